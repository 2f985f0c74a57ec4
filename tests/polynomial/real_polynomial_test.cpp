#include "dqanim/kinematics/polynomial/real_polynomial.hpp"

#include <gtest/gtest.h>

#include <complex>
#include <vector>

#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;

RealPolynomiald productOfQuadratics(const std::vector<std::complex<double>>& roots) {
  RealPolynomiald p({1.0});
  for (const auto& z : roots) p = p * RealPolynomiald::quadratic(std::norm(z), -2.0 * z.real());
  return p;
}

TEST(RealPolynomial, ArithmeticAndEvaluation) {
  const RealPolynomiald a({1.0, 2.0});        // 1 + 2t
  const RealPolynomiald b({-1.0, 0.0, 3.0});  // −1 + 3t²
  const RealPolynomiald c = a * b;            // −1 − 2t + 3t² + 6t³
  ASSERT_EQ(c.degree(), 3);
  EXPECT_EQ(c.coefficients(), (std::vector<double>{-1.0, -2.0, 3.0, 6.0}));
  EXPECT_EQ((a + b).coefficients(), (std::vector<double>{0.0, 2.0, 3.0}));
  EXPECT_EQ((a - b).coefficients(), (std::vector<double>{2.0, 2.0, -3.0}));
  EXPECT_DOUBLE_EQ(c(2.0), a(2.0) * b(2.0));
  const std::complex<double> z(0.5, -1.25);
  EXPECT_NEAR(std::abs(c(z) - a(z) * b(z)), 0.0, 1e-14);
  EXPECT_EQ(c.derivative().coefficients(), (std::vector<double>{-2.0, 6.0, 18.0}));
  EXPECT_EQ(RealPolynomiald({1.0, 2.0, 0.0, 0.0}).trimmed().degree(), 1);
}

TEST(RealPolynomial, ThesisNormPolynomialHasTheTwoPrintedFactors) {
  // Example 6.24: t⁴ − 2t³ + 5t² − 4t + 6 = (t² + 2)(t² − 2t + 3).
  const RealPolynomiald n({6.0, -4.0, 5.0, -2.0, 1.0});
  const NormPolynomialFactors<double> f = normPolynomialQuadraticFactors(n).value();
  ASSERT_EQ(f.quadratics.size(), 2u);
  EXPECT_TRUE(f.real_roots.empty());
  EXPECT_FALSE(f.has_repeated);
  EXPECT_NEAR(f.quadratics[0].c0, 2.0, 1e-15);
  EXPECT_NEAR(f.quadratics[0].c1, 0.0, 1e-15);
  EXPECT_NEAR(f.quadratics[1].c0, 3.0, 1e-15);
  EXPECT_NEAR(f.quadratics[1].c1, -2.0, 1e-15);
}

TEST(RealPolynomial, RootsOfRandomProductsOfQuadraticsUpToDegree32) {
  SeededRandom random;
  for (int n = 1; n <= 16; ++n) {
    std::vector<std::complex<double>> roots;
    for (int i = 0; i < n; ++i) {
      roots.emplace_back(random.uniform(-1.0, 1.0), random.uniform(0.3, 1.5));
    }
    const RealPolynomiald p = productOfQuadratics(roots);
    const NormPolynomialFactors<double> f = normPolynomialQuadraticFactors(p).value();
    ASSERT_EQ(f.quadratics.size(), static_cast<std::size_t>(n)) << "n = " << n;
    // Each generating root is found (nearest match); the tolerance grows with the degree because
    // root clusters of random polynomials of degree 2n are conditioned about like 10^(n/4).
    for (const auto& z : roots) {
      double best = 1e300;
      for (const auto& q : f.quadratics) best = std::min(best, std::abs(q.root - z));
      EXPECT_LT(best, n <= 8 ? 1e-11 : 1e-8) << "n = " << n << ", root " << z;
    }
    // Backward error of the quadratic factors: their product reproduces p, to about the rounding
    // error of forming a product of 16 quadratics in double (≈ 2n ε times the coefficient growth).
    RealPolynomiald product({1.0});
    for (const auto& q : f.quadratics) product = product * q.polynomial();
    double err = 0.0;
    for (int i = 0; i <= p.degree(); ++i) {
      err = std::max(
          err, std::abs(product[static_cast<std::size_t>(i)] - p[static_cast<std::size_t>(i)]));
    }
    EXPECT_LT(err / p.maxAbsCoefficient(), n <= 8 ? 1e-13 : 1e-12) << "n = " << n;
  }
}

TEST(RealPolynomial, RepeatedFactorIsMergedAndAccurate) {
  const std::complex<double> z(0.25, 0.75), w(-0.5, 1.0);
  const RealPolynomiald p = productOfQuadratics({z, z, w});
  const NormPolynomialFactors<double> f = normPolynomialQuadraticFactors(p).value();
  ASSERT_EQ(f.quadratics.size(), 2u);
  EXPECT_TRUE(f.has_repeated);
  const auto& repeated = f.quadratics[1].multiplicity == 2 ? f.quadratics[1] : f.quadratics[0];
  EXPECT_EQ(repeated.multiplicity, 2);
  // The mean of the split double root and Newton on p′ recover it far better than √ε.
  EXPECT_LT(std::abs(repeated.root - z), 1e-12);
}

TEST(RealPolynomial, NearlyEqualFactorsAreKeptApartAndReportedBySeparation) {
  const std::complex<double> z(0.25, 0.75), z2(0.25 + 1e-5, 0.75), w(-0.5, 1.0);
  const NormPolynomialFactors<double> f =
      normPolynomialQuadraticFactors(productOfQuadratics({z, z2, w})).value();
  ASSERT_EQ(f.quadratics.size(), 3u);
  EXPECT_FALSE(f.has_repeated);
  EXPECT_NEAR(f.separation, 1e-5, 1e-7);
}

TEST(RealPolynomial, RealRootsAreDetected) {
  // (t − 2)² (t² + 1): a double real root, as |P1|² has when P1 has the factor (t − 2).
  const RealPolynomiald p =
      RealPolynomiald({4.0, -4.0, 1.0}) * RealPolynomiald::quadratic(1.0, 0.0);
  const NormPolynomialFactors<double> f = normPolynomialQuadraticFactors(p).value();
  ASSERT_EQ(f.real_roots.size(), 1u);
  EXPECT_NEAR(f.real_roots[0], 2.0, 1e-7);
  ASSERT_EQ(f.quadratics.size(), 1u);
}

TEST(RealPolynomial, ConjugatePairsAreMatchedByDistanceNotEquality) {
  // Roots with equal real parts and different imaginary parts: pairing by nearest conjugate
  // must not mix z1 with z̄2.
  const NormPolynomialFactors<double> f =
      normPolynomialQuadraticFactors(productOfQuadratics({{0.5, 0.5}, {0.5, 1.0}, {0.5, 2.0}}))
          .value();
  ASSERT_EQ(f.quadratics.size(), 3u);
  EXPECT_NEAR(f.quadratics[0].root.imag(), 0.5, 1e-13);
  EXPECT_NEAR(f.quadratics[1].root.imag(), 1.0, 1e-13);
  EXPECT_NEAR(f.quadratics[2].root.imag(), 2.0, 1e-13);
}

// Was: "dqanim::normPolynomialQuadraticFactors(): odd root count" and "dqanim::polynomialRoots():
// the eigenvalue iteration did not converge" (aborts) on norm polynomials that had overflowed.
TEST(RealPolynomial, RegressionNumericFailuresAreErrorsNotAborts) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(normPolynomialQuadraticFactors(RealPolynomiald({inf, 0.0, 1.0})).error().message,
            "a coefficient of the polynomial is not finite");
  EXPECT_FALSE(polynomialRoots(RealPolynomiald({std::nan(""), 1.0})).ok());
  // 1e-300 t² + 1e300: the ratio of the coefficients (1e600) is beyond double.
  EXPECT_EQ(polynomialRoots(RealPolynomiald({1e300, 0.0, 1e-300})).error().message,
            "the ratios of the polynomial's coefficients leave the range of floating point");
  // Within range the roots are found, however large: t² + 1e300.
  const auto roots = polynomialRoots(RealPolynomiald({1e300, 0.0, 1.0})).value();
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_NEAR(std::abs(roots[0].imag()), 1e150, 1e136);
}

TEST(RealPolynomialDeathTest, RootsOfAConstantAreRefused) {
  EXPECT_DEATH(static_cast<void>(polynomialRoots(RealPolynomiald({3.0}))),
               "dqanim::polynomialRoots\\(\\): the polynomial is constant");
}

}  // namespace
}  // namespace dqanim
