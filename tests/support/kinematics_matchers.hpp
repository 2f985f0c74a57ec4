#pragma once
/// \file
/// Test predicates for the kinematics types: each failure prints both operands and the largest
/// coefficient difference, and a fixed, printed seed for random inputs.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <sstream>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/quaternion.hpp"

namespace dqanim::test {

/// The seed every randomized kinematics test uses; printed by SeededRandom so a failure can be
/// reproduced.
inline constexpr std::uint32_t kDefaultSeed = 20161207;

/// A seeded generator of random rotations, translations and poses.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint32_t seed = kDefaultSeed) : engine_(seed) {
    ::testing::Test::RecordProperty("seed", static_cast<int>(seed));
  }
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  /// A rotation uniformly distributed on SO(3) (a normalized Gaussian 4-vector), with sign ±.
  Quaterniond rotation() {
    std::normal_distribution<double> n(0.0, 1.0);
    return Quaterniond(n(engine_), n(engine_), n(engine_), n(engine_)).normalized();
  }
  Eigen::Vector3d vector(double scale = 1.0) {
    return Eigen::Vector3d(uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale));
  }
  DualQuaterniond pose(double scale = 1.0) {
    return DualQuaterniond::fromRotationTranslation(rotation(), vector(scale));
  }
  std::mt19937& engine() { return engine_; }

 private:
  std::mt19937 engine_;
};

template <class T>
::testing::AssertionResult quaternionsNear(const char* a_expr, const char* b_expr,
                                           const char* tol_expr, const Quaternion<T>& a,
                                           const Quaternion<T>& b, double tolerance) {
  const double diff = (a.coefficients() - b.coefficients()).cwiseAbs().maxCoeff();
  if (diff <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << a_expr << " = " << a << "\n"
         << b_expr << " = " << b << "\nlargest coefficient difference " << diff << " > " << tol_expr
         << " = " << tolerance;
}

template <class T>
::testing::AssertionResult dualQuaternionsNear(const char* a_expr, const char* b_expr,
                                               const char* tol_expr, const DualQuaternion<T>& a,
                                               const DualQuaternion<T>& b, double tolerance) {
  const double diff = (a.coefficients() - b.coefficients()).cwiseAbs().maxCoeff();
  if (diff <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << a_expr << " = " << a << "\n"
         << b_expr << " = " << b << "\nlargest coefficient difference " << diff << " > " << tol_expr
         << " = " << tolerance;
}

template <class A, class B>
::testing::AssertionResult matricesNear(const char* a_expr, const char* b_expr,
                                        const char* tol_expr, const A& a, const B& b,
                                        double tolerance) {
  const double diff = (a - b).cwiseAbs().maxCoeff();
  if (diff <= tolerance) return ::testing::AssertionSuccess();
  Eigen::IOFormat fmt(Eigen::FullPrecision, 0, ", ", "\n", "[", "]");
  return ::testing::AssertionFailure() << a_expr << " =\n"
                                       << a.format(fmt) << "\n"
                                       << b_expr << " =\n"
                                       << b.format(fmt) << "\nlargest difference " << diff << " > "
                                       << tol_expr << " = " << tolerance;
}

}  // namespace dqanim::test

/// EXPECT_QUAT_NEAR(a, b, tol): coefficient-wise, printing both and the difference.
#define EXPECT_QUAT_NEAR(a, b, tol) EXPECT_PRED_FORMAT3(::dqanim::test::quaternionsNear, a, b, tol)
#define EXPECT_DQ_NEAR(a, b, tol) \
  EXPECT_PRED_FORMAT3(::dqanim::test::dualQuaternionsNear, a, b, tol)
#define EXPECT_MATRIX_NEAR(a, b, tol) EXPECT_PRED_FORMAT3(::dqanim::test::matricesNear, a, b, tol)
