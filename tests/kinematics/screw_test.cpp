#include "dqanim/kinematics/screw.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;
using Vec3 = Eigen::Vector3d;
using DQ = DualQuaterniond;

TEST(Screw, FromScrewMovesPointsLikeAScrew) {
  // A point on the axis only slides; the axis direction is fixed.
  const Vec3 point(1, -2, 0.5);
  const Screw<double> s = screwThroughPoint(Vec3(0, 0, 2), point, 1.1, 0.75);
  const DQ q = fromScrew(s);
  EXPECT_TRUE(q.isUnit(1e-15));
  EXPECT_MATRIX_NEAR(q.transformPoint(point), point + Vec3(0, 0, 0.75), 1e-15);
  EXPECT_MATRIX_NEAR(q.transformVector(Vec3::UnitZ()), Vec3::UnitZ(), 1e-15);
  EXPECT_MATRIX_NEAR(s.pointOnAxis(), Vec3(1, -2, 0), 1e-15);
  EXPECT_NEAR(s.direction.dot(s.moment), 0.0, 1e-15);
}

TEST(Screw, RoundTripRandom) {
  SeededRandom rng;
  for (int n = 0; n < 1000; ++n) {
    const DQ q = rng.pose(3);
    const Screw<double> s = toScrew(q);
    EXPECT_NEAR(s.direction.norm(), 1.0, 1e-15);
    EXPECT_NEAR(s.direction.dot(s.moment), 0.0, 1e-13);
    EXPECT_GE(s.angle, 0.0);
    EXPECT_LE(s.angle, 2 * std::numbers::pi);
    EXPECT_DQ_NEAR(fromScrew(s), q, 1e-13);
  }
}

TEST(Screw, PureTranslationBranch) {
  const DQ q = DQ::fromTranslation(Vec3(0, 3, 4));
  const Screw<double> s = toScrew(q);
  EXPECT_EQ(s.angle, 0.0);  // reached the A = 0 branch
  EXPECT_MATRIX_NEAR(s.direction, Vec3(0, 0.6, 0.8), 1e-16);
  EXPECT_NEAR(s.slide, 5.0, 1e-15);
  EXPECT_EQ(s.moment, Vec3::Zero());
  EXPECT_DQ_NEAR(fromScrew(s), q, 1e-15);
  // The identity: x axis, nothing else.
  const Screw<double> id = toScrew(DQ());
  EXPECT_EQ(id.direction, Vec3::UnitX());
  EXPECT_EQ(id.slide, 0.0);
}

TEST(Screw, LogExpRoundTrip) {
  SeededRandom rng;
  for (int n = 0; n < 1000; ++n) {
    const DQ q = rng.pose(3);
    EXPECT_DQ_NEAR(exp(log(q)), q, 1e-13);
  }
}

TEST(Screw, ExpOfPureDualIsTranslation) {
  const DualVector<double> x{Vec3::Zero(), Vec3(1, 2, 3)};
  EXPECT_DQ_NEAR(exp(x), DQ::fromTranslation(Vec3(2, 4, 6)), 0.0);
}

TEST(Screw, PowFollowsTheScrew) {
  SeededRandom rng;
  for (int n = 0; n < 300; ++n) {
    const DQ q = rng.pose(3);
    const Screw<double> s = toScrew(q);
    const double t = rng.uniform(-2, 2);
    Screw<double> st = s;
    st.angle *= t;
    st.slide *= t;
    EXPECT_DQ_NEAR(pow(q, t), fromScrew(st), 1e-12);
    EXPECT_DQ_NEAR(pow(q, 0.5) * pow(q, 0.5), q, 1e-13);
    EXPECT_TRUE(pow(q, t).isUnit(1e-14));
  }
}

TEST(Screw, TinyRotationsKeepFullAccuracy) {
  // θ = 1e-9 with a translation across the axis: the moment is huge (the axis is far away) but
  // pow stays accurate, because exp/log are written in A and B, not in u and m.
  const Quaterniond r = Quaterniond::fromAxisAngle(Vec3::UnitZ(), 1e-9);
  const DQ q = DQ::fromRotationTranslation(r, Vec3(1, 0, 0.5));
  const DualVector<double> l = log(q);
  EXPECT_LT(l.primal.norm(), 0.1);  // below the series threshold of cosMinusSincOverX2
  const DQ half = pow(q, 0.5);
  EXPECT_DQ_NEAR(half * half, q, 1e-16);
  // Compare with long double: the relative motion at t = 0.3.
  using LD = long double;
  const DualQuaternion<LD> ql = q.cast<LD>();
  const DualQuaternion<LD> pl = pow(ql, LD(0.3));
  EXPECT_DQ_NEAR(pow(q, 0.3), pl.cast<double>(), 2e-16);
}

TEST(Screw, LongWayAroundCornerCase) {
  // Q1 = −1: a rotation by 2π with a translation. log must not produce NaN.
  const DQ q(Quaterniond(-1, 0, 0, 0), Quaterniond(0, 0, 0, -0.5));  // −(1 + ε/2 · (0,0,1))
  const DualVector<double> l = log(q);
  EXPECT_MATRIX_NEAR(l.primal, Vec3(0, 0, std::numbers::pi), 1e-15);  // reached the Q1 = −1 branch
  EXPECT_DQ_NEAR(exp(l), q, 1e-15);
  const DQ mid = pow(q, 0.5);
  EXPECT_TRUE(mid.isUnit(1e-15));
  EXPECT_MATRIX_NEAR(mid.translation(), Vec3(0, 0, 0.5), 1e-15);
}

}  // namespace
}  // namespace dqanim
