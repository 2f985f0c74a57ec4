#pragma once
/// \file
/// A user's motion polynomial brought into the range where floating point can analyse it, by
/// exact changes that keep the motion (docs/motion-polynomials.md, "Normalisation").
///
/// Two changes leave every pose of P unchanged: a non-zero real factor, P ↦ cP (the pose is
/// P(t)/|P1(t)| after Study projection, Trditev 6.11), and a change of parameter t = s·u,
/// P(t) = P(s u), which only renames the parameter. With c and s powers of two both are exact in
/// binary floating point (every operation commutes with them, barring overflow and underflow).
/// normalizeMotionPolynomial() uses them so that no intermediate value of the analysis overflows
/// or underflows: without it, t + 1e155 i has the norm polynomial t² + 1e310 (∞ in double), and
/// Example 6.24 × 1e-300 a leading coefficient whose squared norm is 0.
///
/// Steps:
///  1. every entry must be finite (a "factors" input expanded in floating point can overflow);
///  2. exactly zero leading coefficients are dropped (0·t^m adds nothing; the degree is what is
///     left);
///  3. change of parameter: with l_i = log2 ‖Primar A_i‖∞ − log2 ‖Primar A_n‖∞ (the sizes of the
///     monic polynomial's primal coefficients, which alone decide the norm polynomial), the roots'
///     geometric mean modulus is about 2^ρ, ρ = l_0 / n (Fujiwara's bound max_{i<n} l_i / (n − i)
///     when A_0 has a zero primal part), and the norm polynomial's coefficient of t^k is at most
///     about 2^{L_k}, L_k = max_{i+j=k} (l_i + l_j). When ρ < −kMaxUnscaledRootExponent (small
///     roots, for which RootTolerances, relative to max(1, |z|), would be absolute) or some
///     |L_k| > kMaxUnscaledNormExponent (overflow or underflow), the parameter is scaled,
///     t = 2^σ u with σ = round(ρ), so that the roots in u have moduli near 1 (where the root
///     finder balances its companion matrix anyway). Otherwise σ = 0 and the input's digits are
///     kept exactly;
///  4. every coefficient is multiplied by 2^{−E}, E chosen so that the largest primal entry lies
///     in [1/2, 1) (the primal parts are squared by the norm polynomial; the dual parts only meet
///     primal ones).
/// The result is R(u) = Σ 2^{σ(i−n)−E} A_i u^i = 2^{−E−nσ} P(2^σ u): P(t) and R(t/2^σ) are the
/// same pose for every t, and P's factors H_i are 2^σ times R's.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/polynomial/dual_quaternion_polynomial.hpp"

namespace dqanim {

/// The largest estimated |log2| of a norm polynomial coefficient, |L_k| (see the file comment),
/// left without a change of parameter. The norm polynomial's coefficients then lie within about
/// 2^±256, the root finder's |N(z)|² within 2^±512 and its scale sums Σ|c_i||z|^i within 2^±270:
/// far inside double's 2^±1022, so nothing overflows or underflows.
inline constexpr int kMaxUnscaledNormExponent = 256;
/// The largest −ρ (ρ = log2 of the roots' geometric mean modulus) left without a change of
/// parameter. The root tolerances are relative to max(1, |z|), i.e. absolute for small roots:
/// without the change, t − 1e-32 H (a rotation, |H| ≈ 1) would have a "real root" and be refused,
/// while t − H is fine; in u = t / 2^σ both are the same polynomial. Roots down to 2^-8 ≈ 0.004
/// are analysed exactly as given (there RootTolerances::real, 1e-6, is still below 3e-4 of their
/// size; the change of parameter is exact, but the root finder's own scaling is not a power of
/// two, so it would change the last digits of ordinary results). Large roots need no change unless
/// the norm polynomial leaves the range (kMaxUnscaledNormExponent): their tolerances are relative.
inline constexpr int kMaxUnscaledRootExponent = 8;

/// A motion polynomial after normalizeMotionPolynomial().
template <class T>
struct NormalizedMotionPolynomial {
  /// R(u) = 2^{−E−nσ} P(2^σ u), without zero leading coefficients (the zero polynomial is {0}).
  DualQuaternionPolynomial<T> polynomial;
  /// E: the coefficients of P were multiplied by 2^{−E} (besides the parameter's powers).
  int coefficient_exponent = 0;
  /// σ: the parameter of `polynomial` is u = t / 2^σ (0: the input's own parameter).
  int parameter_exponent = 0;
  /// How many zero leading coefficients of the input were dropped.
  int dropped_leading = 0;

  /// The parameter t of the input for a parameter u of `polynomial`: t = 2^σ u (exact).
  T inputParameter(T u) const { return std::ldexp(u, parameter_exponent); }
  /// The parameter u of `polynomial` for a parameter t of the input: u = t / 2^σ (exact).
  T scaledParameter(T t) const { return std::ldexp(t, -parameter_exponent); }
};

/// Normalises P (steps in the file comment). Errors: an entry that is not finite, and dual parts
/// so much larger than the primal ones that scaling the primal parts to 1 overflows them. The
/// zero polynomial and a leading coefficient with zero primal part are returned as they are
/// (scaled): analyzeMotionPolynomial() refuses them with its own messages.
template <class T>
Result<NormalizedMotionPolynomial<T>> normalizeMotionPolynomial(
    const DualQuaternionPolynomial<T>& input) {
  using std::abs;
  for (std::size_t k = 0; k < input.coefficients().size(); ++k) {
    if (!input[k].coefficients().allFinite()) {
      return Error{"the coefficient of t^" + std::to_string(k) +
                   " is not finite (beyond the range of floating point)"};
    }
  }
  NormalizedMotionPolynomial<T> out;
  const DualQuaternionPolynomial<T> p = input.trimmed();
  out.dropped_leading = input.degree() - p.degree();
  const int n = p.degree();
  const auto primalMax = [&p](int i) {
    return p[static_cast<std::size_t>(i)].primal().coefficients().cwiseAbs().maxCoeff();
  };
  // Step 3: the sizes l_i of the monic polynomial's primal coefficients (log2, −∞ for zero), the
  // estimated sizes L_k of the norm polynomial's coefficients, and the change of parameter.
  const T lead = primalMax(n);
  if (n >= 1 && lead > T(0)) {
    constexpr T kMinusInfinity = -std::numeric_limits<T>::infinity();
    std::vector<T> l(static_cast<std::size_t>(n) + 1, kMinusInfinity);
    for (int i = 0; i <= n; ++i) {
      const T m = primalMax(i);
      if (m > T(0)) l[static_cast<std::size_t>(i)] = std::log2(m) - std::log2(lead);
    }
    T extreme(0);  // max_k |L_k| over the non-zero coefficients
    for (int k = 0; k <= 2 * n; ++k) {
      T lk = kMinusInfinity;
      for (int i = std::max(0, k - n); i <= std::min(k, n); ++i) {
        lk = std::max(lk, l[static_cast<std::size_t>(i)] + l[static_cast<std::size_t>(k - i)]);
      }
      if (lk > kMinusInfinity) extreme = std::max(extreme, abs(lk));
    }
    T rho = l[0] / T(n);  // the geometric mean of the root moduli (log2)
    if (!(rho > kMinusInfinity)) {
      rho = kMinusInfinity;  // A_0 has a zero primal part: Fujiwara's bound instead
      for (int i = 0; i < n; ++i) rho = std::max(rho, l[static_cast<std::size_t>(i)] / T(n - i));
    }
    if (std::isfinite(rho) &&
        (rho < -T(kMaxUnscaledRootExponent) || extreme > T(kMaxUnscaledNormExponent))) {
      out.parameter_exponent = static_cast<int>(std::lround(rho));
    }
  }
  const int sigma = out.parameter_exponent;
  // Step 4: E from the largest primal entry after the change of parameter (from the whole
  // coefficients when every primal part is zero; such a polynomial is refused later anyway).
  bool any_primal = false;
  for (int i = 0; i <= n; ++i) any_primal = any_primal || primalMax(i) > T(0);
  bool any = false;
  int e = std::numeric_limits<int>::min();
  for (int i = 0; i <= n; ++i) {
    const DualQuaternion<T>& a = p[static_cast<std::size_t>(i)];
    const T m = any_primal ? primalMax(i) : a.coefficients().cwiseAbs().maxCoeff();
    if (m == T(0)) continue;
    any = true;
    e = std::max(e, static_cast<int>(std::ilogb(m)) + sigma * (i - n));
  }
  out.coefficient_exponent = any ? e + 1 : 0;
  std::vector<DualQuaternion<T>> r;
  r.reserve(p.coefficients().size());
  for (int i = 0; i <= n; ++i) {
    r.push_back(scaledByPowerOfTwo(p[static_cast<std::size_t>(i)],
                                   sigma * (i - n) - out.coefficient_exponent));
  }
  out.polynomial = DualQuaternionPolynomial<T>(std::move(r));
  if (!out.polynomial.allFinite()) {
    return Error{
        "the dual parts of the coefficients exceed their primal parts by more than the range of "
        "floating point"};
  }
  if (lead > T(0) && !out.polynomial.hasInvertibleLeading()) {
    return Error{"the primal part of the leading coefficient A_" + std::to_string(n) +
                 " is smaller than the largest coefficient by more than the range of floating "
                 "point, so the polynomial cannot be made monic"};
  }
  return out;
}

}  // namespace dqanim
