#include "dqanim/kinematics/polynomial/dual_quaternion_polynomial.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "polynomial/polynomial_test_support.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::dq;
using test::SeededRandom;

DualQuaternionPolynomiald randomPolynomial(SeededRandom& random, int degree) {
  std::vector<DualQuaterniond> c;
  for (int i = 0; i <= degree; ++i) {
    c.push_back(DualQuaterniond(random.rotation() * random.uniform(0.5, 2.0),
                                Quaterniond::fromCoefficients(random.rotation().coefficients() *
                                                              random.uniform(-1.0, 1.0))));
  }
  return DualQuaternionPolynomiald(std::move(c));
}

DualQuaternionPolynomiald linear(const DualQuaterniond& h) {
  return DualQuaternionPolynomiald::t() - DualQuaternionPolynomiald::constant(h);
}

TEST(DualQuaternionPolynomial, ProductKeepsTheOrderOfCoefficients) {
  const DualQuaterniond i = dq(0, 1, 0, 0, 0, 0, 0, 0), j = dq(0, 0, 1, 0, 0, 0, 0, 0);
  // (t − i)(t − j) = t² − (i + j) t + ij, ij = k.
  const DualQuaternionPolynomiald p = linear(i) * linear(j);
  ASSERT_EQ(p.degree(), 2);
  EXPECT_DQ_NEAR(p[0], dq(0, 0, 0, 1, 0, 0, 0, 0), 0.0);
  EXPECT_DQ_NEAR(p[1], dq(0, -1, -1, 0, 0, 0, 0, 0), 0.0);
  EXPECT_DQ_NEAR(p[2], DualQuaterniond(), 0.0);
  const DualQuaternionPolynomiald q = linear(j) * linear(i);
  EXPECT_DQ_NEAR(q[0], dq(0, 0, 0, -1, 0, 0, 0, 0), 0.0);
}

TEST(DualQuaternionPolynomial, SumDifferenceScalarAndFromLinearFactors) {
  SeededRandom random;
  const DualQuaternionPolynomiald a = randomPolynomial(random, 3), b = randomPolynomial(random, 1);
  const DualQuaternionPolynomiald s = a + b, d = a - b;
  ASSERT_EQ(s.degree(), 3);
  for (std::size_t k = 0; k <= 3; ++k) {
    const DualQuaterniond bk = k <= 1 ? b[k] : DualQuaterniond::zero();
    EXPECT_DQ_NEAR(s[k], a[k] + bk, 1e-15);
    EXPECT_DQ_NEAR(d[k], a[k] - bk, 1e-15);
    EXPECT_DQ_NEAR((a * 2.5)[k], a[k] * 2.5, 0.0);
  }
  const std::vector<DualQuaterniond> h = {test::randomRotationQuaternion(random),
                                          test::randomRotationQuaternion(random),
                                          test::randomRotationQuaternion(random)};
  const DualQuaternionPolynomiald expected = linear(h[0]) * linear(h[1]) * linear(h[2]);
  EXPECT_LT(DualQuaternionPolynomiald::fromLinearFactors(h).maxCoefficientDifference(expected),
            1e-14);
}

TEST(DualQuaternionPolynomial, ConjugateReversesProducts) {
  SeededRandom random;
  const DualQuaternionPolynomiald a = randomPolynomial(random, 2), b = randomPolynomial(random, 3);
  EXPECT_LT((a * b).conjugated().maxCoefficientDifference(b.conjugated() * a.conjugated()), 1e-13);
}

TEST(DualQuaternionPolynomial, NormPolynomialIsMultiplicativeAndEqualsPPStar) {
  SeededRandom random;
  const DualQuaternionPolynomiald a = randomPolynomial(random, 2), b = randomPolynomial(random, 2);
  const NormPolynomial<double> n = a.normPolynomial();
  const DualQuaternionPolynomiald pp = a * a.conjugated();
  for (int k = 0; k <= pp.degree(); ++k) {
    const auto& c = pp[static_cast<std::size_t>(k)];
    // PP* has dual-number coefficients: vector parts vanish.
    EXPECT_NEAR(c.primal().vec().norm() + c.dual().vec().norm(), 0.0, 1e-13);
    EXPECT_NEAR(c.primal().w(), n.real[static_cast<std::size_t>(k)], 1e-13);
    EXPECT_NEAR(c.dual().w(), n.dual[static_cast<std::size_t>(k)], 1e-13);
  }
  // N(ab) = N(a) N(b) for the real part.
  const RealPolynomiald lhs = (a * b).normPolynomial().real;
  const RealPolynomiald rhs = a.normPolynomial().real * b.normPolynomial().real;
  for (int k = 0; k <= lhs.degree(); ++k) {
    EXPECT_NEAR(lhs[static_cast<std::size_t>(k)], rhs[static_cast<std::size_t>(k)], 1e-12);
  }
}

TEST(DualQuaternionPolynomial, StudyResidualVanishesForProductsOfRotationQuaternions) {
  SeededRandom random;
  const auto h = test::randomRotationQuaternions(random, 4);
  const NormPolynomial<double> n = DualQuaternionPolynomiald::fromLinearFactors(h).normPolynomial();
  EXPECT_LT(n.relativeResidual(), 1e-14);
  // A random polynomial is off the Study quadric and says so.
  EXPECT_GT(randomPolynomial(random, 2).normPolynomial().relativeResidual(), 1e-3);
}

TEST(DualQuaternionPolynomial, PrimalAndDualParts) {
  const DualQuaternionPolynomiald p = test::example624();
  EXPECT_DQ_NEAR(p.primalPart()[0], dq(-1, 1, 0, 2, 0, 0, 0, 0), 0.0);
  EXPECT_DQ_NEAR(p.dualPart()[0], dq(-2, 0, -1, -1, 0, 0, 0, 0), 0.0);
  const DualQuaternionPolynomiald e =
      DualQuaternionPolynomiald::constant(dq(0, 0, 0, 0, 1, 0, 0, 0));
  EXPECT_LT((p.primalPart() + e * p.dualPart()).maxCoefficientDifference(p), 1e-15);
}

TEST(DualQuaternionPolynomial, MonicIsLeftMultiplicationByTheInverseLeadingCoefficient) {
  SeededRandom random;
  const DualQuaternionPolynomiald p = randomPolynomial(random, 3);
  const Result<DualQuaternionPolynomiald> m = p.monic();
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->leading(), DualQuaterniond());
  EXPECT_LT((p.leading() * m.value()).maxCoefficientDifference(p), 1e-13);
}

TEST(DualQuaternionPolynomial, MonicRefusesANonInvertibleLeadingCoefficient) {
  const DualQuaternionPolynomiald p({dq(1, 0, 0, 0, 0, 0, 0, 0), dq(0, 0, 0, 0, 0, 1, 0, 0)});
  const Result<DualQuaternionPolynomiald> m = p.monic();
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message,
            "the leading coefficient A_1 has a zero primal part, so it is not invertible and the "
            "polynomial cannot be made monic");
}

TEST(DualQuaternionPolynomial, RightDivisionByMonicDualQuaternionPolynomial) {
  SeededRandom random;
  const DualQuaternionPolynomiald p = randomPolynomial(random, 5);
  const DualQuaternionPolynomiald d = randomPolynomial(random, 2).monic().value();
  const RightDivision<double> r = p.rightDivide(d);
  EXPECT_EQ(r.quotient.degree(), 3);
  EXPECT_EQ(r.remainder.degree(), 1);
  EXPECT_LT((r.quotient * d + r.remainder).maxCoefficientDifference(p), 1e-12);
  // Right division differs from left division: Q D, not D Q.
  EXPECT_GT((d * r.quotient + r.remainder).maxCoefficientDifference(p), 1e-3);
}

TEST(DualQuaternionPolynomial, RightDivisionByRealQuadraticGivesThesisRemainder) {
  // Example 6.24, P mod (t² + 2): R1 = −1 + (1 − ε)i + (ε − 1)j − 2(1 + ε)k,
  // R0 = −3 − 2ε + i − εj + (2 − ε)k (checked by expanding Q M + R).
  const DualQuaternionPolynomiald p = test::example624();
  const RightDivision<double> r = p.rightDivideByReal(RealPolynomiald::quadratic(2.0, 0.0));
  EXPECT_DQ_NEAR(r.remainder[1], dq(-1, 1, -1, -2, 0, -1, 1, -2), 1e-15);
  EXPECT_DQ_NEAR(r.remainder[0], dq(-3, 1, 0, 2, -2, 0, -1, -1), 1e-15);
  const DualQuaternionPolynomiald m =
      DualQuaternionPolynomiald::fromReal(RealPolynomiald::quadratic(2.0, 0.0));
  EXPECT_LT((r.quotient * m + r.remainder).maxCoefficientDifference(p), 1e-15);
  // The same division through the general routine.
  const RightDivision<double> g = p.rightDivide(m);
  EXPECT_LT(g.remainder.maxCoefficientDifference(r.remainder), 1e-15);
}

TEST(DualQuaternionPolynomial, RightEvaluationVanishesExactlyAtRightFactors) {
  SeededRandom random;
  const auto h = test::randomRotationQuaternions(random, 3);
  const DualQuaternionPolynomiald p = DualQuaternionPolynomiald::fromLinearFactors(h);
  // (t − H_3) is a right factor: P(H_3) = 0 (Lemma 6.17); H_1 is not (Opomba 6.14).
  EXPECT_LT(p.evaluateRight(h[2]).coefficients().cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_GT(p.evaluateRight(h[0]).coefficients().cwiseAbs().maxCoeff(), 1e-3);
  // P(H) = Σ A_i H^i written out.
  DualQuaterniond sum = DualQuaterniond::zero(), power;
  for (std::size_t i = 0; i <= 3; ++i) {
    sum += p[i] * power;
    power = power * h[0];
  }
  EXPECT_DQ_NEAR(p.evaluateRight(h[0]), sum, 1e-13);
}

TEST(DualQuaternionPolynomial, HomogeneousEvaluation) {
  const DualQuaternionPolynomiald p = test::example624();
  const double t = 0.7;
  EXPECT_DQ_NEAR(p.evaluateHomogeneous(t * 2.0, 2.0), p(t) * 4.0, 1e-14);
  EXPECT_DQ_NEAR(p.evaluateHomogeneous(-3.0, 0.0), p.leading() * 9.0, 0.0);
}

TEST(DualQuaternionPolynomialDeathTest, RightDivisionRequiresAMonicDivisor) {
  const DualQuaternionPolynomiald p = test::example624();
  EXPECT_DEATH(static_cast<void>(p.rightDivide(p * 2.0)),
               "dqanim::DualQuaternionPolynomial::rightDivide\\(\\): the divisor is not monic");
}

}  // namespace
}  // namespace dqanim
