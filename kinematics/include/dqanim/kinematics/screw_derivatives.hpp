#pragma once
/// \file
/// The exponential of a curve in the Lie algebra with its first two derivatives, exactly (no
/// finite differences): what the analytic velocities and accelerations of every screw-based
/// interpolation (ScLerp, the C² spline, the cumulative B-spline) and the spline's C² solve need.
///
/// A curve ξ(σ) = A(σ) + εB(σ) of dual vectors is given by its value and first two derivatives at
/// one σ (a second-order jet); expWithDerivatives() returns X = exp ξ, dX/dσ and d²X/dσ². It
/// differentiates the closed form of exp (screw.hpp),
///   Q1 = C + A S,   Q2 = −(A·B) S + B S + A (A·B) G,   z = A·A,
///   C = cos √z,  S = sinc √z,  G = (cos √z − sinc √z)/z,
/// by the chain rule in z, with C′ = −S/2, C″ = −G/4, S′ = G/2, S″ = G′/2 and G′, G″ from
/// cosMinusSincOverX2Derivatives() (small_angle.hpp): smooth at A = 0, no branch for pure
/// translations.
///
/// Example:
///
///     // exp() of a dual vector with its first and second derivatives: the derivatives of an
///     // interpolated pose (KeyframeTrack and LieCubicSpline use it)
///     const DualQuaternionJet<double> x = expWithDerivatives(xi);

#include <cmath>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/screw.hpp"
#include "dqanim/kinematics/small_angle.hpp"

namespace dqanim {

/// A scalar function at a point with its first two derivatives: f, f′, f″ (a second-order jet;
/// products follow Leibniz: (fg)″ = f″g + 2f′g′ + fg″).
template <class T>
struct Jet2 {
  T value{};
  T first{};
  T second{};

  Jet2 operator+(const Jet2& o) const {
    return {value + o.value, first + o.first, second + o.second};
  }
  Jet2 operator-() const { return {-value, -first, -second}; }
  Jet2 operator*(const Jet2& o) const {
    return {value * o.value, first * o.value + value * o.first,
            second * o.value + T(2) * first * o.first + value * o.second};
  }
  /// f(z(σ)) from f(z), f′(z), f″(z): (f∘z)′ = f′ z′, (f∘z)″ = f″ z′² + f′ z″.
  static Jet2 compose(T f, T f1, T f2, const Jet2& z) {
    return {f, f1 * z.first, f2 * z.first * z.first + f1 * z.second};
  }
};

/// A 3-vector curve at a point with its first two derivatives.
template <class T>
struct VectorJet {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  Vector3 value = Vector3::Zero();
  Vector3 first = Vector3::Zero();
  Vector3 second = Vector3::Zero();

  /// a·b with its derivatives.
  Jet2<T> dot(const VectorJet& b) const {
    return {value.dot(b.value), first.dot(b.value) + value.dot(b.first),
            second.dot(b.value) + T(2) * first.dot(b.first) + value.dot(b.second)};
  }
  /// a s with its derivatives.
  VectorJet operator*(const Jet2<T>& s) const {
    return {value * s.value, first * s.value + value * s.first,
            second * s.value + T(2) * first * s.first + value * s.second};
  }
  VectorJet operator+(const VectorJet& o) const {
    return {value + o.value, first + o.first, second + o.second};
  }
};

/// A dual-vector curve ξ(σ) at a point: ξ, ξ′, ξ″.
template <class T>
struct DualVectorJet {
  DualVector<T> value;
  DualVector<T> first;
  DualVector<T> second;
};

/// A unit-dual-quaternion curve X(σ) at a point: X, X′, X″.
template <class T>
struct DualQuaternionJet {
  DualQuaternion<T> value;
  DualQuaternion<T> first = DualQuaternion<T>::zero();
  DualQuaternion<T> second = DualQuaternion<T>::zero();
};

/// exp ξ(σ) with its first two σ-derivatives (see the file comment for the formulas). The value
/// equals exp(ξ.value) of screw.hpp to rounding. Any dual vectors (|A| need not be below π).
template <class T>
DualQuaternionJet<T> expWithDerivatives(const DualVectorJet<T>& xi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const VectorJet<T> a{xi.value.primal, xi.first.primal, xi.second.primal};
  const VectorJet<T> b{xi.value.dual, xi.first.dual, xi.second.dual};
  const Jet2<T> z = a.dot(a);
  const Jet2<T> ab = a.dot(b);
  const T x = sqrt(z.value);
  const T cos_x = cos(x);
  const T sinc_x = sincFromSin(x, sin(x));
  const T g = cosMinusSincOverX2From(x, cos_x, sinc_x);
  const CosMinusSincOverX2Derivatives<T> dg = cosMinusSincOverX2Derivatives(x, sinc_x, g);
  // C′ = −S/2, C″ = −G/4;  S′ = G/2, S″ = G′/2
  const Jet2<T> c = Jet2<T>::compose(cos_x, -sinc_x / T(2), -g / T(4), z);
  const Jet2<T> s = Jet2<T>::compose(sinc_x, g / T(2), dg.first / T(2), z);
  const Jet2<T> gj = Jet2<T>::compose(g, dg.first, dg.second, z);
  // Q1 = C + A S,  Q2 = −(A·B) S + B S + A (A·B) G
  const VectorJet<T> q1 = a * s;
  const Jet2<T> w2 = -(ab * s);
  const VectorJet<T> q2 = b * s + a * (ab * gj);
  const auto dq = [](T w1, const auto& v1, T w2v, const auto& v2) {
    return DualQuaternion<T>(Quaternion<T>(w1, v1), Quaternion<T>(w2v, v2));
  };
  return {dq(c.value, q1.value, w2.value, q2.value), dq(c.first, q1.first, w2.first, q2.first),
          dq(c.second, q1.second, w2.second, q2.second)};
}

}  // namespace dqanim
