#pragma once
// Central differences of a motion's poses, for the tests that check analytic derivatives
// (tests/kinematics/pose_derivatives_test.cpp, tests/cli/scene_motion_test.cpp).

#include "dqanim/kinematics/motion.hpp"
#include "dqanim/kinematics/pose_derivatives.hpp"

namespace dqanim::test {

/// Central differences of poseAt() with step δ, the neighbours' signs aligned with X(t)
/// (independent of Motion's default, so that a motion overriding derivativesAt() is compared with
/// its poses, not with itself): Ẋ ≈ (X(t+δ) − X(t−δ))/2δ, Ẍ ≈ (X(t+δ) − 2X(t) + X(t−δ))/δ².
inline PoseDerivatives finiteDifferences(const Motion& m, double t, double delta) {
  const DualQuaterniond x = m.poseAt(t);
  const auto aligned = [&](double u) {
    const DualQuaterniond q = m.poseAt(u);
    return x.primal().dot(q.primal()) < 0 ? -q : q;
  };
  const DualQuaterniond after = aligned(t + delta), before = aligned(t - delta);
  return fromPoseJet(
      {x, (after - before) / (2 * delta), (after - x * 2.0 + before) / (delta * delta)});
}

}  // namespace dqanim::test
