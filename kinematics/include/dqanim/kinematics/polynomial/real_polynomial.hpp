#pragma once
/// \file
/// Real polynomials and the roots of norm polynomials (thesis §6.2, Def. 6.4, 6.10, Lemma 6.12).
///
/// A RealPolynomial stores its coefficients in ascending powers, c0 first: c0 + c1 t + … + cm t^m.
/// The norm polynomial PP* of a motion polynomial of degree n is a real polynomial of degree 2n
/// with no real roots (when the motion is generic); its roots come in conjugate pairs z, z̄ and
/// each pair is a monic irreducible quadratic factor t² − 2 Re z · t + |z|² = t² + c1 t + c0.
///
/// normPolynomialQuadraticFactors() finds them: the eigenvalues of the companion matrix (Eigen's
/// real Schur form, after scaling t so the roots have modulus near 1), conjugate pairs matched by
/// nearest distance (never by exact equality: rounding breaks the symmetry), clusters of nearly
/// equal roots merged into repeated factors, and every root polished by Newton's method on the
/// original polynomial (on its (k−1)-th derivative for a root of multiplicity k, where it is a
/// simple root). Nearly real roots and clusters are reported with a separation measure rather
/// than silently accepted. Class invariant of RealPolynomial: at least one coefficient (the zero
/// polynomial is {0}); trailing zeros are kept unless trimmed().

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/result.hpp"

namespace dqanim {

template <class T>
class RealPolynomial {
 public:
  /// The zero polynomial {0}.
  RealPolynomial() : c_(1, T(0)) {}
  /// c0 + c1 t + … (ascending). An empty list is the zero polynomial.
  explicit RealPolynomial(std::vector<T> coefficients) : c_(std::move(coefficients)) {
    if (c_.empty()) c_.push_back(T(0));
  }
  /// The monic quadratic t² + c1 t + c0.
  static RealPolynomial quadratic(T c0, T c1) { return RealPolynomial({c0, c1, T(1)}); }

  /// The stored degree: the number of coefficients minus one (trailing zeros count; see trimmed()).
  int degree() const { return static_cast<int>(c_.size()) - 1; }
  /// The coefficients, ascending.
  const std::vector<T>& coefficients() const { return c_; }
  T operator[](std::size_t i) const { return i < c_.size() ? c_[i] : T(0); }
  /// The coefficient of the highest stored power.
  T leading() const { return c_.back(); }

  /// The same polynomial without trailing coefficients of absolute value ≤ tolerance (the zero
  /// polynomial keeps one coefficient).
  RealPolynomial trimmed(T tolerance = T(0)) const {
    std::vector<T> c = c_;
    while (c.size() > 1 && std::abs(c.back()) <= tolerance) c.pop_back();
    return RealPolynomial(std::move(c));
  }

  RealPolynomial operator+(const RealPolynomial& o) const {
    std::vector<T> c(std::max(c_.size(), o.c_.size()), T(0));
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = (*this)[i] + o[i];
    return RealPolynomial(std::move(c));
  }
  RealPolynomial operator-(const RealPolynomial& o) const { return *this + o * T(-1); }
  RealPolynomial operator*(T s) const {
    std::vector<T> c = c_;
    for (T& x : c) x *= s;
    return RealPolynomial(std::move(c));
  }
  /// The Cauchy product Σ_k (Σ_{i+j=k} a_i b_j) t^k.
  RealPolynomial operator*(const RealPolynomial& o) const {
    std::vector<T> c(c_.size() + o.c_.size() - 1, T(0));
    for (std::size_t i = 0; i < c_.size(); ++i)
      for (std::size_t j = 0; j < o.c_.size(); ++j) c[i + j] += c_[i] * o.c_[j];
    return RealPolynomial(std::move(c));
  }

  /// p(x) by Horner's rule; works for real and complex x.
  template <class X>
  X operator()(const X& x) const {
    X r(c_.back());
    for (std::size_t i = c_.size() - 1; i-- > 0;) r = r * x + X(c_[i]);
    return r;
  }
  /// p′ (the zero polynomial for constants).
  RealPolynomial derivative() const {
    if (c_.size() == 1) return RealPolynomial();
    std::vector<T> c(c_.size() - 1);
    for (std::size_t i = 1; i < c_.size(); ++i) c[i - 1] = c_[i] * T(i);
    return RealPolynomial(std::move(c));
  }
  /// max |c_i|: the scale that relative errors of coefficients refer to.
  T maxAbsCoefficient() const {
    T m(0);
    for (T x : c_) m = std::max(m, std::abs(x));
    return m;
  }

 private:
  std::vector<T> c_;
};

/// All complex roots of p (degree m ≥ 1 after trimming exact trailing zeros), unordered.
///
/// The eigenvalues of the companion matrix of p/c_m (Eigen::RealSchur, the shifted real QR
/// algorithm, started from the companion matrix itself since it is already upper Hessenberg),
/// computed for the scaled polynomial p(s·u) with s = |c0/c_m|^{1/m} (the geometric mean of the
/// root moduli) so that the matrix entries are balanced, then polished by at most `newton_steps`
/// Newton steps each on the original p (a step is kept only while it reduces |p|; it stops once
/// the step is below 4ε|z|). Multiple roots converge only linearly under Newton and are left as the eigenvalue
/// solver returned them (spread by about ε^{1/k} for multiplicity k); see
/// normPolynomialQuadraticFactors() for clustering. Precondition: degree ≥ 1 after trimming.
/// Errors (numeric failures, returned rather than asserted because a user's polynomial reaches
/// here): a coefficient that is not finite, coefficients whose ratios leave the range of T (the
/// scaled companion matrix is not finite), an eigenvalue iteration that does not converge, or a
/// root that is not finite.
template <class T>
Result<std::vector<std::complex<T>>> polynomialRoots(const RealPolynomial<T>& polynomial,
                                                     int newton_steps = 4) {
  using Complex = std::complex<T>;
  using std::abs;
  using std::pow;
  const RealPolynomial<T> p = polynomial.trimmed();
  const int m = p.degree();
  DQANIM_ASSERT(m >= 1, "dqanim::polynomialRoots(): the polynomial is constant");
  for (const T& c : p.coefficients()) {
    using std::isfinite;
    if (!isfinite(c)) return Error{"a coefficient of the polynomial is not finite"};
  }
  std::vector<Complex> roots;
  roots.reserve(static_cast<std::size_t>(m));
  // Roots at zero (c0 = c1 = … = 0) are split off exactly.
  int zeros = 0;
  while (zeros < m && p[static_cast<std::size_t>(zeros)] == T(0)) ++zeros;
  for (int i = 0; i < zeros; ++i) roots.emplace_back(T(0), T(0));
  const int k = m - zeros;
  if (k == 0) return roots;
  const T lead = p.leading();
  // s = |c_zeros / c_m|^{1/k}: the geometric mean of the moduli of the non-zero roots.
  const T s = pow(abs(p[static_cast<std::size_t>(zeros)] / lead), T(1) / T(k));
  // Companion matrix of u^k + Σ a_j u^j with a_j = c_{j+zeros} s^{j−k} / c_m (Frobenius form:
  // ones on the subdiagonal, −a_j in the last column).
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> companion =
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(k, k);
  for (int j = 1; j < k; ++j) companion(j, j - 1) = T(1);
  for (int j = 0; j < k; ++j) {
    companion(j, k - 1) = -p[static_cast<std::size_t>(j + zeros)] / lead * pow(s, T(j - k));
  }
  if (!companion.allFinite() || !(s > T(0)) || !(s < std::numeric_limits<T>::infinity())) {
    return Error{"the ratios of the polynomial's coefficients leave the range of floating point"};
  }
  // The Frobenius companion matrix is already upper Hessenberg, so the real Schur form starts from
  // it directly (no Hessenberg reduction, no Schur vectors).
  Eigen::RealSchur<Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>> schur(k);
  schur.computeFromHessenberg(companion, companion, false);
  if (schur.info() != Eigen::Success) {
    return Error{"the eigenvalue iteration for the roots did not converge"};
  }
  const auto& quasi = schur.matrixT();
  std::vector<Complex> eigenvalues;
  for (int i = 0; i < k; ++i) {
    if (i == k - 1 || quasi(i + 1, i) == T(0)) {
      eigenvalues.emplace_back(quasi(i, i), T(0));
      continue;
    }
    // A 2×2 block [a b; c d]: eigenvalues (a + d)/2 ± sqrt(((a − d)/2)² + bc).
    const T a = quasi(i, i), b = quasi(i, i + 1), c = quasi(i + 1, i), d = quasi(i + 1, i + 1);
    const T half = (a - d) / T(2), mean = (a + d) / T(2);
    const T disc = half * half + b * c;
    if (disc >= T(0)) {
      using std::sqrt;
      const T r = sqrt(disc);
      eigenvalues.emplace_back(mean + r, T(0));
      eigenvalues.emplace_back(mean - r, T(0));
    } else {
      using std::sqrt;
      const T r = sqrt(-disc);
      eigenvalues.emplace_back(mean, r);
      eigenvalues.emplace_back(mean, -r);
    }
    ++i;
  }
  for (const Complex& eigenvalue : eigenvalues) {
    Complex z = eigenvalue * s;
    {
      using std::isfinite;
      if (!isfinite(z.real()) || !isfinite(z.imag())) {
        return Error{"a root of the polynomial is beyond the range of floating point"};
      }
    }
    // Newton polishing on the original polynomial, p and p′ by one Horner pass:
    // z ← z − p(z)/p′(z) while |p| decreases and the step is above 4ε|z|.
    const auto evaluate = [&p](const Complex& x, Complex& derivative) {
      Complex value(p.leading());
      derivative = Complex(0);
      for (std::size_t i = static_cast<std::size_t>(p.degree()); i-- > 0;) {
        derivative = derivative * x + value;
        value = value * x + p[i];
      }
      return value;
    };
    Complex dz;
    Complex value = evaluate(z, dz);
    T residual = std::norm(value);
    for (int step = 0; step < newton_steps && residual > T(0) && dz != Complex(0); ++step) {
      const Complex delta = value / dz;
      const Complex next = z - delta;
      Complex next_dz;
      const Complex next_value = evaluate(next, next_dz);
      const T next_residual = std::norm(next_value);
      if (!(next_residual < residual)) break;
      z = next;
      value = next_value;
      dz = next_dz;
      residual = next_residual;
      if (std::norm(delta) <= T(16) * std::numeric_limits<T>::epsilon() *
                                  std::numeric_limits<T>::epsilon() * std::norm(z)) {
        break;
      }
    }
    roots.push_back(z);
  }
  return roots;
}

/// One monic quadratic factor t² + c1 t + c0 of a norm polynomial, with its root in the upper
/// half-plane and its multiplicity.
template <class T>
struct QuadraticFactor {
  T c0 = T(0);           ///< the constant coefficient |z|²
  T c1 = T(0);           ///< the linear coefficient −2 Re z
  std::complex<T> root;  ///< z, Im z ≥ 0
  int multiplicity = 1;  ///< how often the factor divides the norm polynomial

  /// t² + c1 t + c0.
  RealPolynomial<T> polynomial() const { return RealPolynomial<T>::quadratic(c0, c1); }
};

/// Tolerances of the root analysis, each relative to the root scale max(1, |z|). One place, one
/// reason each.
template <class T>
struct RootTolerances {
  /// Roots closer than this (relative) are one repeated root. A double root is split by rounding
  /// into two roots about √ε ≈ 1.5e-8 apart and a triple one by ∛ε ≈ 6e-6; 1e-6 merges the first
  /// reliably and keeps factors that are genuinely 1e-6 apart separate (they are reported as
  /// nearly equal through the separation measure).
  T cluster = T(1e-6);
  /// Roots closer than this (relative) are a candidate multiple root, accepted only when the
  /// polished mean passes `verify`. A k-fold root splits by about ε^{1/k} (1e-4 for k = 4); 1e-3
  /// covers multiplicities up to 5.
  T cluster_wide = T(1e-3);
  /// |p(z)| / Σ|c_i||z|^i below which a merged cluster's mean counts as a true multiple root: an
  /// accurate k-fold root evaluates to O(ε); two distinct roots d apart leave about (d/2)^k.
  T verify = T(1e-12);
  /// A conjugate pair whose imaginary part is below this (relative) is a real root. A real root of
  /// a norm polynomial |P1(t)|² is at least double, so rounding moves it off the axis by ≈ √ε.
  T real = T(1e-6);
};

/// The monic irreducible quadratic factors of a norm polynomial and what stands in their way.
template <class T>
struct NormPolynomialFactors {
  /// Distinct quadratic factors (conjugate pairs away from the real axis), sorted by Re z, then
  /// Im z, each with its multiplicity.
  std::vector<QuadraticFactor<T>> quadratics;
  /// Real roots (pairs on the real axis), sorted, each listed once per pair (a real root r means
  /// the real factor (t − r) of the primal part, Def. 6.10). Empty for a motion with rotations only.
  std::vector<T> real_roots;
  /// min over pairs of distinct quadratic factors of |z_i − z_j| / max(1, |z_i|, |z_j|): how far the
  /// norm polynomial is from having a repeated factor (∞ for fewer than two factors).
  T separation = std::numeric_limits<T>::infinity();
  /// min over quadratic factors of Im z / max(1, |z|): how far from a real root (∞ when none).
  T distance_to_real_axis = std::numeric_limits<T>::infinity();
  /// Whether some factor is repeated (a cluster was merged).
  bool has_repeated = false;
};

/// Newton's method on the whole factorization p = c_m ∏ M_j, M_j = t² + c1_j t + c0_j, all 2n
/// coefficients at once (a multivariate Bairstow step), for distinct factors.
///
/// With Q_j = ∏_{i≠j} M_i, the linearization Σ_j (δc0_j + δc1_j t) Q_j = p/c_m − ∏ M_i is a square
/// system in the coefficients of t^0 … t^{2n−1} (the leading ones agree). Polishing roots one by
/// one leaves each root accurate but the product's coefficients can still be off by the roots'
/// conditioning; this step minimizes what the factorization of the motion polynomial actually
/// needs, the coefficient residual of ∏ M_j. At most `iterations` steps, each kept only if it
/// reduces max |residual|. Precondition: 2·factors.size() = deg p, the factors pairwise distinct.
template <class T>
void refineQuadraticFactors(const RealPolynomial<T>& p, std::vector<QuadraticFactor<T>>& factors,
                            int iterations = 3) {
  using std::abs;
  using std::sqrt;
  const std::size_t n = factors.size();
  const std::size_t m = 2 * n;
  if (n == 0) return;
  const RealPolynomial<T> target = p * (T(1) / p.leading());
  auto residualOf = [&](const std::vector<QuadraticFactor<T>>& f,
                        Eigen::Matrix<T, Eigen::Dynamic, 1>& r) {
    RealPolynomial<T> prod({T(1)});
    for (const QuadraticFactor<T>& q : f) prod = prod * q.polynomial();
    r.resize(static_cast<Eigen::Index>(m));
    T worst(0);
    for (std::size_t k = 0; k < m; ++k) {
      r[static_cast<Eigen::Index>(k)] = target[k] - prod[k];
      worst = std::max(worst, abs(r[static_cast<Eigen::Index>(k)]));
    }
    return worst;
  };
  Eigen::Matrix<T, Eigen::Dynamic, 1> r;
  T worst = residualOf(factors, r);
  for (int it = 0; it < iterations && worst > T(0); ++it) {
    // Prefix and suffix products give Q_j = L_j R_j.
    std::vector<RealPolynomial<T>> left(n + 1, RealPolynomial<T>({T(1)}));
    std::vector<RealPolynomial<T>> right(n + 1, RealPolynomial<T>({T(1)}));
    for (std::size_t j = 0; j < n; ++j) left[j + 1] = left[j] * factors[j].polynomial();
    for (std::size_t j = n; j-- > 0;) right[j] = right[j + 1] * factors[j].polynomial();
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> jac(static_cast<Eigen::Index>(m),
                                                         static_cast<Eigen::Index>(m));
    jac.setZero();
    for (std::size_t j = 0; j < n; ++j) {
      const RealPolynomial<T> q = left[j] * right[j + 1];
      for (std::size_t k = 0; k < m; ++k) {
        jac(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(2 * j)) = q[k];
        if (k >= 1)
          jac(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(2 * j + 1)) = q[k - 1];
      }
    }
    const Eigen::Matrix<T, Eigen::Dynamic, 1> delta = jac.partialPivLu().solve(r);
    if (!delta.allFinite()) return;
    std::vector<QuadraticFactor<T>> next = factors;
    for (std::size_t j = 0; j < n; ++j) {
      next[j].c0 += delta[static_cast<Eigen::Index>(2 * j)];
      next[j].c1 += delta[static_cast<Eigen::Index>(2 * j + 1)];
      const T disc = next[j].c0 - next[j].c1 * next[j].c1 / T(4);
      if (!(disc > T(0))) return;  // would leave the irreducible quadratics: keep what we have
      next[j].root = std::complex<T>(-next[j].c1 / T(2), sqrt(disc));
    }
    Eigen::Matrix<T, Eigen::Dynamic, 1> r_next;
    const T worst_next = residualOf(next, r_next);
    if (!(worst_next < worst)) return;
    factors = std::move(next);
    r = std::move(r_next);
    worst = worst_next;
  }
}

/// Finds the quadratic factors of a real polynomial of even degree 2n whose roots come in
/// conjugate pairs (a norm polynomial PP*, Lemma 6.12).
///
/// Steps: polynomialRoots() (companion eigenvalues + Newton); pair each root with the nearest
/// unpaired root to its conjugate, processing the roots of largest |Im| first (a real pair is two
/// nearly real roots paired with each other); average each pair into z = (z_a + z̄_b)/2 with
/// Im z ≥ 0; merge pairs whose z are within tolerances.cluster (relative) into one factor of
/// multiplicity k at their mean (the mean of a split multiple root is accurate to O(ε), its members
/// only to O(ε^{1/k})), then polish the merged z by Newton on the (k−1)-th derivative, where it is a
/// simple root. Pairs with |Im z| ≤ tolerances.real (relative) become real roots.
/// Precondition: even degree ≥ 2 after trimming exact trailing zeros. Errors: those of
/// polynomialRoots() (the roots are finite afterwards, so every root finds a partner).
template <class T>
Result<NormPolynomialFactors<T>> normPolynomialQuadraticFactors(
    const RealPolynomial<T>& polynomial, const RootTolerances<T>& tolerances = {}) {
  using Complex = std::complex<T>;
  using std::abs;
  using std::max;
  const RealPolynomial<T> p = polynomial.trimmed();
  DQANIM_ASSERT(p.degree() >= 2 && p.degree() % 2 == 0,
                "dqanim::normPolynomialQuadraticFactors(): the degree is not even and positive");
  Result<std::vector<Complex>> found = polynomialRoots(p);
  if (!found) return found.error();
  std::vector<Complex> roots = std::move(found).value();
  // Pairing: largest |Im| first, each with the unpaired root nearest to its conjugate.
  std::sort(roots.begin(), roots.end(),
            [](const Complex& a, const Complex& b) { return abs(a.imag()) > abs(b.imag()); });
  std::vector<bool> used(roots.size(), false);
  std::vector<Complex> pairs;  // upper half-plane representatives
  for (std::size_t i = 0; i < roots.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    std::size_t best = roots.size();
    T best_distance = std::numeric_limits<T>::infinity();
    for (std::size_t j = 0; j < roots.size(); ++j) {
      if (used[j]) continue;
      const T d = abs(roots[j] - std::conj(roots[i]));
      if (d < best_distance) {
        best_distance = d;
        best = j;
      }
    }
    DQANIM_ASSERT(best < roots.size(), "dqanim::normPolynomialQuadraticFactors(): odd root count");
    used[best] = true;
    Complex z = (roots[i] + std::conj(roots[best])) / T(2);
    if (z.imag() < T(0)) z = std::conj(z);
    pairs.push_back(z);
  }
  auto scale = [](const Complex& a) { return max(T(1), abs(a)); };
  NormPolynomialFactors<T> result;
  // Real roots.
  std::vector<Complex> complex_pairs;
  for (const Complex& z : pairs) {
    if (z.imag() <= tolerances.real * scale(z)) {
      result.real_roots.push_back(z.real());
    } else {
      complex_pairs.push_back(z);
    }
  }
  std::sort(result.real_roots.begin(), result.real_roots.end());
  // Clusters: single linkage at the wide tolerance; a wide cluster of k pairs is accepted as one
  // k-fold factor only if its polished mean is verified to be a root (|p(z)| ≤ tolerances.verify
  // times Σ|c_i||z|^i); otherwise it is split again at the narrow tolerance (unverified).
  const auto link = [&](const std::vector<std::size_t>& members, T tolerance) {
    std::vector<std::vector<std::size_t>> groups;
    std::vector<bool> taken(members.size(), false);
    for (std::size_t i = 0; i < members.size(); ++i) {
      if (taken[i]) continue;
      taken[i] = true;
      std::vector<std::size_t> group{members[i]};
      for (std::size_t g = 0; g < group.size(); ++g) {
        for (std::size_t j = 0; j < members.size(); ++j) {
          if (taken[j]) continue;
          const Complex& za = complex_pairs[group[g]];
          const Complex& zb = complex_pairs[members[j]];
          if (abs(za - zb) <= tolerance * max(scale(za), scale(zb))) {
            taken[j] = true;
            group.push_back(members[j]);
          }
        }
      }
      groups.push_back(std::move(group));
    }
    return groups;
  };
  // The mean of a group, polished by Newton on p^{(k−1)} (where a k-fold root is simple).
  const auto polishedMean = [&](const std::vector<std::size_t>& group) {
    Complex z(0);
    for (std::size_t i : group) z += complex_pairs[i];
    z /= T(group.size());
    RealPolynomial<T> q = p;
    for (std::size_t i = 1; i < group.size(); ++i) q = q.derivative();
    const RealPolynomial<T> dq = q.derivative();
    T residual = abs(q(z));
    for (int step = 0; step < 6 && residual > T(0); ++step) {
      const Complex d = dq(z);
      if (d == Complex(0)) break;
      const Complex next = z - q(z) / d;
      const T next_residual = abs(q(next));
      if (!(next_residual < residual)) break;
      z = next;
      residual = next_residual;
    }
    return z;
  };
  const auto evaluationScale = [&](const Complex& z) {
    T sum(0), power(1);
    for (T c : p.coefficients()) {
      sum += abs(c) * power;
      power *= abs(z);
    }
    return sum;
  };
  std::vector<std::size_t> everything(complex_pairs.size());
  for (std::size_t i = 0; i < everything.size(); ++i) everything[i] = i;
  std::vector<std::pair<Complex, int>> merged;  // root, multiplicity
  for (const auto& wide : link(everything, tolerances.cluster_wide)) {
    if (wide.size() > 1) {
      const Complex z = polishedMean(wide);
      if (abs(p(z)) <= tolerances.verify * evaluationScale(z)) {
        merged.emplace_back(z, static_cast<int>(wide.size()));
        continue;
      }
    }
    for (const auto& narrow : link(wide, tolerances.cluster)) {
      merged.emplace_back(narrow.size() > 1 ? polishedMean(narrow) : complex_pairs[narrow[0]],
                          static_cast<int>(narrow.size()));
    }
  }
  for (const auto& [z, k] : merged) {
    if (k > 1) result.has_repeated = true;
    QuadraticFactor<T> f;
    f.root = z;
    f.c1 = T(-2) * z.real();
    f.c0 = std::norm(z);
    f.multiplicity = k;
    result.quadratics.push_back(f);
  }
  if (!result.has_repeated &&
      2 * result.quadratics.size() == static_cast<std::size_t>(p.degree())) {
    refineQuadraticFactors(p, result.quadratics);
  }
  // Sorted by Re z, then Im z; real parts equal to ~9 digits (relative to the largest root) count
  // as equal, so that rounding does not decide the order of factors with equal real parts. The
  // rounded key keeps the comparison a strict weak ordering.
  T largest(1);
  for (const QuadraticFactor<T>& f : result.quadratics) largest = max(largest, abs(f.root));
  const T grid = T(1e-9) * largest;
  std::sort(result.quadratics.begin(), result.quadratics.end(),
            [grid](const QuadraticFactor<T>& a, const QuadraticFactor<T>& b) {
              const long long ka = std::llround(a.root.real() / grid);
              const long long kb = std::llround(b.root.real() / grid);
              if (ka != kb) return ka < kb;
              return a.root.imag() < b.root.imag();
            });
  for (std::size_t i = 0; i < result.quadratics.size(); ++i) {
    const Complex& zi = result.quadratics[i].root;
    result.distance_to_real_axis = std::min(result.distance_to_real_axis, zi.imag() / scale(zi));
    for (std::size_t j = i + 1; j < result.quadratics.size(); ++j) {
      const Complex& zj = result.quadratics[j].root;
      result.separation = std::min(result.separation, abs(zi - zj) / max(scale(zi), scale(zj)));
    }
  }
  return result;
}

using RealPolynomiald = RealPolynomial<double>;

}  // namespace dqanim
