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
///
/// The root finders (polynomialRoots(), refineQuadraticFactors(), normPolynomialQuadraticFactors())
/// are for double and compiled once, in kinematics/src/real_polynomial.cpp: the eigenvalue solver
/// and the LU behind them are heavy templates that every includer would otherwise instantiate.
///
/// Example:
///
///     const RealPolynomiald p({2.0, -3.0, 1.0});  // t² − 3t + 2
///     auto roots = polynomialRoots(p);           // 1 and 2, as std::complex<double>
///     if (!roots) return roots.error();

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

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

using RealPolynomiald = RealPolynomial<double>;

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
/// here): a coefficient that is not finite, coefficients whose ratios leave the range of double
/// (the scaled companion matrix is not finite), an eigenvalue iteration that does not converge, or
/// a root that is not finite.
Result<std::vector<std::complex<double>>> polynomialRoots(const RealPolynomiald& polynomial,
                                                          int newton_steps = 4);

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
void refineQuadraticFactors(const RealPolynomiald& p, std::vector<QuadraticFactor<double>>& factors,
                            int iterations = 3);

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
Result<NormPolynomialFactors<double>> normPolynomialQuadraticFactors(
    const RealPolynomiald& polynomial, const RootTolerances<double>& tolerances = {});

}  // namespace dqanim
