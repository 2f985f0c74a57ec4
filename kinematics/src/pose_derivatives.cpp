#include "dqanim/kinematics/pose_derivatives.hpp"

#include <algorithm>
#include <cmath>

#include "dqanim/kinematics/motion.hpp"

namespace dqanim {

DualQuaterniond twistQuaternion(const Vector6d& twist) {
  return DualQuaterniond(Quaterniond::pure(twist.head<3>()), Quaterniond::pure(twist.tail<3>()));
}

Vector6d twistVector(const DualQuaterniond& pure) {
  Vector6d w;
  w << pure.primal().vec(), pure.dual().vec();
  return w;
}

PoseDerivatives fromPoseJet(const DualQuaternionJet<double>& x) {
  PoseDerivatives d;
  d.pose = x.value;
  // W = 2 X* Ẋ
  d.body_twist = 2.0 * twistVector(x.value.conjugated() * x.first);
  // Ẇ = 2 (Ẋ* Ẋ + X* Ẍ)
  d.body_twist_derivative =
      2.0 * twistVector(x.first.conjugated() * x.first + x.value.conjugated() * x.second);
  return d;
}

DualQuaternionJet<double> toPoseJet(const PoseDerivatives& d) {
  const DualQuaterniond w = twistQuaternion(d.body_twist);
  const DualQuaterniond w_dot = twistQuaternion(d.body_twist_derivative);
  // Ẋ = ½ X Ŵ,  Ẍ = ½ X Ŵ′ + ¼ X Ŵ²
  return {d.pose, d.pose * w * 0.5, d.pose * w_dot * 0.5 + d.pose * (w * w) * 0.25};
}

DualQuaternionJet<double> poseJetFromRotationTranslation(const std::array<Quaterniond, 3>& r,
                                                         const std::array<Eigen::Vector3d, 3>& g) {
  const Quaterniond g0 = Quaterniond::pure(g[0]), g1 = Quaterniond::pure(g[1]),
                    g2 = Quaterniond::pure(g[2]);
  // X = R + ε ½ Γ R:  X′ = R′ + ε ½ (Γ′R + ΓR′),  X″ = R″ + ε ½ (Γ″R + 2Γ′R′ + ΓR″)
  return {DualQuaterniond(r[0], g0 * r[0] * 0.5),
          DualQuaterniond(r[1], (g1 * r[0] + g0 * r[1]) * 0.5),
          DualQuaterniond(r[2], (g2 * r[0] + g1 * r[1] * 2.0 + g0 * r[2]) * 0.5)};
}

PoseDerivatives composeDerivatives(const PoseDerivatives& parent, const PoseDerivatives& child) {
  const DualQuaternionJet<double> p = toPoseJet(parent);
  const DualQuaternionJet<double> c = toPoseJet(child);
  // X = P C,  Ẋ = Ṗ C + P Ċ,  Ẍ = P̈ C + 2 Ṗ Ċ + P C̈
  return fromPoseJet({p.value * c.value, p.first * c.value + p.value * c.first,
                      p.second * c.value + p.first * c.first * 2.0 + p.value * c.second});
}

PoseDerivatives Motion::derivativesAt(double t) const {
  const double h = kMotionDerivativeStep * std::max(1.0, std::abs(t));
  const DualQuaterniond x = poseAt(t);
  // The same pose may come back with either sign: align the neighbours with X(t).
  const auto aligned = [&x](const DualQuaterniond& q) {
    return x.primal().dot(q.primal()) < 0.0 ? -q : q;
  };
  const DualQuaterniond after = aligned(poseAt(t + h));
  const DualQuaterniond before = aligned(poseAt(t - h));
  // Ẋ ≈ (X(t+h) − X(t−h))/2h,  Ẍ ≈ (X(t+h) − 2X(t) + X(t−h))/h²
  return fromPoseJet({x, (after - before) / (2.0 * h), (after - x * 2.0 + before) / (h * h)});
}

}  // namespace dqanim
