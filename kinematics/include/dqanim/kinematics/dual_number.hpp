#pragma once
/// \file
/// Dual numbers a + εb with ε² = 0 (thesis §4.1).
///
/// A function of a dual number is its Taylor expansion cut after the linear term:
/// f(a + εb) = f(a) + ε b f′(a). That is what makes the dual angle θ + εd of a screw and the norm
/// of a dual quaternion dual numbers. The default value is 0 + ε0.
///
/// Example:
///
///     const DualNumberd x(0.5, 1.0);     // 0.5 + ε: the value and its derivative
///     const DualNumberd y = sin(x) * x;  // y.dual is d/dx (x sin x) at 0.5

#include <cmath>
#include <ostream>

#include "dqanim/common/assert.hpp"

namespace dqanim {

template <class T>
struct DualNumber {
  T real{0};  ///< a, the primal part
  T dual{0};  ///< b, the coefficient of ε

  DualNumber() = default;
  DualNumber(T real_part, T dual_part = T(0)) : real(real_part), dual(dual_part) {}

  DualNumber operator-() const { return {-real, -dual}; }
  DualNumber operator+(const DualNumber& o) const { return {real + o.real, dual + o.dual}; }
  DualNumber operator-(const DualNumber& o) const { return {real - o.real, dual - o.dual}; }
  /// (a + εb)(c + εd) = ac + ε(ad + bc).
  DualNumber operator*(const DualNumber& o) const {
    return {real * o.real, real * o.dual + dual * o.real};
  }
  /// (a + εb)/(c + εd) = a/c + ε(bc − ad)/c². Precondition: c ≠ 0.
  DualNumber operator/(const DualNumber& o) const {
    DQANIM_ASSERT(o.real != T(0),
                  "dqanim::DualNumber::operator/(): the divisor's real part is zero");
    return {real / o.real, (dual * o.real - real * o.dual) / (o.real * o.real)};
  }
  DualNumber& operator+=(const DualNumber& o) { return *this = *this + o; }
  DualNumber& operator-=(const DualNumber& o) { return *this = *this - o; }
  DualNumber& operator*=(const DualNumber& o) { return *this = *this * o; }
  DualNumber& operator/=(const DualNumber& o) { return *this = *this / o; }

  /// Exact equality of both parts.
  bool operator==(const DualNumber& o) const { return real == o.real && dual == o.dual; }

  /// The conjugate a − εb.
  DualNumber conjugated() const { return {real, -dual}; }
};

template <class T>
DualNumber<T> operator+(T s, const DualNumber<T>& x) {
  return DualNumber<T>(s) + x;
}
template <class T>
DualNumber<T> operator-(T s, const DualNumber<T>& x) {
  return DualNumber<T>(s) - x;
}
template <class T>
DualNumber<T> operator*(T s, const DualNumber<T>& x) {
  return {s * x.real, s * x.dual};
}

/// sqrt(a + εb) = sqrt(a) + ε b / (2 sqrt(a)). Precondition: a > 0 (at a = 0 the derivative is
/// infinite unless b = 0; sqrt(0 + ε0) = 0 is allowed).
template <class T>
DualNumber<T> sqrt(const DualNumber<T>& x) {
  using std::sqrt;
  if (x.real == T(0) && x.dual == T(0)) return {};
  DQANIM_ASSERT(x.real > T(0), "dqanim::sqrt(DualNumber): the real part is not positive");
  const T r = sqrt(x.real);
  return {r, x.dual / (T(2) * r)};
}

/// sin(a + εb) = sin a + ε b cos a.
template <class T>
DualNumber<T> sin(const DualNumber<T>& x) {
  using std::cos;
  using std::sin;
  return {sin(x.real), x.dual * cos(x.real)};
}

/// cos(a + εb) = cos a − ε b sin a.
template <class T>
DualNumber<T> cos(const DualNumber<T>& x) {
  using std::cos;
  using std::sin;
  return {cos(x.real), -x.dual * sin(x.real)};
}

/// tan(a + εb) = tan a + ε b / cos² a.
template <class T>
DualNumber<T> tan(const DualNumber<T>& x) {
  using std::cos;
  using std::tan;
  const T c = cos(x.real);
  return {tan(x.real), x.dual / (c * c)};
}

/// atan2(y, x) for dual y, x: atan2(y.a, x.a) + ε (x.a y.b − y.a x.b) / (x.a² + y.a²).
/// Precondition: not both real parts zero.
template <class T>
DualNumber<T> atan2(const DualNumber<T>& y, const DualNumber<T>& x) {
  using std::atan2;
  const T r2 = x.real * x.real + y.real * y.real;
  DQANIM_ASSERT(r2 > T(0), "dqanim::atan2(DualNumber): both real parts are zero");
  return {atan2(y.real, x.real), (x.real * y.dual - y.real * x.dual) / r2};
}

/// exp(a + εb) = e^a (1 + εb).
template <class T>
DualNumber<T> exp(const DualNumber<T>& x) {
  using std::exp;
  const T e = exp(x.real);
  return {e, e * x.dual};
}

/// log(a + εb) = log a + ε b / a. Precondition: a > 0.
template <class T>
DualNumber<T> log(const DualNumber<T>& x) {
  using std::log;
  DQANIM_ASSERT(x.real > T(0), "dqanim::log(DualNumber): the real part is not positive");
  return {log(x.real), x.dual / x.real};
}

template <class T>
std::ostream& operator<<(std::ostream& os, const DualNumber<T>& x) {
  return os << x.real << " + ε" << x.dual;
}

using DualNumberd = DualNumber<double>;

}  // namespace dqanim
