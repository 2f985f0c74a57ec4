#pragma once
/// \file
/// Screw parameters, logarithm, exponential and powers of unit dual quaternions (thesis §5.4).
///
/// Every unit dual quaternion is a screw motion (Chasles; Trditev 5.32):
///   Q = cos(θ̂/2) + Û sin(θ̂/2),  dual angle θ̂ = θ + ε d,  dual axis Û = u + ε m,
/// with θ the rotation angle, d the slide along the axis, u the unit axis direction and
/// m = c × u its moment (c any point of the axis; u·m = 0, m is not a unit vector). Expanded:
///   Q1 = cos(θ/2) + u sin(θ/2),
///   Q2 = −(d/2) sin(θ/2) + m sin(θ/2) + u (d/2) cos(θ/2).
/// The logarithm is the dual vector (θ̂/2) Û = A + εB with A = (θ/2) u, B = (d/2) u + (θ/2) m.
///
/// The formulas here are written in A and B, not u and m, because A and B are smooth everywhere
/// (a pure translation is A = 0, B = t/2) while u and m are not; the only small-angle functions
/// needed are sinc() and cosMinusSincOverX2() (small_angle.hpp), so no pure-translation branch
/// is needed in exp/pow, and ScLerp of nearly equal keys keeps full accuracy.
///
/// Example:
///
///     const Screw<double> s = toScrew(pose);              // axis, angle θ and slide d
///     const DualQuaterniond again = fromScrew(s);         // pose (up to sign)
///     const DualQuaterniond third = pow(pose, 1.0 / 3);   // a third of the screw motion

#include <cmath>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/small_angle.hpp"

namespace dqanim {

/// The screw parameters of a rigid motion.
template <class T>
struct Screw {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  Vector3 direction = Vector3::UnitX();  ///< u, unit
  Vector3 moment = Vector3::Zero();      ///< m = c × u for any point c of the axis; u·m = 0
  T angle = T(0);                        ///< θ, the rotation about the axis (radians)
  T slide = T(0);                        ///< d, the translation along the axis

  /// The point of the axis nearest the origin: u × m (since m = c × u and u·u = 1).
  Vector3 pointOnAxis() const { return direction.cross(moment); }
};

/// A dual vector A + εB: the logarithm of a unit dual quaternion (a pure dual quaternion).
template <class T>
struct DualVector {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  Vector3 primal = Vector3::Zero();  ///< A = (θ/2) u
  Vector3 dual = Vector3::Zero();    ///< B = (d/2) u + (θ/2) m

  DualVector operator*(T s) const { return {primal * s, dual * s}; }
};

/// exp(A + εB) for a dual vector: the unit dual quaternion of the screw with θ/2 = |A|.
///
/// With a = |A|:  Q1 = cos a + A sinc a,
///                Q2 = −(A·B) sinc a + B sinc a + A (A·B) (cos a − sinc a)/a².
/// (Substituting A = a u, B = (d/2) u + a m gives the screw form above.) Smooth at A = 0, where
/// it is the translation 1 + εB. Sibling: log().
namespace detail {
/// exp(x) with a = |x.primal| already known (pow() knows it from the log).
template <class T>
DualQuaternion<T> expWithHalfAngle(const DualVector<T>& x, T a) {
  using std::cos;
  using std::sin;
  // cos a and sin a once (the compiler fuses them into one sincos); sinc and the cos − sinc term
  // from them, rather than from calls of their own.
  const T c = cos(a);
  const T s = sincFromSin(a, sin(a));
  const T ab = x.primal.dot(x.dual);
  return DualQuaternion<T>(
      Quaternion<T>(c, x.primal * s),
      Quaternion<T>(-ab * s, x.dual * s + x.primal * (ab * cosMinusSincOverX2From(a, c, s))));
}
}  // namespace detail

template <class T>
DualQuaternion<T> exp(const DualVector<T>& x) {
  return detail::expWithHalfAngle(x, x.primal.norm());
}

/// log Q = (θ̂/2) Û = A + εB for a unit dual quaternion Q  (Trditev 5.32).
///
/// A = log Q1 (see log(Quaternion)); with a = |A|:
///   A·B = (A·q2) cos a − w2 a sin a        (= a d/2, exact for unit Q),
///   B   = (q2 − A (A·B) (cos a − sinc a)/a²) / sinc a,
/// where Q2 = w2 + q2. Both are smooth for a ∈ [0, π). Corner case Q1 = −1 (a rotation by 2π,
/// which has no defined axis): the axis is taken along the translation, through the origin,
/// so A = π u with u = −q2/|q2| and B = −q2 (x axis and B = 0 for Q = −1 exactly). Near that
/// point (θ → 2π) the logarithm is ill-conditioned by nature. Precondition: Q is unit.
/// Sibling: exp().
namespace detail {
/// log Q, and |A| = θ/2 into `a` (for pow()).
template <class T>
DualVector<T> logAndHalfAngle(const DualQuaternion<T>& q, T& a_out) {
  using std::cos;
  using std::sin;
  using Vector3 = typename DualQuaternion<T>::Vector3;
  const Quaternion<T>& p = q.primal();
  const Quaternion<T>& d = q.dual();
  if (p.w() < T(0) && p.vec().squaredNorm() == T(0)) {
    const T n = d.vec().norm();
    const Vector3 u = n > T(0) ? Vector3(-d.vec() / n) : Vector3(Vector3::UnitX());
    a_out = T(EIGEN_PI);
    return {u * T(EIGEN_PI), -d.vec()};
  }
  // A = log Q1 = q1 · a/|q1| with a = atan2(|q1|, w1) (log(Quaternion), written out here), so
  // for a unit Q1 cos a = w1 and sin a = |q1|: one transcendental call in all.
  using std::atan2;
  const T sin_a = p.vec().norm();
  const T cos_a = p.w();
  const T a = atan2(sin_a, cos_a);
  a_out = a;
  const Vector3 a_vec = sin_a > T(0) ? Vector3(p.vec() * (a / sin_a)) : Vector3(Vector3::Zero());
  const T sinc_a = sincFromSin(a, sin_a);
  const T ab = a_vec.dot(d.vec()) * cos_a - d.w() * a * sin_a;
  return {a_vec, (d.vec() - a_vec * (ab * cosMinusSincOverX2From(a, cos_a, sinc_a))) / sinc_a};
}
}  // namespace detail

template <class T>
DualVector<T> log(const DualQuaternion<T>& q) {
  T a;
  return detail::logAndHalfAngle(q, a);
}

/// Q^t = exp(t log Q) = cos(tθ̂/2) + Û sin(tθ̂/2) for a unit dual quaternion: the same screw axis,
/// t times the angle and t times the slide (Trditev 5.35). Precondition: Q is unit.
template <class T>
DualQuaternion<T> pow(const DualQuaternion<T>& q, T t) {
  using std::abs;
  T a;
  const DualVector<T> l = detail::logAndHalfAngle(q, a);
  return detail::expWithHalfAngle(l * t, abs(t) * a);  // |t A| = |t| |A|: no norm again
}

/// The screw parameters of a unit dual quaternion, faithful to its sign: θ ∈ [0, 2π]. (−Q is
/// the same pose with angle 2π − θ about −u: the same end pose reached the other way round, which
/// is what pow() and ScLerp follow.)
///
/// From log Q = A + εB: θ = 2|A|, u = A/|A|, d = 2 u·B, m = (B − (d/2) u)/(θ/2).
/// Corner cases: a pure translation (A = 0) has u along the translation, d = |t|, m = 0; the
/// identity has u = x, d = 0, m = 0. For tiny θ with a translation across the axis the moment is
/// large (the axis is far away): that is the geometry, not an error. Precondition: Q is unit.
/// Sibling: fromScrew().
template <class T>
Screw<T> toScrew(const DualQuaternion<T>& q) {
  const DualVector<T> l = log(q);
  Screw<T> s;
  const T half_angle = l.primal.norm();
  if (half_angle > T(0)) {
    s.direction = l.primal / half_angle;
    const T half_slide = s.direction.dot(l.dual);
    s.angle = T(2) * half_angle;
    s.slide = T(2) * half_slide;
    s.moment = (l.dual - s.direction * half_slide) / half_angle;
    return s;
  }
  const T half_slide = l.dual.norm();
  if (half_slide > T(0)) s.direction = l.dual / half_slide;
  s.slide = T(2) * half_slide;
  return s;
}

/// The unit dual quaternion of a screw:
///   Q1 = cos(θ/2) + u sin(θ/2),  Q2 = −(d/2) sin(θ/2) + m sin(θ/2) + u (d/2) cos(θ/2).
/// Preconditions: |u| = 1 and u·m = 0 (not checked; use fromScrewChecked() for user input).
template <class T>
DualQuaternion<T> fromScrew(const Screw<T>& s) {
  using std::cos;
  using std::sin;
  const T c = cos(s.angle / T(2));
  const T sn = sin(s.angle / T(2));
  const T h = s.slide / T(2);
  return DualQuaternion<T>(Quaternion<T>(c, s.direction * sn),
                           Quaternion<T>(-h * sn, s.moment * sn + s.direction * (h * c)));
}

/// The screw whose axis passes through `point` along `direction` (need not be unit, not zero),
/// with the given angle and slide.
template <class T>
Screw<T> screwThroughPoint(const typename Screw<T>::Vector3& direction,
                           const typename Screw<T>::Vector3& point, T angle, T slide) {
  const T n = direction.norm();
  DQANIM_ASSERT(n > T(0), "dqanim::screwThroughPoint(): the direction is zero");
  Screw<T> s;
  s.direction = direction / n;
  s.moment = point.cross(s.direction);
  s.angle = angle;
  s.slide = slide;
  return s;
}

}  // namespace dqanim
