#include "dqanim/kinematics/polynomial/linkage.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "dqanim/kinematics/polynomial/motion_polynomial_motion.hpp"
#include "polynomial/polynomial_test_support.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;

void expectSameLine(const Line<double>& a, const Line<double>& b, double tolerance) {
  EXPECT_LT(std::min((a.direction - b.direction).norm(), (a.direction + b.direction).norm()),
            tolerance);
  EXPECT_LT(a.distanceTo(b), tolerance);
}

TEST(Linkage, OpenChainEndsAtThePoseOfP) {
  SeededRandom random;
  const auto h = test::randomRotationQuaternions(random, 4);
  const auto p = DualQuaternionPolynomiald::fromLinearFactors(h);
  const MotionPolynomialMotion motion(p);
  for (double t : {-2.0, 0.3, 5.0}) {
    const auto poses = linkPoses(h, t);
    ASSERT_EQ(poses.size(), 5u);
    EXPECT_TRUE(poses.back().isSamePose(motion.poseAtParameter(t), 1e-12));
    const auto axes = jointAxes(h, t);
    ASSERT_EQ(axes.size(), 4u);
    // Joint i's axis is carried by link i−1 and by link i alike (the joint turns about it).
    for (std::size_t i = 0; i < 4; ++i) {
      expectSameLine(axes[i], rotationAxis(h[i]).transformed(poses[i + 1]), 1e-12);
    }
    // The fixed joint does not move.
    expectSameLine(axes[0], rotationAxis(h[0]), 1e-15);
  }
  const auto home = jointAxesAtInfinity(h);
  const auto far = jointAxes(h, 1e9);
  for (std::size_t i = 0; i < 4; ++i) expectSameLine(home[i], far[i], 1e-7);
}

TEST(Linkage, Example624ClosesIntoABennettLoop) {
  const auto a = analyzeMotionPolynomial(test::example624());
  const auto f = factorizeAll(a);
  ASSERT_EQ(f.size(), 2u);
  const FourBarLoop<double> home = bennettLoopAtInfinity(f[0].factors, f[1].factors);
  EXPECT_LT(home.bennettDefect(), 1e-12);
  for (double t : {-10.0, -1.0, 0.0, 0.5, 2.0, 30.0}) {
    const FourBarLoop<double> loop = bennettLoop(f[0].factors, f[1].factors, t);
    EXPECT_LT(loop.bennettDefect(), 1e-12) << "t = " << t;
    // Link lengths and twists are those of the home configuration (rigid links).
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(loop.link_lengths[i], home.link_lengths[i], 1e-12);
      EXPECT_NEAR(loop.twists[i], home.twists[i], 1e-12);
    }
    // The end effector carries both of its joint axes: the loop closes.
    const DualQuaterniond end = MotionPolynomialMotion(a.monic).poseAtParameter(t);
    expectSameLine(loop.axes[1], rotationAxis(f[0].factors[1]).transformed(end), 1e-12);
    expectSameLine(loop.axes[2], rotationAxis(f[1].factors[1]).transformed(end), 1e-12);
  }
  // A proper spatial loop: non-zero lengths and twists.
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_GT(home.link_lengths[i], 1e-3);
    EXPECT_GT(home.twists[i], 1e-3);
  }
}

TEST(Linkage, RandomQuadraticMotionsGiveBennettLoops) {
  SeededRandom random(22);
  for (int trial = 0; trial < 5; ++trial) {
    const auto p =
        DualQuaternionPolynomiald::fromLinearFactors(test::randomRotationQuaternions(random, 2));
    const auto a = analyzeMotionPolynomial(p);
    ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable);
    const auto f = factorizeAll(a);
    ASSERT_EQ(f.size(), 2u);
    for (double t : {-1.5, 0.0, 0.7}) {
      EXPECT_LT(bennettLoop(f[0].factors, f[1].factors, t).bennettDefect(), 1e-10);
    }
  }
}

TEST(Linkage, ARandomFourBarIsNotBennett) {
  SeededRandom random(23);
  std::array<Line<double>, 4> axes;
  for (auto& l : axes) l = Line<double>::throughPoint(random.vector(), random.vector());
  EXPECT_GT(fourBarLoop(axes).bennettDefect(), 1e-3);
}

}  // namespace
}  // namespace dqanim
