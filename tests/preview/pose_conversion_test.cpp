// Dual quaternions and row-major matrices become glm transforms that move points the same way.
#include "dqanim/preview/pose_conversion.hpp"

#include <gtest/gtest.h>

#include <glm/vec4.hpp>

#include "dqanim/kinematics/homogeneous_matrix.hpp"

namespace dqanim::preview {
namespace {

TEST(PoseConversion, DualQuaternionMovesPointsLikeTransformPoint) {
  const auto r = Quaterniond::fromAxisAngle(Eigen::Vector3d(1.0, -2.0, 0.5), 2.3);
  const auto q = DualQuaterniond::fromRotationTranslation(r, Eigen::Vector3d(0.3, -1.2, 4.0));
  const glm::mat4 m = toGlm(q);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-4, 0.5, 2)}) {
    const Eigen::Vector3d expected = q.transformPoint(p);
    const glm::vec4 got = m * glm::vec4(p.x(), p.y(), p.z(), 1.0f);
    EXPECT_NEAR(got.x, expected.x(), 1e-5);
    EXPECT_NEAR(got.y, expected.y(), 1e-5);
    EXPECT_NEAR(got.z, expected.z(), 1e-5);
    EXPECT_EQ(got.w, 1.0f);
  }
}

TEST(PoseConversion, RowMajorMatrixMatchesTheGraphicsMatrix) {
  const auto r = Quaterniond::fromAxisAngle(Eigen::Vector3d(0.0, 0.0, 1.0), 0.7);
  const auto q = DualQuaterniond::fromRotationTranslation(r, Eigen::Vector3d(1.0, 2.0, 3.0));
  const Eigen::Matrix4d g = toGraphicsMatrix(q);
  std::array<double, 16> rows{};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) rows[4 * i + j] = g(i, j);
  }
  const glm::mat4 a = fromRowMajor(rows);
  const glm::mat4 b = toGlm(q);
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(a[c][k], b[c][k], 1e-6) << c << "," << k;
  }
  EXPECT_NEAR(a[3][0], 1.0f, 1e-6);  // translation in glm's last column
  EXPECT_NEAR(a[3][2], 3.0f, 1e-6);
}

}  // namespace
}  // namespace dqanim::preview
