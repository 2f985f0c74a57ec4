#pragma once
/// \file
/// Factorization of motion polynomials into linear rotation factors (thesis §6.2: Lemma 6.18,
/// Theorem 6.15, the Algorithm with Opomba 6.22, Theorem 6.23).
///
/// A monic motion polynomial P of degree n whose norm polynomial PP* = M_1⋯M_n has n monic
/// irreducible quadratic factors none of which divides Primar(P) factors as
///   P = (t − H_1)(t − H_2)⋯(t − H_n),   H_i rotation quaternions, M_{σ(i)} = (t − H_i)(t − H_i*),
/// one factorization for each ordering of the M's (Theorem 6.23). One step (Lemma 6.18): the
/// remainder R_1 t + R_0 of P right-divided by M, H = −R_1⁻¹ R_0 (then M(H) = P(H) = 0), and
/// P ← P / (t − H) on the right (Lemma 6.17). The first step yields the rightmost factor H_n.
///
/// Vocabulary of this file:
/// - an *order* is the algorithm's sequence of quadratic-factor indices: order[0] is divided off
///   first and gives H_n, order[k] gives H_{n−k}; `quadratic_of_factor[i]` is the same information
///   per factor (the index of M with M = (t − H_{i+1})(t − H_{i+1}*)).
/// - the *conditioning* of a step is |Primar(R_1)| / |R_1| (8-vector norms): 1 is ideal, 0 means
///   M divides Primar(P) (R_1 is not invertible; Lemma 6.18 fails), small values lose that many
///   digits in H.
/// - the *backward error* of a factorization is max_k ‖(expanded product)_k − P_k‖∞ / max_k ‖P_k‖∞
///   over the coefficients of the monic P.
/// Repeated quadratic factors (PP* = M² ⋯, P not generic in the sense of Def. 6.10) still factor
/// as long as no M divides Primar(P); each distinct ordering of the multiset is produced once.
///
/// The result types are templates over the scalar; the algorithm (analyzeMotionPolynomial(),
/// factorizeAll(), factorizeInOrder()) is for double and compiled once, in
/// kinematics/src/factorization.cpp, with the root finders of real_polynomial.hpp and the 4×4 LU of
/// its Newton refinement.
///
/// Example:
///
///     const MotionPolynomialAnalysis<double> analysis = analyzeMotionPolynomial(c);
///     if (analysis.status != MotionPolynomialStatus::kFactorizable) return analysis.reason;
///     for (const Factorization<double>& f : factorizeAll(analysis)) use(f.factors);

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/polynomial/dual_quaternion_polynomial.hpp"
#include "dqanim/kinematics/polynomial/line.hpp"
#include "dqanim/kinematics/polynomial/normalization.hpp"
#include "dqanim/kinematics/polynomial/real_polynomial.hpp"

namespace dqanim {

/// Every threshold of the analysis, in one place, each with its reason.
template <class T>
struct FactorizationTolerances {
  /// Root clustering and real-root detection; see RootTolerances.
  RootTolerances<T> roots;
  /// Largest Study residual max|D_i| / max|N_i| of PP* = N + εD accepted as a motion polynomial.
  /// Coefficients given to 16 digits leave residuals near 1e-15; 1e-9 accepts data rounded to
  /// about 10 digits and refuses anything visibly off the Study quadric.
  T study = T(1e-9);
  /// Primar(P) has a real factor when primal_factor_measure is below this. A common root of the
  /// components is a simple root of their combination g (accurate to O(ε), measure O(ε)), or a
  /// double one (accurate to O(√ε), but then every component vanishes to second order: O(ε)
  /// again); 1e-9 leaves six digits of margin and accepts inputs rounded to about 10 digits.
  T primal_factor = T(1e-9);
  /// Below these a warning is issued (the result is still returned): conditioning of a step,
  /// separation of the quadratic factors, distance of a root from the real axis, primal-factor
  /// measure. 1e-4 means at most about 4 of 16 digits are lost.
  T warn_conditioning = T(1e-4);
  T warn_separation = T(1e-4);
  /// A step refines its H by Newton's method on P(H) = 0 when the dropped division remainder
  /// exceeds this, relative to max‖P_i‖∞ (see factorStep() in src/factorization.cpp). Well-conditioned steps drop
  /// a few ulps (≈ 1e-15) and skip the solve. Measured trade-off on random inputs: 1e-13 is 15%
  /// faster for all 720 orders at n = 6 but lets backward errors reach 4e-13 at n ≤ 8; 3e-14
  /// keeps them near 1e-13; without refinement degree 16 reaches 1e-10.
  T refine = T(3e-14);
  /// Above this backward error a factorization carries a warning (well-conditioned inputs of
  /// degree ≤ 16 stay below 1e-11).
  T warn_backward_error = T(1e-10);
};

/// Why a polynomial cannot be factored.
enum class MotionPolynomialStatus {
  kFactorizable,         ///< generic, or repeated factors without a real factor of the primal part
  kNotMotionPolynomial,  ///< zero, non-invertible leading coefficient, or off the Study quadric
  kNotGeneric,           ///< a real root / real factor of the primal part: no or ∞ factorizations
  /// Beyond floating point: a coefficient is not finite, the monic polynomial or its norm
  /// polynomial is not representable, or the roots cannot be computed (their sizes differ too
  /// much, or the eigenvalue iteration does not converge).
  kOutOfRange,
};

/// Everything known about a motion polynomial before factoring it.
template <class T>
struct MotionPolynomialAnalysis {
  MotionPolynomialStatus status = MotionPolynomialStatus::kFactorizable;
  /// A sentence when status ≠ kFactorizable (names the real factor, the residual, …).
  std::string reason;
  /// The input after normalizeMotionPolynomial(): R(u) = 2^{−E−nσ} P(2^σ u), zero leading
  /// coefficients dropped. The same motion as P with the parameter u = t / 2^σ.
  NormalizedMotionPolynomial<T> normalized;
  /// A_n⁻¹ P in the input's parameter t (valid when the leading coefficient is invertible).
  DualQuaternionPolynomial<T> monic;
  /// The monic polynomial the roots and factors are computed from, in u = t / 2^σ:
  /// Q(u) = 2^{−nσ} monic(2^σ u) = R_n⁻¹ R(u). Equal to monic when σ = parameterExponent() = 0.
  DualQuaternionPolynomial<T> scaled;
  /// The norm polynomial of the input P (zero leading coefficients dropped), in t. Computed from
  /// normalized_norm by exact powers of two, so it has the digits of P's own norm polynomial and
  /// entries beyond the range of T are ±∞ rather than NaN.
  NormPolynomial<T> input_norm;
  /// The norm polynomial of the normalized input R (in u, coefficients times 2^{−2E}): its
  /// relative Study residual decided kNotMotionPolynomial (for σ = 0 it is input_norm's, exactly).
  NormPolynomial<T> normalized_norm;
  /// The norm polynomial of `scaled` (real part N; dual part the residual left), in u.
  NormPolynomial<T> norm;
  /// Quadratic factors of norm.real (in u), real roots, separation measures.
  NormPolynomialFactors<T> factors;
  /// How close Primar(P) is to having a real factor: the smallest, over the roots w of a fixed
  /// real combination g of its four component polynomials, of max_c |P1_c(w)| / max_c Σ_k
  /// |P1_c,k| |w|^k. Zero iff the components share a root (a real factor); +∞ for degree 0.
  T primal_factor_measure = std::numeric_limits<T>::infinity();
  /// Def. 6.10: n distinct quadratic factors (false with repeated ones, which still factor).
  bool generic = false;
  /// Reduced-accuracy notes (nearly equal factors, nearly real roots, nearly a primal factor).
  std::vector<std::string> warnings;

  int degree() const { return monic.degree(); }
  /// σ: norm and factors are in the parameter u = t / 2^σ (0 for all but extreme inputs).
  int parameterExponent() const { return normalized.parameter_exponent; }
  /// How many distinct orderings exist: n! / Π multiplicity!, saturated at SIZE_MAX.
  std::size_t orderingCount() const {
    long double count = 1;
    int k = 0;
    for (const auto& q : factors.quadratics) {
      for (int j = 1; j <= q.multiplicity; ++j) {
        ++k;
        count = count * k / j;
      }
    }
    if (count >= static_cast<long double>(std::numeric_limits<std::size_t>::max())) {
      return std::numeric_limits<std::size_t>::max();
    }
    return static_cast<std::size_t>(count + 0.5L);
  }
};

/// One factorization P = (t − H_1)⋯(t − H_n) with its accuracy measures.
template <class T>
struct Factorization {
  /// The algorithm's order of quadratic-factor indices (order[0] is used first and gives H_n).
  std::vector<int> order;
  /// H_1, …, H_n, left to right.
  std::vector<DualQuaternion<T>> factors;
  /// For H_i (0-based i): the index of its quadratic factor, i.e. order[n − 1 − i].
  std::vector<int> quadratic_of_factor;
  /// For H_i: the conditioning |Primar(R_1)| / |R_1| of the step that produced it.
  std::vector<T> conditioning;
  /// max_k ‖(Π(u − K_i))_k − Q_k‖∞ / max_k ‖Q_k‖∞ for the monic polynomial Q the analysis works
  /// on (the monic P itself when its parameter exponent σ is 0) and K_i = H_i / 2^σ. +∞ when a
  /// factor is not finite.
  T backward_error = T(0);
  /// max over i of rotationQuaternionResidual(H_i).
  T rotation_residual = T(0);

  T worstConditioning() const {
    T c(1);
    for (T x : conditioning) c = std::min(c, x);
    return c;
  }
};

/// How far H = h0 + h + ε(d0 + d) is from a rotation quaternion (H + H* and HH* real, h ≠ 0):
/// max(|d0|, |h0 d0 + h·d| / |H_1|) / ‖H‖, ‖H‖ the 8-vector norm. Zero for an exact rotation
/// quaternion; +∞ when h = 0 (a translation or a real number is no rotation).
template <class T>
T rotationQuaternionResidual(const DualQuaternion<T>& h) {
  using std::abs;
  using std::max;
  const T hv = h.primal().vec().norm();
  if (hv == T(0)) return std::numeric_limits<T>::infinity();
  const T n1 = h.primal().norm();
  const T n = h.coefficients().norm();
  return max(abs(h.dual().w()), abs(h.primal().dot(h.dual())) / n1) / n;
}

/// The axis of the rotation quaternion H = h0 + h + ε d as a line: the joint axis of (t − H).
///
/// (t − H)/|t − H_1| = cos(φ/2) + u sin(φ/2) + ε m sin(φ/2) with u = −h/|h| and m = −d/|h|, so the
/// line has direction −h/|h|, moment −d/|h| and nearest point (h × d)/|h|² (compare
/// fromScrew() with zero slide). The moment's component along u (non-zero only off the rotation
/// quaternions) is dropped. Precondition: h ≠ 0.
template <class T>
Line<T> rotationAxis(const DualQuaternion<T>& h) {
  using Vector3 = typename Line<T>::Vector3;
  const Vector3& v = h.primal().vec();
  const T n = v.norm();
  DQANIM_ASSERT(n > T(0), "dqanim::rotationAxis(): the primal vector part is zero");
  Line<T> l;
  l.direction = -v / n;
  const Vector3 m = -h.dual().vec() / n;
  l.moment = m - l.direction * l.direction.dot(m);
  return l;
}

/// The rotation angle of (t − H) about rotationAxis(H) at parameter t: φ(t) = 2 atan2(|h|, t − h0),
/// in (0, 2π). It falls from 2π (t → −∞) through π (t = h0) to 0 (t → +∞): one full turn over
/// ℝ ∪ {∞}. Precondition: h ≠ 0.
template <class T>
T rotationAngle(const DualQuaternion<T>& h, T t) {
  using std::atan2;
  return T(2) * atan2(h.primal().vec().norm(), t - h.primal().w());
}

namespace detail {

/// The 8×8 matrices of x ↦ a x and x ↦ x a on [w, x, y, z, dw, dx, dy, dz] (columns: images of
/// the basis elements).
template <class T>
Eigen::Matrix<T, 4, 4> quaternionLeftMatrix(const Quaternion<T>& a) {
  // a q = (a0 q0 − a·q, a0 q + q0 a + a × q).
  Eigen::Matrix<T, 4, 4> m;
  m << a.w(), -a.x(), -a.y(), -a.z(),  //
      a.x(), a.w(), -a.z(), a.y(),     //
      a.y(), a.z(), a.w(), -a.x(),     //
      a.z(), -a.y(), a.x(), a.w();
  return m;
}
template <class T>
Eigen::Matrix<T, 4, 4> quaternionRightMatrix(const Quaternion<T>& a) {
  // q a = (q0 a0 − q·a, q0 a + a0 q + q × a).
  Eigen::Matrix<T, 4, 4> m;
  m << a.w(), -a.x(), -a.y(), -a.z(),  //
      a.x(), a.w(), a.z(), -a.y(),     //
      a.y(), -a.z(), a.w(), a.x(),     //
      a.z(), a.y(), -a.x(), a.w();
  return m;
}
/// The 8×8 matrices of x ↦ a x and x ↦ x a on [w, x, y, z, dw, dx, dy, dz]:
/// a x = (a1 x1, a1 x2 + a2 x1) gives [L(a1) 0; L(a2) L(a1)], and likewise on the right.
template <class T>
Eigen::Matrix<T, 8, 8> leftMultiplicationMatrix(const DualQuaternion<T>& a) {
  Eigen::Matrix<T, 8, 8> m;
  const Eigen::Matrix<T, 4, 4> l1 = quaternionLeftMatrix(a.primal());
  m << l1, Eigen::Matrix<T, 4, 4>::Zero(), quaternionLeftMatrix(a.dual()), l1;
  return m;
}
template <class T>
Eigen::Matrix<T, 8, 8> rightMultiplicationMatrix(const DualQuaternion<T>& a) {
  Eigen::Matrix<T, 8, 8> m;
  const Eigen::Matrix<T, 4, 4> r1 = quaternionRightMatrix(a.primal());
  m << r1, Eigen::Matrix<T, 4, 4>::Zero(), quaternionRightMatrix(a.dual()), r1;
  return m;
}

}  // namespace detail

/// Analyses P: Study condition, monic form, quadratic factors of the norm polynomial, real roots,
/// real factors of the primal part, repeated factors, and warnings (thesis Def. 6.6, 6.10).
///
/// The input is first normalised (normalizeMotionPolynomial(): finite entries, zero leading
/// coefficients dropped, coefficients scaled by a power of two, the parameter too when the sizes
/// of the coefficients demand it), so any finite input is analysed without overflow or underflow
/// and c·P gives the results of P for every real c ≠ 0. The result's status says whether P can be
/// factored; `reason` is a complete sentence otherwise (its numbers are in the input's parameter
/// t). A polynomial of degree 0 is factorizable with the single empty factorization.
MotionPolynomialAnalysis<double> analyzeMotionPolynomial(
    const DualQuaternionPolynomiald& input, const FactorizationTolerances<double>& tol = {});

/// All factorizations (at most `limit`, lexicographic in the order) of a factorizable analysis.
///
/// Depth-first over the orderings in lexicographic order of `order`; the quotient after the
/// first k steps and the expanded product of the k factors found so far ((t − H_{n−k+1})⋯(t − H_n),
/// grown by one left multiplication per step) are computed once per prefix and shared by all
/// orderings that start with it: Σ_k n!/(n−k)! steps instead of n·n!. Buffers are allocated once.
/// Precondition: analysis.status == kFactorizable.
std::vector<Factorization<double>> factorizeAll(
    const MotionPolynomialAnalysis<double>& analysis,
    std::size_t limit = std::numeric_limits<std::size_t>::max(),
    const FactorizationTolerances<double>& tolerances = {});

/// The factorization for one order: a sequence of quadratic-factor indices in which factor i
/// appears exactly multiplicity(i) times; an Error names what is wrong with the order.
/// Precondition: analysis.status == kFactorizable.
Result<Factorization<double>> factorizeInOrder(
    const MotionPolynomialAnalysis<double>& analysis, const std::vector<int>& order,
    const FactorizationTolerances<double>& tolerances = {});

/// The order at position `index` of factorizeAll()'s enumeration (lexicographic over the distinct
/// orderings of the multiset of quadratic factors), found without enumerating the ones before it:
/// at each position the smallest factor j whose block of orderings (those continuing with j, a
/// multinomial count) contains the index. O(n² m) time for m distinct factors, O(n + m) memory,
/// for any index. Empty when index ≥ the number of orderings (analysis.orderingCount()).
std::optional<std::vector<int>> orderAtIndex(const MotionPolynomialAnalysis<double>& analysis,
                                             std::size_t index);

/// Warnings about one factorization's accuracy (empty when all measures are within tolerances).
std::vector<std::string> factorizationWarnings(const Factorization<double>& f,
                                               const FactorizationTolerances<double>& tol = {});

}  // namespace dqanim
