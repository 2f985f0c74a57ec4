#include "dqanim/scene/scene_file.hpp"

#include <algorithm>
#include <cmath>

#include "dqanim/common/assert.hpp"

namespace dqanim::scene {

double frameTime(const Scene& scene, int i) {
  const int n = scene.output.frames;
  DQANIM_ASSERT(i >= 0 && i < n, "dqanim::scene::frameTime(): frame index out of range");
  if (n == 1) return scene.time.start;
  // start + i·(end − start)/(N − 1); std::lerp(a, b, 1) is exactly b.
  return std::lerp(scene.time.start, scene.time.end, static_cast<double>(i) / (n - 1));
}

std::optional<TimeRange> motionTimeSpan(const MotionSpec& motion) {
  // One key is a constant pose: it knows no duration.
  if (const auto* keys = std::get_if<KeyframesSpec>(&motion);
      keys && keys->keyframes().size() > 1) {
    return TimeRange{keys->keyframes().front().time, keys->keyframes().back().time};
  }
  if (const auto* gltf = std::get_if<GltfSpec>(&motion); gltf && gltf->animation) {
    const std::vector<double> times = gltf->animation->keyTimes();  // sorted
    if (times.size() > 1) return TimeRange{times.front(), times.back()};
  }
  // A robot link: the keys (or trajectory rows) of the joint that drives it; none for a constant.
  if (const auto* joint = std::get_if<RobotJointSpec>(&motion); joint && joint->value) {
    const std::vector<double>& times = joint->value->times();
    if (times.size() > 1) return TimeRange{times.front(), times.back()};
  }
  return std::nullopt;
}

std::optional<TimeRange> sceneMotionSpan(const Scene& scene) {
  std::optional<TimeRange> span;
  const auto add = [&span](const MotionSpec& motion) {
    const std::optional<TimeRange> own = motionTimeSpan(motion);
    if (!own) return;
    span =
        span ? TimeRange{std::min(span->start, own->start), std::max(span->end, own->end)} : *own;
  };
  for (const BodySpec& body : scene.bodies) add(body.motion);
  if (scene.camera.motion) add(*scene.camera.motion);
  return span;
}

std::string motionTypeName(const MotionSpec& motion) {
  struct Name {
    std::string operator()(const HelixSpec&) const { return "helix"; }
    std::string operator()(const StaticSpec&) const { return "static"; }
    std::string operator()(const KeyframesSpec& keys) const {
      return keys.file.empty() ? "keyframes" : "trajectory";
    }
    std::string operator()(const MotionPolynomialSpec&) const { return "motion_polynomial"; }
    std::string operator()(const GltfSpec&) const { return "gltf"; }
    std::string operator()(const RobotJointSpec&) const { return "robot_joint"; }
  };
  return std::visit(Name{}, motion);
}

std::vector<std::size_t> parentsFirstOrder(const Scene& scene) {
  const std::size_t n = scene.bodies.size();
  std::vector<std::size_t> order;
  order.reserve(n);
  std::vector<bool> placed(n, false);
  // Place each body after its chain of ancestors, root first. A chain is at most n long when
  // there is no cycle; the bound keeps a broken precondition from looping forever.
  std::vector<std::size_t> chain;
  for (std::size_t i = 0; i < n; ++i) {
    chain.clear();
    std::size_t j = i;
    while (!placed[j]) {
      chain.push_back(j);
      DQANIM_ASSERT(chain.size() <= n,
                    "dqanim::scene::parentsFirstOrder(): the parents form a cycle");
      const auto& parent = scene.bodies[j].parent_index;
      if (!parent) break;
      DQANIM_ASSERT(*parent < n, "dqanim::scene::parentsFirstOrder(): parent index out of range");
      j = *parent;
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      if (!placed[*it]) {
        placed[*it] = true;
        order.push_back(*it);
      }
    }
  }
  return order;
}

}  // namespace dqanim::scene
