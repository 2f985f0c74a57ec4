#pragma once
/// \file
/// The small-angle functions that make every exp/log/pow/Slerp formula in dqanim free of 0/0.
///
/// Each function is smooth at 0; below its threshold it switches to a truncated Taylor series.
/// The thresholds are chosen so that the first omitted term is below double rounding
/// (and far below float rounding) at the threshold, while the direct formula above the
/// threshold loses at most a few ulps. Both claims are tested in small_angle_test.cpp.
///
/// Example:
///
///     const double s = sinc(x);  // sin(x)/x, its series below the threshold (1 at x = 0)

#include <cmath>

namespace dqanim {

/// sinc(x) from x and a known sin(x): sin_x / x, or below |x| < 1e-2 the series of sinc() (where
/// sin_x / x would be fine too, but the series is what sinc() promises near 0, bit for bit).
/// For callers that have sin(x) already (exp and log of dual quaternions): one transcendental
/// call fewer.
template <class T>
T sincFromSin(T x, T sin_x) {
  using std::abs;
  if (abs(x) < T(1e-2)) {
    const T x2 = x * x;
    return T(1) + x2 * (T(-1) / T(6) + x2 * (T(1) / T(120) + x2 * (T(-1) / T(5040))));
  }
  return sin_x / x;
}

/// sinc(x) = sin(x) / x, with sinc(0) = 1.
///
/// Below |x| < 1e-2: 1 − x²/6 + x⁴/120 − x⁶/5040; the first omitted term x⁸/362880 is
/// < 3e-22 there. Above it sin(x)/x has no cancellation, so it is accurate to an ulp or two.
template <class T>
T sinc(T x) {
  using std::abs;
  using std::sin;
  return sincFromSin(x, abs(x) < T(1e-2) ? T(0) : sin(x));
}

/// cosMinusSincOverX2(x) = (cos x − sinc x) / x², with the value −1/3 at 0.
///
/// It appears in the exponential of a dual vector (the dual part's component along the axis).
/// Below |x| < 0.1: −1/3 + x²/30 − x⁴/840 + x⁶/45360 − x⁸/3991680; the first omitted term
/// x¹⁰/518918400 is < 2e-19 there. Above it the numerator, about x²/3, has lost at most
/// 3ε/x² ≈ 7e-14 relative to cancellation, and the callers multiply the result by x², so the
/// absolute error they see stays at the ε level.
/// cosMinusSincOverX2(x) from x, cos(x) and sinc(x) already known (exp and log of dual
/// quaternions have them): the same series below |x| < 0.1, (cos_x − sinc_x) / x² above.
template <class T>
T cosMinusSincOverX2From(T x, T cos_x, T sinc_x) {
  using std::abs;
  const T x2 = x * x;
  if (abs(x) < T(0.1)) {
    return T(-1) / T(3) +
           x2 * (T(1) / T(30) +
                 x2 * (T(-1) / T(840) + x2 * (T(1) / T(45360) + x2 * (T(-1) / T(3991680)))));
  }
  return (cos_x - sinc_x) / x2;
}

template <class T>
T cosMinusSincOverX2(T x) {
  using std::abs;
  using std::cos;
  if (abs(x) < T(0.1)) return cosMinusSincOverX2From(x, T(0), T(0));
  return cosMinusSincOverX2From(x, cos(x), sinc(x));
}

/// The first two derivatives of G(z) = (cos √z − sinc √z) / z (cosMinusSincOverX2() as a
/// function of z = x²), which the second-order derivatives of exp(A + εB) need
/// (screw_derivatives.hpp). Written in z because exp depends on A through A·A only.
///
/// G(z) = Σ_k g_k z^k with g_k = (−1)^(k+1) (2k + 2) / (2k + 3)!, so
///   G′(z) = Σ_k k g_k z^(k−1)  (1/30 at 0),   G″(z) = Σ_k k (k − 1) g_k z^(k−2)  (−1/420 at 0).
/// Differentiating G = (C − S)/z with C′ = −S/2, S′ = G/2 (C = cos √z, S = sinc √z) gives the
/// closed forms used above the threshold:
///   G′ = −(S + 3G) / (2z),   G″ = −(G + 10 G′) / (4z).
/// Both cancel near z = 0 (the numerators are O(z)), G″ twice, so below |x| < 2 (z < 4) the
/// series is summed to k = 16: the first omitted term of G″ is below 1e-25 there. At z = 4 the
/// closed forms lose about 30 ulps of G″ to cancellation, fewer above; G″ only ever multiplies
/// squared velocities, so that stays at rounding level in the callers.
template <class T>
struct CosMinusSincOverX2Derivatives {
  T first;   ///< G′(z)
  T second;  ///< G″(z)
};

/// G′(x²) and G″(x²) from x, sinc x and G(x²) = cosMinusSincOverX2From(x, cos x, sinc x).
template <class T>
CosMinusSincOverX2Derivatives<T> cosMinusSincOverX2Derivatives(T x, T sinc_x, T g) {
  using std::abs;
  const T z = x * x;
  if (abs(x) < T(2)) {
    // Horner from k = 16 down; g_k from g_{k−1}: the ratio is −1 / (2k (2k + 3)).
    constexpr int kTerms = 16;
    T coefficient[kTerms + 1];
    coefficient[0] = T(-1) / T(3);
    for (int k = 1; k <= kTerms; ++k) {
      coefficient[k] = -coefficient[k - 1] / (T(2 * k) * T(2 * k + 3));
    }
    T first = T(0), second = T(0);
    for (int k = kTerms; k >= 1; --k) first = first * z + T(k) * coefficient[k];
    for (int k = kTerms; k >= 2; --k) second = second * z + T(k * (k - 1)) * coefficient[k];
    return {first, second};
  }
  // G′ = −(S + 3G)/(2z),  G″ = −(G + 10 G′)/(4z)
  const T first = -(sinc_x + T(3) * g) / (T(2) * z);
  return {first, -(g + T(10) * first) / (T(4) * z)};
}

}  // namespace dqanim
