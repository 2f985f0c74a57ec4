#pragma once
/// \file
/// Link frames of the open revolute chain of a factorization (t − H_1)⋯(t − H_n), placed the way
/// Denavit–Hartenberg parameters need them (Craig's "modified" convention), at home (t = ∞).
///
/// At t = ∞ every factor is the identity pose (linkage.hpp), so joint i's axis is L_i =
/// rotationAxis(H_i) itself. Frame i has z_i = the direction u_i of L_i, its origin o_i on L_i at
/// the foot of the common normal with L_{i+1}, and x_i along that common normal, pointing towards
/// L_{i+1}. Then frame i−1 to frame i is Rot_x(α_{i−1}) Trans_x(a_{i−1}) Rot_z(θ_i) Trans_z(d_i)
/// with a_{i−1} the distance of L_{i−1} and L_i, α_{i−1} the angle from z_{i−1} to z_i about
/// x_{i−1}, and d_i, θ_i the offset and angle along z_i from x_{i−1} to x_i. Degenerate cases:
/// - intersecting axes (a = 0): x_i = u_i × u_{i+1} / |u_i × u_{i+1}|;
/// - parallel axes (sin angle ≤ 1e-12): the origin is the foot of the perpendicular from o_{i−1}
///   (from the origin for i = 1) and x_i points towards L_{i+1} (or is carried over when the lines
///   coincide);
/// - the last frame (no L_{n+1}): origin at the foot of the common normal with L_{n−1}, x_n the
///   part of x_{n−1} perpendicular to u_n;
/// - whenever the rule gives no direction, the part of the previous x (of the base x for i = 1)
///   perpendicular to u_i, or of the base y when that vanishes too.
/// Rotating the joint by θ about z_i turns every later frame about L_i: at joint angles
/// φ_i(t) = rotationAngle(H_i, t) the chain's end frame (base_T_n · frame_n⁻¹ at home) is P(t)'s pose.
///
/// Example:
///
///     // The frames of the revolute joints of a factorization at its home pose (a URDF's joints):
///     const std::vector<Eigen::Matrix4d> frames = homeJointFrames(factorization.factors);

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <vector>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "dqanim/kinematics/polynomial/line.hpp"

namespace dqanim {

namespace detail {

/// The unit part of v perpendicular to the unit u, or nothing (zero) when it is below 1e-12.
template <class T>
Eigen::Matrix<T, 3, 1> perpendicularUnit(const Eigen::Matrix<T, 3, 1>& v,
                                         const Eigen::Matrix<T, 3, 1>& u) {
  const Eigen::Matrix<T, 3, 1> p = v - u * u.dot(v);
  const T n = p.norm();
  return n > T(1e-12) ? Eigen::Matrix<T, 3, 1>(p / n) : Eigen::Matrix<T, 3, 1>::Zero();
}

/// x from the candidate, else from the fallback, else from the base y (see the file comment).
template <class T>
Eigen::Matrix<T, 3, 1> frameX(const Eigen::Matrix<T, 3, 1>& candidate,
                              const Eigen::Matrix<T, 3, 1>& fallback,
                              const Eigen::Matrix<T, 3, 1>& u) {
  using V = Eigen::Matrix<T, 3, 1>;
  for (const V& v : {candidate, fallback, V(V::UnitX()), V(V::UnitY())}) {
    const V x = perpendicularUnit(v, u);
    if (x != V::Zero()) return x;
  }
  // Not reached: a unit u is parallel to at most one of the base x and y.
  return V::UnitZ();
}

}  // namespace detail

/// The home frames base_T_i (4×4, graphics convention [R o; 0 1]) of the joints of the open chain
/// (t − H_1)⋯(t − H_n), as the file comment defines them. Precondition: each H_i has a non-zero
/// primal vector part (rotationAxis()).
template <class T>
std::vector<Eigen::Matrix<T, 4, 4>> homeJointFrames(const std::vector<DualQuaternion<T>>& factors) {
  using V = Eigen::Matrix<T, 3, 1>;
  std::vector<Line<T>> axes;
  for (const DualQuaternion<T>& h : factors) axes.push_back(rotationAxis(h));
  std::vector<Eigen::Matrix<T, 4, 4>> frames;
  V previous_origin = V::Zero(), previous_x = V::UnitX();
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const Line<T>& l = axes[i];
    const V u = l.direction;
    const bool last = i + 1 == axes.size();
    const Line<T>& neighbour = last ? (i > 0 ? axes[i - 1] : l) : axes[i + 1];
    const bool parallel = u.cross(neighbour.direction).norm() <= T(1e-12);
    V origin, x_candidate = V::Zero();
    if (parallel) {
      // Every point is a foot: the one nearest the previous origin.
      origin = l.point() + u * u.dot(previous_origin - l.point());
      if (!last) x_candidate = neighbour.point() - origin;
    } else {
      origin = l.point() + u * l.footParameter(neighbour);
      const V foot = neighbour.point() + neighbour.direction * neighbour.footParameter(l);
      if (!last) {
        x_candidate = foot - origin;
        if (x_candidate.norm() <= T(1e-12)) x_candidate = u.cross(neighbour.direction);
      }
    }
    const V x = detail::frameX<T>(x_candidate, previous_x, u);
    Eigen::Matrix<T, 4, 4> f = Eigen::Matrix<T, 4, 4>::Identity();
    f.template block<3, 1>(0, 0) = x;
    f.template block<3, 1>(0, 1) = u.cross(x);
    f.template block<3, 1>(0, 2) = u;
    f.template block<3, 1>(0, 3) = origin;
    frames.push_back(f);
    previous_origin = origin;
    previous_x = x;
  }
  return frames;
}

/// The inverse of a rigid 4×4 transform [R o; 0 1]: [Rᵀ −Rᵀo; 0 1].
template <class T>
Eigen::Matrix<T, 4, 4> invertedRigid(const Eigen::Matrix<T, 4, 4>& m) {
  Eigen::Matrix<T, 4, 4> r = Eigen::Matrix<T, 4, 4>::Identity();
  const Eigen::Matrix<T, 3, 3> rt = m.template topLeftCorner<3, 3>().transpose();
  r.template topLeftCorner<3, 3>() = rt;
  r.template block<3, 1>(0, 3) = -rt * m.template block<3, 1>(0, 3);
  return r;
}

}  // namespace dqanim
