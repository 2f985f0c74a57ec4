#pragma once
/// \file
/// The one place where kinematics poses become renderer transforms: unit dual quaternions and
/// graphics-convention 4×4 matrices ([R t; 0 1], row-major as numbers; see
/// kinematics/homogeneous_matrix.hpp) to glm::mat4 (column-major storage, column vectors).
/// Convert once per pose at the boundary; the rest of the renderer sees only glm.
///
/// Example:
///
///     renderer::MeshInstance body;
///     body.world_from_body = preview::toGlm(world_T_body);  // a unit DualQuaterniond

#include <Eigen/Core>
#include <array>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "dqanim/kinematics/dual_quaternion.hpp"

namespace dqanim::preview {

/// world_from_body as glm::mat4 from the unit dual quaternion Q = R + (ε/2) T R (v ↦ R v + t):
/// the upper 3×3 is R (Trditev 2.6 / 3.8, from Q.rotation()), the last column is
/// t = 2 Q2 R* (Q.translation()), the last row (0, 0, 0, 1). Computed in double, rounded to float
/// once. Precondition: Q is unit (not checked; a non-unit Q gives a non-rigid matrix).
template <class T>
glm::mat4 toGlm(const DualQuaternion<T>& q) {
  const auto r = q.rotation().toRotationMatrix();
  const auto t = q.translation();
  glm::mat4 m(1.0f);
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) m[col][row] = static_cast<float>(r(row, col));
  }
  m[3][0] = static_cast<float>(t[0]);
  m[3][1] = static_cast<float>(t[1]);
  m[3][2] = static_cast<float>(t[2]);
  return m;
}

/// A point or direction in float for the renderer (rounded once).
inline glm::vec3 toVec3(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

/// A renderer point or direction in double (exactly).
inline Eigen::Vector3d toEigen(const glm::vec3& v) { return {v.x, v.y, v.z}; }

/// glm::mat4 from 16 numbers in row-major order (the graphics convention of dqanim's files:
/// row 0 is (r00, r01, r02, tx), …, row 3 is (0, 0, 0, 1)). Any affine matrix is accepted as is.
inline glm::mat4 fromRowMajor(const std::array<double, 16>& rows) {
  glm::mat4 m;
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) m[col][row] = static_cast<float>(rows[4 * row + col]);
  }
  return m;
}

}  // namespace dqanim::preview
