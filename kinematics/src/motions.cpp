#include "dqanim/kinematics/motions.hpp"

#include <utility>

#include "dqanim/common/assert.hpp"

namespace dqanim {

ComposedMotion::ComposedMotion(std::shared_ptr<const Motion> parent,
                               std::shared_ptr<const Motion> child)
    : parent_(std::move(parent)), child_(std::move(child)) {
  DQANIM_ASSERT(parent_ != nullptr, "dqanim::ComposedMotion::ComposedMotion(): the parent is null");
  DQANIM_ASSERT(child_ != nullptr, "dqanim::ComposedMotion::ComposedMotion(): the child is null");
}

DualQuaterniond ComposedMotion::poseAt(double t) const {
  // world_T_child = world_T_parent * parent_T_child
  return parent_->poseAt(t) * child_->poseAt(t);
}

PoseDerivatives ComposedMotion::derivativesAt(double t) const {
  return composeDerivatives(parent_->derivativesAt(t), child_->derivativesAt(t));
}

std::vector<double> sampleTimes(double t0, double t1, int samples) {
  DQANIM_ASSERT(samples >= 2, "dqanim::sampleTimes(): at least two samples are needed");
  std::vector<double> times(static_cast<std::size_t>(samples));
  const double step = (t1 - t0) / (samples - 1);
  for (int k = 0; k < samples; ++k) times[static_cast<std::size_t>(k)] = t0 + step * k;
  times.back() = t1;  // exactly, whatever the rounding of the steps
  return times;
}

std::vector<Eigen::Vector3d> sampleTrail(const Motion& motion, double t0, double t1, int samples,
                                         const Eigen::Vector3d& point) {
  DQANIM_ASSERT(samples >= 2, "dqanim::sampleTrail(): at least two samples are needed");
  std::vector<Eigen::Vector3d> trail;
  trail.reserve(static_cast<std::size_t>(samples));
  for (double t : sampleTimes(t0, t1, samples)) {
    trail.push_back(motion.poseAt(t).transformPoint(point));
  }
  return trail;
}

}  // namespace dqanim
