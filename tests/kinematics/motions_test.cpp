#include "dqanim/kinematics/motions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "dqanim/kinematics/helix.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;
using Vec3 = Eigen::Vector3d;
using DQ = DualQuaterniond;

TEST(ConstantMotion, SamePoseAtEveryTime) {
  SeededRandom rng;
  const DQ pose = rng.pose(3);
  const ConstantMotion motion(pose);
  for (double t : {-1e9, 0.0, 1.5, 1e9}) EXPECT_EQ(motion.poseAt(t), pose);
  EXPECT_EQ(ConstantMotion().poseAt(2.0), DQ());
}

TEST(ComposedMotion, ChildRelativeToParent) {
  // The parent translates by (t, 0, 0); the child turns by 90°·t about its z axis. A point
  // (1, 0, 0) of the child at t = 1: turned to (0, 1, 0) in the parent, then moved to (1, 1, 0).
  class Sliding final : public Motion {
   public:
    DQ poseAt(double t) const override { return DQ::fromTranslation(Vec3(t, 0, 0)); }
  };
  class Turning final : public Motion {
   public:
    DQ poseAt(double t) const override {
      return DQ::fromRotation(Quaterniond::fromAxisAngle(Vec3::UnitZ(), t * std::numbers::pi / 2));
    }
  };
  const ComposedMotion composed(std::make_shared<Sliding>(), std::make_shared<Turning>());
  EXPECT_MATRIX_NEAR(composed.poseAt(1.0).transformPoint(Vec3(1, 0, 0)), Vec3(1, 1, 0), 1e-15);
  EXPECT_MATRIX_NEAR(composed.poseAt(0.0).transformPoint(Vec3(1, 0, 0)), Vec3(1, 0, 0), 0.0);
}

TEST(ComposedMotion, IsTheProductAndNests) {
  SeededRandom rng;
  const auto helix = std::make_shared<HelixMotion>(1.0, 0.5, 3.0);
  const DQ offset = rng.pose(2);
  const auto fixed = std::make_shared<ConstantMotion>(offset);
  const auto arm = std::make_shared<ComposedMotion>(helix, fixed);
  const ComposedMotion hand(arm, helix);
  for (double t : {0.0, 0.4, 2.0}) {
    EXPECT_DQ_NEAR(arm->poseAt(t), helix->poseAt(t) * offset, 0.0);
    EXPECT_DQ_NEAR(hand.poseAt(t), helix->poseAt(t) * offset * helix->poseAt(t), 1e-15);
    EXPECT_TRUE(hand.poseAt(t).isUnit(1e-14));
  }
  EXPECT_EQ(arm->parent(), helix);
  EXPECT_EQ(arm->child(), fixed);
}

TEST(SampleTrail, TimesIncludeBothEndsExactly) {
  const std::vector<double> times = sampleTimes(0.1, 0.7, 7);
  ASSERT_EQ(times.size(), 7u);
  EXPECT_EQ(times.front(), 0.1);
  EXPECT_EQ(times.back(), 0.7);
  for (std::size_t k = 1; k < times.size(); ++k) EXPECT_NEAR(times[k] - times[k - 1], 0.1, 1e-15);
  const std::vector<double> backwards = sampleTimes(1.0, 0.0, 3);
  EXPECT_EQ(backwards, (std::vector<double>{1.0, 0.5, 0.0}));
}

TEST(SampleTrail, FollowsTheMotion) {
  const HelixMotion helix(2.0, 0.25, 5.0);
  const std::vector<Vec3> trail = sampleTrail(helix, 0.0, 5.0, 11);
  ASSERT_EQ(trail.size(), 11u);
  for (std::size_t k = 0; k < trail.size(); ++k) {
    EXPECT_MATRIX_NEAR(trail[k], helix.curve(0.5 * double(k)), 1e-15);
  }
  // Another body point: the corner (1, 1, 1) of the cube.
  const std::vector<Vec3> corner = sampleTrail(helix, 1.0, 2.0, 2, Vec3(1, 1, 1));
  EXPECT_MATRIX_NEAR(corner[1], helix.poseAt(2.0).transformPoint(Vec3(1, 1, 1)), 0.0);
}

TEST(MotionsDeathTest, PreconditionMessages) {
  const ConstantMotion still;
  EXPECT_DEATH(sampleTrail(still, 0, 1, 1), "dqanim::sampleTrail\\(\\): at least two samples");
  EXPECT_DEATH(sampleTimes(0, 1, 0), "dqanim::sampleTimes\\(\\): at least two samples");
  EXPECT_DEATH(ComposedMotion(nullptr, std::make_shared<ConstantMotion>()),
               "dqanim::ComposedMotion::ComposedMotion\\(\\): the parent is null");
  EXPECT_DEATH(ComposedMotion(std::make_shared<ConstantMotion>(), nullptr),
               "dqanim::ComposedMotion::ComposedMotion\\(\\): the child is null");
}

}  // namespace
}  // namespace dqanim
