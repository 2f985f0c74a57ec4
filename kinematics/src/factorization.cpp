#include "dqanim/kinematics/polynomial/factorization.hpp"

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/polynomial/polynomial_format.hpp"
#include "dqanim/kinematics/polynomial/real_polynomial.hpp"

// The factorization algorithm of factorization.hpp, for double. The bodies are the former header
// templates with T = double (the alias keeps them as they were written), so every factor, measure
// and message is the same as before, bit for bit.
namespace dqanim {

namespace {

using T = double;
using detail::quaternionLeftMatrix;
using detail::quaternionRightMatrix;

/// x with `digits` significant digits; |x| < 1e-12 prints as 0 (rounding noise in messages).
std::string formatNumber(T x, int digits = 6) {
  using std::abs;
  std::ostringstream s;
  s.precision(digits);
  s << (abs(x) < T(1e-12) ? T(0) : x);
  return s.str();
}

/// formatNumber() with its default digits: the number text of the polynomials in messages, laid
/// out by formatPolynomial() (polynomial_format.hpp), e.g. "t^2 - 2 t + 3".
std::string messageNumber(T x) { return formatNumber(x); }

/// One Newton step on the right zero H of p: solve J δ = −p(H), J the 8×8 derivative of the
/// right evaluation H ↦ Σ A_i H^i (carried through Horner's rule: r ← r H + A_i,
/// dr ← dr·H + r·dH), and return H + δ. The right zeros of a motion polynomial without real
/// factors are isolated, so J is invertible there; if the solve fails, H is returned unchanged.
///
/// Every map x ↦ Σ a x b on dual quaternions has the block form [X 0; Y X] on (primal, dual)
/// (left and right multiplications do, and the form is closed under sums and products:
/// [X 0; Y X][U 0; V U] = [XU 0; YU + XV XU]), so J is carried as the two 4×4 blocks (X, Y) and
/// solved as X δ1 = −r1, X δ2 = −r2 − Y δ1: three 4×4 products per Horner step, one 4×4 LU.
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

/// Enumerates the factorizations of an analysed, factorizable polynomial, sharing prefixes (see
/// factorizeAll() for the order and the cost).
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
    factorStep(quotients_[k], f.c0, f.c1, work_, quotients_[k + 1], factors_[position],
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

/// Sets the refusal `status` and `reason` of `a`; returns false, so a step can end with
/// `return refuse(…)`.
bool refuse(MotionPolynomialAnalysis<T>& a, MotionPolynomialStatus status, std::string reason) {
  a.status = status;
  a.reason = std::move(reason);
  return false;
}

/// The norm polynomial of the input P from that of its normalisation R(u) = 2^{−E−nσ} P(2^σ u):
/// N_P(t) = 2^{2E+2nσ} N_R(t / 2^σ), so coefficient k is 2^{2E+σ(2n−k)} times R's (exact; ±∞
/// where it leaves the range).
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
        real ? formatPolynomial(std::vector<T>{-wt.real(), T(1)}, messageNumber)
             : formatPolynomial(std::vector<T>{std::norm(wt), T(-2) * wt.real(), T(1)},
                                messageNumber);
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

}  // namespace

MotionPolynomialAnalysis<double> analyzeMotionPolynomial(
    const DualQuaternionPolynomiald& input, const FactorizationTolerances<double>& tol) {
  MotionPolynomialAnalysis<T> a;
  if (!analyzeMonicForm(input, tol, a)) return a;
  if (a.scaled.degree() == 0) {
    a.generic = true;
    return a;
  }
  Result<NormPolynomialFactors<T>> factors = normPolynomialQuadraticFactors(a.norm.real, tol.roots);
  if (!factors) {
    refuse(a, MotionPolynomialStatus::kOutOfRange,
           "the roots of the norm polynomial could not be computed: " + factors.error().message);
    return a;
  }
  a.factors = std::move(factors).value();
  if (!analyzePrimalFactors(tol, a)) return a;
  if (!a.factors.real_roots.empty()) {
    const T r = std::ldexp(a.factors.real_roots.front(), a.parameterExponent());  // in t
    refuse(a, MotionPolynomialStatus::kNotGeneric,
           "the norm polynomial has the real root " + formatNumber(r) +
               ", so the primal part has the real factor " +
               formatPolynomial(std::vector<T>{-r, T(1)}, messageNumber) +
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

std::vector<Factorization<double>> factorizeAll(const MotionPolynomialAnalysis<double>& analysis,
                                                std::size_t limit,
                                                const FactorizationTolerances<double>& tolerances) {
  return Factorizer(analysis, tolerances).all(limit);
}

Result<Factorization<double>> factorizeInOrder(const MotionPolynomialAnalysis<double>& analysis,
                                               const std::vector<int>& order,
                                               const FactorizationTolerances<double>& tolerances) {
  return Factorizer(analysis, tolerances).inOrder(order);
}

namespace {

/// The number of distinct orderings of a multiset with these multiplicities,
/// (Σ m_j)! / Π m_j!, saturated at SIZE_MAX (exact below it: each partial product is a product of
/// binomial coefficients, an integer).
std::size_t orderingCountOf(const std::vector<int>& multiplicities) {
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

}  // namespace

std::optional<std::vector<int>> orderAtIndex(const MotionPolynomialAnalysis<double>& analysis,
                                             std::size_t index) {
  std::vector<int> counts;
  for (const auto& q : analysis.factors.quadratics) counts.push_back(q.multiplicity);
  if (index >= orderingCountOf(counts)) return std::nullopt;
  std::vector<int> order;
  const std::size_t n = static_cast<std::size_t>(analysis.degree());
  order.reserve(n);
  for (std::size_t position = 0; position < n; ++position) {
    for (std::size_t j = 0; j < counts.size(); ++j) {
      if (counts[j] == 0) continue;
      --counts[j];
      const std::size_t block = orderingCountOf(counts);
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

std::vector<std::string> factorizationWarnings(const Factorization<double>& f,
                                               const FactorizationTolerances<double>& tol) {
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
