#include "dqanim/kinematics/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;
using Vec3 = Eigen::Vector3d;

TEST(Quaternion, DefaultIsIdentity) {
  const Quaterniond q;
  EXPECT_EQ(q, Quaterniond(1, 0, 0, 0));
  EXPECT_EQ(Quaternionf(), Quaternionf(1, 0, 0, 0));
  EXPECT_EQ(Quaternion<long double>(), Quaternion<long double>(1, 0, 0, 0));
}

TEST(Quaternion, HamiltonUnitProducts) {
  const Quaterniond one(1, 0, 0, 0), i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * i, j);
  EXPECT_EQ(j * i, -k);
  EXPECT_EQ(i * i, -one);
  EXPECT_EQ(j * j, -one);
  EXPECT_EQ(k * k, -one);
  EXPECT_EQ(i * j * k, -one);
}

TEST(Quaternion, ConjugateNormInverse) {
  const Quaterniond q(1, -2, 3, 0.5);
  EXPECT_EQ(q.conjugated(), Quaterniond(1, 2, -3, -0.5));
  EXPECT_DOUBLE_EQ(q.squaredNorm(), 1 + 4 + 9 + 0.25);
  EXPECT_QUAT_NEAR(q * q.inverted(), Quaterniond(), 1e-15);
  EXPECT_QUAT_NEAR(q.inverted() * q, Quaterniond(), 1e-15);
  // (QP)* = P* Q*.
  const Quaterniond p(0.3, 0.1, -0.7, 2);
  EXPECT_QUAT_NEAR((q * p).conjugated(), p.conjugated() * q.conjugated(), 1e-15);
}

TEST(Quaternion, RotationByAxisAngleMatchesRodrigues) {
  SeededRandom rng;
  for (int n = 0; n < 200; ++n) {
    const Vec3 axis = rng.vector(2).normalized();
    const double angle = rng.uniform(-2 * std::numbers::pi, 2 * std::numbers::pi);
    const Vec3 v = rng.vector(3);
    const Quaterniond q = Quaterniond::fromAxisAngle(axis, angle);
    const Vec3 rodrigues = v * std::cos(angle) + axis.cross(v) * std::sin(angle) +
                           axis * axis.dot(v) * (1 - std::cos(angle));
    EXPECT_MATRIX_NEAR(q.rotate(v), rodrigues, 1e-14 * 3);
    // rotate() is Q v Q* expanded.
    EXPECT_MATRIX_NEAR(q.rotate(v), (q * Quaterniond::pure(v) * q.conjugated()).vec(), 1e-14);
    EXPECT_MATRIX_NEAR(q.toRotationMatrix() * v, q.rotate(v), 1e-14 * 3);
  }
}

TEST(Quaternion, Example47RotatesXToY) {
  // Thesis Example 4.7: the rotation by 2π/3 about (1,1,1)/√3 is 1/2 + i/2 + j/2 + k/2 and maps
  // (α, 0, 0) to (0, α, 0).
  const Quaterniond r = Quaterniond::fromAxisAngle(Vec3(1, 1, 1), 2 * std::numbers::pi / 3);
  EXPECT_QUAT_NEAR(r, Quaterniond(0.5, 0.5, 0.5, 0.5), 2.3e-16);  // cos(π/3) rounds up one ulp
  const double alpha = 1.75;
  const Quaterniond image = r * Quaterniond::pure(Vec3(alpha, 0, 0)) * r.conjugated();
  EXPECT_QUAT_NEAR(image, Quaterniond::pure(Vec3(0, alpha, 0)), 1e-15);
}

TEST(Quaternion, MatrixRoundTripRandom) {
  SeededRandom rng;
  for (int n = 0; n < 2000; ++n) {
    const Quaterniond q = rng.rotation();
    const Eigen::Matrix3d m = q.toRotationMatrix();
    EXPECT_TRUE(isRotationMatrix(m, 1e-14));
    const Quaterniond back = Quaterniond::fromRotationMatrix(m);
    EXPECT_TRUE(back.isSameRotation(q, 4e-16 * 4)) << q << " -> " << back;
    EXPECT_GE(back.w(), 0.0);
    EXPECT_NEAR(back.squaredNorm(), 1.0, 1e-15);
  }
}

TEST(Quaternion, MatrixRoundTripHalfTurns) {
  // Trace −1: the w pivot is 0, so a trace-only method divides by zero here.
  const Vec3 axes[] = {Vec3::UnitX(),
                       Vec3::UnitY(),
                       Vec3::UnitZ(),
                       Vec3(1, 1, 0).normalized(),
                       Vec3(1, -2, 3).normalized(),
                       Vec3(0, 1, 1e-9).normalized()};
  for (const Vec3& axis : axes) {
    const Quaterniond q = Quaterniond::fromAxisAngle(axis, std::numbers::pi);
    const Eigen::Matrix3d m = q.toRotationMatrix();
    EXPECT_NEAR(m.trace(), -1.0, 1e-15);
    const Quaterniond back = Quaterniond::fromRotationMatrix(m);
    EXPECT_TRUE(back.isSameRotation(q, 1e-15)) << axis.transpose() << ": " << q << " -> " << back;
    EXPECT_MATRIX_NEAR(back.toRotationMatrix(), m, 1e-15);
  }
  // Exact half-turn matrices, as a user would type them.
  Eigen::Matrix3d flip_x;
  flip_x << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  EXPECT_EQ(Quaterniond::fromRotationMatrix(flip_x), Quaterniond(0, 1, 0, 0));
  Eigen::Matrix3d flip_z;
  flip_z << -1, 0, 0, 0, -1, 0, 0, 0, 1;
  EXPECT_EQ(Quaterniond::fromRotationMatrix(flip_z), Quaterniond(0, 0, 0, 1));
}

TEST(Quaternion, AngleAndAxisAreSignIndependent) {
  const Quaterniond q = Quaterniond::fromAxisAngle(Vec3(0, 0, 2), 0.5);
  EXPECT_NEAR(q.angle(), 0.5, 1e-16);
  EXPECT_NEAR((-q).angle(), 0.5, 1e-16);
  EXPECT_MATRIX_NEAR(q.axis(), Vec3::UnitZ(), 0.0);
  EXPECT_MATRIX_NEAR((-q).axis(), Vec3::UnitZ(), 0.0);
  EXPECT_MATRIX_NEAR(Quaterniond().axis(), Vec3::UnitX(), 0.0);
  // A 1e-9 rad rotation keeps its angle to full relative precision (atan2, not acos).
  EXPECT_NEAR(Quaterniond::fromAxisAngle(Vec3::UnitY(), 1e-9).angle(), 1e-9, 1e-24);
}

TEST(Quaternion, LogExpPow) {
  SeededRandom rng;
  for (int n = 0; n < 500; ++n) {
    const Quaterniond q = rng.rotation();
    EXPECT_QUAT_NEAR(exp<double>(log(q)), q, 1e-15);
    EXPECT_QUAT_NEAR(pow(q, 1.0), q, 1e-15);
    EXPECT_QUAT_NEAR(pow(q, 0.0), Quaterniond(), 0.0);
    EXPECT_QUAT_NEAR(pow(q, 0.5) * pow(q, 0.5), q, 1e-15);
    EXPECT_QUAT_NEAR(pow(q, -1.0), q.conjugated(), 1e-15);
  }
  // log of a unit quaternion cos(φ/2) + u sin(φ/2) is u φ/2.
  const Quaterniond q = Quaterniond::fromAxisAngle(Vec3(0, 3, 0), 1.2);
  EXPECT_MATRIX_NEAR(log(q), Vec3(0, 0.6, 0), 1e-16);
}

TEST(Quaternion, LogCornerCases) {
  // Identity: exactly zero, no 0/0.
  EXPECT_EQ(log(Quaterniond()), Vec3::Zero());
  // −1: a rotation by 2π; the documented choice of axis is x.
  EXPECT_MATRIX_NEAR(log(Quaterniond(-1, 0, 0, 0)), Vec3(std::numbers::pi, 0, 0), 0.0);
  // Tiny angle: relative accuracy kept.
  const Quaterniond tiny = Quaterniond::fromAxisAngle(Vec3::UnitZ(), 2e-12);
  EXPECT_NEAR(log(tiny)[2], 1e-12, 1e-28);
  const Quaterniond half = pow(tiny, 0.5);
  EXPECT_NEAR(half.angle(), 1e-12, 1e-27);
}

TEST(QuaternionDeathTest, PreconditionMessages) {
  EXPECT_DEATH(Quaterniond::fromAxisAngle(Vec3::Zero(), 1.0),
               "dqanim::Quaternion::fromAxisAngle\\(\\): the axis is zero");
  EXPECT_DEATH(Quaterniond::zero().inverted(),
               "dqanim::Quaternion::inverted\\(\\): the quaternion is zero");
  EXPECT_DEATH(Quaterniond::zero().normalized(),
               "dqanim::Quaternion::normalized\\(\\): the quaternion is zero");
}

TEST(Quaternion, FloatAndLongDoubleCompile) {
  const Quaternionf qf = Quaternionf::fromAxisAngle(Eigen::Vector3f::UnitZ(), 0.5f);
  EXPECT_NEAR(qf.angle(), 0.5f, 1e-6f);
  using LD = long double;
  const Quaternion<LD> ql = Quaternion<LD>::fromAxisAngle(Eigen::Matrix<LD, 3, 1>::UnitZ(), 0.5L);
  EXPECT_NEAR(static_cast<double>(pow(ql, 2.0L).angle()), 1.0, 1e-18);
}

}  // namespace
}  // namespace dqanim
