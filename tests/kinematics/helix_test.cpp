#include "dqanim/kinematics/helix.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dqanim/kinematics/homogeneous_matrix.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat4 = Eigen::Matrix4d;

TEST(Helix, Example27MatrixA) {
  // A(t) = [1 0 0 0; α cos t − α, cos(2πt/T), −sin(2πt/T), 0; α sin t, sin(2πt/T), cos(2πt/T), 0;
  //         β t, 0, 0, 1], the weight-first matrix of Example 2.7.
  const double alpha = 2, beta = 0.5, period = 7.5;
  const HelixMotion helix(alpha, beta, period);
  for (double t : {0.0, 1.0, 2.0, 3.3, period}) {
    const double phi = 2 * std::numbers::pi * t / period;
    Mat4 a;
    a << 1, 0, 0, 0,                                                    //
        alpha * std::cos(t) - alpha, std::cos(phi), -std::sin(phi), 0,  //
        alpha * std::sin(t), std::sin(phi), std::cos(phi), 0,           //
        beta * t, 0, 0, 1;
    const DualQuaterniond q = helix.poseAt(t);
    EXPECT_TRUE(q.isUnit(1e-15));
    EXPECT_MATRIX_NEAR(toWeightFirstMatrix(q), a, 1e-15) << t;
    EXPECT_MATRIX_NEAR(q.transformPoint(Vec3::Zero()), helix.curve(t), 1e-15);
  }
}

TEST(Helix, StartsAtTheIdentityAndTurnsOncePerPeriod) {
  const HelixMotion helix(1.5, -0.25, 4.0);
  EXPECT_EQ(helix.poseAt(0.0), DualQuaterniond());
  // After one period the body has turned by 2π about z: the rotation quaternion is −1.
  EXPECT_QUAT_NEAR(helix.rotation(4.0), Quaterniond(-1, 0, 0, 0), 1e-15);
  EXPECT_MATRIX_NEAR(helix.poseAt(1.0).transformVector(Vec3::UnitX()), Vec3::UnitY(), 1e-15);
  EXPECT_MATRIX_NEAR(helix.poseAt(3.0).transformVector(Vec3::UnitZ()), Vec3::UnitZ(), 0.0);
}

TEST(Helix, TheReferencePointRunsOnAHelix) {
  // γ(t) lies on the cylinder of radius α about the vertical line through (−α, 0) and rises β t.
  const double alpha = 2.5, beta = 0.3;
  const HelixMotion helix(alpha, beta, 10.0);
  for (double t = -3; t <= 12; t += 0.7) {
    const Vec3 p = helix.poseAt(t).transformPoint(Vec3::Zero());
    EXPECT_NEAR(std::hypot(p.x() + alpha, p.y()), alpha, 1e-14);
    EXPECT_NEAR(p.z(), beta * t, 1e-15);
  }
  EXPECT_EQ(helix.alpha(), alpha);
  EXPECT_EQ(helix.beta(), beta);
  EXPECT_EQ(helix.period(), 10.0);
}

TEST(HelixDeathTest, PreconditionMessages) {
  EXPECT_DEATH(HelixMotion(1, 1, 0), "dqanim::HelixMotion::HelixMotion\\(\\): the period is zero");
  EXPECT_DEATH(HelixMotion(INFINITY, 1, 1),
               "dqanim::HelixMotion::HelixMotion\\(\\): the parameters must be finite");
}

}  // namespace
}  // namespace dqanim
