#pragma once
/// \file
/// One joint of a serial robot (a URDF joint, docs/robots.md) as a Motion: the child link's pose
/// in its parent link's frame as a function of the joint value q(t),
///   parent_T_child(t) = parent_T_joint · J(q(t)),
/// with parent_T_joint the joint's fixed origin and J the joint's own displacement about (revolute)
/// or along (prismatic) its unit axis u, written in the joint frame:
///   revolute:  J(q) = cos(q/2) + u sin(q/2)                 (a rotation by q, Trditev 3.7)
///   prismatic: J(q) = 1 + (ε/2) (0, q u)                    (a translation by q u, eq. 3)
///   fixed:     J(q) = 1.
/// The product order is that of kinematics.md: "apply J, then the origin" is origin · J.
/// A mimic joint (URDF `mimic` element) follows another joint's value: q = multiplier · q_other + offset.
///
/// The joint value over time is a JointCurve: a constant, or keys joined linearly or by the C²
/// natural cubic spline through them (clamped to the first and last key outside them).
///
/// Example:
///
///     const JointCurve q = JointCurve::keys({0, 2}, {0, 1.2}, JointCurve::Interpolation::kLinear);
///     const JointMotion elbow(origin, JointType::kRevolute, Eigen::Vector3d::UnitZ(),
///                             std::make_shared<JointCurve>(q));
///     const DualQuaterniond parent_T_child = elbow.poseAt(1.0);  // q = 0.6

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/motion.hpp"

namespace dqanim {

/// The joint types a JointMotion moves by (URDF's continuous joint is kRevolute without limits).
enum class JointType { kFixed, kRevolute, kPrismatic };

/// J(q) of the file comment: the joint's own displacement by value q about or along the unit
/// `axis` (joint frame). Precondition: axis is unit for kRevolute and kPrismatic.
DualQuaterniond jointDisplacement(JointType type, const Eigen::Vector3d& axis, double q);

/// A joint value q(t) (radians or metres) over time.
class JointCurve {
 public:
  enum class Interpolation {
    kLinear,  ///< straight lines between the keys (continuous, not C¹ at a key)
    kSpline,  ///< the natural cubic spline: through every key, C², zero q″ at the ends
  };
  /// q(t) = value for every t.
  static JointCurve constant(double value);
  /// Through (times[i], values[i]); before the first key and after the last, the end value.
  /// Preconditions: the sizes agree and are ≥ 1, times strictly increasing, all finite.
  static JointCurve keys(std::vector<double> times, std::vector<double> values,
                         Interpolation interpolation);

  /// q(t); precondition: t is not NaN.
  double valueAt(double t) const;
  /// The key values (one for a constant): what a limit check looks at.
  const std::vector<double>& values() const { return values_; }
  const std::vector<double>& times() const { return times_; }

 private:
  JointCurve() = default;
  std::vector<double> times_;
  std::vector<double> values_;
  /// kSpline: the second derivatives q″ at the keys (the natural spline's moments); empty for
  /// linear keys and constants.
  std::vector<double> moments_;
};

/// parent_T_child(t) = origin · J(multiplier · q(t) + offset) of the file comment.
class JointMotion final : public Motion {
 public:
  /// `value` null: the joint stays at q = offset (a fixed joint, or a joint no one drives).
  /// Preconditions: origin unit, axis unit unless type is kFixed.
  JointMotion(const DualQuaterniond& origin, JointType type, const Eigen::Vector3d& axis,
              std::shared_ptr<const JointCurve> value, double multiplier = 1, double offset = 0);

  /// The joint value at t, multiplier · q(t) + offset.
  double jointValueAt(double t) const;
  DualQuaterniond poseAt(double t) const override;

 private:
  DualQuaterniond origin_;
  JointType type_;
  Eigen::Vector3d axis_;
  std::shared_ptr<const JointCurve> value_;
  double multiplier_;
  double offset_;
};

}  // namespace dqanim
