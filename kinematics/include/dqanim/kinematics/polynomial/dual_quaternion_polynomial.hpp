#pragma once
/// \file
/// Polynomials in t with dual quaternion coefficients (thesis §6.1, Def. 6.1–6.9, Lemma 6.16, 6.17).
///
/// P(t) = Σ_{i=0}^{n} A_i t^i with A_i ∈ DH, stored ascending (A_0 first). The indeterminate t
/// commutes with every coefficient, so (A t^i)(B t^j) = AB t^{i+j} while AB ≠ BA in general.
/// Class invariant: at least one coefficient (the zero polynomial is {0}); the stored degree is
/// the number of coefficients minus one (trailing zeros are kept; see trimmed()).
///
/// What is here: +, −, ×, scalar ×, the conjugate P* = Σ A_i* t^i (Def. 6.3), the norm polynomial
/// PP* (Def. 6.4) as a real polynomial plus the Study residual (its dual part, which is zero
/// exactly for motion polynomials, Def. 6.6), primal and dual parts (Def. 6.9), monic
/// normalization A_n⁻¹ P, right division with remainder by a monic polynomial (Lemma 6.16), right
/// evaluation P(H) = Σ A_i H^i (Lemma 6.17) and the product of linear factors (t − H_1)⋯(t − H_n).
///
/// Example:
///
///     // C = (t − h1)(t − h2) from two rotation quaternions h1, h2 (DualQuaterniond):
///     const std::vector<DualQuaterniond> h = {h1, h2};
///     const DualQuaternionPolynomiald c = DualQuaternionPolynomiald::fromLinearFactors(h);

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <ostream>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/polynomial/real_polynomial.hpp"

namespace dqanim {

template <class T>
class DualQuaternionPolynomial;

/// 2^k Q, entry by entry with std::ldexp: exact unless an entry leaves the range of T (overflow
/// to ±∞, or underflow into the subnormals or to zero). Every arithmetic operation commutes with
/// such a scaling, so code that scales its operands by powers of two computes the same digits.
template <class T>
DualQuaternion<T> scaledByPowerOfTwo(const DualQuaternion<T>& q, int k) {
  return DualQuaternion<T>::fromCoefficients(
      q.coefficients().unaryExpr([k](T x) { return static_cast<T>(std::ldexp(x, k)); }));
}

/// The binary exponent e of the largest |entry| of q's primal part (2^e ≤ max |q1_c| < 2^(e+1)),
/// or of the whole q when the primal part is zero; 0 for q = 0.
template <class T>
int largestExponent(const DualQuaternion<T>& q) {
  T m = q.primal().coefficients().cwiseAbs().maxCoeff();
  if (m == T(0)) m = q.coefficients().cwiseAbs().maxCoeff();
  return m == T(0) ? 0 : static_cast<int>(std::ilogb(m));
}

/// Q⁻¹ (Trditev 4.5) computed on 2^(−e) Q with e = largestExponent(Q), then scaled back: the same
/// digits as Q.inverted() wherever that is representable, and no spurious "zero primal part" when
/// |Q1|² underflows (|Q1| below about 1e-154). Precondition: Q1 ≠ 0. The result may overflow (a
/// primal part tiny against the dual part); callers check it is finite.
template <class T>
DualQuaternion<T> invertedScaled(const DualQuaternion<T>& q) {
  const int e = largestExponent(q);
  return scaledByPowerOfTwo(scaledByPowerOfTwo(q, -e).inverted(), -e);
}

/// The norm polynomial PP* = N + ε D of a dual quaternion polynomial: N is real (the primal part,
/// Σ over i+j=k of ⟨B_i, B_j⟩-type sums, i.e. |Primar(P)(t)|²) and D is the Study residual
/// polynomial, zero exactly when P lies on the Study quadric (Def. 6.5, 6.6).
template <class T>
struct NormPolynomial {
  RealPolynomial<T> real;  ///< the real polynomial N(t) = Primar(P)(t) Primar(P)(t)*
  RealPolynomial<T> dual;  ///< the residual D(t) = Primar(P) Dual(P)* + Dual(P) Primar(P)*

  /// max |D_i| / max |N_i|: the Study residual relative to the norm (∞ when N = 0).
  T relativeResidual() const {
    const T n = real.maxAbsCoefficient();
    const T d = dual.maxAbsCoefficient();
    if (n == T(0)) return d == T(0) ? T(0) : std::numeric_limits<T>::infinity();
    return d / n;
  }
};

/// Quotient and remainder of a right division P = Q D + R, deg R < deg D (Lemma 6.16).
template <class T>
struct RightDivision {
  DualQuaternionPolynomial<T> quotient;
  DualQuaternionPolynomial<T> remainder;
};

template <class T>
class DualQuaternionPolynomial {
 public:
  using Scalar = T;
  using DQ = DualQuaternion<T>;
  using Quat = Quaternion<T>;

  /// The zero polynomial {0}.
  DualQuaternionPolynomial() : c_(1, DQ::zero()) {}
  /// A_0 + A_1 t + … (ascending). An empty list is the zero polynomial.
  explicit DualQuaternionPolynomial(std::vector<DQ> coefficients) : c_(std::move(coefficients)) {
    if (c_.empty()) c_.push_back(DQ::zero());
  }
  /// The constant polynomial A.
  static DualQuaternionPolynomial constant(const DQ& a) { return DualQuaternionPolynomial({a}); }
  /// The polynomial t.
  static DualQuaternionPolynomial t() { return DualQuaternionPolynomial({DQ::zero(), DQ()}); }
  /// The real polynomial p embedded (each coefficient c becomes c + 0i + 0j + 0k + ε0).
  static DualQuaternionPolynomial fromReal(const RealPolynomial<T>& p) {
    std::vector<DQ> c;
    c.reserve(p.coefficients().size());
    for (T x : p.coefficients()) c.emplace_back(Quat::real(x), Quat::zero());
    return DualQuaternionPolynomial(std::move(c));
  }
  /// (t − H_1)(t − H_2)⋯(t − H_n), expanded; the constant 1 for an empty list.
  ///
  /// Built from the right by S ← (t − H_i) S, i.e. t S − H_i S, one left multiplication by a
  /// dual quaternion per factor: n² / 2 products in all.
  static DualQuaternionPolynomial fromLinearFactors(std::span<const DQ> factors) {
    std::vector<DQ> s{DQ()};
    for (std::size_t i = factors.size(); i-- > 0;) s = multiplyLinearFromLeft(factors[i], s);
    return DualQuaternionPolynomial(std::move(s));
  }

  /// The stored degree (number of coefficients − 1).
  int degree() const { return static_cast<int>(c_.size()) - 1; }
  const std::vector<DQ>& coefficients() const { return c_; }
  const DQ& operator[](std::size_t i) const { return c_[i]; }
  /// A_n, the coefficient of the highest stored power.
  const DQ& leading() const { return c_.back(); }

  /// Without trailing coefficients whose 8 entries are all of absolute value ≤ tolerance.
  DualQuaternionPolynomial trimmed(T tolerance = T(0)) const {
    std::vector<DQ> c = c_;
    while (c.size() > 1 && c.back().coefficients().cwiseAbs().maxCoeff() <= tolerance) c.pop_back();
    return DualQuaternionPolynomial(std::move(c));
  }

  DualQuaternionPolynomial operator+(const DualQuaternionPolynomial& o) const {
    std::vector<DQ> c(std::max(c_.size(), o.c_.size()), DQ::zero());
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (i < c_.size()) c[i] += c_[i];
      if (i < o.c_.size()) c[i] += o.c_[i];
    }
    return DualQuaternionPolynomial(std::move(c));
  }
  DualQuaternionPolynomial operator-() const { return *this * T(-1); }
  DualQuaternionPolynomial operator-(const DualQuaternionPolynomial& o) const {
    return *this + (-o);
  }
  DualQuaternionPolynomial operator*(T s) const {
    std::vector<DQ> c = c_;
    for (DQ& a : c) a *= s;
    return DualQuaternionPolynomial(std::move(c));
  }
  friend DualQuaternionPolynomial operator*(T s, const DualQuaternionPolynomial& p) {
    return p * s;
  }
  /// (Σ A_i t^i)(Σ B_j t^j) = Σ_k (Σ_{i+j=k} A_i B_j) t^k: the order of each product A_i B_j is kept.
  DualQuaternionPolynomial operator*(const DualQuaternionPolynomial& o) const {
    std::vector<DQ> c(c_.size() + o.c_.size() - 1, DQ::zero());
    for (std::size_t i = 0; i < c_.size(); ++i)
      for (std::size_t j = 0; j < o.c_.size(); ++j) c[i + j] += c_[i] * o.c_[j];
    return DualQuaternionPolynomial(std::move(c));
  }
  /// A P (left multiplication of every coefficient by A).
  friend DualQuaternionPolynomial operator*(const DQ& a, const DualQuaternionPolynomial& p) {
    std::vector<DQ> c = p.c_;
    for (DQ& x : c) x = a * x;
    return DualQuaternionPolynomial(std::move(c));
  }
  /// P A (right multiplication of every coefficient by A).
  DualQuaternionPolynomial operator*(const DQ& a) const {
    std::vector<DQ> c = c_;
    for (DQ& x : c) x = x * a;
    return DualQuaternionPolynomial(std::move(c));
  }

  /// P* = Σ A_i* t^i (Def. 6.3, type I conjugate of each coefficient): (PQ)* = Q* P*.
  DualQuaternionPolynomial conjugated() const {
    std::vector<DQ> c = c_;
    for (DQ& a : c) a = a.conjugated();
    return DualQuaternionPolynomial(std::move(c));
  }

  /// The norm polynomial PP* (Def. 6.4) split into its real part N and Study residual D.
  ///
  /// The coefficient of t^k in PP* is Σ_{i+j=k} A_i A_j*; the vector parts cancel in pairs (the
  /// (i, j) and (j, i) terms are conjugate), leaving the dual number Σ_{i+j=k} ⟨B_i, B_j⟩ +
  /// ε Σ_{i+j=k} (⟨B_i, C_j⟩ + ⟨C_i, B_j⟩) with A_i = B_i + ε C_i and ⟨·,·⟩ the dot product in ℝ⁴.
  /// Computed that way (symmetric dot products), so N is exactly symmetric in rounding too.
  NormPolynomial<T> normPolynomial() const {
    const std::size_t m = c_.size();
    std::vector<T> n(2 * m - 1, T(0)), d(2 * m - 1, T(0));
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t j = 0; j < m; ++j) {
        n[i + j] += c_[i].primal().dot(c_[j].primal());
        d[i + j] += c_[i].primal().dot(c_[j].dual()) + c_[i].dual().dot(c_[j].primal());
      }
    }
    return {RealPolynomial<T>(std::move(n)), RealPolynomial<T>(std::move(d))};
  }

  /// Primar(P) = Σ B_i t^i (Def. 6.9), as a dual quaternion polynomial with zero dual parts.
  DualQuaternionPolynomial primalPart() const {
    std::vector<DQ> c = c_;
    for (DQ& a : c) a = DQ(a.primal(), Quat::zero());
    return DualQuaternionPolynomial(std::move(c));
  }
  /// Dual(P) = Σ C_i t^i (Def. 6.9): the coefficients of ε, as a polynomial with zero dual parts.
  DualQuaternionPolynomial dualPart() const {
    std::vector<DQ> c = c_;
    for (DQ& a : c) a = DQ(a.dual(), Quat::zero());
    return DualQuaternionPolynomial(std::move(c));
  }

  /// Whether the leading coefficient is invertible in DH, i.e. its primal part is non-zero
  /// (Trditev 4.5; the zero divisors are exactly ε Q2). Tested entry by entry, so a primal part
  /// whose squared norm underflows still counts as non-zero.
  bool hasInvertibleLeading() const {
    return c_.back().primal().coefficients().cwiseAbs().maxCoeff() > T(0);
  }
  /// Whether all 8 entries of every coefficient are finite.
  bool allFinite() const {
    return std::all_of(c_.begin(), c_.end(),
                       [](const DQ& a) { return a.coefficients().allFinite(); });
  }

  /// A_n⁻¹ P: the monic polynomial parametrizing the same motion (Def. 6.7, §6.1).
  ///
  /// Refused (an Error naming the reason) when A_n's primal part is zero, since then A_n has no
  /// inverse (Trditev 4.5). The leading coefficient of the result is set to exactly 1 + ε0. A_n⁻¹
  /// is computed by invertedScaled(), so a tiny A_n is inverted without underflow; the result
  /// can still overflow when the other coefficients are too large against A_n (see allFinite()).
  Result<DualQuaternionPolynomial> monic() const {
    if (!hasInvertibleLeading()) {
      return Error{"the leading coefficient A_" + std::to_string(degree()) +
                   " has a zero primal part, so it is not invertible and the polynomial cannot be "
                   "made monic"};
    }
    const DQ inv = invertedScaled(c_.back());
    std::vector<DQ> c = c_;
    for (DQ& a : c) a = inv * a;
    c.back() = DQ();
    return DualQuaternionPolynomial(std::move(c));
  }

  /// Right division P = Q D + R with deg R < deg D by a monic D (Lemma 6.16).
  ///
  /// Long division from the top: while deg P ≥ m = deg D, the leading term A t^k is removed by
  /// subtracting (A t^{k−m}) D, whose leading term is A t^k because D is monic. Precondition: D's
  /// leading coefficient is exactly 1 + ε0 (call monic() first). For a real D the division is also
  /// a left division (real polynomials commute with everything). Sibling: rightDivideByReal().
  RightDivision<T> rightDivide(const DualQuaternionPolynomial& divisor) const {
    DQANIM_ASSERT(divisor.leading() == DQ(),
                  "dqanim::DualQuaternionPolynomial::rightDivide(): the divisor is not monic");
    const int m = divisor.degree();
    std::vector<DQ> r = c_;
    if (degree() < m) return {DualQuaternionPolynomial(), *this};
    std::vector<DQ> q(static_cast<std::size_t>(degree() - m + 1), DQ::zero());
    for (int k = degree(); k >= m; --k) {
      const DQ a = r[static_cast<std::size_t>(k)];
      q[static_cast<std::size_t>(k - m)] = a;
      // r ← r − (a t^{k−m}) D.
      for (int j = 0; j <= m; ++j) {
        r[static_cast<std::size_t>(k - m + j)] -= a * divisor.c_[static_cast<std::size_t>(j)];
      }
    }
    r.resize(static_cast<std::size_t>(std::max(m, 1)));
    return {DualQuaternionPolynomial(std::move(q)), DualQuaternionPolynomial(std::move(r))};
  }

  /// Right division by a monic real polynomial M (coefficients real, leading 1): P = Q M + R.
  ///
  /// The same long division as rightDivide() with real multipliers (8 multiplications per term
  /// instead of a dual quaternion product). Precondition: M's leading coefficient is exactly 1.
  RightDivision<T> rightDivideByReal(const RealPolynomial<T>& divisor) const {
    DQANIM_ASSERT(
        divisor.leading() == T(1),
        "dqanim::DualQuaternionPolynomial::rightDivideByReal(): the divisor is not monic");
    const int m = divisor.degree();
    if (degree() < m) return {DualQuaternionPolynomial(), *this};
    std::vector<DQ> r = c_;
    std::vector<DQ> q(static_cast<std::size_t>(degree() - m + 1), DQ::zero());
    for (int k = degree(); k >= m; --k) {
      const DQ a = r[static_cast<std::size_t>(k)];
      q[static_cast<std::size_t>(k - m)] = a;
      for (int j = 0; j <= m; ++j) {
        r[static_cast<std::size_t>(k - m + j)] -= a * divisor[static_cast<std::size_t>(j)];
      }
    }
    r.resize(static_cast<std::size_t>(std::max(m, 1)));
    return {DualQuaternionPolynomial(std::move(q)), DualQuaternionPolynomial(std::move(r))};
  }

  /// Right evaluation P(H) = Σ A_i H^i (Lemma 6.17): H stands to the right of each coefficient.
  ///
  /// Horner's rule in the right-handed form P(H) = ((A_n H + A_{n−1}) H + …) H + A_0, valid because
  /// Σ A_i H^i = (Σ_{i≥1} A_i H^{i−1}) H + A_0. (t − H) is a right factor of P iff P(H) = 0.
  DQ evaluateRight(const DQ& h) const {
    DQ r = c_.back();
    for (std::size_t i = c_.size() - 1; i-- > 0;) r = r * h + c_[i];
    return r;
  }
  /// P(t) at a real t: Σ A_i t^i (real t commutes, so left and right evaluation agree).
  DQ operator()(T t) const {
    DQ r = c_.back();
    for (std::size_t i = c_.size() - 1; i-- > 0;) r = r * t + c_[i];
    return r;
  }
  /// The homogeneous value Σ A_i a^i b^{n−i}, equal to b^n P(a/b) for b ≠ 0 and to a^n A_n for
  /// b = 0 (the point t = ∞ of the projective line).
  DQ evaluateHomogeneous(T a, T b) const {
    // Horner in (a, b): r ← r a + A_i b^{n−i}, accumulated as r ← r·a + A_i·b^{n−i}.
    DQ r = c_.back();
    T b_power(1);
    for (std::size_t i = c_.size() - 1; i-- > 0;) {
      b_power *= b;
      r = r * a + c_[i] * b_power;
    }
    return r;
  }

  /// max over coefficients of the largest absolute entry: the scale of relative coefficient errors.
  T maxAbsCoefficient() const {
    T m(0);
    for (const DQ& a : c_) m = std::max(m, a.coefficients().cwiseAbs().maxCoeff());
    return m;
  }
  /// Whether the two polynomials agree coefficient-wise to `tolerance` (missing coefficients are 0).
  bool isApprox(const DualQuaternionPolynomial& o, T tolerance) const {
    return maxCoefficientDifference(o) <= tolerance;
  }
  /// max_i ‖A_i − B_i‖∞ over the 8 entries (missing coefficients count as 0).
  T maxCoefficientDifference(const DualQuaternionPolynomial& o) const {
    T m(0);
    for (std::size_t i = 0; i < std::max(c_.size(), o.c_.size()); ++i) {
      const DQ a = i < c_.size() ? c_[i] : DQ::zero();
      const DQ b = i < o.c_.size() ? o.c_[i] : DQ::zero();
      m = std::max(m, (a.coefficients() - b.coefficients()).cwiseAbs().maxCoeff());
    }
    return m;
  }

  /// (t − H) S for S given by its coefficients: coefficient k is S_{k−1} − H S_k.
  static std::vector<DQ> multiplyLinearFromLeft(const DQ& h, const std::vector<DQ>& s) {
    std::vector<DQ> r(s.size() + 1, DQ::zero());
    for (std::size_t k = 0; k < s.size(); ++k) {
      r[k + 1] += s[k];
      r[k] -= h * s[k];
    }
    return r;
  }

 private:
  std::vector<DQ> c_;
};

template <class T>
std::ostream& operator<<(std::ostream& os, const DualQuaternionPolynomial<T>& p) {
  for (int i = p.degree(); i >= 0; --i) {
    os << "(" << p[static_cast<std::size_t>(i)] << ") t^" << i << (i > 0 ? " + " : "");
  }
  return os;
}

using DualQuaternionPolynomiald = DualQuaternionPolynomial<double>;

}  // namespace dqanim
