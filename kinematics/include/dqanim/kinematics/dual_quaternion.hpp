#pragma once
/// \file
/// Dual quaternions Q = Q1 + ε Q2 and rigid transforms (thesis §4).
///
/// Conventions (fixed for all of dqanim):
/// - Q1 is the primal part, Q2 the dual part; as 8 numbers [w, x, y, z, dw, dx, dy, dz].
/// - Product (Q1 + εQ2)(P1 + εP2) = Q1P1 + ε(Q1P2 + Q2P1), with the Hamilton quaternion product.
/// - Conjugates (Def. 4.2, 4.3): type I Q* = Q1* + ε Q2* (conjugated()), type II
///   Q̄ = Q1* − ε Q2* (fullyConjugated()).
/// - The rigid transform v ↦ R v + t (rotate, then translate) is Q = R + (ε/2) T R with
///   T = (0, t) (eq. 3); the translation comes back as T = 2 Q2 R*. Points map by
///   1 + εv ↦ Q (1 + εv) Q̄ = 1 + ε(R v R* + T).
/// - Composition: applying Q1, then Q2, …, then Qn is the product Qn ⋯ Q2 Q1, so a pose named by
///   its frames composes like a matrix: world_T_body = world_T_parent * parent_T_body.
///
/// Class invariant: none (any eight numbers). A *unit* dual quaternion (QQ* = 1, i.e. |Q1| = 1 and
/// the Study condition Q1·Q2 = 0 in ℝ⁴) is a rigid transform; functions that need one say "unit".
/// The default-constructed value is the identity 1 + ε0.
///
/// Example:
///
///     const DualQuaterniond world_T_body = DualQuaterniond::fromRotationTranslation(
///         Quaterniond::fromAxisAngle(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2),
///         Eigen::Vector3d(1, 0, 0));
///     const DualQuaterniond body_T_world = world_T_body.inverted();
///     const Eigen::Vector3d t = (world_T_body * body_T_world).translation();  // (0, 0, 0)

#include <Eigen/Core>
#include <cmath>
#include <ostream>

#include "dqanim/common/assert.hpp"
#include "dqanim/kinematics/dual_number.hpp"
#include "dqanim/kinematics/quaternion.hpp"

namespace dqanim {

template <class T>
class DualQuaternion {
 public:
  using Scalar = T;
  using Quat = Quaternion<T>;
  using Vector3 = typename Quat::Vector3;
  using Matrix3 = typename Quat::Matrix3;
  using Vector8 = Eigen::Matrix<T, 8, 1>;

  /// The identity 1 + ε0.
  DualQuaternion() : primal_(), dual_(Quat::zero()) {}
  /// Q1 + ε Q2.
  DualQuaternion(const Quat& primal, const Quat& dual) : primal_(primal), dual_(dual) {}

  static DualQuaternion identity() { return DualQuaternion(); }
  static DualQuaternion zero() { return DualQuaternion(Quat::zero(), Quat::zero()); }
  /// From [w, x, y, z, dw, dx, dy, dz] (primal then dual, scalar first).
  static DualQuaternion fromCoefficients(const Vector8& c) {
    return DualQuaternion(Quat(c[0], c[1], c[2], c[3]), Quat(c[4], c[5], c[6], c[7]));
  }

  /// The pure rotation R + ε0. Precondition: R is unit.
  static DualQuaternion fromRotation(const Quat& rotation) {
    return DualQuaternion(rotation, Quat::zero());
  }
  /// The pure translation 1 + (ε/2) T, T = (0, t).
  static DualQuaternion fromTranslation(const Vector3& t) {
    return DualQuaternion(Quat(), Quat::pure(t / T(2)));
  }
  /// v ↦ R v + t (rotate, then translate): R + (ε/2) T R  (eq. 3). Precondition: R is unit.
  static DualQuaternion fromRotationTranslation(const Quat& rotation, const Vector3& t) {
    return DualQuaternion(rotation, Quat::pure(t / T(2)) * rotation);
  }
  /// v ↦ R (v + t) (translate, then rotate): R + (ε/2) R T  (Trditev 4.8). Precondition: R unit.
  static DualQuaternion fromTranslationRotation(const Vector3& t, const Quat& rotation) {
    return DualQuaternion(rotation, rotation * Quat::pure(t / T(2)));
  }

  const Quat& primal() const { return primal_; }
  const Quat& dual() const { return dual_; }
  /// [w, x, y, z, dw, dx, dy, dz].
  Vector8 coefficients() const {
    Vector8 c;
    c << primal_.coefficients(), dual_.coefficients();
    return c;
  }

  DualQuaternion operator-() const { return DualQuaternion(-primal_, -dual_); }
  DualQuaternion operator+(const DualQuaternion& o) const {
    return DualQuaternion(primal_ + o.primal_, dual_ + o.dual_);
  }
  DualQuaternion operator-(const DualQuaternion& o) const {
    return DualQuaternion(primal_ - o.primal_, dual_ - o.dual_);
  }
  DualQuaternion operator*(T s) const { return DualQuaternion(primal_ * s, dual_ * s); }
  friend DualQuaternion operator*(T s, const DualQuaternion& q) { return q * s; }
  DualQuaternion operator/(T s) const { return DualQuaternion(primal_ / s, dual_ / s); }
  /// (a + εb) Q = a Q1 + ε (a Q2 + b Q1): a dual number commutes with everything.
  friend DualQuaternion operator*(const DualNumber<T>& s, const DualQuaternion& q) {
    return DualQuaternion(q.primal_ * s.real, q.dual_ * s.real + q.primal_ * s.dual);
  }
  /// (Q1 + εQ2)(P1 + εP2) = Q1P1 + ε(Q1P2 + Q2P1): first apply P, then Q.
  DualQuaternion operator*(const DualQuaternion& p) const {
    return DualQuaternion(primal_ * p.primal_, primal_ * p.dual_ + dual_ * p.primal_);
  }
  DualQuaternion& operator+=(const DualQuaternion& o) { return *this = *this + o; }
  DualQuaternion& operator-=(const DualQuaternion& o) { return *this = *this - o; }
  DualQuaternion& operator*=(const DualQuaternion& o) { return *this = *this * o; }
  DualQuaternion& operator*=(T s) { return *this = *this * s; }

  /// Exact equality of all eight coefficients (no tolerance; see isApprox()).
  bool operator==(const DualQuaternion& o) const {
    return primal_ == o.primal_ && dual_ == o.dual_;
  }

  /// Type I conjugate Q* = Q1* + ε Q2* (Def. 4.2): (QP)* = P* Q*; QQ* is the norm.
  DualQuaternion conjugated() const {
    return DualQuaternion(primal_.conjugated(), dual_.conjugated());
  }
  /// Type II conjugate Q̄ = Q1* − ε Q2* (Def. 4.3): the one in the point map Q (1 + εv) Q̄.
  DualQuaternion fullyConjugated() const {
    return DualQuaternion(primal_.conjugated(), -dual_.conjugated());
  }

  /// The norm QQ* = |Q1|² + ε 2⟨Q1, Q2⟩, a dual number (its dual part is the Study residual).
  DualNumber<T> squaredNorm() const {
    return DualNumber<T>(primal_.squaredNorm(), T(2) * primal_.dot(dual_));
  }
  /// sqrt(QQ*) = |Q1| + ε ⟨Q1, Q2⟩/|Q1|. Precondition: Q1 ≠ 0.
  DualNumber<T> norm() const {
    const T n = primal_.norm();
    DQANIM_ASSERT(n > T(0), "dqanim::DualQuaternion::norm(): the primal part is zero");
    return DualNumber<T>(n, primal_.dot(dual_) / n);
  }
  /// The Study condition's left side Q2 Q1* + Q1 Q2* (Def. 6.5), a real number 2⟨Q1, Q2⟩; zero
  /// exactly for points of the Study quadric.
  T studyResidual() const { return T(2) * primal_.dot(dual_); }

  /// Q⁻¹ = Q1⁻¹ (1 − ε Q2 Q1⁻¹) = Q1⁻¹ − ε Q1⁻¹ Q2 Q1⁻¹  (Trditev 4.5). Precondition: Q1 ≠ 0.
  /// For unit dual quaternions this equals conjugated(), which is cheaper.
  DualQuaternion inverted() const {
    DQANIM_ASSERT(primal_.squaredNorm() > T(0),
                  "dqanim::DualQuaternion::inverted(): the primal part is zero");
    const Quat p_inv = primal_.inverted();
    return DualQuaternion(p_inv, -(p_inv * dual_ * p_inv));
  }

  /// The nearest unit dual quaternion: Q divided by its dual norm |Q1| + ε⟨Q1,Q2⟩/|Q1|.
  ///
  /// That gives a unit primal p = Q1/|Q1| and the dual part d = Q2/|Q1| − ⟨p, Q2/|Q1|⟩ p, made
  /// orthogonal to p, so the result satisfies the Study condition to rounding (a plain division by
  /// |Q1| would leave a non-zero residual and a pose that shears points). Precondition: Q1 ≠ 0.
  DualQuaternion normalized() const {
    const T n = primal_.norm();
    DQANIM_ASSERT(n > T(0), "dqanim::DualQuaternion::normalized(): the primal part is zero");
    const Quat p = primal_ / n;
    const Quat d = dual_ / n;
    return DualQuaternion(p, d - p * p.dot(d));
  }

  /// Whether |Q1|² − 1 and the Study residual 2⟨Q1, Q2⟩ are both within tolerance.
  bool isUnit(T tolerance) const {
    using std::abs;
    const DualNumber<T> n = squaredNorm();
    return abs(n.real - T(1)) <= tolerance && abs(n.dual) <= tolerance;
  }
  /// As isUnit(), with the Study residual measured against the size of the dual part:
  /// |2⟨Q1, Q2⟩| ≤ tolerance · max(1, |Q2|). A unit dual quaternion of translation t rounded to
  /// doubles has a residual of about ε·|t| (|Q2| = |t|/2), which a fixed tolerance refuses once
  /// t is large enough (1e-9 from |t| ≈ 1e7 on); relative to |Q2| it is ε whatever the size.
  bool isUnitRelative(T tolerance) const {
    using std::abs;
    using std::max;
    const DualNumber<T> n = squaredNorm();
    return abs(n.real - T(1)) <= tolerance && abs(n.dual) <= tolerance * max(T(1), dual_.norm());
  }
  /// Coefficient-wise comparison (Q and −Q differ here; see isSamePose()).
  bool isApprox(const DualQuaternion& o, T tolerance) const {
    return (coefficients() - o.coefficients()).cwiseAbs().maxCoeff() <= tolerance;
  }
  /// Whether Q and P are the same rigid transform up to tolerance: Q ≈ P or Q ≈ −P.
  bool isSamePose(const DualQuaternion& o, T tolerance) const {
    return isApprox(o, tolerance) || isApprox(-o, tolerance);
  }

  /// The rotation R of a unit dual quaternion: its primal part.
  const Quat& rotation() const { return primal_; }
  /// The translation t of a unit dual quaternion R + (ε/2) T R: T = 2 Q2 R*  (§4.3).
  Vector3 translation() const { return T(2) * (dual_ * primal_.conjugated()).vec(); }
  /// The translation t′ of the other order, v ↦ R (v + t′): T′ = 2 R* Q2  (Trditev 4.8).
  Vector3 translationBeforeRotation() const { return T(2) * (primal_.conjugated() * dual_).vec(); }

  /// The image R v + t of the point v under a unit dual quaternion; equal to the dual vector part
  /// of Q (1 + εv) Q̄ (Example 4.7), computed as a rotation plus the translation.
  Vector3 transformPoint(const Vector3& v) const { return primal_.rotate(v) + translation(); }
  /// The image R v of a direction (translations do not act on directions).
  Vector3 transformVector(const Vector3& v) const { return primal_.rotate(v); }

  /// The dual quaternion with another scalar type.
  template <class U>
  DualQuaternion<U> cast() const {
    return DualQuaternion<U>(primal_.template cast<U>(), dual_.template cast<U>());
  }

 private:
  Quat primal_;
  Quat dual_;
};

template <class T>
std::ostream& operator<<(std::ostream& os, const DualQuaternion<T>& q) {
  return os << q.primal() << " + ε" << q.dual();
}

using DualQuaterniond = DualQuaternion<double>;
using DualQuaternionf = DualQuaternion<float>;

}  // namespace dqanim
