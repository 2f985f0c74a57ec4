#pragma once
/// \file
/// The helical motion of the thesis's Example 2.7.
///
/// Example:
///
///     const HelixMotion helix(1.0, 0.5, 2 * std::numbers::pi);  // radius 1, rise 0.5 per t
///     const DualQuaterniond pose = helix.poseAt(1.0);

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/motion.hpp"

namespace dqanim {

/// Example 2.7: the reference point (the body origin, the centre of the cube [−1, 1]³) follows
///   γ(t) = (α cos t − α, α sin t, β t),
/// a helix of radius α about the vertical line through (−α, 0), rising β per radian, and the body
/// turns about its z axis by 2πt/T:
///   R(t) = rotation about z by 2πt/T,   pose(t) = R(t) + (ε/2) (0, γ(t)) R(t)
/// (the weight-first matrix A(t) of §2.2 is toWeightFirstMatrix(poseAt(t))). Defined for every
/// real t; the thesis uses t ∈ [0, T]. γ(0) = 0 and R(0) = 1, so poseAt(0) is the identity.
class HelixMotion final : public Motion {
 public:
  /// The helix with radius `alpha`, rise `beta` per unit of t and turning period `period`.
  /// Precondition: period ≠ 0 and all three finite.
  HelixMotion(double alpha, double beta, double period);

  DualQuaterniond poseAt(double t) const override;
  /// Exact: R′ = (π/T) k R, R″ = −(π/T)² R, γ′ = (−α sin t, α cos t, β), γ″ = (−α cos t,
  /// −α sin t, 0), combined by poseJetFromRotationTranslation(). The body twist is
  /// ω = (0, 0, 2π/T), v = Rᵀ γ′.
  PoseDerivatives derivativesAt(double t) const override;

  /// γ(t) = (α cos t − α, α sin t, β t).
  Eigen::Vector3d curve(double t) const;
  /// The rotation about z by 2πt/T.
  Quaterniond rotation(double t) const;

  double alpha() const { return alpha_; }
  double beta() const { return beta_; }
  double period() const { return period_; }

 private:
  double alpha_;
  double beta_;
  double period_;
};

}  // namespace dqanim
