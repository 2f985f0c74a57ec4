#pragma once
/// \file
/// Interpolation between two rotations (Lerp, NLerp, Slerp) and two poses (ScLerp), thesis §5.
///
/// Definitions (see docs/conventions.md):
/// - Lerp(P, Q; t) = (1 − t) P + t Q  (Def. 5.8), NLerp = Lerp / |Lerp|  (Def. 5.9);
/// - Slerp(P, Q; t) = P (P* Q)^t = sin((1−t)φ)/sin φ · P + sin(tφ)/sin φ · Q, cos φ = ⟨P, Q⟩
///   (Trditev 5.21 and 5.28; φ ∈ [0, π] is the angle on S³, half the rotation angle between them);
/// - ScLerp(P, Q; t) = P (P* Q)^t for unit dual quaternions  (Trditev 5.35).
/// The plain functions interpolate between the given coefficients, so with ⟨P, Q⟩ < 0 they take
/// the long way round. The `...ShortestPath` variants first replace Q by −Q (the same rotation or
/// pose) when the dot product of the (primal) parts is negative.
///
/// Every function accepts any real t: outside [0, 1] it extrapolates along the same curve.
/// Preconditions: the keys are unit (not checked, not renormalized).
///
/// Example:
///
///     const Quaterniond r = slerpShortestPath(q0, q1, 0.25);     // a quarter of the way
///     const DualQuaterniond p = sclerpShortestPath(p0, p1, 0.5);  // half way along the screw

#include <cmath>
#include <type_traits>

#include "dqanim/common/assert.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/quaternion.hpp"
#include "dqanim/kinematics/screw.hpp"
#include "dqanim/kinematics/small_angle.hpp"

namespace dqanim {

// ---------------------------------------------------------------------------------------------
// Lerp and NLerp
// ---------------------------------------------------------------------------------------------

/// Lerp(P, Q; t) = (1 − t) P + t Q  (Def. 5.8). Not unit between the keys: the chord runs under
/// the sphere (|Lerp| = cos(φ/2) at t = ½). Sibling: lerpShortestPath(), nlerp().
template <class T>
Quaternion<T> lerp(const Quaternion<T>& p, const Quaternion<T>& q, std::type_identity_t<T> t) {
  // (1 − t) P + t Q
  return p * (T(1) - t) + q * t;
}

/// Lerp(P, ±Q; t) with the sign of Q chosen so that ⟨P, ±Q⟩ ≥ 0.
template <class T>
Quaternion<T> lerpShortestPath(const Quaternion<T>& p, const Quaternion<T>& q,
                               std::type_identity_t<T> t) {
  return lerp(p, p.dot(q) < T(0) ? -q : q, t);
}

/// NLerp(P, Q; t) = Lerp(P, Q; t) / |Lerp(P, Q; t)|  (Def. 5.9): unit, on the same great circle as
/// Slerp, but not at constant speed (fast in the middle; Opomba 5.10).
///
/// Precondition: Lerp ≠ 0, which fails only for antipodal keys (Q = −P) at t = ½; the shortest
/// path variant never meets it. Sibling: nlerpShortestPath().
template <class T>
Quaternion<T> nlerp(const Quaternion<T>& p, const Quaternion<T>& q, std::type_identity_t<T> t) {
  const Quaternion<T> l = lerp(p, q, t);
  const T n = l.norm();
  DQANIM_ASSERT(n > T(0),
                "dqanim::nlerp(): Lerp is zero (antipodal keys at t = 1/2); use "
                "nlerpShortestPath()");
  return l / n;
}

/// NLerp(P, ±Q; t) with the sign of Q chosen so that ⟨P, ±Q⟩ ≥ 0 (never zero for unit keys and
/// t ∈ [0, 1]).
template <class T>
Quaternion<T> nlerpShortestPath(const Quaternion<T>& p, const Quaternion<T>& q,
                                std::type_identity_t<T> t) {
  return nlerp(p, p.dot(q) < T(0) ? -q : q, t);
}

// ---------------------------------------------------------------------------------------------
// Slerp
// ---------------------------------------------------------------------------------------------

/// The angle φ ∈ [0, π] between unit quaternions on S³, cos φ = ⟨P, Q⟩, computed as
/// φ = 2 atan2(|Q − P|, |Q + P|) (|Q ∓ P| = 2 sin(φ/2), 2 cos(φ/2)): accurate to an ulp or two
/// for 1e-9 rad and for nearly antipodal keys alike, where acos⟨P, Q⟩ loses half the digits.
/// (It is half the rotation angle between P and Q, or π minus that half when ⟨P, Q⟩ < 0.)
template <class T>
T sphericalAngle(const Quaternion<T>& p, const Quaternion<T>& q) {
  using std::atan2;
  return T(2) * atan2((q - p).norm(), (q + p).norm());
}

/// Which formula slerp() evaluates for a pair of keys (exposed so that tests can show which
/// branch a corner case reaches).
enum class SlerpMethod {
  kSine,  ///< the sine form written with sinc(): ⟨P, Q⟩ ≥ 0, i.e. φ ≤ π/2
  kPower,  ///< the power form P (P*Q)^t: ⟨P, Q⟩ < 0, the long way round (antipodal keys included)
};

/// The method slerp(p, q, t) uses: kSine when ⟨P, Q⟩ ≥ 0, kPower otherwise.
template <class T>
SlerpMethod slerpMethod(const Quaternion<T>& p, const Quaternion<T>& q) {
  return p.dot(q) >= T(0) ? SlerpMethod::kSine : SlerpMethod::kPower;
}

namespace detail {
/// The sine form w0 P + w1 Q for unit P, Q with c = ⟨P, Q⟩ (see slerpSineForm()).
template <class T>
Quaternion<T> slerpSine(typename Quaternion<T>::Vector4 p, typename Quaternion<T>::Vector4 q, T c,
                        T t) {
  using std::acos;
  using std::asin;
  using std::cos;
  using std::sin;
  const T d = (q - p).norm();  // 2 sin(φ/2)
  const T s = (q + p).norm();  // 2 cos(φ/2)
  // φ/2 = asin(|Q − P|/2) for φ ≤ π/2, acos(|Q + P|/2) beyond: each where it is well conditioned
  const T phi = T(2) * (d <= s ? asin(d / T(2)) : acos(s / T(2)));
  T w0, w1;
  if (phi < T(1e-2)) {
    // w0 = (1−t) sinc((1−t)φ) / sinc φ,  w1 = t sinc(tφ) / sinc φ
    const T u = T(1) - t;
    const T inv_sinc_phi = T(1) / sinc(phi);
    w0 = u * sinc(u * phi) * inv_sinc_phi;
    w1 = t * sinc(t * phi) * inv_sinc_phi;
  } else {
    // w1 = sin(tφ)/sin φ with sin φ = 2 sin(φ/2) cos(φ/2) = d s / 2;
    // w0 = sin((1−t)φ)/sin φ = (sin φ cos(tφ) − cos φ sin(tφ))/sin φ = cos(tφ) − c w1
    const T inv_sin_phi = T(2) / (d * s);  // divides while sin and cos run
    const T tphi = t * phi;
    w1 = sin(tphi) * inv_sin_phi;
    w0 = cos(tphi) - c * w1;
  }
  // w0 P + w1 Q
  return Quaternion<T>::fromCoefficients(p * w0 + q * w1);
}
}  // namespace detail

/// Slerp by the sine formula  (Trditev 5.28),
///   Slerp(P, Q; t) = w0 P + w1 Q,  w0 = sin((1−t)φ)/sin φ,  w1 = sin(tφ)/sin φ,  cos φ = ⟨P, Q⟩,
/// evaluated without 0/0 and without a threshold-induced error:
/// - φ/2 = asin(|Q − P|/2) when |Q − P| ≤ |Q + P| (φ ≤ π/2), else acos(|Q + P|/2): |Q ∓ P| are
///   2 sin(φ/2) and 2 cos(φ/2), and each inverse function is used where it is well conditioned, so
///   φ is accurate to an ulp or two from 1e-9 rad to antipodal keys (acos⟨P, Q⟩ would lose half
///   the digits of small angles);
/// - for φ ≥ 1e-2: w1 = sin(tφ)/sin φ with sin φ = |Q − P| |Q + P| / 2, and by the angle
///   subtraction formula w0 = cos(tφ) − cos φ · w1 (one sin/cos pair, one division);
/// - for φ < 1e-2 (the threshold of sinc()'s series) the same weights written with sinc():
///   w0 = (1−t) sinc((1−t)φ) / sinc φ,  w1 = t sinc(tφ) / sinc φ, exact to rounding: identical keys
///   give exactly (1 − t) P + t Q = P, keys 1e-9 rad apart keep full relative accuracy.
///
/// Corner cases: the weights grow like 1/sin φ as φ → π, so for nearly antipodal keys the result
/// drifts off the unit sphere by about ε/sin φ, and for Q = −P exactly (sin φ = 0) the formula
/// has no answer; slerp() uses slerpPowerForm() there instead.
/// Preconditions: P, Q unit; Q ≠ −P.
template <class T>
Quaternion<T> slerpSineForm(const Quaternion<T>& p, const Quaternion<T>& q,
                            std::type_identity_t<T> t) {
  DQANIM_ASSERT((q + p).squaredNorm() > T(0),
                "dqanim::slerpSineForm(): the keys are antipodal (Q = -P); use slerp()");
  return detail::slerpSine<T>(p.coefficients(), q.coefficients(), p.dot(q), t);
}

/// Slerp by the power formula  (Trditev 5.21): P (P* Q)^t = P exp(t log(P* Q)).
///
/// Unit to rounding for every pair of unit keys, antipodal ones included (log(−1) is π·(1, 0, 0),
/// see log(Quaternion), so Slerp(P, −P; t) turns about P's x axis). Costs two Hamilton products,
/// a log and an exp. Precondition: P, Q unit.
template <class T>
Quaternion<T> slerpPowerForm(const Quaternion<T>& p, const Quaternion<T>& q,
                             std::type_identity_t<T> t) {
  // P (P* Q)^t
  return p * pow(p.conjugated() * q, t);
}

/// Slerp(P, Q; t) = P (P* Q)^t, the great-circle arc from P to Q at constant angular speed,
/// following the coefficients as given (the long way round when ⟨P, Q⟩ < 0).
///
/// Evaluates slerpSineForm() for ⟨P, Q⟩ ≥ 0 (φ ≤ π/2, where both weights lie in [0, 1] for
/// t ∈ [0, 1], so the result is unit to a few ulps) and slerpPowerForm() for ⟨P, Q⟩ < 0, which
/// stays unit near and at antipodal keys; slerpMethod() says which. Both are the same curve, so the
/// switch is invisible (they agree to rounding, see interpolation_test.cpp). Precondition: P, Q
/// unit. Sibling: slerpShortestPath().
template <class T>
Quaternion<T> slerp(const Quaternion<T>& p, const Quaternion<T>& q, std::type_identity_t<T> t) {
  if (slerpMethod(p, q) == SlerpMethod::kSine) return slerpSineForm(p, q, t);
  return slerpPowerForm(p, q, t);
}

/// Slerp(P, ±Q; t) with the sign of Q chosen so that ⟨P, ±Q⟩ ≥ 0: the shorter of the two arcs
/// that reach the rotation Q (rotation angle between the keys at most π). Always the sine form.
/// Precondition: P, Q unit.
template <class T>
Quaternion<T> slerpShortestPath(const Quaternion<T>& p, const Quaternion<T>& q,
                                std::type_identity_t<T> t) {
  using std::abs;
  using std::copysign;
  // ±Q as a multiplication by ±1, no branch on a random sign (⟨P, Q⟩ = −0 flips too: harmless,
  // both signs are then equally short); Q ≠ −P since ⟨P, ±Q⟩ ≥ 0
  const T c = p.dot(q);
  return detail::slerpSine<T>(p.coefficients(), q.coefficients() * copysign(T(1), c), abs(c), t);
}

// ---------------------------------------------------------------------------------------------
// ScLerp
// ---------------------------------------------------------------------------------------------

/// ScLerp(P, Q; t) = P (P* Q)^t  (Trditev 5.35): the screw motion from P to Q, about one fixed
/// axis, with rotation angle and slide both linear in t.
///
/// Uses pow(DualQuaternion) (screw.hpp), written in the log's A + εB form, so a pure translation
/// (P*Q = 1 + εB) needs no branch: ScLerp of two translations is exactly the straight line
/// 1 + (ε/2) ((1 − t) a + t b). Nearly equal keys keep full accuracy (sinc() and
/// cosMinusSincOverX2() series). Follows the coefficients as given; see sclerpShortestPath().
/// Precondition: P, Q unit. Sibling: ScLerpSegment (precomputed, with the screw axis).
template <class T>
DualQuaternion<T> sclerp(const DualQuaternion<T>& p, const DualQuaternion<T>& q,
                         std::type_identity_t<T> t) {
  // P (P* Q)^t; P* is the inverse of a unit P
  return p * pow(p.conjugated() * q, t);
}

/// ScLerp(P, ±Q; t) with Q replaced by −Q (the same pose) when ⟨P1, Q1⟩ < 0: the relative
/// rotation is then at most π. Precondition: P, Q unit.
template <class T>
DualQuaternion<T> sclerpShortestPath(const DualQuaternion<T>& p, const DualQuaternion<T>& q,
                                     std::type_identity_t<T> t) {
  return sclerp(p, p.primal().dot(q.primal()) < T(0) ? -q : q, t);
}

/// One ScLerp segment from P to Q with its relative logarithm log(P* Q) precomputed, so that each
/// evaluation is one exp and one product; and the screw it follows, for drawing.
///
/// Class invariant: start() and end() are unit; end() is Q or −Q (shortest path).
template <class T>
class ScLerpSegment {
 public:
  using DQ = DualQuaternion<T>;

  /// The segment from P to Q (to −Q instead when shortest_path and ⟨P1, Q1⟩ < 0).
  /// Precondition: P, Q unit.
  ScLerpSegment(const DQ& p, const DQ& q, bool shortest_path = true)
      : start_(p),
        end_(shortest_path && p.primal().dot(q.primal()) < T(0) ? -q : q),
        relative_log_(log(start_.conjugated() * end_)) {}

  /// ScLerp(P, Q; t) = P exp(t log(P* Q)), any real t.
  DQ operator()(std::type_identity_t<T> t) const { return start_ * exp(relative_log_ * t); }

  const DQ& start() const { return start_; }
  /// Q, or −Q when the shortest path flipped it.
  const DQ& end() const { return end_; }
  /// log(P* Q) = A + εB (in P's body frame).
  const DualVector<T>& relativeLog() const { return relative_log_; }

  /// The screw the segment follows, in the frame P and Q are given in (the parent frame):
  /// ScLerp(t) = (Q P*)^t P, so the body screws about the fixed axis of Q P*, by t·angle and
  /// t·slide. (The axis of P* Q, mapped by P.) For a pure translation the direction is the
  /// translation's and the moment zero; for identical keys the x axis, angle 0 and slide 0.
  Screw<T> screw() const { return toScrew(end_ * start_.conjugated()); }

 private:
  DQ start_;
  DQ end_;
  DualVector<T> relative_log_;
};

}  // namespace dqanim
