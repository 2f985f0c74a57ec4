// Joints of serial robots as motions (see joint_motion.hpp).
#include "dqanim/kinematics/joint_motion.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dqanim/common/assert.hpp"

namespace dqanim {

DualQuaterniond jointDisplacement(JointType type, const Eigen::Vector3d& axis, double q) {
  switch (type) {
    case JointType::kRevolute:
      // J(q) = cos(q/2) + u sin(q/2).
      return DualQuaterniond::fromRotation(Quaterniond::fromAxisAngle(axis, q));
    case JointType::kPrismatic:
      // J(q) = 1 + (ε/2) (0, q u).
      return DualQuaterniond::fromTranslation(q * axis);
    case JointType::kFixed:
      break;
  }
  return DualQuaterniond();
}

JointCurve JointCurve::constant(double value) {
  JointCurve curve;
  curve.times_ = {0.0};
  curve.values_ = {value};
  return curve;
}

JointCurve JointCurve::keys(std::vector<double> times, std::vector<double> values,
                            Interpolation interpolation) {
  DQANIM_ASSERT(!times.empty() && times.size() == values.size(),
                "dqanim::JointCurve::keys(): needs as many values as times, at least one");
  JointCurve curve;
  curve.times_ = std::move(times);
  curve.values_ = std::move(values);
  const std::size_t n = curve.times_.size();
  if (interpolation != Interpolation::kSpline || n < 3) return curve;
  // The natural cubic spline's moments M_i = q″(t_i): M_0 = M_{n−1} = 0 and for 0 < i < n−1
  //   h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 (d_i − d_{i−1}),
  // with h_i = t_{i+1} − t_i and d_i = (q_{i+1} − q_i)/h_i; the tridiagonal system is diagonally
  // dominant and solved by the Thomas algorithm.
  const std::vector<double>& t = curve.times_;
  const std::vector<double>& q = curve.values_;
  std::vector<double> diagonal(n, 1.0), upper(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1];
    const double h1 = t[i + 1] - t[i];
    const double lower = h0;
    diagonal[i] = 2 * (h0 + h1);
    upper[i] = h1;
    rhs[i] = 6 * ((q[i + 1] - q[i]) / h1 - (q[i] - q[i - 1]) / h0);
    // Eliminate the lower entry with the previous row (row 0 is M_0 = 0: upper 0).
    const double factor = lower / diagonal[i - 1];
    diagonal[i] -= factor * upper[i - 1];
    rhs[i] -= factor * rhs[i - 1];
  }
  std::vector<double> moments(n, 0.0);
  for (std::size_t i = n - 1; i-- > 1;) {
    moments[i] = (rhs[i] - upper[i] * moments[i + 1]) / diagonal[i];
  }
  curve.moments_ = std::move(moments);
  return curve;
}

double JointCurve::valueAt(double t) const {
  if (times_.size() == 1 || t <= times_.front()) return values_.front();
  if (t >= times_.back()) return values_.back();
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) -
      1;
  const double h = times_[i + 1] - times_[i];
  const double a = (times_[i + 1] - t) / h;  // weight of key i
  const double b = 1 - a;                    // weight of key i + 1
  const double linear = a * values_[i] + b * values_[i + 1];
  if (moments_.empty()) return linear;
  // q(t) = a q_i + b q_{i+1} + ((a³ − a) M_i + (b³ − b) M_{i+1}) h²/6.
  return linear + ((a * a * a - a) * moments_[i] + (b * b * b - b) * moments_[i + 1]) * h * h / 6;
}

JointMotion::JointMotion(const DualQuaterniond& origin, JointType type, const Eigen::Vector3d& axis,
                         std::shared_ptr<const JointCurve> value, double multiplier, double offset)
    : origin_(origin),
      type_(type),
      axis_(axis),
      value_(std::move(value)),
      multiplier_(multiplier),
      offset_(offset) {}

double JointMotion::jointValueAt(double t) const {
  return value_ ? multiplier_ * value_->valueAt(t) + offset_ : offset_;
}

DualQuaterniond JointMotion::poseAt(double t) const {
  // parent_T_child = parent_T_joint · J(q).
  return origin_ * jointDisplacement(type_, axis_, jointValueAt(t));
}

}  // namespace dqanim
