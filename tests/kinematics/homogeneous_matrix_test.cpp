#include "dqanim/kinematics/homogeneous_matrix.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;
using Vec3 = Eigen::Vector3d;
using Mat4 = Eigen::Matrix4d;
using DQ = DualQuaterniond;

TEST(HomogeneousMatrix, GraphicsMatrixActsLikeThePose) {
  SeededRandom rng;
  for (int n = 0; n < 300; ++n) {
    const DQ q = rng.pose(5);
    const Mat4 m = toGraphicsMatrix(q);
    const Vec3 v = rng.vector(5);
    const Eigen::Vector4d image = m * v.homogeneous();
    EXPECT_MATRIX_NEAR(image.head<3>(), q.transformPoint(v), 1e-13);
    EXPECT_EQ(image[3], 1.0);
    EXPECT_TRUE(fromGraphicsMatrix(m).isSamePose(q, 1e-14));
    // Composition: the matrix of a product is the product of the matrices.
    const DQ p = rng.pose(5);
    EXPECT_MATRIX_NEAR(toGraphicsMatrix(q * p), m * toGraphicsMatrix(p), 1e-13);
  }
}

TEST(HomogeneousMatrix, ConventionsAgree) {
  SeededRandom rng;
  for (int n = 0; n < 300; ++n) {
    const DQ q = rng.pose(5);
    const Mat4 w = toWeightFirstMatrix(q);
    EXPECT_MATRIX_NEAR(w, graphicsToWeightFirst(toGraphicsMatrix(q)), 0.0);
    EXPECT_TRUE(fromWeightFirstMatrix(w).isSamePose(q, 1e-14));
    const Vec3 v = rng.vector(5);
    Eigen::Vector4d weighted;
    weighted << 1, v;
    const Eigen::Vector4d image = w * weighted;  // weight first
    EXPECT_EQ(image[0], 1.0);
    EXPECT_MATRIX_NEAR(image.tail<3>(), q.transformPoint(v), 1e-13);
  }
}

TEST(HomogeneousMatrix, Example27MatrixA) {
  // Thesis Example 2.7: A(t) = [1 0 0 0; α cos t − α, cos(2πt/T), −sin(2πt/T), 0;
  //                              α sin t, sin(2πt/T), cos(2πt/T), 0; β t, 0, 0, 1].
  const double alpha = 2, beta = 0.5, period = 2 * std::numbers::pi;
  for (double t : {0.0, 1.0, 2.0, period}) {
    const double phi = 2 * std::numbers::pi * t / period;
    Mat4 a;
    a << 1, 0, 0, 0,                                                    //
        alpha * std::cos(t) - alpha, std::cos(phi), -std::sin(phi), 0,  //
        alpha * std::sin(t), std::sin(phi), std::cos(phi), 0,           //
        beta * t, 0, 0, 1;
    const Vec3 gamma(alpha * std::cos(t) - alpha, alpha * std::sin(t), beta * t);
    const DQ q = DQ::fromRotationTranslation(Quaterniond::fromAxisAngle(Vec3::UnitZ(), phi), gamma);
    EXPECT_MATRIX_NEAR(toWeightFirstMatrix(q), a, 1e-15);
    // The centre of the cube (the origin) is at γ(t); e′₃ stays (0, 0, 1).
    EXPECT_MATRIX_NEAR(q.transformPoint(Vec3::Zero()), gamma, 1e-15);
    EXPECT_MATRIX_NEAR(q.transformVector(Vec3::UnitZ()), Vec3::UnitZ(), 1e-15);
  }
}

}  // namespace
}  // namespace dqanim
