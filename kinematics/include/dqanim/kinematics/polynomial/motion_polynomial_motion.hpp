#pragma once
/// \file
/// The rigid motion of a motion polynomial (thesis Def. 6.8, Trditev 6.11 with our factor ½):
/// at parameter t the pose x ↦ (P1 x P1* + 2 P2 P1*) / (P1 P1*), P(t) = P1 + ε P2, i.e. the unit
/// dual quaternion P(t) / |P1(t)| (after Study projection against rounding). The motion is closed:
/// as t → ±∞ the pose tends to that of the leading coefficient A_n (1 for a monic P), so the curve
/// is a loop over the projective line ℝ ∪ {∞}.
///
/// The whole loop is swept by s ∈ [0, 1] through t(s) = c + r tan(π (s − ½)), evaluated
/// homogeneously as P(c sin πs − r cos πs, sin πs) = Σ A_i a^i b^{n−i}, which is smooth at s = 0 and
/// s = 1 (both t = ∞) and needs no special case there. The centre c and radius r default to the
/// mean real part and the mean imaginary part of the norm polynomial's roots, so equal steps in s
/// spend their time where the motion happens.
///
/// Example:
///
///     const MotionPolynomialMotion motion(c);  // poseAt(t): the unit pose of C(t)
///     const DualQuaterniond pose = motion.poseAt(0.5);

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <utility>
#include <vector>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/motion.hpp"
#include "dqanim/kinematics/polynomial/dual_quaternion_polynomial.hpp"
#include "dqanim/kinematics/polynomial/real_polynomial.hpp"
#include "dqanim/kinematics/pose_derivatives.hpp"

namespace dqanim {

/// A homogeneous parameter (a, b), t = a/b, with its first two time derivatives: a = {a, ȧ, ä},
/// b = {b, ḃ, b̈}.
struct HomogeneousParameterJet {
  std::array<double, 3> a{};
  std::array<double, 3> b{};
};

/// A motion polynomial as a Motion.
///
/// poseAt(time) follows the parametrization chosen at construction: the polynomial parameter
/// itself (time = t) or the whole closed motion swept once per `period` (time ↦ s = time/period
/// modulo 1, then t(s) as above). Class invariant: the polynomial's primal part has no real root
/// (every finite t is a pose) and its leading coefficient is invertible (t = ∞ is a pose); both
/// hold for every motion polynomial that factors into rotations.
class MotionPolynomialMotion : public Motion {
 public:
  enum class Parametrization {
    kParameter,  ///< poseAt(t) is the pose at polynomial parameter t
    kWholeMotion,  ///< poseAt(time) sweeps ℝ ∪ {∞} once per period, starting and ending at t = ∞
  };

  /// Precondition: p has an invertible leading coefficient; period > 0. For a user's polynomial
  /// pass normalizeMotionPolynomial()'s (the same poses, in its parameter u = t / 2^σ): then no
  /// evaluation overflows or underflows.
  explicit MotionPolynomialMotion(DualQuaternionPolynomiald p,
                                  Parametrization parametrization = Parametrization::kParameter,
                                  double period = 1.0)
      : p_(std::move(p)), parametrization_(parametrization), period_(period) {
    DQANIM_ASSERT(p_.hasInvertibleLeading(),
                  "dqanim::MotionPolynomialMotion::MotionPolynomialMotion(): the leading "
                  "coefficient is not invertible");
    DQANIM_ASSERT(period > 0.0,
                  "dqanim::MotionPolynomialMotion::MotionPolynomialMotion(): the period is not "
                  "positive");
    const RealPolynomiald norm = p_.normPolynomial().real.trimmed();
    // Without roots (a numeric failure of the root finder) the sweep keeps c = 0, r = 1: still the
    // whole motion, only spread differently over s.
    const auto found = norm.degree() >= 2 ? polynomialRoots(norm)
                                          : Result<std::vector<std::complex<double>>>(Error{});
    if (found) {
      const std::vector<std::complex<double>>& roots = *found;
      double re = 0.0, im = 0.0;
      for (const auto& z : roots) {
        re += z.real();
        im += std::abs(z.imag());
      }
      center_ = re / static_cast<double>(roots.size());
      radius_ = im / static_cast<double>(roots.size());
      if (!(radius_ > 1e-9)) radius_ = 1.0;
    }
  }

  const DualQuaternionPolynomiald& polynomial() const { return p_; }

  /// The pose of the chosen parametrization with its body twist and derivative, analytically
  /// (derivativesAtHomogeneous() of the parameter's jet): for kParameter (t, 1), for kWholeMotion
  /// (c sin πs − r cos πs, sin πs) with s = time/period, both derivatives of which are
  /// −(π/period)² times the value.
  PoseDerivatives derivativesAt(double time) const override;

  /// The pose at P_h(a, b) = Σ A_i a^i b^{n−i} and its derivatives for a moving (a, b): Q, Q̇, Q̈
  /// by the product rule on each a^i b^{n−i}, then X = Q g^{−1/2} with g = |Q1|² (a motion
  /// polynomial keeps Q on the Study quadric, so X is unit), Ẋ = Q̇ n + Q ṅ, Ẍ = Q̈ n + 2 Q̇ ṅ + Q n̈,
  /// n = g^{−1/2}, ṅ = −½ g^{−3/2} ġ, n̈ = ¾ g^{−5/2} ġ² − ½ g^{−3/2} g̈, ġ = 2⟨Q1, Q̇1⟩,
  /// g̈ = 2(|Q̇1|² + ⟨Q1, Q̈1⟩); fromPoseJet() gives the twists. Q, Q̇, Q̈ are first scaled by the
  /// same power of two as unitPose() scales Q. The pose is unitPose(P_h(a, b)) by Horner, as poseAt() gives it.
  /// Precondition: Q1 ≠ 0.
  PoseDerivatives derivativesAtHomogeneous(const HomogeneousParameterJet& ab) const;

  /// The pose at the chosen parametrization (see the class doc).
  DualQuaterniond poseAt(double time) const override {
    if (parametrization_ == Parametrization::kParameter) return poseAtParameter(time);
    double s = std::fmod(time / period_, 1.0);
    if (s < 0.0) s += 1.0;
    return poseAtSweep(s);
  }

  /// The pose at parameter t: P(t) / |P1(t)|, Study-projected (Trditev 6.11, factor ½ kept).
  /// For |t| > 1 evaluated homogeneously at (2^{−k} t, 2^{−k}) with 2^{k−1} ≤ |t| < 2^k, which is
  /// 2^{−kn} P(t) with the same digits but cannot overflow for any finite t and degree.
  /// t = ±∞ is the point t = ∞ of the closed motion, poseAtInfinity() (NaN gives the same rather
  /// than a NaN pose). Precondition: P1(t) ≠ 0 (true for all t unless the primal part has the
  /// real root t).
  DualQuaterniond poseAtParameter(double t) const {
    if (!std::isfinite(t)) return poseAtInfinity();
    DualQuaterniond q;
    if (std::abs(t) > 1.0) {
      const int k = std::ilogb(t) + 1;
      q = p_.evaluateHomogeneous(std::ldexp(t, -k), std::ldexp(1.0, -k));
    } else {
      q = p_(t);
    }
    DQANIM_ASSERT(q.primal().coefficients().cwiseAbs().maxCoeff() > 0.0,
                  "dqanim::MotionPolynomialMotion::poseAtParameter(): the primal part vanishes "
                  "at this parameter");
    return unitPose(q);
  }
  /// The pose at t = ∞: that of the leading coefficient A_n (the identity for a monic P).
  DualQuaterniond poseAtInfinity() const { return unitPose(p_.leading()); }

  /// The pose at sweep parameter s ∈ [0, 1] (s = 0 and s = 1 are t = ∞; s = ½ is t = centre):
  /// P evaluated homogeneously at (c sin πs − r cos πs, sin πs). Any real s is accepted (the sweep
  /// is periodic with period 1 up to the sign of the dual quaternion, which is the same pose).
  DualQuaterniond poseAtSweep(double s) const {
    const double angle = std::numbers::pi * s;  // πs
    const double a = center_ * std::sin(angle) - radius_ * std::cos(angle);
    const double b = std::sin(angle);
    const DualQuaterniond q = p_.evaluateHomogeneous(a, b);
    DQANIM_ASSERT(q.primal().coefficients().cwiseAbs().maxCoeff() > 0.0,
                  "dqanim::MotionPolynomialMotion::poseAtSweep(): the primal part vanishes at "
                  "this parameter");
    return unitPose(q);
  }

  /// The polynomial parameter of sweep parameter s: t(s) = c + r tan(π (s − ½)) (±∞ at the ends).
  double parameterOfSweep(double s) const {
    return center_ + radius_ * std::tan(std::numbers::pi * (s - 0.5));
  }
  /// The inverse of parameterOfSweep(): s(t) = ½ + atan((t − c)/r)/π ∈ (0, 1).
  double sweepOfParameter(double t) const {
    return 0.5 + std::atan((t - center_) / radius_) / std::numbers::pi;
  }

  double center() const { return center_; }
  double radius() const { return radius_; }

  /// q normalized (q / |q1|, Study-projected) after scaling q by 2^{−e}, e the exponent of its
  /// largest primal entry: the same digits as q.normalized() wherever |q1|² is representable, and
  /// no underflow to a "zero" primal part (or overflow) otherwise. Precondition: q1 ≠ 0.
  static DualQuaterniond unitPose(const DualQuaterniond& q) {
    return scaledByPowerOfTwo(q, -largestExponent(q)).normalized();
  }

 private:
  DualQuaternionPolynomiald p_;
  Parametrization parametrization_;
  double period_;
  double center_ = 0.0;
  double radius_ = 1.0;
};

}  // namespace dqanim
