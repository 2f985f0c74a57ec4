// normalization.hpp: zero leading coefficients dropped, powers of two that keep the motion, and
// the analysis of inputs whose squares overflow or underflow double (regressions for aborts and
// wrong verdicts on scaled polynomials).
#include "dqanim/kinematics/polynomial/normalization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "polynomial/polynomial_test_support.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::dq;

DualQuaternionPolynomiald scaledBy(const DualQuaternionPolynomiald& p,
                                   const std::vector<double>& factors) {
  std::vector<DualQuaterniond> c = p.coefficients();
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = c[i] * factors[i];
  return DualQuaternionPolynomiald(std::move(c));
}

/// The largest entry difference of the factors of two lists of factorizations, relative to the
/// largest entry of the first.
double factorDifference(const std::vector<Factorization<double>>& a,
                        const std::vector<Factorization<double>>& b) {
  EXPECT_EQ(a.size(), b.size());
  double diff = 0, scale = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    EXPECT_EQ(a[k].order, b[k].order);
    for (std::size_t i = 0; i < a[k].factors.size(); ++i) {
      scale = std::max(scale, a[k].factors[i].coefficients().cwiseAbs().maxCoeff());
      diff = std::max(
          diff,
          (a[k].factors[i].coefficients() - b[k].factors[i].coefficients()).cwiseAbs().maxCoeff());
    }
  }
  return diff / scale;
}

TEST(Normalization, OrdinaryInputsKeepTheirParameterAndOnlyLosePowersOfTwo) {
  const DualQuaternionPolynomiald p = test::example624();
  const NormalizedMotionPolynomial<double> n = normalizeMotionPolynomial(p).value();
  EXPECT_EQ(n.parameter_exponent, 0);
  EXPECT_EQ(n.dropped_leading, 0);
  // The largest primal entry is 2: E = 2, so R = P / 4 exactly.
  EXPECT_EQ(n.coefficient_exponent, 2);
  EXPECT_EQ(n.polynomial.maxCoefficientDifference(p * 0.25), 0.0);
}

TEST(Normalization, NonFiniteEntriesAreRefusedWithTheirPower) {
  std::vector<DualQuaterniond> c = test::example624().coefficients();
  c[1] = dq(1, 0, std::numeric_limits<double>::infinity(), 0, 0, 0, 0, 0);
  const auto n = normalizeMotionPolynomial(DualQuaternionPolynomiald(c));
  ASSERT_FALSE(n.ok());
  EXPECT_EQ(n.error().message,
            "the coefficient of t^1 is not finite (beyond the range of floating point)");
  const auto a = analyzeMotionPolynomial(DualQuaternionPolynomiald(c));
  EXPECT_EQ(a.status, MotionPolynomialStatus::kOutOfRange);
  EXPECT_EQ(a.reason, n.error().message);
}

// Was: "dqanim::normPolynomialQuadraticFactors(): odd root count" (abort). The norm polynomial
// t² + 1e310 overflows; in u = t / 2^515 it is u² + 0.87, and the factor is exact.
TEST(Normalization, RegressionTPlus1e155iIsARotationAboutI) {
  const DualQuaternionPolynomiald p({dq(0, 1e155, 0, 0, 0, 0, 0, 0), dq(1, 0, 0, 0, 0, 0, 0, 0)});
  const auto a = analyzeMotionPolynomial(p);
  ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable) << a.reason;
  EXPECT_EQ(a.parameterExponent(), 515);  // 2^515 ≈ 1.07e155
  EXPECT_TRUE(a.generic);
  const std::vector<Factorization<double>> all = factorizeAll(a);
  ASSERT_EQ(all.size(), 1u);
  // P = t − H with H = −1e155 i, to the last digit (the scalings are powers of two).
  EXPECT_EQ(all[0].factors[0].coefficients(), dq(0, -1e155, 0, 0, 0, 0, 0, 0).coefficients());
  EXPECT_EQ(all[0].backward_error, 0.0);
  EXPECT_EQ(a.monic.maxCoefficientDifference(p), 0.0);
  // The same for every huge and tiny rotation about i: t ± 2^k i.
  for (double h : {1e300, -1e300, 1e-300, 4.9e-324, 1.7976931348623157e308}) {
    const auto b = analyzeMotionPolynomial(
        DualQuaternionPolynomiald({dq(0, h, 0, 0, 0, 0, 0, 0), DualQuaterniond()}));
    ASSERT_EQ(b.status, MotionPolynomialStatus::kFactorizable) << h << ": " << b.reason;
    const Factorization<double> f = factorizeAll(b).at(0);
    EXPECT_EQ(f.factors[0].coefficients(), dq(0, -h, 0, 0, 0, 0, 0, 0).coefficients()) << h;
  }
}

// Was: "dqanim::polynomialRoots(): the eigenvalue iteration did not converge" (abort). Scaling A_0
// and A_1 of Example 6.24 differently takes P off the Study quadric, which the input's residual
// (relative to its huge real part) hid; in the balanced parameter it is plain.
TEST(Normalization, RegressionUnbalancedExample624IsRefusedAsOffTheStudyQuadric) {
  const auto a = analyzeMotionPolynomial(scaledBy(test::example624(), {1e300, 1e-300, 1.0}));
  ASSERT_EQ(a.status, MotionPolynomialStatus::kNotMotionPolynomial);
  EXPECT_EQ(a.reason,
            "the dual part of the norm polynomial is not zero (in the parameter u = t / 2^499, "
            "which balances the coefficients, its largest coefficient is 1.49 relative to the "
            "real part, more than 1e-09), so the polynomial does not lie on the Study quadric");
}

// Was: × 1e300 exited 3 ("the real factor t": A_n⁻¹ underflowed to 0) and × 1e-300 exited 2
// ("a zero primal part": |A_n|² underflowed). A real constant does not change the motion.
TEST(Normalization, RegressionExample624TimesAConstantGivesTheSameFactorizations) {
  const auto reference = analyzeMotionPolynomial(test::example624());
  const std::vector<Factorization<double>> expected = factorizeAll(reference);
  for (double c : {1e300, -1e300, 1e-300, 3.0, -0.1, 1e-310, 1.7e308 / 2}) {
    const auto a = analyzeMotionPolynomial(test::example624() * c);
    ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable) << c << ": " << a.reason;
    EXPECT_EQ(a.parameterExponent(), 0) << c;
    EXPECT_EQ(a.monic.degree(), 2);
    // c is rounded into each coefficient and A_n⁻¹ is not exact: equal to rounding.
    EXPECT_LT(factorDifference(expected, factorizeAll(a)), 1e-14) << c;
    EXPECT_LT(a.monic.maxCoefficientDifference(reference.monic), 1e-14) << c;
  }
  // Powers of two are exact: the same digits.
  for (int k : {-1070, -1000, -3, 5, 1000}) {
    const auto a = analyzeMotionPolynomial(test::example624() * std::ldexp(1.0, k));
    ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable) << k;
    EXPECT_EQ(factorDifference(expected, factorizeAll(a)), 0.0) << k;
    EXPECT_EQ(a.normalized_norm.relativeResidual(), reference.normalized_norm.relativeResidual());
  }
}

// Was: the scene path aborted in MotionPolynomialMotion on a zero leading coefficient (the analysis
// dropped it, the motion did not). Now one function drops it for both.
TEST(Normalization, RegressionZeroLeadingCoefficientsAreDropped) {
  std::vector<DualQuaterniond> c = test::example624().coefficients();
  c.push_back(DualQuaterniond::zero());
  c.push_back(DualQuaterniond::zero());
  const NormalizedMotionPolynomial<double> n =
      normalizeMotionPolynomial(DualQuaternionPolynomiald(c)).value();
  EXPECT_EQ(n.dropped_leading, 2);
  EXPECT_EQ(n.polynomial.degree(), 2);
  EXPECT_TRUE(n.polynomial.hasInvertibleLeading());
  const auto a = analyzeMotionPolynomial(DualQuaternionPolynomiald(c));
  ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable) << a.reason;
  EXPECT_EQ(
      factorDifference(factorizeAll(analyzeMotionPolynomial(test::example624())), factorizeAll(a)),
      0.0);
}

TEST(Normalization, HighDegreeRootsFarFromOneAreAnalysedInABalancedParameter) {
  // 24 factors of size 2^±40: the norm polynomial's constant coefficient is about 2^±1920, beyond
  // double. Exactly scaled inputs (powers of two) give exactly scaled factors.
  test::SeededRandom random(20261217);
  const std::vector<DualQuaterniond> unit = test::randomRotationQuaternions(random, 24);
  const auto reference =
      analyzeMotionPolynomial(DualQuaternionPolynomiald::fromLinearFactors(unit));
  ASSERT_EQ(reference.status, MotionPolynomialStatus::kFactorizable);
  const Factorization<double> expected = factorizeAll(reference, 1).at(0);
  for (int k : {-40, 40}) {
    std::vector<DualQuaterniond> h;
    for (const DualQuaterniond& x : unit) h.push_back(scaledByPowerOfTwo(x, k));
    const auto a = analyzeMotionPolynomial(DualQuaternionPolynomiald::fromLinearFactors(h));
    ASSERT_EQ(a.status, MotionPolynomialStatus::kFactorizable) << k << ": " << a.reason;
    EXPECT_EQ(a.parameterExponent(), reference.parameterExponent() + k);
    const Factorization<double> f = factorizeAll(a, 1).at(0);
    EXPECT_EQ(f.backward_error, expected.backward_error) << k;
    for (std::size_t i = 0; i < f.factors.size(); ++i) {
      EXPECT_EQ(f.factors[i].coefficients(),
                scaledByPowerOfTwo(expected.factors[i], k).coefficients())
          << k << ", factor " << i;
    }
  }
}

}  // namespace
}  // namespace dqanim
