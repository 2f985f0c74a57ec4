#pragma once
/// \file
/// The one "pose at time t" interface that every motion implements (helix, keyframe track,
/// constant pose, motion polynomial, composition), so that scene loading and rendering never need
/// to know which kind of motion a body has.
///
/// Example:
///
///     class Spin final : public Motion {  // a quarter turn about z per unit of time
///      public:
///       DualQuaterniond poseAt(double t) const override {
///         return DualQuaterniond::fromRotation(
///             Quaterniond::fromAxisAngle(Eigen::Vector3d::UnitZ(), t * std::numbers::pi / 2));
///       }
///     };

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/pose_derivatives.hpp"

namespace dqanim {

/// A rigid motion t ↦ parent_T_body(t).
///
/// poseAt(t) is a unit dual quaternion mapping body coordinates to the parent's (the world's for a
/// body without parent): p_parent = poseAt(t).transformPoint(p_body). Implementations are
/// immutable after construction and safe to call from several threads at once.
/// The default derivativesAt()'s relative step: about ε^(1/4), which balances the O(h²) truncation
/// error against the ε/h² rounding error of the second difference.
inline constexpr double kMotionDerivativeStep = 1e-4;

class Motion {
 public:
  virtual ~Motion() = default;
  /// The pose at time t (any real t; motions defined on an interval clamp or extend as they
  /// document).
  virtual DualQuaterniond poseAt(double t) const = 0;

  /// The pose with its body twist (ω, v) and the twist's time derivative at t
  /// (pose_derivatives.hpp: body frame, per unit of scene time).
  ///
  /// Default: central differences of poseAt() with step h = kMotionDerivativeStep ·
  /// max(1, |t|), Ẋ ≈ (X(t+h) − X(t−h))/2h, Ẍ ≈ (X(t+h) − 2X(t) + X(t−h))/h² (the neighbours'
  /// signs aligned with X(t)), accurate to about 1e-7 relative for a smooth motion; across a kink
  /// (a key of piecewise ScLerp) it averages the two sides. The motions of kinematics/ override it
  /// with exact formulas (KeyframeTrack, HelixMotion, ConstantMotion, ComposedMotion,
  /// MotionPolynomialMotion).
  virtual PoseDerivatives derivativesAt(double t) const;
};

}  // namespace dqanim
