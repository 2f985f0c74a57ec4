// Exact factorization over ℚ (exact_factorization.hpp): Example 6.24 in fractions, products
// multiplied out exactly, agreement with the floating-point factorization, and the fallback.
#include "dqanim/kinematics/exact/exact_factorization.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "polynomial/exact_test_support.hpp"
#include "polynomial/polynomial_test_support.hpp"

namespace dqanim {
namespace {

using Q = mpq_class;
using RDQ = RationalDualQuaternion;
using RPoly = RationalDualQuaternionPolynomial;
using test::exactOf;
using test::randomRationalRotationQuaternion;
using test::rdq;
using test::text;

/// Checks the exact factorizations of `exact_p` against the floating ones of its double rounding:
/// products equal the exact monic polynomial exactly, factors agree to 1e-12.
void expectExactMatchesFloating(const RPoly& exact_p, const DualQuaternionPolynomiald& p) {
  const MotionPolynomialAnalysis<double> floating = analyzeMotionPolynomial(p);
  ASSERT_EQ(floating.status, MotionPolynomialStatus::kFactorizable) << floating.reason;
  const ExactMotionPolynomialAnalysis exact = analyzeExactly(exact_p, floating);
  ASSERT_TRUE(exact.split) << exact.reason;
  for (const Factorization<double>& f : factorizeAll(floating)) {
    Result<ExactFactorization> e = factorizeExactlyInOrder(exact, f.order);
    ASSERT_TRUE(e) << e.error().message;
    EXPECT_EQ(RPoly::fromLinearFactors(e->factors).coefficients(), exact.monic.coefficients());
    ASSERT_EQ(e->factors.size(), f.factors.size());
    for (std::size_t i = 0; i < f.factors.size(); ++i) {
      const DualQuaterniond d = toDouble(e->factors[i]);
      EXPECT_TRUE(d.isApprox(f.factors[i], 1e-12 * std::max(1.0, d.coefficients().norm())))
          << "H" << i + 1 << " exact " << d << " floating " << f.factors[i];
    }
  }
}

TEST(ExactFactorization, Example624InFractionsWithTheCorrectedH2) {
  const DualQuaternionPolynomiald p = test::example624();
  const MotionPolynomialAnalysis<double> floating = analyzeMotionPolynomial(p);
  const ExactMotionPolynomialAnalysis exact = analyzeExactly(exactOf(p), floating);
  ASSERT_TRUE(exact.split) << exact.reason;
  // PP* = (t² + 2)(t² − 2t + 3) = t⁴ − 2t³ + 5t² − 4t + 6.
  EXPECT_EQ(exact.norm, (std::vector<Q>{6, -4, 5, -2, 1}));
  ASSERT_EQ(exact.quadratics.size(), 2u);
  EXPECT_EQ(exact.quadratics[0].c0, 2);
  EXPECT_EQ(exact.quadratics[0].c1, 0);
  EXPECT_EQ(exact.quadratics[1].c0, 3);
  EXPECT_EQ(exact.quadratics[1].c1, -2);
  const Result<ExactFactorization> h = factorizeExactlyInOrder(exact, {0, 1});
  ASSERT_TRUE(h) << h.error().message;
  // H_1 = 1 − 3/7 i + 8/7 j + 5/7 k + ε(19/49 i − 46/49 j + 85/49 k) and the corrected H_2 =
  // (−4/7 + 30/49 ε) i + (−1/7 − 3/49 ε) j + (9/7 + 13/49 ε) k (docs/motion-polynomials.md).
  EXPECT_EQ(text(h->factors[0]), "1 -3/7 8/7 5/7 0 19/49 -46/49 85/49");
  EXPECT_EQ(text(h->factors[1]), "0 -4/7 -1/7 9/7 0 30/49 -3/49 13/49");
  EXPECT_EQ(RPoly::fromLinearFactors(h->factors).coefficients(), exactOf(p).coefficients());
  const Result<ExactFactorization> k = factorizeExactlyInOrder(exact, {1, 0});
  ASSERT_TRUE(k) << k.error().message;
  // K_1 = (1 − ε) j + (1 + ε) k.
  EXPECT_EQ(text(k->factors[0]), "0 0 1 1 0 0 -1 1");
  EXPECT_EQ(RPoly::fromLinearFactors(k->factors).coefficients(), exactOf(p).coefficients());
  expectExactMatchesFloating(exactOf(p), p);
}

TEST(ExactFactorization, RandomRationalFactorsAreRecoveredExactly) {
  test::SeededRandom random;
  for (int n = 1; n <= 4; ++n) {
    std::vector<RDQ> h;
    for (int i = 0; i < n; ++i) h.push_back(randomRationalRotationQuaternion(random, 1 + i));
    const RPoly exact_p = RPoly::fromLinearFactors(h);
    std::vector<DualQuaterniond> hd;
    for (const RDQ& x : h) hd.push_back(toDouble(x));
    std::string hs;
    for (const RDQ& x : h) hs.append("[").append(text(x)).append("] ");
    SCOPED_TRACE("degree " + std::to_string(n) + ", factors " + hs);
    expectExactMatchesFloating(exact_p, DualQuaternionPolynomiald::fromLinearFactors(hd));
  }
}

TEST(ExactFactorization, ARealMultipleGivesTheSameExactMonicPolynomial) {
  // c·P with c = the double nearest 1/3: the exact monic form removes c exactly.
  const DualQuaternionPolynomiald p = test::example624() * (1.0 / 3.0);
  const ExactMotionPolynomialAnalysis exact =
      analyzeExactly(exactOf(p), analyzeMotionPolynomial(p));
  ASSERT_TRUE(exact.split) << exact.reason;
  EXPECT_EQ(exact.monic.coefficients(), exactOf(test::example624()).coefficients());
}

TEST(ExactFactorization, ANormPolynomialWithIrrationalFactorsFallsBack) {
  // P = t² + i t + 2j: PP* = t⁴ + t² + 4 = (t² + √3 t + 2)(t² − √3 t + 2), irreducible over ℚ.
  const DualQuaternionPolynomiald p(
      {test::dq(0, 0, 2, 0, 0, 0, 0, 0), test::dq(0, 1, 0, 0, 0, 0, 0, 0), DualQuaterniond()});
  const MotionPolynomialAnalysis<double> floating = analyzeMotionPolynomial(p);
  ASSERT_EQ(floating.status, MotionPolynomialStatus::kFactorizable) << floating.reason;
  const ExactMotionPolynomialAnalysis exact = analyzeExactly(exactOf(p), floating);
  EXPECT_FALSE(exact.split);
  EXPECT_EQ(exact.reason, "the norm polynomial does not split into quadratics over ℚ");
  EXPECT_EQ(exact.norm, (std::vector<Q>{4, 0, 1, 0, 1}));
}

TEST(ExactFactorization, APolynomialOffTheStudyQuadricExactlyFallsBack) {
  // Example 6.24 with one dual coefficient moved by 2^-40: within the floating Study tolerance,
  // exactly off the quadric.
  DualQuaternionPolynomiald p = test::example624();
  std::vector<DualQuaterniond> c = p.coefficients();
  c[0] = c[0] + test::dq(0, 0, 0, 0, 0, std::ldexp(1.0, -40), 0, 0);
  p = DualQuaternionPolynomiald(c);
  const MotionPolynomialAnalysis<double> floating = analyzeMotionPolynomial(p);
  ASSERT_EQ(floating.status, MotionPolynomialStatus::kFactorizable) << floating.reason;
  const ExactMotionPolynomialAnalysis exact = analyzeExactly(exactOf(p), floating);
  EXPECT_FALSE(exact.split);
  EXPECT_NE(exact.reason.find("not exactly on the Study quadric"), std::string::npos)
      << exact.reason;
}

TEST(ExactFactorization, AMalformedOrderIsAnError) {
  const DualQuaternionPolynomiald p = test::example624();
  const ExactMotionPolynomialAnalysis exact =
      analyzeExactly(exactOf(p), analyzeMotionPolynomial(p));
  ASSERT_TRUE(exact.split);
  EXPECT_FALSE(factorizeExactlyInOrder(exact, {0, 0}));
  EXPECT_FALSE(factorizeExactlyInOrder(exact, {0, 2}));
}

TEST(ExactFactorization, ExactMonicRefusesANonInvertibleLeadingCoefficient) {
  const RPoly p({RDQ(), rdq({"0", "0", "0", "0", "1", "0", "0", "0"})});
  const Result<RPoly> m = exactMonic(p);
  ASSERT_FALSE(m);
  EXPECT_NE(m.error().message.find("zero primal part"), std::string::npos) << m.error().message;
}

}  // namespace
}  // namespace dqanim
