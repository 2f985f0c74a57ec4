#include "dqanim/kinematics/helix.hpp"

#include <cmath>
#include <numbers>

#include "dqanim/common/assert.hpp"

namespace dqanim {

HelixMotion::HelixMotion(double alpha, double beta, double period)
    : alpha_(alpha), beta_(beta), period_(period) {
  DQANIM_ASSERT(std::isfinite(alpha) && std::isfinite(beta) && std::isfinite(period),
                "dqanim::HelixMotion::HelixMotion(): the parameters must be finite");
  DQANIM_ASSERT(period != 0.0, "dqanim::HelixMotion::HelixMotion(): the period is zero");
}

Eigen::Vector3d HelixMotion::curve(double t) const {
  // γ(t) = (α cos t − α, α sin t, β t)
  return {alpha_ * std::cos(t) - alpha_, alpha_ * std::sin(t), beta_ * t};
}

Quaterniond HelixMotion::rotation(double t) const {
  // R(t): about z by 2πt/T, i.e. cos(πt/T) + k sin(πt/T)
  const double half = std::numbers::pi * t / period_;
  return Quaterniond(std::cos(half), 0.0, 0.0, std::sin(half));
}

DualQuaterniond HelixMotion::poseAt(double t) const {
  // R(t) + (ε/2) (0, γ(t)) R(t)
  return DualQuaterniond::fromRotationTranslation(rotation(t), curve(t));
}

PoseDerivatives HelixMotion::derivativesAt(double t) const {
  const double rate = std::numbers::pi / period_;  // the half angle's rate π/T
  const Quaterniond r = rotation(t);
  // R′ = (π/T) k R,  R″ = −(π/T)² R
  const Quaterniond r1 = Quaterniond(0.0, 0.0, 0.0, rate) * r;
  const Quaterniond r2 = r * (-rate * rate);
  const Eigen::Vector3d g1(-alpha_ * std::sin(t), alpha_ * std::cos(t), beta_);
  const Eigen::Vector3d g2(-alpha_ * std::cos(t), -alpha_ * std::sin(t), 0.0);
  return fromPoseJet(poseJetFromRotationTranslation({r, r1, r2}, {curve(t), g1, g2}));
}

}  // namespace dqanim
