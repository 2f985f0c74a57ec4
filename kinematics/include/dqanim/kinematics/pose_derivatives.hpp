#pragma once
/// \file
/// Velocity and acceleration of a rigid motion: the body twist and its time derivative.
///
/// For a motion X(t) = parent_T_body(t) (a unit dual quaternion) the body twist (ω, v) is
///   X* Ẋ = ½ (ω + ε v)   (a pure dual quaternion; X* = X⁻¹ for unit X),
/// i.e. ω is the angular velocity and v the velocity of the body origin, both expressed in the
/// body frame (X = R + (ε/2) T R gives ω = 2 R* Ṙ and v = Rᵀ ṫ). Units: rad per unit of scene
/// time and length per unit of scene time. Its derivative follows from X* Ẍ + Ẋ* Ẋ:
///   d/dt (ω + εv) = 2 (Ẋ* Ẋ + X* Ẍ).
/// Conversely Ẋ = ½ X Ŵ and Ẍ = ½ X Ŵ′ + ¼ X Ŵ² with Ŵ = ω + εv as a pure dual quaternion.
///
/// Composition (a body with a parent): X = P C gives Ẋ = Ṗ C + P Ċ and
/// Ẍ = P̈ C + 2 Ṗ Ċ + P C̈, from which the child's world body twist follows by the formula above
/// (it equals Ad_{C⁻¹} W_P + W_C).
///
/// Example:
///
///     const PoseDerivatives d = motion.derivativesAt(t);  // pose, body twist and its derivative

#include <Eigen/Core>
#include <array>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/screw_derivatives.hpp"

namespace dqanim {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// A pose with its velocity and acceleration as body twists (see the file comment).
struct PoseDerivatives {
  DualQuaterniond pose;  ///< parent_T_body (unit)
  /// (ωx, ωy, ωz, vx, vy, vz): angular velocity and origin velocity in the body frame.
  Vector6d body_twist = Vector6d::Zero();
  /// d/dt of body_twist (the components as seen in the moving body frame).
  Vector6d body_twist_derivative = Vector6d::Zero();
};

/// The pure dual quaternion ω + εv of a twist (ω, v).
DualQuaterniond twistQuaternion(const Vector6d& twist);
/// The twist (ω, v) of a pure dual quaternion ω + εv (the scalar parts are dropped).
Vector6d twistVector(const DualQuaterniond& pure);

/// Body twist and derivative from X, Ẋ, Ẍ: W = 2 X* Ẋ, Ẇ = 2 (Ẋ* Ẋ + X* Ẍ).
/// Precondition: X is unit and Ẋ, Ẍ are derivatives of a unit curve.
PoseDerivatives fromPoseJet(const DualQuaternionJet<double>& x);
/// X, Ẋ = ½ X Ŵ, Ẍ = ½ X Ŵ′ + ¼ X Ŵ² (the inverse of fromPoseJet()).
DualQuaternionJet<double> toPoseJet(const PoseDerivatives& d);

/// X, Ẋ, Ẍ of X = R + (ε/2) Γ R from the rotation's and the translation's (value, first, second
/// time derivatives): Ẋ = Ṙ + (ε/2)(Γ̇R + ΓṘ), Ẍ = R̈ + (ε/2)(Γ̈R + 2Γ̇Ṙ + ΓR̈), Γ = (0, γ).
DualQuaternionJet<double> poseJetFromRotationTranslation(const std::array<Quaterniond, 3>& r,
                                                         const std::array<Eigen::Vector3d, 3>& g);

/// The derivatives of parent · child (world_T_child = world_T_parent · parent_T_child) by the
/// product rule (see the file comment).
PoseDerivatives composeDerivatives(const PoseDerivatives& parent, const PoseDerivatives& child);

}  // namespace dqanim
