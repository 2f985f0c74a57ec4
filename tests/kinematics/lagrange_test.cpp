#include "dqanim/kinematics/lagrange.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;
using Vec3 = Eigen::Vector3d;

/// Def. 5.2 literally: Σ_j x_j Π_{k≠j} (t − t_k)/(t_j − t_k).
Vec3 lagrangeByDefinition(const std::vector<double>& times, const std::vector<Vec3>& points,
                          double t) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t j = 0; j < times.size(); ++j) {
    double basis = 1;
    for (std::size_t k = 0; k < times.size(); ++k) {
      if (k != j) basis *= (t - times[k]) / (times[j] - times[k]);
    }
    sum += basis * points[j];
  }
  return sum;
}

TEST(Lagrange, PassesThroughTheKeysExactly) {
  SeededRandom rng;
  const std::vector<double> times = {0.0, 0.3, 1.7, 2.0, 5.5};  // not equidistant
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < times.size(); ++i) points.push_back(rng.vector(4));
  const LagrangeCurve curve(times, points);
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_EQ(curve(times[i]), points[i]);
}

TEST(Lagrange, AgreesWithTheDefinition) {
  SeededRandom rng;
  for (int n = 0; n < 50; ++n) {
    std::vector<double> times;
    std::vector<Vec3> points;
    double t = rng.uniform(-2, 2);
    for (int i = 0; i < 6; ++i) {
      times.push_back(t);
      points.push_back(rng.vector(3));
      t += rng.uniform(0.1, 1.0);  // arbitrary distinct times
    }
    const LagrangeCurve curve(times, points);
    for (int k = 0; k < 20; ++k) {
      const double s = rng.uniform(times.front(), times.back());
      EXPECT_MATRIX_NEAR(curve(s), lagrangeByDefinition(times, points, s), 1e-11);
    }
  }
}

TEST(Lagrange, ReproducesPolynomialsOfItsDegree) {
  // A cubic curve sampled at 4 arbitrary times (given out of order) is reproduced everywhere,
  // extrapolation included.
  const auto cubic = [](double t) {
    return Vec3(1 - 2 * t + t * t * t, 0.5 * t * t, 3 - t + 0.25 * t * t * t);
  };
  const std::vector<double> times = {2.0, -1.0, 0.25, 1.0};
  std::vector<Vec3> points;
  for (double t : times) points.push_back(cubic(t));
  const LagrangeCurve curve(times, points);
  for (double t = -1.5; t <= 2.5; t += 0.125) EXPECT_MATRIX_NEAR(curve(t), cubic(t), 1e-13) << t;
}

TEST(Lagrange, OneAndTwoKeys) {
  const LagrangeCurve constant({3.0}, {Vec3(1, 2, 3)});
  EXPECT_EQ(constant(-10.0), Vec3(1, 2, 3));
  EXPECT_EQ(constant(3.0), Vec3(1, 2, 3));
  const LagrangeCurve line({1.0, 3.0}, {Vec3(0, 0, 0), Vec3(2, 4, -2)});
  EXPECT_MATRIX_NEAR(line(2.0), Vec3(1, 2, -1), 1e-15);
  EXPECT_MATRIX_NEAR(line(4.0), Vec3(3, 6, -3), 1e-15);
}

TEST(Lagrange, NearAKeyAndManyKeys) {
  // Arbitrarily close to a key the barycentric form stays finite and tends to the key point; at
  // the smallest denormal distance w_j/(t − t_j) overflows and the key point is returned.
  const LagrangeCurve curve({0.0, 1.0, 2.0}, {Vec3(1, 1, 1), Vec3(0, 0, 0), Vec3(4, 0, 2)});
  EXPECT_TRUE(std::isinf(curve.weights()[0] / 4.9e-324));  // reaches the overflow branch
  for (double eps : {1e-8, 1e-300, 4.9e-324}) {
    const Vec3 v = curve(eps);
    EXPECT_FALSE(v.hasNaN()) << eps;
    EXPECT_MATRIX_NEAR(v, Vec3(1, 1, 1), 1e-7) << eps;
  }
  // 60 keys over a long span: no overflow of the weights (Π of 59 differences of up to 1e3).
  std::vector<double> times;
  std::vector<Vec3> points;
  for (int i = 0; i < 60; ++i) {
    // Chebyshev points on [0, 1000] (no Runge oscillation for a smooth curve).
    const double x = 500 - 500 * std::cos(std::numbers::pi * (i + 0.5) / 60);
    times.push_back(x);
    points.push_back(Vec3(std::sin(x / 300), x / 1000, 1));
  }
  const LagrangeCurve many(times, points);
  for (double w : many.weights()) EXPECT_TRUE(std::isfinite(w) && w != 0.0);
  for (double x = 10; x < 1000; x += 37) {
    EXPECT_MATRIX_NEAR(many(x), Vec3(std::sin(x / 300), x / 1000, 1), 1e-12) << x;
  }
}

TEST(LagrangeDeathTest, PreconditionMessages) {
  EXPECT_DEATH(LagrangeCurve({}, {}), "dqanim::LagrangeCurve::LagrangeCurve\\(\\): no keys");
  EXPECT_DEATH(LagrangeCurve({0.0, 1.0}, {Vec3::Zero()}),
               "dqanim::LagrangeCurve::LagrangeCurve\\(\\): as many times as points are needed");
  EXPECT_DEATH(LagrangeCurve({0.0, 1.0, 0.0}, {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}),
               "dqanim::LagrangeCurve::LagrangeCurve\\(\\): key times must be distinct");
  EXPECT_DEATH(LagrangeCurve({0.0, NAN}, {Vec3::Zero(), Vec3::Zero()}),
               "dqanim::LagrangeCurve::LagrangeCurve\\(\\): key times must be finite");
}

}  // namespace
}  // namespace dqanim
