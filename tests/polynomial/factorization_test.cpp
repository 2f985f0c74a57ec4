#include "dqanim/kinematics/polynomial/factorization.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "polynomial/polynomial_test_support.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::dq;
using test::SeededRandom;

/// Index of the quadratic factor M = t² − 2 h0 t + |H_1|² of the rotation quaternion h.
int quadraticIndexOf(const MotionPolynomialAnalysis<double>& a, const DualQuaterniond& h) {
  int best = -1;
  double best_distance = 1e300;
  for (std::size_t j = 0; j < a.factors.quadratics.size(); ++j) {
    const auto& q = a.factors.quadratics[j];
    const double d =
        std::abs(q.c1 + 2.0 * h.primal().w()) + std::abs(q.c0 - h.primal().squaredNorm());
    if (d < best_distance) {
      best_distance = d;
      best = static_cast<int>(j);
    }
  }
  return best;
}

double expansionError(const std::vector<DualQuaterniond>& factors,
                      const DualQuaternionPolynomiald& p) {
  return DualQuaternionPolynomiald::fromLinearFactors(factors).maxCoefficientDifference(p) /
         p.maxAbsCoefficient();
}

TEST(Factorization, Example624BothFactorizationsExpandToP) {
  const DualQuaternionPolynomiald p = test::example624();
  const MotionPolynomialAnalysis<double> a = analyzeMotionPolynomial(p);
  ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable) << a.reason;
  EXPECT_TRUE(a.generic);
  ASSERT_EQ(a.factors.quadratics.size(), 2u);
  // M_1 = t² + 2, M_2 = t² − 2t + 3 (sorted by the real part of their roots).
  EXPECT_NEAR(a.factors.quadratics[0].c0, 2.0, 1e-14);
  EXPECT_NEAR(a.factors.quadratics[0].c1, 0.0, 1e-14);
  EXPECT_NEAR(a.factors.quadratics[1].c0, 3.0, 1e-14);
  EXPECT_NEAR(a.factors.quadratics[1].c1, -2.0, 1e-14);
  const std::vector<Factorization<double>> all = factorizeAll(a);
  ASSERT_EQ(all.size(), 2u);
  // Starting with M_1 = t² + 2 (order {0, 1}) gives the right factor H_2 with M_1(H_2) = 0. The
  // thesis prints H_2 = (−4/7 + 30/49 ε) i + (1/7 + 3/49 ε) j + (9/7 + 13/49 ε) k; the j
  // coefficients' signs are wrong there: with them the product (t − H_1)(t − H_2) differs from P
  // (its t coefficient's j part is −9/7 instead of −1). Derived in exact arithmetic and checked by
  // expanding: H_2 = (−4/7 + 30/49 ε) i + (−1/7 − 3/49 ε) j + (9/7 + 13/49 ε) k, and H_1 as
  // printed, 1 + (−3/7 + 19/49 ε) i + (8/7 − 46/49 ε) j + (5/7 + 85/49 ε) k.
  const DualQuaterniond h1 = dq(1, -3.0 / 7, 8.0 / 7, 5.0 / 7, 0, 19.0 / 49, -46.0 / 49, 85.0 / 49);
  const DualQuaterniond h2 = dq(0, -4.0 / 7, -1.0 / 7, 9.0 / 7, 0, 30.0 / 49, -3.0 / 49, 13.0 / 49);
  const DualQuaterniond h2_printed =
      dq(0, -4.0 / 7, 1.0 / 7, 9.0 / 7, 0, 30.0 / 49, 3.0 / 49, 13.0 / 49);
  EXPECT_LT(expansionError({h1, h2}, p), 1e-15);
  EXPECT_GT(expansionError({h1, h2_printed}, p), 0.1);  // the printed value is wrong
  EXPECT_EQ(all[0].order, (std::vector<int>{0, 1}));
  EXPECT_EQ(all[0].quadratic_of_factor, (std::vector<int>{1, 0}));
  EXPECT_DQ_NEAR(all[0].factors[0], h1, 1e-15);
  EXPECT_DQ_NEAR(all[0].factors[1], h2, 1e-15);
  // Starting with M_2: K_1 = (1 − ε) j + (1 + ε) k, K_2 = 1 − (1 − ε) i + (1 + ε) k (as printed,
  // and their product is P).
  const DualQuaterniond k1 = dq(0, 0, 1, 1, 0, 0, -1, 1);
  const DualQuaterniond k2 = dq(1, -1, 0, 1, 0, 1, 0, 1);
  EXPECT_LT(expansionError({k1, k2}, p), 1e-15);
  EXPECT_EQ(all[1].order, (std::vector<int>{1, 0}));
  EXPECT_DQ_NEAR(all[1].factors[0], k1, 1e-15);
  EXPECT_DQ_NEAR(all[1].factors[1], k2, 1e-15);
  for (const auto& f : all) {
    EXPECT_LT(f.backward_error, 1e-15);
    EXPECT_LT(f.rotation_residual, 1e-15);
    EXPECT_GT(f.worstConditioning(), 0.1);
    EXPECT_LT(expansionError(f.factors, p), 1e-15);
    // M_{σ(i)}(H_i) = 0 (Theorem 6.23).
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& q = a.factors.quadratics[static_cast<std::size_t>(f.quadratic_of_factor[i])];
      const DualQuaterniond& h = f.factors[i];
      EXPECT_LT((h * h + h * q.c1 + DualQuaterniond(Quaterniond::real(q.c0), Quaterniond::zero()))
                    .coefficients()
                    .cwiseAbs()
                    .maxCoeff(),
                1e-14);
    }
  }
}

TEST(Factorization, RandomGenericPolynomialsAllOrderingsReproduceP) {
  SeededRandom random;
  for (int n = 1; n <= 8; ++n) {
    const std::vector<DualQuaterniond> h = test::randomRotationQuaternions(random, n);
    const DualQuaternionPolynomiald p = DualQuaternionPolynomiald::fromLinearFactors(h);
    const MotionPolynomialAnalysis<double> a = analyzeMotionPolynomial(p);
    ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable) << "n = " << n << ": " << a.reason;
    ASSERT_TRUE(a.generic) << "n = " << n;
    ASSERT_EQ(a.factors.quadratics.size(), static_cast<std::size_t>(n));
    // The ordering of the generating factors reproduces them (uniqueness, Theorem 6.23).
    std::vector<int> order;
    for (std::size_t i = h.size(); i-- > 0;) order.push_back(quadraticIndexOf(a, h[i]));
    const Result<Factorization<double>> mine = factorizeInOrder(a, order);
    ASSERT_TRUE(mine.ok()) << mine.error().message;
    for (int i = 0; i < n; ++i) {
      EXPECT_DQ_NEAR(mine->factors[static_cast<std::size_t>(i)], h[static_cast<std::size_t>(i)],
                     1e-10)
          << "n = " << n << ", factor " << i + 1;
    }
    if (n > 6) continue;
    const std::vector<Factorization<double>> all = factorizeAll(a);
    std::size_t factorial = 1;
    for (int i = 2; i <= n; ++i) factorial *= static_cast<std::size_t>(i);
    ASSERT_EQ(all.size(), factorial) << "n = " << n;
    bool found_generating = false;
    for (const auto& f : all) {
      EXPECT_LT(expansionError(f.factors, p), 1e-12) << "n = " << n;
      EXPECT_LT(f.backward_error, 1e-12);
      EXPECT_LT(f.rotation_residual, 1e-12);
      // The shared-prefix enumeration agrees with a factorization computed on its own.
      const Result<Factorization<double>> alone = factorizeInOrder(a, f.order);
      ASSERT_TRUE(alone.ok());
      for (int i = 0; i < n; ++i) {
        EXPECT_DQ_NEAR(alone->factors[static_cast<std::size_t>(i)],
                       f.factors[static_cast<std::size_t>(i)], 0.0);
      }
      if (f.order == order) {
        found_generating = true;
        for (int i = 0; i < n; ++i) {
          EXPECT_DQ_NEAR(f.factors[static_cast<std::size_t>(i)], h[static_cast<std::size_t>(i)],
                         1e-10);
        }
      }
    }
    EXPECT_TRUE(found_generating) << "n = " << n;
    // Orders are distinct and lexicographic.
    for (std::size_t i = 1; i < all.size(); ++i) EXPECT_LT(all[i - 1].order, all[i].order);
  }
}

TEST(Factorization, LimitReturnsTheFirstOrderings) {
  SeededRandom random(7);
  const auto p =
      DualQuaternionPolynomiald::fromLinearFactors(test::randomRotationQuaternions(random, 4));
  const auto a = analyzeMotionPolynomial(p);
  ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable);
  const auto all = factorizeAll(a);
  const auto first = factorizeAll(a, 5);
  ASSERT_EQ(first.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(first[i].order, all[i].order);
  EXPECT_TRUE(factorizeAll(a, 0).empty());
}

TEST(Factorization, OrderAtIndexIsTheEnumerationsOrderWithoutEnumerating) {
  SeededRandom random(7);
  const auto a = analyzeMotionPolynomial(
      DualQuaternionPolynomiald::fromLinearFactors(test::randomRotationQuaternions(random, 4)));
  ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable);
  const auto all = factorizeAll(a);
  ASSERT_EQ(all.size(), 24u);
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(orderAtIndex(a, i).value(), all[i].order);
  EXPECT_FALSE(orderAtIndex(a, all.size()).has_value());
  // Only the multiplicities decide the enumeration: {2, 1, 3} against the lexicographic
  // permutations of the multiset (std::next_permutation), 6!/(2! 1! 3!) = 60 of them.
  MotionPolynomialAnalysis<double> m;
  m.monic = DualQuaternionPolynomiald(std::vector<DualQuaterniond>(7, DualQuaterniond()));
  for (int k : {2, 1, 3}) {
    QuadraticFactor<double> q;
    q.multiplicity = k;
    m.factors.quadratics.push_back(q);
  }
  std::vector<int> permutation = {0, 0, 1, 2, 2, 2};
  std::size_t index = 0;
  do {
    EXPECT_EQ(orderAtIndex(m, index).value(), permutation) << "index " << index;
    ++index;
  } while (std::next_permutation(permutation.begin(), permutation.end()));
  EXPECT_EQ(index, 60u);
  EXPECT_EQ(m.orderingCount(), 60u);
  EXPECT_FALSE(orderAtIndex(m, 60).has_value());
}

// Was: a scene's "order" k computed the first k + 1 factorizations (and reserved room for them):
// 2147483647 with 13 factors threw bad_alloc, 2·10⁶ took 28 s and 2.3 GB.
TEST(Factorization, RegressionAHugeOrderIndexIsDecodedNotEnumerated) {
  MotionPolynomialAnalysis<double> m;
  m.monic = DualQuaternionPolynomiald(std::vector<DualQuaterniond>(14, DualQuaterniond()));
  m.factors.quadratics.resize(13);
  for (std::size_t index :
       {std::size_t{0}, std::size_t{2000000}, std::size_t{2147483647}, std::size_t{6227020799}}) {
    const std::vector<int> order = orderAtIndex(m, index).value();
    ASSERT_EQ(order.size(), 13u);
    // The order's Lehmer code read as a factorial-base number is the index.
    std::vector<int> remaining(13);
    std::iota(remaining.begin(), remaining.end(), 0);
    std::size_t decoded = 0;
    for (std::size_t position = 0; position < order.size(); ++position) {
      const auto it = std::find(remaining.begin(), remaining.end(), order[position]);
      ASSERT_NE(it, remaining.end());
      decoded = decoded * (13 - position) + static_cast<std::size_t>(it - remaining.begin());
      remaining.erase(it);
    }
    EXPECT_EQ(decoded, index);
  }
  EXPECT_FALSE(orderAtIndex(m, 6227020800).has_value());  // 13!
}

TEST(Factorization, InOrderRejectsBadOrders) {
  const auto a = analyzeMotionPolynomial(test::example624());
  EXPECT_EQ(
      factorizeInOrder(a, {0}).error().message,
      "the order has 1 entries but the polynomial has 2 quadratic factors (with multiplicity)");
  EXPECT_EQ(factorizeInOrder(a, {0, 2}).error().message,
            "the order names quadratic factor 2 but there are 2 (indices 0 to 1)");
  EXPECT_EQ(factorizeInOrder(a, {1, 1}).error().message,
            "the order uses quadratic factor 1 more often than its multiplicity 1");
}

TEST(Factorization, RepeatedQuadraticFactorsStillFactorOncePerDistinctOrdering) {
  SeededRandom random(11);
  // H_1 and H_2 share M = t² − 2 h0 t + h0² + |h|² but have different axes: PP* = M² N.
  const DualQuaterniond g1 = test::randomRotationQuaternion(random);
  const Eigen::Vector3d v = random.rotation().vec().normalized() * g1.primal().vec().norm();
  const Eigen::Vector3d c = random.vector();
  const DualQuaterniond g2(Quaterniond(g1.primal().w(), v), Quaterniond::pure(c.cross(v)));
  const DualQuaterniond g3 = test::randomRotationQuaternion(random);
  const auto p =
      DualQuaternionPolynomiald::fromLinearFactors(std::vector<DualQuaterniond>{g1, g2, g3});
  const auto a = analyzeMotionPolynomial(p);
  ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable) << a.reason;
  EXPECT_FALSE(a.generic);
  ASSERT_EQ(a.factors.quadratics.size(), 2u);
  EXPECT_EQ(a.orderingCount(), 3u);
  EXPECT_FALSE(a.warnings.empty());
  const auto all = factorizeAll(a);
  ASSERT_EQ(all.size(), 3u);
  for (const auto& f : all) {
    EXPECT_LT(expansionError(f.factors, p), 1e-12);
    EXPECT_LT(f.backward_error, 1e-12);
    EXPECT_LT(f.rotation_residual, 1e-12);
  }
}

TEST(Factorization, RealQuadraticFactorOfThePrimalPartIsRefusedByName) {
  SeededRandom random(3);
  // P = (t² + 1)(t − H): the primal part has the real factor t² + 1.
  const auto h = test::randomRotationQuaternion(random);
  const auto p = DualQuaternionPolynomiald::fromReal(RealPolynomiald::quadratic(1.0, 0.0)) *
                 DualQuaternionPolynomiald::fromLinearFactors(std::vector<DualQuaterniond>{h});
  const auto a = analyzeMotionPolynomial(p);
  ASSERT_EQ(a.status, MotionPolynomialStatus::kNotGeneric);
  EXPECT_NE(a.reason.find("the primal part has the real factor t^2 + 1 "), std::string::npos)
      << a.reason;
}

TEST(Factorization, RealLinearFactorOfThePrimalPartIsRefusedByName) {
  SeededRandom random(4);
  const auto h = test::randomRotationQuaternions(random, 2);
  const auto p = DualQuaternionPolynomiald::fromReal(RealPolynomiald({-2.0, 1.0})) *
                 DualQuaternionPolynomiald::fromLinearFactors(h);
  const auto a = analyzeMotionPolynomial(p);
  ASSERT_EQ(a.status, MotionPolynomialStatus::kNotGeneric);
  EXPECT_NE(a.reason.find("the primal part has the real factor t - 2 (all four of its components "
                          "vanish at 2)"),
            std::string::npos)
      << a.reason;
}

TEST(Factorization, TripleNormFactorFromARealPrimalFactorIsRefused) {
  // P = (t² + 1)(t − j): PP* = (t² + 1)³, whose triple root rounding splits by ∛ε ≈ 6e-6; the
  // real factor is still found exactly through the primal part's components.
  const auto j = dq(0, 0, 1, 0, 0, 0, 0, 0);
  const auto p = DualQuaternionPolynomiald::fromReal(RealPolynomiald::quadratic(1.0, 0.0)) *
                 DualQuaternionPolynomiald::fromLinearFactors(std::vector<DualQuaterniond>{j});
  const auto a = analyzeMotionPolynomial(p);
  ASSERT_EQ(a.status, MotionPolynomialStatus::kNotGeneric);
  EXPECT_NE(a.reason.find("the primal part has the real factor t^2 + 1 "), std::string::npos)
      << a.reason;
  EXPECT_LT(a.primal_factor_measure, 1e-14);
}

TEST(Factorization, TripleRepeatedFactorWithoutRealPrimalFactorIsMergedAndFactors) {
  SeededRandom random(12);
  // Three rotation quaternions with the same real part and |h|: PP* = M³.
  const double h0 = 0.3, len = 0.8;
  std::vector<DualQuaterniond> h;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d v = random.rotation().vec().normalized() * len;
    h.emplace_back(Quaterniond(h0, v), Quaterniond::pure(random.vector().cross(v)));
  }
  const auto p = DualQuaternionPolynomiald::fromLinearFactors(h);
  const auto a = analyzeMotionPolynomial(p);
  ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable) << a.reason;
  ASSERT_EQ(a.factors.quadratics.size(), 1u);
  EXPECT_EQ(a.factors.quadratics[0].multiplicity, 3);
  EXPECT_NEAR(a.factors.quadratics[0].c0, h0 * h0 + len * len, 1e-12);
  const auto all = factorizeAll(a);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_LT(all[0].backward_error, 1e-10);
}

TEST(Factorization, OffTheStudyQuadricIsNotAMotionPolynomial) {
  DualQuaternionPolynomiald p = test::example624();
  std::vector<DualQuaterniond> c = p.coefficients();
  c[0] = c[0] + dq(0, 0, 0, 0, 0.5, 0, 0, 0);
  const auto a = analyzeMotionPolynomial(DualQuaternionPolynomiald(c));
  ASSERT_EQ(a.status, MotionPolynomialStatus::kNotMotionPolynomial);
  EXPECT_NE(a.reason.find("does not lie on the Study quadric"), std::string::npos) << a.reason;
  EXPECT_GT(a.input_norm.dual.maxAbsCoefficient(), 0.1);
}

TEST(Factorization, NonInvertibleLeadingCoefficientIsNotAMotionPolynomial) {
  const auto a = analyzeMotionPolynomial(
      DualQuaternionPolynomiald({dq(1, 0, 0, 0, 0, 0, 0, 0), dq(0, 0, 0, 0, 0, 0, 0, 1)}));
  ASSERT_EQ(a.status, MotionPolynomialStatus::kNotMotionPolynomial);
  EXPECT_NE(a.reason.find("not invertible"), std::string::npos);
}

TEST(Factorization, NearlyEqualQuadraticFactorsReportReducedAccuracy) {
  SeededRandom random(5);
  const DualQuaterniond g1 = test::randomRotationQuaternion(random);
  // g2 has nearly the quadratic factor of g1 (real parts 1e-5 apart), a different axis.
  const Eigen::Vector3d v = random.rotation().vec().normalized() * g1.primal().vec().norm();
  const DualQuaterniond g2(Quaterniond(g1.primal().w() + 1e-5, v),
                           Quaterniond::pure(random.vector().cross(v)));
  const auto p = DualQuaternionPolynomiald::fromLinearFactors(std::vector<DualQuaterniond>{g1, g2});
  const auto a = analyzeMotionPolynomial(p);
  ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable) << a.reason;
  EXPECT_LT(a.factors.separation, 2e-5);
  ASSERT_FALSE(a.warnings.empty());
  EXPECT_NE(a.warnings[0].find("two quadratic factors are nearly equal"), std::string::npos);
  // Still a usable factorization, its accuracy reported.
  for (const auto& f : factorizeAll(a)) {
    EXPECT_LT(f.backward_error, 1e-6);
    EXPECT_LT(expansionError(f.factors, p), 1e-6);
  }
}

TEST(Factorization, AxisAndAngleOfARotationQuaternion) {
  SeededRandom random(9);
  const DualQuaterniond h = test::randomRotationQuaternion(random);
  const Line<double> axis = rotationAxis(h);
  EXPECT_NEAR(axis.direction.norm(), 1.0, 1e-15);
  EXPECT_NEAR(axis.direction.dot(axis.moment), 0.0, 1e-15);
  for (double t : {-3.0, -0.5, 0.0, 0.25, 4.0}) {
    const DualQuaterniond pose =
        (DualQuaterniond(Quaterniond::real(t), Quaterniond::zero()) - h).normalized();
    // The pose of (t − H) fixes every point of the axis and rotates about it by φ(t).
    for (double lambda : {-1.0, 0.0, 2.0}) {
      const Eigen::Vector3d x = axis.point() + lambda * axis.direction;
      EXPECT_MATRIX_NEAR(pose.transformPoint(x), x, 1e-13);
    }
    const double phi = rotationAngle(h, t);
    EXPECT_QUAT_NEAR(pose.primal(), Quaterniond::fromAxisAngle(axis.direction, phi), 1e-13);
  }
  EXPECT_LT(rotationQuaternionResidual(h), 1e-16);
  EXPECT_EQ(rotationQuaternionResidual(dq(1, 0, 0, 0, 0, 1, 0, 0)),
            std::numeric_limits<double>::infinity());
  EXPECT_GT(rotationQuaternionResidual(h + dq(0, 0, 0, 0, 0.1, 0, 0, 0)), 1e-3);
}

TEST(Factorization, MultiplicationMatricesMatchTheProduct) {
  SeededRandom random(31);
  const DualQuaterniond a = random.pose(), x = random.pose();
  EXPECT_MATRIX_NEAR(detail::leftMultiplicationMatrix(a) * x.coefficients(), (a * x).coefficients(),
                     1e-15);
  EXPECT_MATRIX_NEAR(detail::rightMultiplicationMatrix(a) * x.coefficients(),
                     (x * a).coefficients(), 1e-15);
}

TEST(Factorization, DegreeSixteenBackwardError) {
  SeededRandom random(16);
  const auto h = test::randomRotationQuaternions(random, 16);
  const auto p = DualQuaternionPolynomiald::fromLinearFactors(h);
  const auto a = analyzeMotionPolynomial(p);
  ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable) << a.reason;
  const auto first = factorizeAll(a, 3);
  ASSERT_EQ(first.size(), 3u);
  for (const auto& f : first) EXPECT_LT(f.backward_error, 1e-11);
}

}  // namespace
}  // namespace dqanim
