#pragma once
/// \file
/// 4×4 homogeneous matrices of rigid transforms, in both conventions (thesis §2.1–2.2).
///
/// - **Graphics** (our files, outputs and the renderer): [R t; 0 1], translation in the last
///   column, acting on column vectors (x, y, z, 1)ᵀ; row-major when written as numbers.
/// - **Weight-first** (the thesis's A(t), §2.2 and Example 2.7): row 0 is (1, 0, 0, 0), the
///   translation sits in column 0 below it, acting on (w, x, y, z)ᵀ with the weight first:
///   A = [1 0; t R].
/// Both take unit dual quaternions; the From functions expect exact rigid transforms (a rotation
/// block, see isRotationMatrix(), and the fixed row/column of the convention).
///
/// Example:
///
///     const Eigen::Matrix4d m = toGraphicsMatrix(pose);       // [R t; 0 1]
///     const DualQuaterniond back = fromGraphicsMatrix(m);  // the pose again (or −pose)

#include <Eigen/Core>

#include "dqanim/kinematics/dual_quaternion.hpp"

namespace dqanim {

/// [R t; 0 1] of the unit dual quaternion Q = R + (ε/2) T R.
template <class T>
Eigen::Matrix<T, 4, 4> toGraphicsMatrix(const DualQuaternion<T>& q) {
  Eigen::Matrix<T, 4, 4> m = Eigen::Matrix<T, 4, 4>::Identity();
  m.template topLeftCorner<3, 3>() = q.rotation().toRotationMatrix();
  m.template topRightCorner<3, 1>() = q.translation();
  return m;
}

/// The unit dual quaternion of [R t; 0 1] (R by the largest-pivot method, half-turns included).
template <class T>
DualQuaternion<T> fromGraphicsMatrix(const Eigen::Matrix<T, 4, 4>& m) {
  const Eigen::Matrix<T, 3, 3> r = m.template topLeftCorner<3, 3>();
  return DualQuaternion<T>::fromRotationTranslation(Quaternion<T>::fromRotationMatrix(r),
                                                    m.template topRightCorner<3, 1>());
}

/// The thesis's weight-first matrix A = [1 0; t R] (§2.2) of a unit dual quaternion.
template <class T>
Eigen::Matrix<T, 4, 4> toWeightFirstMatrix(const DualQuaternion<T>& q) {
  Eigen::Matrix<T, 4, 4> m = Eigen::Matrix<T, 4, 4>::Identity();
  m.template bottomRightCorner<3, 3>() = q.rotation().toRotationMatrix();
  m.template bottomLeftCorner<3, 1>() = q.translation();
  return m;
}

/// The unit dual quaternion of a weight-first matrix [1 0; t R].
template <class T>
DualQuaternion<T> fromWeightFirstMatrix(const Eigen::Matrix<T, 4, 4>& m) {
  const Eigen::Matrix<T, 3, 3> r = m.template bottomRightCorner<3, 3>();
  return DualQuaternion<T>::fromRotationTranslation(Quaternion<T>::fromRotationMatrix(r),
                                                    m.template bottomLeftCorner<3, 1>());
}

/// Converts between the conventions: the weight-first matrix is the graphics one with the
/// homogeneous coordinate moved from last to first (a permutation similarity P M Pᵀ).
template <class T>
Eigen::Matrix<T, 4, 4> graphicsToWeightFirst(const Eigen::Matrix<T, 4, 4>& g) {
  Eigen::Matrix<T, 4, 4> p = Eigen::Matrix<T, 4, 4>::Zero();
  p(0, 3) = p(1, 0) = p(2, 1) = p(3, 2) = T(1);
  return p * g * p.transpose();
}

}  // namespace dqanim
