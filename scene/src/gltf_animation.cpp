// Evaluating glTF animations (gltf_animation.hpp): Appendix C of the glTF 2.0 specification.
#include "dqanim/scene/gltf_animation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dqanim/kinematics/interpolation.hpp"

namespace dqanim::scene {

namespace {

Eigen::Vector4d element(const GltfChannel& channel, std::size_t i) {
  const int n = channel.components();
  Eigen::Vector4d v = Eigen::Vector4d::Zero();
  for (int c = 0; c < n; ++c) v[c] = channel.values[i * static_cast<std::size_t>(n) + c];
  return v;
}

/// (x, y, z, w) as a quaternion, scalar first.
Quaterniond quaternionXyzw(const Eigen::Vector4d& v) { return Quaterniond(v[3], v[0], v[1], v[2]); }

Eigen::Vector4d xyzw(const Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

/// A rotation value normalized, unchanged for the other paths.
Eigen::Vector4d finish(const GltfChannel& channel, const Eigen::Vector4d& v) {
  if (channel.path != GltfPath::kRotation) return v;
  return v / v.norm();
}

/// A CUBICSPLINE rotation p(u) normalized; where p vanishes, the nearer key's value. p = 0 is
/// reached by legitimate files: from q to −q (the same rotation) with zero tangents p(½) = 0
/// exactly, the rotation being q on both sides; and tangents of 3e38 cancel to 0 at u = ½ in
/// double. Its direction is undefined there, so the nearer key stands in (for q → −q the limit
/// itself), instead of 0 / 0.
Eigen::Vector4d finishCubicRotation(const GltfChannel& channel, const Eigen::Vector4d& p,
                                    std::size_t k, double u) {
  const double norm = p.norm();
  if (norm > 0 && std::isfinite(norm)) return p / norm;
  return finish(channel, channel.keyValue(u < 0.5 ? k : k + 1));
}

}  // namespace

Eigen::Vector4d GltfChannel::keyValue(std::size_t k) const {
  return element(*this, interpolation == GltfInterpolation::kCubicSpline ? 3 * k + 1 : k);
}

Eigen::Vector4d evaluateGltfChannel(const GltfChannel& channel, double t) {
  const std::vector<double>& times = channel.times;
  // Clamped outside the keys; the key's own value at a key time.
  if (t <= times.front()) return finish(channel, channel.keyValue(0));
  if (t >= times.back()) return finish(channel, channel.keyValue(times.size() - 1));
  const auto k =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1);
  if (t == times[k] || channel.interpolation == GltfInterpolation::kStep) {
    return finish(channel, channel.keyValue(k));
  }
  const double delta = times[k + 1] - times[k];
  const double u = (t - times[k]) / delta;
  if (channel.interpolation == GltfInterpolation::kLinear) {
    const Eigen::Vector4d a = channel.keyValue(k);
    const Eigen::Vector4d b = channel.keyValue(k + 1);
    if (channel.path != GltfPath::kRotation) return (1 - u) * a + u * b;
    // Slerp on the shorter arc between the normalized keys.
    return xyzw(
        slerpShortestPath(quaternionXyzw(a).normalized(), quaternionXyzw(b).normalized(), u));
  }
  // p(u) = (2u³ − 3u² + 1) v_k + Δ (u³ − 2u² + u) b_k + (−2u³ + 3u²) v_{k+1} + Δ (u³ − u²) a_{k+1}
  const double u2 = u * u;
  const double u3 = u2 * u;
  const Eigen::Vector4d v_k = element(channel, 3 * k + 1);
  const Eigen::Vector4d b_k = element(channel, 3 * k + 2);
  const Eigen::Vector4d v_next = element(channel, 3 * (k + 1) + 1);
  const Eigen::Vector4d a_next = element(channel, 3 * (k + 1));
  const Eigen::Vector4d p = (2 * u3 - 3 * u2 + 1) * v_k + delta * (u3 - 2 * u2 + u) * b_k +
                            (-2 * u3 + 3 * u2) * v_next + delta * (u3 - u2) * a_next;
  if (channel.path == GltfPath::kRotation) return finishCubicRotation(channel, p, k, u);
  return p;
}

GltfSimilarity GltfSimilarity::operator*(const GltfSimilarity& child) const {
  // (t_a + s_a R_a t_b, R_a R_b, s_a s_b)
  GltfSimilarity out;
  out.translation = translation + scale * rotation.rotate(child.translation);
  out.rotation = (rotation * child.rotation).normalized();
  out.scale = scale * child.scale;
  return out;
}

DualQuaterniond GltfSimilarity::pose() const {
  return DualQuaterniond::fromRotationTranslation(rotation, translation);
}

GltfSimilarity GltfChainNode::localAt(double t) const {
  GltfSimilarity local = rest;
  if (translation) local.translation = evaluateGltfChannel(*translation, t).head<3>();
  if (rotation) local.rotation = quaternionXyzw(evaluateGltfChannel(*rotation, t));
  // Uniform (checked when read): the first component stands for all three.
  if (scale) local.scale = evaluateGltfChannel(*scale, t)[0];
  return local;
}

GltfSimilarity GltfNodeAnimation::worldAt(double t) const {
  GltfSimilarity world;
  for (const GltfChainNode& node : chain) world = world * node.localAt(t);
  return world;
}

std::vector<double> GltfNodeAnimation::keyTimes() const {
  std::vector<double> times;
  for (const GltfChainNode& node : chain) {
    for (const auto* channel : {&node.translation, &node.rotation, &node.scale}) {
      if (*channel) times.insert(times.end(), (*channel)->times.begin(), (*channel)->times.end());
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

DualQuaterniond gltfYUpToZUp() {
  return DualQuaterniond::fromRotation(
      Quaterniond::fromAxisAngle(Eigen::Vector3d::UnitX(), std::numbers::pi / 2));
}

DualQuaterniond GltfNodeMotion::poseAt(double t) const {
  return up_ * animation_->worldAt(t).pose();
}

}  // namespace dqanim::scene
