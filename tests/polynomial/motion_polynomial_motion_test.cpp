#include "dqanim/kinematics/polynomial/motion_polynomial_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "polynomial/polynomial_test_support.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;

TEST(MotionPolynomialMotion, PoseIsThePointMapOfTrditev611WithTheFactorOneHalf) {
  const DualQuaternionPolynomiald p = test::example624();
  const MotionPolynomialMotion motion(p);
  SeededRandom random;
  for (double t : {-2.0, 0.0, 0.5, 3.0}) {
    const DualQuaterniond pose = motion.poseAtParameter(t);
    EXPECT_TRUE(pose.isUnit(1e-14));
    const DualQuaterniond q = p(t);
    const Quaterniond p1 = q.primal(), p2 = q.dual();
    const Eigen::Vector3d x = random.vector(2.0);
    // x ↦ (P1 x P1* + 2 P2 P1*) / (P1 P1*).
    const Quaterniond image =
        (p1 * Quaterniond::pure(x) * p1.conjugated() + p2 * p1.conjugated() * 2.0) /
        p1.squaredNorm();
    EXPECT_MATRIX_NEAR(pose.transformPoint(x), image.vec(), 1e-13);
    EXPECT_TRUE(motion.poseAt(t).isSamePose(pose, 0.0));
  }
  EXPECT_TRUE(motion.poseAtInfinity().isSamePose(DualQuaterniond(), 0.0));
  EXPECT_TRUE(motion.poseAtParameter(1e8).isSamePose(DualQuaterniond(), 1e-7));
}

TEST(MotionPolynomialMotion, SweepCoversTheWholeClosedMotionSmoothly) {
  SeededRandom random;
  const auto p =
      DualQuaternionPolynomiald::fromLinearFactors(test::randomRotationQuaternions(random, 3));
  const MotionPolynomialMotion motion(p, MotionPolynomialMotion::Parametrization::kWholeMotion,
                                      2.0);
  // Both ends are t = ∞.
  EXPECT_TRUE(motion.poseAtSweep(0.0).isSamePose(motion.poseAtInfinity(), 1e-14));
  EXPECT_TRUE(motion.poseAtSweep(1.0).isSamePose(motion.poseAtInfinity(), 1e-14));
  // Interior sweep parameters are polynomial parameters.
  for (double s : {0.1, 0.37, 0.5, 0.93}) {
    const double t = motion.parameterOfSweep(s);
    EXPECT_NEAR(motion.sweepOfParameter(t), s, 1e-14);
    EXPECT_TRUE(motion.poseAtSweep(s).isSamePose(motion.poseAtParameter(t), 1e-13));
    // poseAt(time) with period 2 sweeps s = time/2.
    EXPECT_TRUE(motion.poseAt(2.0 * s).isSamePose(motion.poseAtSweep(s), 1e-14));
    EXPECT_TRUE(motion.poseAt(2.0 * s - 4.0).isSamePose(motion.poseAtSweep(s), 1e-13));
  }
  // Continuity across s = 0 ≡ 1: small steps give small pose changes (up to the sign of Q).
  const Eigen::Vector3d x(0.3, -0.2, 0.5);
  double largest_jump = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double s0 = i / 1000.0 - 0.0005, s1 = i / 1000.0 + 0.0005;
    largest_jump = std::max(largest_jump, (motion.poseAtSweep(s0).transformPoint(x) -
                                           motion.poseAtSweep(s1).transformPoint(x))
                                              .norm());
  }
  EXPECT_LT(largest_jump, 0.2);
}

// A direct evaluation of P(1e300) overflows and |P1(t)|² of a polynomial of size 2^-600
// underflows (which aborted in DualQuaternion::normalized()); neither happens now.
TEST(MotionPolynomialMotion, HugeParametersAndTinyPolynomialsGiveTheirPoses) {
  const MotionPolynomialMotion motion(test::example624());
  for (double t : {1e300, -1e300, 1.7e308, 1e200, 1e20}) {
    const DualQuaterniond pose = motion.poseAtParameter(t);
    EXPECT_TRUE(pose.coefficients().allFinite()) << t;
    EXPECT_TRUE(pose.isSamePose(motion.poseAtInfinity(), 1e-12)) << t;
  }
  EXPECT_TRUE(motion.poseAtParameter(std::numeric_limits<double>::infinity())
                  .isSamePose(motion.poseAtInfinity(), 0.0));
  const MotionPolynomialMotion tiny(test::example624() * std::ldexp(1.0, -600));
  for (double t : {-2.0, 0.0, 0.5, 3.0, 1e30}) {
    EXPECT_TRUE(tiny.poseAtParameter(t).isSamePose(motion.poseAtParameter(t), 0.0)) << t;
  }
  EXPECT_TRUE(tiny.poseAtInfinity().isSamePose(DualQuaterniond(), 0.0));
}

TEST(MotionPolynomialMotionDeathTest, ZeroPeriodIsRefused) {
  EXPECT_DEATH(MotionPolynomialMotion(test::example624(),
                                      MotionPolynomialMotion::Parametrization::kWholeMotion, 0.0),
               "dqanim::MotionPolynomialMotion::MotionPolynomialMotion\\(\\): the period is not "
               "positive");
}

}  // namespace
}  // namespace dqanim
