#pragma once
/// \file
/// The small-angle functions that make every exp/log/pow/Slerp formula in dqanim free of 0/0.
///
/// Each function is smooth at 0; below its threshold it switches to a truncated Taylor series.
/// The thresholds are chosen so that the first omitted term is below double rounding
/// (and far below float rounding) at the threshold, while the direct formula above the
/// threshold loses at most a few ulps. Both claims are tested in small_angle_test.cpp.

#include <cmath>

namespace dqanim {

/// sinc(x) = sin(x) / x, with sinc(0) = 1.
///
/// Below |x| < 1e-2: 1 − x²/6 + x⁴/120 − x⁶/5040; the first omitted term x⁸/362880 is
/// < 3e-22 there. Above it sin(x)/x has no cancellation, so it is accurate to an ulp or two.
template <class T>
T sinc(T x) {
  using std::abs;
  using std::sin;
  if (abs(x) < T(1e-2)) {
    const T x2 = x * x;
    return T(1) + x2 * (T(-1) / T(6) + x2 * (T(1) / T(120) + x2 * (T(-1) / T(5040))));
  }
  return sin(x) / x;
}

/// cosMinusSincOverX2(x) = (cos x − sinc x) / x², with the value −1/3 at 0.
///
/// It appears in the exponential of a dual vector (the dual part's component along the axis).
/// Below |x| < 0.1: −1/3 + x²/30 − x⁴/840 + x⁶/45360 − x⁸/3991680; the first omitted term
/// x¹⁰/518918400 is < 2e-19 there. Above it the numerator, about x²/3, has lost at most
/// 3ε/x² ≈ 7e-14 relative to cancellation, and the callers multiply the result by x², so the
/// absolute error they see stays at the ε level.
template <class T>
T cosMinusSincOverX2(T x) {
  using std::abs;
  using std::cos;
  const T x2 = x * x;
  if (abs(x) < T(0.1)) {
    return T(-1) / T(3) +
           x2 * (T(1) / T(30) +
                 x2 * (T(-1) / T(840) + x2 * (T(1) / T(45360) + x2 * (T(-1) / T(3991680)))));
  }
  return (cos(x) - sinc(x)) / x2;
}

}  // namespace dqanim
