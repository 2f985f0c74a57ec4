#pragma once
/// \file
/// Quaternions q0 + q1 i + q2 j + q3 k (thesis §3).
///
/// Conventions (fixed for all of dqanim, see docs/conventions.md):
/// - scalar first: the four coefficients are (w, x, y, z) = (q0, q1, q2, q3);
/// - Hamilton product: i² = j² = k² = ijk = −1, so ij = k, jk = i, ki = j, and
///   QP = (q0 p0 − q·p, q0 p + p0 q + q × p)  (§3.2; the thesis prints p × q, a typo);
/// - a unit quaternion cos(φ/2) + e sin(φ/2) is the rotation by φ about the unit axis e, acting on
///   vectors by v ↦ Q v Q* (Trditev 3.7). Q and −Q are the same rotation.
///
/// Class invariant: none; any four numbers are a quaternion. Functions that need a unit
/// quaternion say so in their names or docs ("unit" precondition); they do not renormalize.
/// The default-constructed quaternion is the identity 1, never zero.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <ostream>

#include "dqanim/common/assert.hpp"
#include "dqanim/kinematics/small_angle.hpp"

namespace dqanim {

template <class T>
class Quaternion {
 public:
  using Scalar = T;
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Vector4 = Eigen::Matrix<T, 4, 1>;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;

  /// The identity rotation 1 + 0i + 0j + 0k.
  Quaternion() : w_(T(1)), v_(Vector3::Zero()) {}
  /// w + x i + y j + z k (scalar first).
  Quaternion(T w, T x, T y, T z) : w_(w), v_(x, y, z) {}
  /// w + v (scalar part, vector part).
  Quaternion(T w, const Vector3& v) : w_(w), v_(v) {}

  /// The zero quaternion (not a rotation).
  static Quaternion zero() { return Quaternion(T(0), Vector3::Zero()); }
  /// The identity 1.
  static Quaternion identity() { return Quaternion(); }
  /// The real quaternion s + 0i + 0j + 0k.
  static Quaternion real(T s) { return Quaternion(s, Vector3::Zero()); }
  /// The pure quaternion 0 + v (how the thesis embeds points and translations).
  static Quaternion pure(const Vector3& v) { return Quaternion(T(0), v); }
  /// From the coefficient vector (w, x, y, z).
  static Quaternion fromCoefficients(const Vector4& c) {
    return Quaternion(c[0], c[1], c[2], c[3]);
  }

  /// Rotation by `angle` (radians, right-handed) about `axis`: cos(φ/2) + e sin(φ/2), e = axis/|axis|.
  ///
  /// Precondition: axis ≠ 0 (it need not be unit). Trditev 3.6.
  static Quaternion fromAxisAngle(const Vector3& axis, T angle) {
    const T n = axis.norm();
    DQANIM_ASSERT(n > T(0), "dqanim::Quaternion::fromAxisAngle(): the axis is zero");
    using std::cos;
    using std::sin;
    return Quaternion(cos(angle / T(2)), axis * (sin(angle / T(2)) / n));
  }

  /// The unit quaternion of a rotation matrix, with non-negative scalar part where possible.
  ///
  /// Inverts Trditev 3.8 by Shepperd's method: of 4w², 4x², 4y², 4z² (all available from the trace
  /// and the diagonal) the largest is used as the pivot, so the division is by a number ≥ 1/2 for
  /// every rotation, half-turns (trace −1) included. The result is normalized, so a matrix that is
  /// a rotation up to rounding gives a unit quaternion to the last bit.
  /// Precondition: m is a rotation matrix (orthonormal, det +1); it is not checked here (see
  /// isRotationMatrix()).
  static Quaternion fromRotationMatrix(const Matrix3& m) {
    using std::sqrt;
    const T trace = m(0, 0) + m(1, 1) + m(2, 2);
    Quaternion q;
    if (trace >= m(0, 0) && trace >= m(1, 1) && trace >= m(2, 2)) {
      // 4w² = 1 + trace is the largest pivot.
      const T s = T(2) * sqrt(T(1) + trace);  // s = 4w
      q = Quaternion(s / T(4), (m(2, 1) - m(1, 2)) / s, (m(0, 2) - m(2, 0)) / s,
                     (m(1, 0) - m(0, 1)) / s);
    } else if (m(0, 0) >= m(1, 1) && m(0, 0) >= m(2, 2)) {
      // 4x² = 1 + 2 m00 − trace.
      const T s = T(2) * sqrt(T(1) + m(0, 0) - m(1, 1) - m(2, 2));  // s = 4x
      q = Quaternion((m(2, 1) - m(1, 2)) / s, s / T(4), (m(0, 1) + m(1, 0)) / s,
                     (m(0, 2) + m(2, 0)) / s);
    } else if (m(1, 1) >= m(2, 2)) {
      // 4y² = 1 + 2 m11 − trace.
      const T s = T(2) * sqrt(T(1) + m(1, 1) - m(0, 0) - m(2, 2));  // s = 4y
      q = Quaternion((m(0, 2) - m(2, 0)) / s, (m(0, 1) + m(1, 0)) / s, s / T(4),
                     (m(1, 2) + m(2, 1)) / s);
    } else {
      // 4z² = 1 + 2 m22 − trace.
      const T s = T(2) * sqrt(T(1) + m(2, 2) - m(0, 0) - m(1, 1));  // s = 4z
      q = Quaternion((m(1, 0) - m(0, 1)) / s, (m(0, 2) + m(2, 0)) / s, (m(1, 2) + m(2, 1)) / s,
                     s / T(4));
    }
    if (q.w_ < T(0)) q = -q;  // canonical sign; Q and −Q are the same rotation
    return q.normalized();
  }

  T w() const { return w_; }
  T x() const { return v_[0]; }
  T y() const { return v_[1]; }
  T z() const { return v_[2]; }
  /// The scalar part q0.
  T scalar() const { return w_; }
  /// The vector part (q1, q2, q3).
  const Vector3& vec() const { return v_; }
  /// (w, x, y, z).
  Vector4 coefficients() const { return Vector4(w_, v_[0], v_[1], v_[2]); }

  Quaternion operator-() const { return Quaternion(-w_, -v_); }
  Quaternion operator+(const Quaternion& o) const { return Quaternion(w_ + o.w_, v_ + o.v_); }
  Quaternion operator-(const Quaternion& o) const { return Quaternion(w_ - o.w_, v_ - o.v_); }
  Quaternion operator*(T s) const { return Quaternion(w_ * s, v_ * s); }
  friend Quaternion operator*(T s, const Quaternion& q) { return q * s; }
  Quaternion operator/(T s) const { return Quaternion(w_ / s, v_ / s); }
  Quaternion& operator+=(const Quaternion& o) { return *this = *this + o; }
  Quaternion& operator-=(const Quaternion& o) { return *this = *this - o; }
  Quaternion& operator*=(const Quaternion& o) { return *this = *this * o; }
  Quaternion& operator*=(T s) { return *this = *this * s; }

  /// Hamilton product QP = (q0 p0 − q·p, q0 p + p0 q + q × p)  (§3.2, with q × p).
  Quaternion operator*(const Quaternion& p) const {
    return Quaternion(w_ * p.w_ - v_.dot(p.v_), w_ * p.v_ + p.w_ * v_ + v_.cross(p.v_));
  }

  /// Exact, coefficient-wise equality (no tolerance; use isApprox() for that).
  bool operator==(const Quaternion& o) const { return w_ == o.w_ && v_ == o.v_; }

  /// Q* = q0 − q (Def. 3.2).
  Quaternion conjugated() const { return Quaternion(w_, -v_); }
  /// QQ* = q0² + q1² + q2² + q3².
  T squaredNorm() const { return w_ * w_ + v_.squaredNorm(); }
  /// |Q| = sqrt(QQ*).
  T norm() const {
    using std::sqrt;
    return sqrt(squaredNorm());
  }
  /// Euclidean dot product ⟨Q, P⟩ = q0 p0 + q·p in ℝ⁴ (the cosine of the angle between unit
  /// quaternions on S³, used by Slerp).
  T dot(const Quaternion& o) const { return w_ * o.w_ + v_.dot(o.v_); }

  /// Q⁻¹ = Q* / (QQ*). Precondition: Q ≠ 0. For unit quaternions prefer conjugated().
  Quaternion inverted() const {
    const T n2 = squaredNorm();
    DQANIM_ASSERT(n2 > T(0), "dqanim::Quaternion::inverted(): the quaternion is zero");
    return conjugated() / n2;
  }
  /// Q / |Q|. Precondition: Q ≠ 0.
  Quaternion normalized() const {
    const T n = norm();
    DQANIM_ASSERT(n > T(0), "dqanim::Quaternion::normalized(): the quaternion is zero");
    return *this / n;
  }
  /// Whether |QQ* − 1| ≤ tolerance.
  bool isUnit(T tolerance) const {
    using std::abs;
    return abs(squaredNorm() - T(1)) <= tolerance;
  }
  /// Whether every coefficient differs from `o`'s by at most `tolerance` (not a rotation
  /// comparison: Q and −Q differ here; see isSameRotation()).
  bool isApprox(const Quaternion& o, T tolerance) const {
    return (coefficients() - o.coefficients()).cwiseAbs().maxCoeff() <= tolerance;
  }
  /// Whether Q and P are the same rotation up to tolerance, i.e. Q ≈ P or Q ≈ −P.
  bool isSameRotation(const Quaternion& o, T tolerance) const {
    return isApprox(o, tolerance) || isApprox(-o, tolerance);
  }

  /// The rotation matrix of a unit quaternion (Trditev 2.6 / 3.8).
  Matrix3 toRotationMatrix() const {
    const T w = w_, x = v_[0], y = v_[1], z = v_[2];
    Matrix3 m;
    m << w * w + x * x - y * y - z * z, T(2) * (x * y - w * z), T(2) * (x * z + w * y),
        T(2) * (x * y + w * z), w * w - x * x + y * y - z * z, T(2) * (y * z - w * x),
        T(2) * (x * z - w * y), T(2) * (y * z + w * x), w * w - x * x - y * y + z * z;
    return m;
  }

  /// Q v Q* for a unit quaternion Q (Trditev 3.7), computed as v + 2w (q × v) + 2 q × (q × v),
  /// which is the same product expanded (15 multiplications instead of 32).
  Vector3 rotate(const Vector3& v) const {
    const Vector3 t = T(2) * v_.cross(v);
    return v + w_ * t + v_.cross(t);
  }

  /// The rotation angle φ ∈ [0, π] of a unit quaternion (sign-independent: Q and −Q agree).
  /// Uses 2·atan2(|q|, |q0|), accurate for tiny angles and half-turns alike.
  T angle() const {
    using std::abs;
    using std::atan2;
    return T(2) * atan2(v_.norm(), abs(w_));
  }
  /// The unit rotation axis of a unit quaternion, oriented so that angle() is in [0, π]; the x axis
  /// for the identity (any axis would do).
  Vector3 axis() const {
    const T n = v_.norm();
    if (n == T(0)) return Vector3::UnitX();
    return (w_ < T(0) ? -v_ : v_) / n;
  }

  /// The quaternion with another scalar type.
  template <class U>
  Quaternion<U> cast() const {
    return Quaternion<U>(U(w_), v_.template cast<U>());
  }

  /// Eigen's quaternion with the same coefficients (Eigen stores x, y, z, w; the meaning is equal).
  Eigen::Quaternion<T> toEigen() const { return Eigen::Quaternion<T>(w_, v_[0], v_[1], v_[2]); }
  static Quaternion fromEigen(const Eigen::Quaternion<T>& q) {
    return Quaternion(q.w(), q.x(), q.y(), q.z());
  }

 private:
  T w_;
  Vector3 v_;
};

/// log Q = u φ/2 for a unit quaternion Q = cos(φ/2) + u sin(φ/2), φ ∈ [0, 2π]  (§5.2).
///
/// Computed as q · atan2(|q|, q0)/|q|: atan2 keeps full accuracy for tiny and for large angles and
/// the quotient has no cancellation, so no small-angle branch is needed except |q| = 0 exactly.
/// Corner cases: log(1) = 0; log(−1) is π·u for any unit u: we return π·(1, 0, 0), so that
/// pow(−1, t) is a definite (if arbitrary) rotation about x. Precondition: Q is unit.
/// Returns the pure quaternion as a 3-vector. Sibling: exp().
template <class T>
typename Quaternion<T>::Vector3 log(const Quaternion<T>& q) {
  using std::atan2;
  using Vector3 = typename Quaternion<T>::Vector3;
  const T s = q.vec().norm();
  if (s == T(0)) {
    return q.w() >= T(0) ? Vector3::Zero() : Vector3(T(EIGEN_PI), T(0), T(0));
  }
  return q.vec() * (atan2(s, q.w()) / s);
}

/// exp(a) = cos|a| + a sinc|a| for a pure quaternion a (given as a 3-vector): a unit quaternion.
/// Sibling: log(). Smooth at 0 through sinc()'s series.
template <class T>
Quaternion<T> exp(const typename Quaternion<T>::Vector3& a) {
  using std::cos;
  const T n = a.norm();
  return Quaternion<T>(cos(n), a * sinc(n));
}

/// Q^t = exp(t log Q) for a unit quaternion Q: the rotation about Q's axis by t times Q's angle
/// (with Q's sign deciding between the short and the long way round). Precondition: Q is unit.
template <class T>
Quaternion<T> pow(const Quaternion<T>& q, T t) {
  return exp<T>(t * log(q));
}

/// Whether m is a rotation matrix: ‖mᵀm − I‖∞ ≤ tolerance and det m > 0.
template <class Derived>
bool isRotationMatrix(const Eigen::MatrixBase<Derived>& m, typename Derived::Scalar tolerance) {
  using T = typename Derived::Scalar;
  const Eigen::Matrix<T, 3, 3> r = m;
  const T orthogonality_error =
      (r.transpose() * r - Eigen::Matrix<T, 3, 3>::Identity()).cwiseAbs().maxCoeff();
  return orthogonality_error <= tolerance && r.determinant() > T(0);
}

template <class T>
std::ostream& operator<<(std::ostream& os, const Quaternion<T>& q) {
  return os << "(" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << ")";
}

using Quaterniond = Quaternion<double>;
using Quaternionf = Quaternion<float>;

}  // namespace dqanim
