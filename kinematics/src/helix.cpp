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

}  // namespace dqanim
