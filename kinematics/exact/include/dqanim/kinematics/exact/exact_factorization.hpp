#pragma once
/// \file
/// Factorization of motion polynomials in exact rational arithmetic (thesis §6.2, Lemma 6.18,
/// Theorem 6.15, over ℚ instead of ℝ).
///
/// The algorithm needs only field operations once the quadratic factors M_j of the norm
/// polynomial N = PP* are known: the remainder R_1 t + R_0 of P right-divided by M, H = −R_1⁻¹ R_0,
/// P ← P / (t − H). So when every M_j has rational coefficients, every H_i does too and the
/// factorization can be computed exactly. The M_j are found in three steps:
///  1. N is computed exactly from the rational P (its dual part, the Study residual, must be 0);
///  2. the floating-point analysis (analyzeMotionPolynomial()) gives each M_j to about 15 digits;
///  3. each coefficient is rounded to the only rationals it can be: with D the least common
///     multiple of the denominators of the monic N, D^{2n} N(s/D) is a monic integer polynomial,
///     so by Gauss's lemma its monic factors over ℚ have integer coefficients; a factor
///     s² + b_1 s + b_0 is M(t) = t² + (b_1/D) t + b_0/D². Hence c1 = round(c1·D)/D and
///     c0 = round(c0·D²)/D², and the product Π M_j^{m_j} is compared with N exactly.
/// If N does not split into quadratics over ℚ (the product differs), the exact analysis says so
/// and the caller falls back to floating point. Step 3 needs the floating coefficients accurate to
/// better than 1/(2D) and 1/(2D²); when they are not, the comparison fails and the polynomial is
/// (correctly, but conservatively) reported as not split.
///
/// Every H_i of an exact factorization satisfies (t − H_1)⋯(t − H_n) = A_n⁻¹ P exactly; the tests
/// multiply it out. Sibling: factorization.hpp (double precision, all the accuracy measures).

#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/exact/rational.hpp"
#include "dqanim/kinematics/polynomial/dual_quaternion_polynomial.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"

namespace dqanim {

using RationalDualQuaternion = DualQuaternion<mpq_class>;
using RationalDualQuaternionPolynomial = DualQuaternionPolynomial<mpq_class>;

/// One monic quadratic factor t² + c1 t + c0 of the exact norm polynomial.
struct RationalQuadraticFactor {
  mpq_class c0;
  mpq_class c1;
  int multiplicity = 1;
};

/// The exact counterpart of MotionPolynomialAnalysis (in the input's parameter t, never scaled).
struct ExactMotionPolynomialAnalysis {
  /// Whether N splits into the floating analysis's quadratic factors over ℚ, confirmed exactly.
  bool split = false;
  /// Why not, when !split: a sentence fragment such as "the norm polynomial does not split into
  /// quadratics over ℚ".
  std::string reason;
  /// A_n⁻¹ P, exactly (leading coefficient 1 + ε0).
  RationalDualQuaternionPolynomial monic;
  /// N = monic · monic*, ascending (2n + 1 rationals, leading 1).
  std::vector<mpq_class> norm;
  /// The M_j, indexed like the floating analysis's factors.quadratics (empty unless split).
  std::vector<RationalQuadraticFactor> quadratics;
};

/// One exact factorization A_n⁻¹ P = (t − H_1)⋯(t − H_n).
struct ExactFactorization {
  /// The algorithm's order of quadratic-factor indices (order[0] is divided off first, gives H_n).
  std::vector<int> order;
  /// H_1, …, H_n, left to right.
  std::vector<RationalDualQuaternion> factors;
};

/// A_n⁻¹ P in exact arithmetic, after dropping trailing zero coefficients. An Error when P is zero
/// or A_n has a zero primal part (not invertible, Trditev 4.5).
Result<RationalDualQuaternionPolynomial> exactMonic(const RationalDualQuaternionPolynomial& p);

/// The real part of the norm polynomial PP* (Def. 6.4), exactly; `residual_is_zero` is set to
/// whether its dual part (the Study residual, Def. 6.6) vanishes exactly.
std::vector<mpq_class> exactNormPolynomial(const RationalDualQuaternionPolynomial& p,
                                           bool* residual_is_zero = nullptr);

/// The exact analysis of the rational polynomial `p`, guided by `floating`, the floating-point
/// analysis of p rounded to double (see the file comment for the method). Precondition:
/// floating.status == kFactorizable. Never throws; `split` false with a reason otherwise:
/// "the polynomial is not exactly on the Study quadric …", "the norm polynomial does not split
/// into quadratics over ℚ".
ExactMotionPolynomialAnalysis analyzeExactly(const RationalDualQuaternionPolynomial& p,
                                             const MotionPolynomialAnalysis<double>& floating);

/// The exact factorization for one order (the same orders as factorizeInOrder(): each quadratic
/// factor index j appears multiplicity(j) times). Precondition: analysis.split. An Error when the
/// order is malformed or a step's R_1 is not invertible (M divides Primar(P), Lemma 6.18).
Result<ExactFactorization> factorizeExactlyInOrder(const ExactMotionPolynomialAnalysis& analysis,
                                                   const std::vector<int>& order);

/// The rational x/1 of a double, exactly (every finite double is a dyadic rational).
inline mpq_class exactRational(double x) { return mpq_class(x); }

/// The dual quaternion of doubles of its eight rational coefficients (each truncated toward zero
/// by mpq_get_d: within one ulp).
DualQuaterniond toDouble(const RationalDualQuaternion& q);

}  // namespace dqanim
