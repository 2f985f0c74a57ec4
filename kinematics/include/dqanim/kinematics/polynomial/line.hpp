#pragma once
/// \file
/// Oriented lines in space in Plücker form (direction u, moment m = c × u), the way joint axes of
/// revolute linkages are described (thesis §5.4's screw axes; §6's linkages).
///
/// Class invariant: |u| = 1 and u·m = 0. The point of the line nearest the origin is u × m
/// (since u × (c × u) = c − u (u·c)), the same convention as Screw in kinematics/screw.hpp.
///
/// Example:
///
///     const Lined axis = Lined::throughPoint({1, 0, 0}, {0, 0, 1});  // along z, through (1, 0, 0)
///     const Lined moved = axis.transformed(pose);

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "dqanim/common/assert.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"

namespace dqanim {

template <class T>
struct Line {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  Vector3 direction = Vector3::UnitX();  ///< u, unit
  Vector3 moment = Vector3::Zero();      ///< m = c × u for any point c of the line

  /// The line through `point` along `direction` (need not be unit; must not be zero).
  static Line throughPoint(const Vector3& point, const Vector3& direction) {
    const T n = direction.norm();
    DQANIM_ASSERT(n > T(0), "dqanim::Line::throughPoint(): the direction is zero");
    Line l;
    l.direction = direction / n;
    l.moment = point.cross(l.direction);
    return l;
  }

  /// The point of the line nearest the origin, u × m.
  Vector3 point() const { return direction.cross(moment); }

  /// The image of the line under a unit dual quaternion pose (a point and the direction moved).
  Line transformed(const DualQuaternion<T>& pose) const {
    return throughPoint(pose.transformPoint(point()), pose.transformVector(direction));
  }

  /// The angle between the directions, in [0, π] (oriented lines: u and −u differ by π).
  T angleTo(const Line& o) const {
    using std::atan2;
    return atan2(direction.cross(o.direction).norm(), direction.dot(o.direction));
  }
  /// The angle between the undirected lines, in [0, π/2] (the twist of a link).
  T undirectedAngleTo(const Line& o) const {
    using std::abs;
    using std::atan2;
    return atan2(direction.cross(o.direction).norm(), abs(direction.dot(o.direction)));
  }
  /// The distance between the lines (the length of their common normal); for parallel lines the
  /// distance of the point of `o` from this line.
  T distanceTo(const Line& o) const {
    using std::abs;
    const Vector3 n = direction.cross(o.direction);
    const T s = n.norm();
    const Vector3 w = o.point() - point();
    // Parallel below 1e-12 in sin(angle): |w × u| is then the distance exactly.
    if (s <= T(1e-12)) return w.cross(direction).norm();
    return abs(w.dot(n)) / s;
  }
  /// The parameter λ of the foot point() + λ u on this line of the common normal with `o`.
  /// For parallel lines (sin angle ≤ 1e-12) every point is a foot and 0 is returned.
  T footParameter(const Line& o) const {
    const T b = direction.dot(o.direction);
    const T denom = T(1) - b * b;
    if (direction.cross(o.direction).norm() <= T(1e-12)) return T(0);
    const Vector3 w = point() - o.point();
    const T d = direction.dot(w);
    const T e = o.direction.dot(w);
    return (b * e - d) / denom;
  }
};

using Lined = Line<double>;

}  // namespace dqanim
