// Joints of serial robots (kinematics/joint_motion.hpp): the displacement per joint type, the
// product order with the origin, and the joint curves (constant, linear, natural C² spline).
#include "dqanim/kinematics/joint_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace dqanim {
namespace {

TEST(JointDisplacement, RevoluteTurnsAboutTheAxisAndPrismaticSlidesAlongIt) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0, 0.6, 0.8);
  const Eigen::Vector3d p(1, 2, 3);
  // Revolute: a point on the axis stays, a point off it turns by q about it (Rodrigues).
  const double q = 0.9;
  const DualQuaterniond r = jointDisplacement(JointType::kRevolute, axis, q);
  EXPECT_LE((r.transformPoint(2 * axis) - 2 * axis).norm(), 1e-15);
  const Eigen::Vector3d rodrigues =
      p * std::cos(q) + axis.cross(p) * std::sin(q) + axis * axis.dot(p) * (1 - std::cos(q));
  EXPECT_LE((r.transformPoint(p) - rodrigues).norm(), 1e-14);
  const DualQuaterniond s = jointDisplacement(JointType::kPrismatic, axis, 0.25);
  EXPECT_LE((s.transformPoint(p) - (p + 0.25 * axis)).norm(), 1e-15);
  const DualQuaterniond f = jointDisplacement(JointType::kFixed, axis, 5.0);
  EXPECT_EQ(f.coefficients(), DualQuaterniond().coefficients());
}

TEST(JointMotion, TheJointMovesInTheFrameOfItsOrigin) {
  // origin: a quarter turn about z and a shift; the joint slides along its own x: in the parent
  // frame that is along y.
  const DualQuaterniond origin = DualQuaterniond::fromRotationTranslation(
      Quaterniond::fromAxisAngle(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2),
      Eigen::Vector3d(1, 0, 0));
  const JointMotion joint(origin, JointType::kPrismatic, Eigen::Vector3d::UnitX(),
                          std::make_shared<JointCurve>(JointCurve::constant(0.5)), 2.0, 0.1);
  EXPECT_DOUBLE_EQ(joint.jointValueAt(3.0), 1.1);  // mimic form: 2 · 0.5 + 0.1
  EXPECT_LE((joint.poseAt(3.0).transformPoint(Eigen::Vector3d::Zero()) - Eigen::Vector3d(1, 1.1, 0))
                .norm(),
            1e-15);
  const JointMotion idle(origin, JointType::kRevolute, Eigen::Vector3d::UnitZ(), nullptr);
  EXPECT_EQ(idle.poseAt(7.0).coefficients(), origin.coefficients());
}

TEST(JointCurve, LinearKeysAndClampedEnds) {
  const JointCurve c =
      JointCurve::keys({0, 2, 3}, {0, 1.2, -1}, JointCurve::Interpolation::kLinear);
  EXPECT_DOUBLE_EQ(c.valueAt(-1), 0);
  EXPECT_DOUBLE_EQ(c.valueAt(1), 0.6);
  EXPECT_DOUBLE_EQ(c.valueAt(2.5), 0.1);
  EXPECT_DOUBLE_EQ(c.valueAt(9), -1);
  EXPECT_DOUBLE_EQ(JointCurve::constant(0.3).valueAt(-5), 0.3);
}

TEST(JointCurve, TheSplineIsC2ThroughTheKeysWithNaturalEnds) {
  const std::vector<double> t = {0, 1, 1.5, 3, 4};
  const std::vector<double> v = {0, 1, -0.5, 0.25, 2};
  const JointCurve c = JointCurve::keys(t, v, JointCurve::Interpolation::kSpline);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(c.valueAt(t[i]), v[i], 1e-14);
  // One-sided first and second differences at each interior key agree (C¹, C²): the cubic's
  // derivatives are polynomials, so with h = 1e-4 the one-sided estimates differ by O(h).
  const double h = 1e-4;
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    const double k = t[i];
    const double left_1 = (c.valueAt(k) - c.valueAt(k - h)) / h;
    const double right_1 = (c.valueAt(k + h) - c.valueAt(k)) / h;
    EXPECT_NEAR(left_1, right_1, 1e-3) << "key " << i;
    const double left_2 = (c.valueAt(k) - 2 * c.valueAt(k - h) + c.valueAt(k - 2 * h)) / (h * h);
    const double right_2 = (c.valueAt(k + 2 * h) - 2 * c.valueAt(k + h) + c.valueAt(k)) / (h * h);
    EXPECT_NEAR(left_2, right_2, 5e-3 * (1 + std::abs(left_2))) << "key " << i;
  }
  // Natural ends: q″ = 0 at the first and the last key.
  const double start_2 = (c.valueAt(2 * h) - 2 * c.valueAt(h) + c.valueAt(0)) / (h * h);
  EXPECT_NEAR(start_2, 0, 5e-3);
  // Not the polyline: between keys the spline bends.
  EXPECT_GT(std::abs(c.valueAt(0.5) - 0.5), 1e-3);
}

}  // namespace
}  // namespace dqanim
