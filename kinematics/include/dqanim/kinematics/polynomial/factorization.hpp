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
#include <string>
#include <vector>

#include "dqanim/common/number_format.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/polynomial/dual_quaternion_polynomial.hpp"
#include "dqanim/kinematics/polynomial/line.hpp"
#include "dqanim/kinematics/polynomial/polynomial_format.hpp"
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
};

/// Everything known about a motion polynomial before factoring it.
template <class T>
struct MotionPolynomialAnalysis {
  MotionPolynomialStatus status = MotionPolynomialStatus::kFactorizable;
  /// A sentence when status ≠ kFactorizable (names the real factor, the residual, …).
  std::string reason;
  /// A_n⁻¹ P (valid when the leading coefficient is invertible).
  DualQuaternionPolynomial<T> monic;
  /// The norm polynomial of the *input* P (before normalization): its dual part is the Study
  /// residual that decided kNotMotionPolynomial.
  NormPolynomial<T> input_norm;
  /// The norm polynomial of the monic polynomial (real part N; dual part the residual left).
  NormPolynomial<T> norm;
  /// Quadratic factors of norm.real, real roots, separation measures.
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
  /// max_k ‖(Π(t − H_i))_k − P_k‖∞ / max_k ‖P_k‖∞ (monic P).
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

/// x with `digits` significant digits (formatSignificant()); |x| < 1e-12 prints as 0 (rounding
/// noise in messages).
template <class T>
std::string formatNumber(T x, int digits = 6) {
  using std::abs;
  return formatSignificant(static_cast<double>(abs(x) < T(1e-12) ? T(0) : x), digits);
}

/// c0 + c1 t + … written from the highest power, e.g. "t^2 - 2 t + 3", numbers as by
/// formatNumber() (so noise terms are left out).
template <class T>
std::string formatPolynomial(const std::vector<T>& c) {
  return dqanim::formatPolynomial(c, [](T x) { return formatNumber(x); });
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
  const T r1_norm = r1.coefficients().norm();
  conditioning = r1_norm > T(0) ? r1.primal().norm() / r1_norm : T(0);
  if (r1.primal().squaredNorm() > T(0)) {
    h = -(r1.inverted() * r0);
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

}  // namespace detail

/// Analyses P: Study condition, monic form, quadratic factors of the norm polynomial, real roots,
/// real factors of the primal part, repeated factors, and warnings (thesis Def. 6.6, 6.10).
///
/// The result's status says whether P can be factored; `reason` is a complete sentence otherwise.
/// A polynomial of degree 0 is factorizable with the single empty factorization.
template <class T>
MotionPolynomialAnalysis<T> analyzeMotionPolynomial(const DualQuaternionPolynomial<T>& input,
                                                    const FactorizationTolerances<T>& tol = {}) {
  MotionPolynomialAnalysis<T> a;
  const DualQuaternionPolynomial<T> p = input.trimmed();
  a.input_norm = p.normPolynomial();
  if (p.maxAbsCoefficient() == T(0)) {
    a.status = MotionPolynomialStatus::kNotMotionPolynomial;
    a.reason = "the polynomial is zero";
    return a;
  }
  Result<DualQuaternionPolynomial<T>> monic = p.monic();
  if (!monic) {
    a.status = MotionPolynomialStatus::kNotMotionPolynomial;
    a.reason = monic.error().message;
    return a;
  }
  const T residual = a.input_norm.relativeResidual();
  if (!(residual <= tol.study)) {
    a.status = MotionPolynomialStatus::kNotMotionPolynomial;
    a.reason = "the dual part of the norm polynomial is not zero (largest coefficient " +
               formatSignificant(residual, 3) + " relative to its real part, more than " +
               formatSignificant(tol.study, 3) +
               "), so the polynomial does not lie on the Study quadric";
    return a;
  }
  a.monic = std::move(monic).value();
  a.norm = a.monic.normPolynomial();
  const int n = a.monic.degree();
  if (n == 0) {
    a.generic = true;
    return a;
  }
  a.factors = normPolynomialQuadraticFactors(a.norm.real, tol.roots);
  // Real factors of the primal part (Def. 6.10, Lemma 6.18's hypothesis): common roots of its four
  // real component polynomials are roots of the combination g = Σ r_c P1_c (fixed weights r; g is
  // monic of degree n because P is). Each root w of g is tested on all four components.
  {
    static constexpr double kWeights[4] = {1.0, 0.5377, -0.3431, 0.8719};
    std::vector<std::vector<T>> comp(4, std::vector<T>(static_cast<std::size_t>(n) + 1));
    std::vector<T> g(static_cast<std::size_t>(n) + 1, T(0));
    for (std::size_t k = 0; k <= static_cast<std::size_t>(n); ++k) {
      const auto c = a.monic[k].primal().coefficients();
      for (int j = 0; j < 4; ++j) {
        comp[static_cast<std::size_t>(j)][k] = c[j];
        g[k] += T(kWeights[j]) * c[j];
      }
    }
    for (const std::complex<T>& w : polynomialRoots(RealPolynomial<T>(g))) {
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
      if (measure < a.primal_factor_measure) {
        a.primal_factor_measure = measure;
        const bool real = std::abs(w.imag()) <= tol.roots.real * std::max(T(1), std::abs(w));
        const std::string factor =
            real ? detail::formatPolynomial(std::vector<T>{-w.real(), T(1)})
                 : detail::formatPolynomial(std::vector<T>{std::norm(w), T(-2) * w.real(), T(1)});
        if (measure <= tol.primal_factor) {
          a.status = MotionPolynomialStatus::kNotGeneric;
          a.reason = "the primal part has the real factor " + factor +
                     " (all four of its components vanish at " +
                     (real ? detail::formatNumber(w.real())
                           : detail::formatNumber(w.real()) + " ± " +
                                 detail::formatNumber(std::abs(w.imag())) + "i") +
                     "), so there are no or infinitely many factorizations into rotations";
        }
      }
    }
    if (a.status != MotionPolynomialStatus::kFactorizable) return a;
    if (a.primal_factor_measure <= tol.warn_conditioning) {
      a.warnings.push_back("the primal part nearly has a real factor (measure " +
                           detail::formatNumber(a.primal_factor_measure, 3) +
                           "): the polynomial is nearly not generic and its factors lose accuracy");
    }
  }
  if (!a.factors.real_roots.empty()) {
    a.status = MotionPolynomialStatus::kNotGeneric;
    const T r = a.factors.real_roots.front();
    a.reason = "the norm polynomial has the real root " + detail::formatNumber(r) +
               ", so the primal part has the real factor " +
               detail::formatPolynomial(std::vector<T>{-r, T(1)}) +
               " (no factorization into rotations exists, or infinitely many)";
    return a;
  }
  if (a.status != MotionPolynomialStatus::kFactorizable) return a;
  a.generic = !a.factors.has_repeated;
  if (a.factors.has_repeated) {
    a.warnings.push_back(
        "the norm polynomial has a repeated quadratic factor (not generic, Def. 6.10); each "
        "distinct ordering is factored once, with reduced accuracy");
  }
  if (a.factors.separation < tol.warn_separation) {
    a.warnings.push_back("two quadratic factors are nearly equal (separation " +
                         formatSignificant(a.factors.separation, 3) +
                         "): the factorizations lose accuracy");
  }
  if (a.factors.distance_to_real_axis < tol.warn_separation) {
    a.warnings.push_back("a root of the norm polynomial is nearly real (distance " +
                         formatSignificant(a.factors.distance_to_real_axis, 3) +
                         "): a factor is nearly a translation and loses accuracy");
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
    scale_ = analysis.monic.maxAbsCoefficient();
    quotients_.resize(n_ + 1);
    products_.resize(n_ + 1);
    quotients_[0] = analysis.monic.coefficients();
    products_[0] = {DQ()};
    factors_.resize(n_);
    conditioning_.resize(n_);
    order_.resize(n_);
    for (const auto& q : analysis.factors.quadratics) counts_.push_back(q.multiplicity);
  }

  /// The first `limit` factorizations in lexicographic order of their orders.
  std::vector<Factorization<T>> all(std::size_t limit = std::numeric_limits<std::size_t>::max()) {
    out_.clear();
    limit_ = limit;
    if (limit_ > 0) {
      if (n_ == 0) {
        out_.push_back({});
      } else {
        out_.reserve(std::min(limit_, a_.orderingCount()));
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
    for (std::size_t i = 0; i < p.size(); ++i) {
      err = std::max(err, (product[i].coefficients() - p[i].coefficients()).cwiseAbs().maxCoeff());
    }
    f.backward_error = err / scale_;
    for (const DQ& h : factors_) {
      f.rotation_residual = std::max(f.rotation_residual, rotationQuaternionResidual(h));
    }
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

/// Warnings about one factorization's accuracy (empty when all measures are within tolerances).
template <class T>
std::vector<std::string> factorizationWarnings(const Factorization<T>& f,
                                               const FactorizationTolerances<T>& tol = {}) {
  std::vector<std::string> w;
  if (f.worstConditioning() < tol.warn_conditioning) {
    w.push_back("a step is ill-conditioned (|primal(R1)|/|R1| = " +
                formatSignificant(f.worstConditioning(), 3) +
                "): the factors may have lost accuracy");
  }
  if (!(f.backward_error <= tol.warn_backward_error)) {
    w.push_back("the expanded product differs from the polynomial by " +
                formatSignificant(f.backward_error, 3) + " relative (more than " +
                formatSignificant(tol.warn_backward_error, 3) + ")");
  }
  return w;
}

}  // namespace dqanim
