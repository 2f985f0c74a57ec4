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

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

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
  /// exceeds this, relative to max‖P_i‖∞ (see detail::factorStep()). Well-conditioned steps drop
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

/// x with `digits` significant digits; |x| < 1e-12 prints as 0 (rounding noise in messages).
template <class T>
std::string formatNumber(T x, int digits = 6) {
  using std::abs;
  std::ostringstream s;
  s.precision(digits);
  s << (abs(x) < T(1e-12) ? T(0) : x);
  return s.str();
}

/// c0 + c1 t + … written from the highest power, e.g. "t^2 - 2 t + 3" (zero terms dropped).
template <class T>
std::string formatPolynomial(const std::vector<T>& c) {
  using std::abs;
  std::string out;
  for (std::size_t i = c.size(); i-- > 0;) {
    const T x = abs(c[i]) < T(1e-12) ? T(0) : c[i];
    if (x == T(0) && !(i == 0 && out.empty())) continue;
    const bool one = abs(abs(x) - T(1)) < T(1e-12) && i > 0;
    std::string term = one ? "" : formatNumber(abs(x));
    if (i > 0) {
      // Appended piece by piece: `"^" + std::to_string(i)` trips a false -Wrestrict of GCC 12.
      if (!one) term += ' ';
      term += 't';
      if (i > 1) term.append("^").append(std::to_string(i));
    }
    if (out.empty()) {
      out = (x < T(0) ? "-" : "") + term;
    } else {
      out += (x < T(0) ? " - " : " + ") + term;
    }
  }
  return out;
}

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

/// One Newton step on the right zero H of p: solve J δ = −p(H), J the 8×8 derivative of the
/// right evaluation H ↦ Σ A_i H^i (carried through Horner's rule: r ← r H + A_i,
/// dr ← dr·H + r·dH), and return H + δ. The right zeros of a motion polynomial without real
/// factors are isolated, so J is invertible there; if the solve fails, H is returned unchanged.
///
/// Every map x ↦ Σ a x b on dual quaternions has the block form [X 0; Y X] on (primal, dual)
/// (left and right multiplications do, and the form is closed under sums and products:
/// [X 0; Y X][U 0; V U] = [XU 0; YU + XV XU]), so J is carried as the two 4×4 blocks (X, Y) and
/// solved as X δ1 = −r1, X δ2 = −r2 − Y δ1: three 4×4 products per Horner step, one 4×4 LU.
template <class T>
DualQuaternion<T> newtonRightZero(const std::vector<DualQuaternion<T>>& p,
                                  const DualQuaternion<T>& h) {
  using DQ = DualQuaternion<T>;
  using M4 = Eigen::Matrix<T, 4, 4>;
  const M4 r1 = quaternionRightMatrix(h.primal()), r2 = quaternionRightMatrix(h.dual());
  DQ r = p.back();
  M4 x = M4::Zero(), y = M4::Zero();
  for (std::size_t i = p.size() - 1; i-- > 0;) {
    // dr ← R(H) dr + L(r): [R1 0; R2 R1][X 0; Y X] + [L1 0; L2 L1].
    const M4 x_next = r1.lazyProduct(x) + quaternionLeftMatrix(r.primal());
    const M4 y_next = r2.lazyProduct(x) + r1.lazyProduct(y) + quaternionLeftMatrix(r.dual());
    x = x_next;
    y = y_next;
    r = r * h + p[i];
  }
  const Eigen::PartialPivLU<M4> lu(x);
  const Eigen::Matrix<T, 4, 1> d1 = lu.solve(-r.primal().coefficients());
  const Eigen::Matrix<T, 4, 1> d2 = lu.solve(-r.dual().coefficients() - y * d1);
  if (!d1.allFinite() || !d2.allFinite()) return h;
  return DQ(h.primal() + Quaternion<T>::fromCoefficients(d1),
            h.dual() + Quaternion<T>::fromCoefficients(d2));
}

/// One step of the algorithm on the monic polynomial p (degree m ≥ 1, ascending, p[m] = 1):
/// the remainder R_1 t + R_0 of p mod t² + c1 t + c0 (synthetic division with real multipliers),
/// H = −R_1⁻¹ R_0 (Opomba 6.22), the quotient q with p = q (t − H) (q[k−1] = p[k] + q[k] H from
/// the top, Lemma 6.17), and the conditioning |Primar(R_1)| / |R_1|. `work` is scratch space.
///
/// The division's remainder p(H) = A_0 + B_0 H, which the quotient drops, is zero in exact
/// arithmetic. When it exceeds `refine_threshold` (relative to max‖A_i‖∞), rounding in M or in p
/// (which after earlier steps is only nearly on the Study quadric) has made H inexact, and up to
/// two Newton steps on p(H) = 0 (newtonRightZero()) restore it before dividing again: this keeps
/// the backward error at rounding level for high degrees at the cost of an 8×8 solve, which
/// well-conditioned steps never pay. Returns the relative remainder finally dropped.
template <class T>
T factorStep(const std::vector<DualQuaternion<T>>& p, T c0, T c1,
             std::vector<DualQuaternion<T>>& work, std::vector<DualQuaternion<T>>& q,
             DualQuaternion<T>& h, T& conditioning, T refine_threshold) {
  using DQ = DualQuaternion<T>;
  const std::size_t m = p.size() - 1;
  DQ r1, r0;
  if (m == 1) {
    r1 = p[1];
    r0 = p[0];
  } else {
    work.assign(p.begin(), p.end());
    for (std::size_t k = m; k >= 2; --k) {
      const DQ a = work[k];
      work[k - 1] -= a * c1;
      work[k - 2] -= a * c0;
    }
    r1 = work[1];
    r0 = work[0];
  }
  {
    // |Primar(R_1)| / |R_1| is scale-free: computed on 2^{−e} R_1 so that neither norm overflows.
    const DQ r1_scaled = scaledByPowerOfTwo(r1, -largestExponent(r1));
    const T r1_norm = r1_scaled.coefficients().norm();
    conditioning = r1_norm > T(0) ? r1_scaled.primal().norm() / r1_norm : T(0);
  }
  const bool finite = r1.coefficients().allFinite() && r0.coefficients().allFinite();
  if (finite && r1.primal().coefficients().cwiseAbs().maxCoeff() > T(0)) {
    // invertedScaled(): the same digits as inverted(), without underflow of |Primar(R_1)|².
    h = -(invertedScaled(r1) * r0);
  } else if (!finite) {
    // An earlier step of a badly conditioned polynomial overflowed: no H can be computed. H = 0
    // with conditioning 0; the backward error, computed from the factors themselves, says how bad
    // the factorization is (+∞ when their product overflows).
    conditioning = T(0);
    h = DQ::zero();
  } else {
    // Primar(R_1) = 0: M divides Primar(p), Lemma 6.18 does not apply. The analysis refuses such
    // polynomials, but a root cluster it could not resolve (e.g. a 52-fold factor, split by
    // rounding into 52 apparently distinct ones) gets here: H = 0 with conditioning 0, so the
    // factorization carries the ill-conditioning warning and its true backward error.
    conditioning = T(0);
    h = DQ::zero();
  }
  q.resize(m);
  T scale(0);
  for (const DQ& a : p) scale = std::max(scale, a.coefficients().cwiseAbs().maxCoeff());
  T dropped(0);
  for (int attempt = 0;; ++attempt) {
    q[m - 1] = p[m];
    for (std::size_t k = m - 1; k >= 1; --k) q[k - 1] = p[k] + q[k] * h;
    dropped = (p[0] + q[0] * h).coefficients().cwiseAbs().maxCoeff() / scale;
    if (m == 1 || dropped <= refine_threshold || attempt == 2) break;
    h = newtonRightZero(p, h);
  }
  return dropped;
}

/// Sets the refusal `status` and `reason` of `a`; returns false, so a step can end with
/// `return refuse(…)`.
template <class T>
bool refuse(MotionPolynomialAnalysis<T>& a, MotionPolynomialStatus status, std::string reason) {
  a.status = status;
  a.reason = std::move(reason);
  return false;
}

/// The norm polynomial of the input P from that of its normalisation R(u) = 2^{−E−nσ} P(2^σ u):
/// N_P(t) = 2^{2E+2nσ} N_R(t / 2^σ), so coefficient k is 2^{2E+σ(2n−k)} times R's (exact; ±∞
/// where it leaves the range).
template <class T>
NormPolynomial<T> inputNorm(const NormalizedMotionPolynomial<T>& normalized,
                            const NormPolynomial<T>& r_norm) {
  const int two_n = 2 * normalized.polynomial.degree();
  const auto back = [&](const RealPolynomial<T>& r) {
    std::vector<T> c = r.coefficients();
    for (std::size_t k = 0; k < c.size(); ++k) {
      c[k] = std::ldexp(c[k], 2 * normalized.coefficient_exponent +
                                  normalized.parameter_exponent * (two_n - static_cast<int>(k)));
    }
    return RealPolynomial<T>(std::move(c));
  };
  return {back(r_norm.real), back(r_norm.dual)};
}

/// The first steps of analyzeMotionPolynomial(): normalisation, the zero polynomial, the
/// leading coefficient, the Study condition (judged on the balanced R), the monic polynomial in u
/// (`scaled`) and in t (`monic`) and the norm polynomial of `scaled`. False when P is refused.
template <class T>
bool analyzeMonicForm(const DualQuaternionPolynomial<T>& input,
                      const FactorizationTolerances<T>& tol, MotionPolynomialAnalysis<T>& a) {
  using Status = MotionPolynomialStatus;
  Result<NormalizedMotionPolynomial<T>> normalized = normalizeMotionPolynomial(input);
  if (!normalized) return refuse(a, Status::kOutOfRange, normalized.error().message);
  a.normalized = std::move(normalized).value();
  const DualQuaternionPolynomial<T>& p = a.normalized.polynomial;
  const int sigma = a.parameterExponent();
  a.normalized_norm = p.normPolynomial();
  a.input_norm = inputNorm(a.normalized, a.normalized_norm);
  if (p.maxAbsCoefficient() == T(0)) {
    return refuse(a, Status::kNotMotionPolynomial, "the polynomial is zero");
  }
  Result<DualQuaternionPolynomial<T>> monic = p.monic();
  if (!monic) return refuse(a, Status::kNotMotionPolynomial, monic.error().message);
  const T residual = a.normalized_norm.relativeResidual();
  if (!(residual <= tol.study)) {
    std::ostringstream s;
    s.precision(3);
    s << "the dual part of the norm polynomial is not zero (";
    if (sigma != 0) {
      s << "in the parameter u = t / 2^" << sigma << ", which balances the coefficients, its ";
    }
    s << "largest coefficient " << (sigma != 0 ? "is " : "") << residual << " relative to "
      << (sigma != 0 ? "the" : "its") << " real part, more than " << tol.study
      << "), so the polynomial does not lie on the Study quadric";
    return refuse(a, Status::kNotMotionPolynomial, s.str());
  }
  a.scaled = std::move(monic).value();
  const int n = a.scaled.degree();
  const std::string monic_name = "the monic polynomial A_" + std::to_string(n) + "⁻¹ P";
  if (!a.scaled.allFinite()) {
    return refuse(a, Status::kOutOfRange,
                  monic_name +
                      " is beyond the range of floating point: the primal part of the leading "
                      "coefficient is too small against its dual part");
  }
  // The monic polynomial in t: B_i = 2^{σ(n−i)} Q_i.
  std::vector<DualQuaternion<T>> b = a.scaled.coefficients();
  for (int i = 0; i <= n; ++i) {
    b[static_cast<std::size_t>(i)] =
        scaledByPowerOfTwo(b[static_cast<std::size_t>(i)], sigma * (n - i));
  }
  a.monic = DualQuaternionPolynomial<T>(std::move(b));
  if (!a.monic.allFinite()) {
    return refuse(a, Status::kOutOfRange,
                  "the coefficients of " + monic_name +
                      " exceed the range of floating point (its roots have moduli near 2^" +
                      std::to_string(sigma) + " and its degree is " + std::to_string(n) + ")");
  }
  a.norm = a.scaled.normPolynomial();
  const std::vector<T>& norm = a.norm.real.coefficients();
  if (!std::all_of(norm.begin(), norm.end(), [](const T& x) { return std::isfinite(x); })) {
    // One change of parameter balances roots of one size; these differ by hundreds of orders of
    // magnitude, and the squares of the large ones overflow.
    return refuse(a, Status::kOutOfRange,
                  "the norm polynomial of the monic polynomial exceeds the range of floating "
                  "point: the sizes of its roots (of its factors) differ too much to be balanced "
                  "by one scale of t");
  }
  return true;
}

/// Real factors of the primal part (Def. 6.10, Lemma 6.18's hypothesis): common roots of its four
/// real component polynomials are roots of the combination g = Σ r_c P1_c (fixed weights r; g is
/// monic of degree n because P is). Each root w of g is tested on all four components; sets
/// primal_factor_measure, refuses a real factor (named in the input's parameter t = 2^σ u) and
/// warns about a near one. False when P is refused.
template <class T>
bool analyzePrimalFactors(const FactorizationTolerances<T>& tol, MotionPolynomialAnalysis<T>& a) {
  static constexpr double kWeights[4] = {1.0, 0.5377, -0.3431, 0.8719};
  const int n = a.scaled.degree();
  std::vector<std::vector<T>> comp(4, std::vector<T>(static_cast<std::size_t>(n) + 1));
  std::vector<T> g(static_cast<std::size_t>(n) + 1, T(0));
  for (std::size_t k = 0; k <= static_cast<std::size_t>(n); ++k) {
    const auto c = a.scaled[k].primal().coefficients();
    for (int j = 0; j < 4; ++j) {
      comp[static_cast<std::size_t>(j)][k] = c[j];
      g[k] += T(kWeights[j]) * c[j];
    }
  }
  Result<std::vector<std::complex<T>>> g_roots = polynomialRoots(RealPolynomial<T>(g));
  if (!g_roots) {
    return refuse(a, MotionPolynomialStatus::kOutOfRange,
                  "the roots of the primal part could not be computed: " + g_roots.error().message);
  }
  for (const std::complex<T>& w : *g_roots) {
    T value(0), size(0);
    for (const std::vector<T>& cj : comp) {
      std::complex<T> v(0);
      T sz(0), power(1);
      for (std::size_t k = cj.size(); k-- > 0;) v = v * w + cj[k];
      for (T x : cj) {
        sz += std::abs(x) * power;
        power *= std::abs(w);
      }
      value = std::max(value, std::abs(v));
      size = std::max(size, sz);
    }
    const T measure = value / size;
    if (!(measure < a.primal_factor_measure)) continue;
    a.primal_factor_measure = measure;
    if (measure > tol.primal_factor) continue;
    const bool real = std::abs(w.imag()) <= tol.roots.real * std::max(T(1), std::abs(w));
    const int sigma = a.parameterExponent();
    const std::complex<T> wt(std::ldexp(w.real(), sigma), std::ldexp(w.imag(), sigma));
    const std::string factor =
        real ? formatPolynomial(std::vector<T>{-wt.real(), T(1)})
             : formatPolynomial(std::vector<T>{std::norm(wt), T(-2) * wt.real(), T(1)});
    refuse(a, MotionPolynomialStatus::kNotGeneric,
           "the primal part has the real factor " + factor +
               " (all four of its components vanish at " +
               (real ? formatNumber(wt.real())
                     : formatNumber(wt.real()) + " ± " + formatNumber(std::abs(wt.imag())) + "i") +
               "), so there are no or infinitely many factorizations into rotations");
  }
  if (a.status != MotionPolynomialStatus::kFactorizable) return false;
  if (a.primal_factor_measure <= tol.warn_conditioning) {
    a.warnings.push_back("the primal part nearly has a real factor (measure " +
                         formatNumber(a.primal_factor_measure, 3) +
                         "): the polynomial is nearly not generic and its factors lose accuracy");
  }
  return true;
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
template <class T>
MotionPolynomialAnalysis<T> analyzeMotionPolynomial(const DualQuaternionPolynomial<T>& input,
                                                    const FactorizationTolerances<T>& tol = {}) {
  MotionPolynomialAnalysis<T> a;
  if (!detail::analyzeMonicForm(input, tol, a)) return a;
  if (a.scaled.degree() == 0) {
    a.generic = true;
    return a;
  }
  Result<NormPolynomialFactors<T>> factors = normPolynomialQuadraticFactors(a.norm.real, tol.roots);
  if (!factors) {
    detail::refuse(
        a, MotionPolynomialStatus::kOutOfRange,
        "the roots of the norm polynomial could not be computed: " + factors.error().message);
    return a;
  }
  a.factors = std::move(factors).value();
  if (!detail::analyzePrimalFactors(tol, a)) return a;
  if (!a.factors.real_roots.empty()) {
    const T r = std::ldexp(a.factors.real_roots.front(), a.parameterExponent());  // in t
    detail::refuse(a, MotionPolynomialStatus::kNotGeneric,
                   "the norm polynomial has the real root " + detail::formatNumber(r) +
                       ", so the primal part has the real factor " +
                       detail::formatPolynomial(std::vector<T>{-r, T(1)}) +
                       " (no factorization into rotations exists, or infinitely many)");
    return a;
  }
  a.generic = !a.factors.has_repeated;
  if (a.factors.has_repeated) {
    a.warnings.push_back(
        "the norm polynomial has a repeated quadratic factor (not generic, Def. 6.10); each "
        "distinct ordering is factored once, with reduced accuracy");
  }
  if (a.factors.separation < tol.warn_separation) {
    std::ostringstream w;
    w.precision(3);
    w << "two quadratic factors are nearly equal (separation " << a.factors.separation
      << "): the factorizations lose accuracy";
    a.warnings.push_back(w.str());
  }
  if (a.factors.distance_to_real_axis < tol.warn_separation) {
    std::ostringstream w;
    w.precision(3);
    w << "a root of the norm polynomial is nearly real (distance "
      << a.factors.distance_to_real_axis
      << "): a factor is nearly a translation and loses accuracy";
    a.warnings.push_back(w.str());
  }
  return a;
}

/// Enumerates factorizations of an analysed, factorizable polynomial, sharing prefixes.
///
/// Depth-first over the orderings in lexicographic order of `order`; the quotient after the
/// first k steps and the expanded product of the k factors found so far ((t − H_{n−k+1})⋯(t − H_n),
/// grown by one left multiplication per step) are computed once per prefix and shared by all
/// orderings that start with it: Σ_k n!/(n−k)! steps instead of n·n!. Buffers are allocated once.
template <class T>
class Factorizer {
 public:
  using DQ = DualQuaternion<T>;

  /// Precondition: analysis.status == kFactorizable.
  explicit Factorizer(const MotionPolynomialAnalysis<T>& analysis,
                      const FactorizationTolerances<T>& tolerances = {})
      : a_(analysis), refine_threshold_(tolerances.refine) {
    DQANIM_ASSERT(analysis.status == MotionPolynomialStatus::kFactorizable,
                  "dqanim::Factorizer::Factorizer(): the polynomial is not factorizable");
    n_ = static_cast<std::size_t>(analysis.degree());
    sigma_ = analysis.parameterExponent();
    scale_ = analysis.scaled.maxAbsCoefficient();
    quotients_.resize(n_ + 1);
    products_.resize(n_ + 1);
    // The steps work on Q(u) (the monic polynomial in u = t / 2^σ); leaf() scales the factors.
    quotients_[0] = analysis.scaled.coefficients();
    products_[0] = {DQ()};
    factors_.resize(n_);
    conditioning_.resize(n_);
    order_.resize(n_);
    for (const auto& q : analysis.factors.quadratics) counts_.push_back(q.multiplicity);
  }

  /// The first `limit` factorizations in lexicographic order of their orders. Memory grows with
  /// the number computed (about 100 n bytes each); callers bound `limit` (n! grows fast).
  std::vector<Factorization<T>> all(std::size_t limit = std::numeric_limits<std::size_t>::max()) {
    out_.clear();
    limit_ = limit;
    if (limit_ > 0) {
      if (n_ == 0) {
        out_.push_back({});
      } else {
        // Reserved up to a modest count only: a large limit must not allocate before computing.
        out_.reserve(std::min({limit_, a_.orderingCount(), std::size_t{5040}}));
        descend(0);
      }
    }
    return std::move(out_);
  }

  /// The factorization for one order (a sequence of quadratic-factor indices in which factor i
  /// appears exactly multiplicity(i) times); an Error names what is wrong with the order.
  Result<Factorization<T>> inOrder(const std::vector<int>& order) {
    std::vector<int> seen(counts_.size(), 0);
    if (order.size() != n_) {
      return Error{"the order has " + std::to_string(order.size()) +
                   " entries but the polynomial has " + std::to_string(n_) +
                   " quadratic factors (with multiplicity)"};
    }
    for (int i : order) {
      if (i < 0 || static_cast<std::size_t>(i) >= counts_.size()) {
        return Error{"the order names quadratic factor " + std::to_string(i) + " but there are " +
                     std::to_string(counts_.size()) + " (indices 0 to " +
                     std::to_string(counts_.size() - 1) + ")"};
      }
      if (++seen[static_cast<std::size_t>(i)] > counts_[static_cast<std::size_t>(i)]) {
        return Error{"the order uses quadratic factor " + std::to_string(i) +
                     " more often than its "
                     "multiplicity " +
                     std::to_string(counts_[static_cast<std::size_t>(i)])};
      }
    }
    for (std::size_t k = 0; k < n_; ++k) step(k, order[k]);
    return leaf();
  }

 private:
  void step(std::size_t k, int j) {
    const QuadraticFactor<T>& f = a_.factors.quadratics[static_cast<std::size_t>(j)];
    const std::size_t position = n_ - 1 - k;  // H_{position+1}
    detail::factorStep(quotients_[k], f.c0, f.c1, work_, quotients_[k + 1], factors_[position],
                       conditioning_[position], refine_threshold_);
    // products_[k+1] = (t − H) products_[k].
    const std::vector<DQ>& s = products_[k];
    std::vector<DQ>& r = products_[k + 1];
    r.assign(s.size() + 1, DQ::zero());
    for (std::size_t i = 0; i < s.size(); ++i) {
      r[i + 1] += s[i];
      r[i] -= factors_[position] * s[i];
    }
    order_[k] = j;
  }

  Factorization<T> leaf() const {
    Factorization<T> f;
    f.order = order_;
    f.factors = factors_;
    f.conditioning = conditioning_;
    f.quadratic_of_factor.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) f.quadratic_of_factor[i] = order_[n_ - 1 - i];
    const std::vector<DQ>& product = products_[n_];
    const std::vector<DQ>& p = quotients_[0];
    T err(0);
    bool finite = true;
    for (std::size_t i = 0; i < p.size(); ++i) {
      finite = finite && product[i].coefficients().allFinite();
      err = std::max(err, (product[i].coefficients() - p[i].coefficients()).cwiseAbs().maxCoeff());
    }
    f.backward_error = err / scale_;
    for (const DQ& h : factors_) {
      f.rotation_residual = std::max(f.rotation_residual, rotationQuaternionResidual(h));
    }
    if (sigma_ != 0) {
      for (DQ& h : f.factors) h = scaledByPowerOfTwo(h, sigma_);  // H_i = 2^σ K_i
    }
    for (const DQ& h : f.factors) finite = finite && h.coefficients().allFinite();
    // A step that met overflow leaves ∞ or NaN (which max() above can hide): reported as +∞.
    if (!finite) f.backward_error = std::numeric_limits<T>::infinity();
    return f;
  }

  void descend(std::size_t k) {
    for (std::size_t j = 0; j < counts_.size() && out_.size() < limit_; ++j) {
      if (counts_[j] == 0) continue;
      --counts_[j];
      step(k, static_cast<int>(j));
      if (k + 1 == n_) {
        out_.push_back(leaf());
      } else {
        descend(k + 1);
      }
      ++counts_[j];
    }
  }

  const MotionPolynomialAnalysis<T>& a_;
  std::size_t n_ = 0;
  int sigma_ = 0;
  T scale_ = T(1);
  std::vector<int> counts_;
  std::vector<std::vector<DQ>> quotients_;  // quotients_[k]: P after k steps (degree n − k)
  std::vector<std::vector<DQ>> products_;   // products_[k]: the k factors found, expanded
  std::vector<DQ> work_;
  std::vector<DQ> factors_;
  std::vector<T> conditioning_;
  std::vector<int> order_;
  std::vector<Factorization<T>> out_;
  std::size_t limit_ = 0;
  T refine_threshold_;
};

/// All factorizations (at most `limit`, lexicographic in the order) of a factorizable analysis.
template <class T>
std::vector<Factorization<T>> factorizeAll(
    const MotionPolynomialAnalysis<T>& analysis,
    std::size_t limit = std::numeric_limits<std::size_t>::max(),
    const FactorizationTolerances<T>& tolerances = {}) {
  return Factorizer<T>(analysis, tolerances).all(limit);
}

/// The factorization for one order (see Factorizer::inOrder()).
template <class T>
Result<Factorization<T>> factorizeInOrder(const MotionPolynomialAnalysis<T>& analysis,
                                          const std::vector<int>& order,
                                          const FactorizationTolerances<T>& tolerances = {}) {
  return Factorizer<T>(analysis, tolerances).inOrder(order);
}

namespace detail {

/// The number of distinct orderings of a multiset with these multiplicities,
/// (Σ m_j)! / Π m_j!, saturated at SIZE_MAX (exact below it: each partial product is a product of
/// binomial coefficients, an integer).
inline std::size_t orderingCountOf(const std::vector<int>& multiplicities) {
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  std::size_t count = 1, k = 0;
  for (int m : multiplicities) {
    for (int j = 1; j <= m; ++j) {
      ++k;
      // count ← count · k / j, exact (count · k is divisible by j); saturate before overflow.
      if (count > kMax / k) return kMax;
      count = count * k / static_cast<std::size_t>(j);
    }
  }
  return count;
}

}  // namespace detail

/// The order at position `index` of factorizeAll()'s enumeration (lexicographic over the distinct
/// orderings of the multiset of quadratic factors), found without enumerating the ones before it:
/// at each position the smallest factor j whose block of orderings (those continuing with j, a
/// multinomial count) contains the index. O(n² m) time for m distinct factors, O(n + m) memory,
/// for any index. Empty when index ≥ the number of orderings (analysis.orderingCount()).
template <class T>
std::optional<std::vector<int>> orderAtIndex(const MotionPolynomialAnalysis<T>& analysis,
                                             std::size_t index) {
  std::vector<int> counts;
  for (const auto& q : analysis.factors.quadratics) counts.push_back(q.multiplicity);
  if (index >= detail::orderingCountOf(counts)) return std::nullopt;
  std::vector<int> order;
  const std::size_t n = static_cast<std::size_t>(analysis.degree());
  order.reserve(n);
  for (std::size_t position = 0; position < n; ++position) {
    for (std::size_t j = 0; j < counts.size(); ++j) {
      if (counts[j] == 0) continue;
      --counts[j];
      const std::size_t block = detail::orderingCountOf(counts);
      if (index < block) {
        order.push_back(static_cast<int>(j));
        break;
      }
      index -= block;
      ++counts[j];
    }
  }
  return order;
}

/// Warnings about one factorization's accuracy (empty when all measures are within tolerances).
template <class T>
std::vector<std::string> factorizationWarnings(const Factorization<T>& f,
                                               const FactorizationTolerances<T>& tol = {}) {
  std::vector<std::string> w;
  std::ostringstream s;
  s.precision(3);
  if (f.worstConditioning() < tol.warn_conditioning) {
    s << "a step is ill-conditioned (|primal(R1)|/|R1| = " << f.worstConditioning()
      << "): the factors may have lost accuracy";
    w.push_back(s.str());
    s.str("");
  }
  if (!(f.backward_error <= tol.warn_backward_error)) {
    s << "the expanded product differs from the polynomial by " << f.backward_error
      << " relative (more than " << tol.warn_backward_error << ")";
    w.push_back(s.str());
  }
  return w;
}

}  // namespace dqanim
