// homeJointFrames() (joint_frames.hpp): the link frames of a factorization's open chain satisfy
// the modified Denavit–Hartenberg conditions, so consecutive frames differ by
// Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d).
#include "dqanim/kinematics/polynomial/joint_frames.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "polynomial/polynomial_test_support.hpp"

namespace dqanim {
namespace {

using Matrix4 = Eigen::Matrix4d;
using Vector3 = Eigen::Vector3d;

/// The DH conditions between every pair of consecutive frames, and each frame on its axis.
void expectDenavitHartenbergFrames(const std::vector<DualQuaterniond>& h) {
  const std::vector<Matrix4> f = homeJointFrames(h);
  ASSERT_EQ(f.size(), h.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Lined axis = rotationAxis(h[i]);
    const Eigen::Matrix3d r = f[i].topLeftCorner<3, 3>();
    const Vector3 o = f[i].block<3, 1>(0, 3);
    EXPECT_LE((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_LE((r.col(2) - axis.direction).norm(), 1e-12) << "z_" << i + 1 << " is the axis";
    EXPECT_LE((o - axis.point()).cross(axis.direction).norm(), 1e-12) << "o_" << i + 1;
    if (i + 1 == f.size()) continue;
    // x_i ⊥ z_{i+1}, and o_{i+1} − o_i = a x_i + d z_{i+1}.
    const Vector3 x = r.col(0), z_next = f[i + 1].block<3, 1>(0, 2);
    EXPECT_NEAR(x.dot(z_next), 0.0, 1e-12) << "x_" << i + 1 << " is normal to axis " << i + 2;
    const Vector3 step = f[i + 1].block<3, 1>(0, 3) - o;
    const Vector3 normal = x.cross(z_next);
    if (normal.norm() > 1e-9) {
      EXPECT_NEAR(step.dot(normal / normal.norm()), 0.0, 1e-12) << "frame " << i + 2;
    } else {
      EXPECT_LE(step.cross(x).norm(), 1e-12) << "parallel axes: the offset is along x";
    }
    EXPECT_GE(step.dot(x), -1e-12) << "x points towards the next axis";
  }
}

TEST(JointFrames, RandomChainsHaveDenavitHartenbergFrames) {
  test::SeededRandom random;
  for (int n = 1; n <= 6; ++n)
    expectDenavitHartenbergFrames(test::randomRotationQuaternions(random, n));
}

TEST(JointFrames, ParallelIntersectingAndRepeatedAxes) {
  const auto about_z_through = [](double x, double y) {
    const Vector3 v(0, 0, 1);
    return DualQuaterniond(Quaterniond(0.2, v), Quaterniond::pure(Vector3(x, y, 0).cross(v)));
  };
  expectDenavitHartenbergFrames(
      {about_z_through(0, 0), about_z_through(1, 0), about_z_through(1, 2)});
  expectDenavitHartenbergFrames({test::dq(0.2, 1, 0, 0, 0, 0, 0, 0),
                                 test::dq(-1, 0, 1, 0.5, 0, 0, 0, 0),
                                 test::dq(0.5, 0, 1, 0.5, 0, 0, 0, 0)});
}

}  // namespace
}  // namespace dqanim
