#pragma once
/// \file
/// The simple motions (a constant pose, one motion relative to another) and sampling a motion for
/// drawing its trail.
///
/// Example:
///
///     auto parent = std::make_shared<HelixMotion>(1.0, 0.5, 2 * std::numbers::pi);
///     auto child = std::make_shared<ConstantMotion>(DualQuaterniond::fromTranslation({0, 0, 1}));
///     const ComposedMotion world_T_child(parent, child);  // world_T_parent(t) · parent_T_child
///     const std::vector<Eigen::Vector3d> trail = sampleTrail(world_T_child, 0.0, 6.28, 64);

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/motion.hpp"

namespace dqanim {

/// A body at rest: poseAt(t) = pose for every t.
class ConstantMotion final : public Motion {
 public:
  /// Precondition: pose is unit (not checked).
  explicit ConstantMotion(const DualQuaterniond& pose = DualQuaterniond()) : pose_(pose) {}
  DualQuaterniond poseAt(double) const override { return pose_; }
  /// The pose, zero twist and zero twist derivative.
  PoseDerivatives derivativesAt(double) const override { return {pose_}; }
  const DualQuaterniond& pose() const { return pose_; }

 private:
  DualQuaterniond pose_;
};

/// A body moving relative to a moving parent body:
///   world_T_child(t) = world_T_parent(t) * parent_T_child(t),
/// i.e. poseAt(t) = parent->poseAt(t) * child->poseAt(t) (apply the child's motion, then the
/// parent's; docs/conventions.md, composition order). Chains nest: the parent may itself be a
/// ComposedMotion.
class ComposedMotion final : public Motion {
 public:
  /// Preconditions: parent and child are not null.
  ComposedMotion(std::shared_ptr<const Motion> parent, std::shared_ptr<const Motion> child);
  DualQuaterniond poseAt(double t) const override;
  /// composeDerivatives() of the parent's and the child's derivatives: the child's world body
  /// twist through the chain.
  PoseDerivatives derivativesAt(double t) const override;
  const std::shared_ptr<const Motion>& parent() const { return parent_; }
  const std::shared_ptr<const Motion>& child() const { return child_; }

 private:
  std::shared_ptr<const Motion> parent_;
  std::shared_ptr<const Motion> child_;
};

/// The times t0 + (t1 − t0) k / (samples − 1), k = 0 … samples − 1 (t0 and t1 exactly included;
/// t1 < t0 runs backwards). Precondition: samples ≥ 2.
std::vector<double> sampleTimes(double t0, double t1, int samples);

/// The trail of a body point for an overlay: motion.poseAt(t_k).transformPoint(point) at the
/// times sampleTimes(t0, t1, samples). `point` is in body coordinates (default: the reference
/// point, the body origin); the result is in the motion's parent frame.
/// Precondition: samples ≥ 2.
std::vector<Eigen::Vector3d> sampleTrail(const Motion& motion, double t0, double t1, int samples,
                                         const Eigen::Vector3d& point = Eigen::Vector3d::Zero());

}  // namespace dqanim
