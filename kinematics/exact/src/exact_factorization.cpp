// Exact factorization of motion polynomials over ℚ (see exact_factorization.hpp).
#include "dqanim/kinematics/exact/exact_factorization.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace dqanim {
namespace {

using RDQ = RationalDualQuaternion;
using RPoly = RationalDualQuaternionPolynomial;

/// The nearest integer to q (halves rounded up): floor((2 num + den) / (2 den)).
mpz_class nearestInteger(const mpq_class& q) {
  mpz_class result;
  const mpz_class twice_den = 2 * q.get_den();
  const mpz_class shifted = 2 * q.get_num() + q.get_den();
  mpz_fdiv_q(result.get_mpz_t(), shifted.get_mpz_t(), twice_den.get_mpz_t());
  return result;
}

/// The rational nearest to x among the multiples of 1/d.
mpq_class nearestWithDenominator(const mpq_class& x, const mpz_class& d) {
  mpq_class r(nearestInteger(x * mpq_class(d)), d);
  r.canonicalize();
  return r;
}

/// x · 2^k, exactly.
mpq_class timesPowerOfTwo(const mpq_class& x, int k) {
  mpq_class r;
  if (k >= 0) {
    mpq_mul_2exp(r.get_mpq_t(), x.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
  } else {
    mpq_div_2exp(r.get_mpq_t(), x.get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
  }
  return r;
}

/// The product of two real polynomials (ascending coefficients).
std::vector<mpq_class> multiply(const std::vector<mpq_class>& a, const std::vector<mpq_class>& b) {
  std::vector<mpq_class> c(a.size() + b.size() - 1, mpq_class(0));
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

/// The least common multiple of the denominators of c.
mpz_class denominatorLcm(const std::vector<mpq_class>& c) {
  mpz_class d = 1;
  for (const mpq_class& x : c) mpz_lcm(d.get_mpz_t(), d.get_mpz_t(), x.get_den().get_mpz_t());
  return d;
}

/// The floating quadratics rounded to their only possible rationals (see the file comment of the
/// header): c1 to a multiple of 1/D, c0 of 1/D², after undoing the parameter scale t = 2^σ u.
std::vector<RationalQuadraticFactor> roundedQuadratics(
    const std::vector<mpq_class>& norm, const MotionPolynomialAnalysis<double>& floating) {
  const mpz_class d = denominatorLcm(norm);
  const mpz_class d2 = d * d;
  const int sigma = floating.parameterExponent();
  std::vector<RationalQuadraticFactor> out;
  for (const auto& q : floating.factors.quadratics) {
    // M_t(t) = 2^{2σ} M_u(t / 2^σ): c1 scales by 2^σ, c0 by 2^{2σ}.
    RationalQuadraticFactor r;
    r.c1 = nearestWithDenominator(timesPowerOfTwo(mpq_class(q.c1), sigma), d);
    r.c0 = nearestWithDenominator(timesPowerOfTwo(mpq_class(q.c0), 2 * sigma), d2);
    r.multiplicity = q.multiplicity;
    out.push_back(std::move(r));
  }
  return out;
}

/// t² + c1 t + c0 as a dual quaternion polynomial (real coefficients, leading exactly 1).
RPoly quadraticPolynomial(const RationalQuadraticFactor& m) {
  return RPoly({RDQ(Quaternion<mpq_class>::real(m.c0), Quaternion<mpq_class>::zero()),
                RDQ(Quaternion<mpq_class>::real(m.c1), Quaternion<mpq_class>::zero()), RDQ()});
}

bool isZero(const RDQ& q) { return q == RDQ::zero(); }

/// Whether every index of `order` names a quadratic factor and appears multiplicity times.
bool isValidOrder(const ExactMotionPolynomialAnalysis& a, const std::vector<int>& order) {
  std::vector<int> count(a.quadratics.size(), 0);
  for (int j : order) {
    if (j < 0 || static_cast<std::size_t>(j) >= a.quadratics.size()) return false;
    ++count[static_cast<std::size_t>(j)];
  }
  for (std::size_t j = 0; j < count.size(); ++j) {
    if (count[j] != a.quadratics[j].multiplicity) return false;
  }
  return true;
}

}  // namespace

Result<RPoly> exactMonic(const RPoly& p) {
  std::vector<RDQ> c = p.coefficients();
  while (c.size() > 1 && isZero(c.back())) c.pop_back();
  if (c.back().primal() == Quaternion<mpq_class>::zero()) {
    return Error{"the leading coefficient A_" + std::to_string(c.size() - 1) +
                 " has a zero primal part, so it is not invertible"};
  }
  // A_n⁻¹ = A1⁻¹ (1 − ε A2 A1⁻¹) (Trditev 4.5), exact in ℚ.
  const RDQ inv = c.back().inverted();
  for (RDQ& a : c) a = inv * a;
  c.back() = RDQ();
  return RPoly(std::move(c));
}

std::vector<mpq_class> exactNormPolynomial(const RPoly& p, bool* residual_is_zero) {
  const NormPolynomial<mpq_class> n = p.normPolynomial();
  if (residual_is_zero != nullptr) {
    const auto& d = n.dual.coefficients();
    *residual_is_zero = std::all_of(d.begin(), d.end(), [](const mpq_class& x) { return x == 0; });
  }
  return n.real.coefficients();
}

ExactMotionPolynomialAnalysis analyzeExactly(const RPoly& p,
                                             const MotionPolynomialAnalysis<double>& floating) {
  ExactMotionPolynomialAnalysis a;
  Result<RPoly> monic = exactMonic(p);
  if (!monic) {
    a.reason = "the polynomial is not exactly a motion polynomial: " + monic.error().message;
    return a;
  }
  a.monic = std::move(monic).value();
  bool on_study_quadric = false;
  a.norm = exactNormPolynomial(a.monic, &on_study_quadric);
  if (!on_study_quadric) {
    a.reason =
        "the polynomial is not exactly on the Study quadric (the dual part of its norm "
        "polynomial is not exactly zero)";
    return a;
  }
  if (a.monic.degree() != floating.degree()) {
    a.reason = "the exact and the floating-point degree differ";
    return a;
  }
  std::vector<RationalQuadraticFactor> quadratics = roundedQuadratics(a.norm, floating);
  // N = Π M_j^{m_j}, compared exactly.
  std::vector<mpq_class> product{mpq_class(1)};
  for (const RationalQuadraticFactor& m : quadratics) {
    for (int k = 0; k < m.multiplicity; ++k) product = multiply(product, {m.c0, m.c1, 1});
  }
  if (product != a.norm) {
    a.reason = "the norm polynomial does not split into quadratics over ℚ";
    return a;
  }
  a.quadratics = std::move(quadratics);
  a.split = true;
  return a;
}

Result<ExactFactorization> factorizeExactlyInOrder(const ExactMotionPolynomialAnalysis& analysis,
                                                   const std::vector<int>& order) {
  DQANIM_ASSERT(analysis.split,
                "dqanim::factorizeExactlyInOrder(): the norm polynomial has not split over Q");
  if (!isValidOrder(analysis, order)) {
    return Error{
        "the order does not use each quadratic factor as often as it divides the norm "
        "polynomial"};
  }
  ExactFactorization f;
  f.order = order;
  RPoly p = analysis.monic;
  for (int j : order) {
    // Lemma 6.18: P = Q M + R_1 t + R_0, H = −R_1⁻¹ R_0, then M(H) = P(H) = 0.
    const RightDivision<mpq_class> by_m =
        p.rightDivide(quadraticPolynomial(analysis.quadratics[static_cast<std::size_t>(j)]));
    const RDQ r0 = by_m.remainder[0];
    const RDQ r1 = by_m.remainder.degree() >= 1 ? by_m.remainder[1] : RDQ::zero();
    if (r1.primal() == Quaternion<mpq_class>::zero()) {
      return Error{"the remainder's R_1 is not invertible: the quadratic factor " +
                   std::to_string(j) + " divides the primal part (Lemma 6.18)"};
    }
    const RDQ h = -(r1.inverted() * r0);
    // P ← P / (t − H) on the right; the remainder P(H) is exactly zero.
    const RightDivision<mpq_class> by_linear = p.rightDivide(RPoly({-h, RDQ()}));
    if (!isZero(by_linear.remainder[0])) {
      return Error{"P(H) is not zero for the factor of quadratic factor " + std::to_string(j)};
    }
    p = by_linear.quotient;
    f.factors.push_back(h);
  }
  std::reverse(f.factors.begin(), f.factors.end());
  return f;
}

DualQuaterniond toDouble(const RDQ& q) {
  Eigen::Matrix<double, 8, 1> c;
  const auto e = q.coefficients();
  for (int i = 0; i < 8; ++i) c[i] = e[i].get_d();
  return DualQuaterniond::fromCoefficients(c);
}

}  // namespace dqanim
