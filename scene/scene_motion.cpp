// MotionSpec → Motion, parents composed (see scene_motion.hpp).
#include "scene/scene_motion.hpp"

#include <type_traits>
#include <utility>
#include <variant>

#include "kinematics/helix.hpp"
#include "kinematics/motions.hpp"

namespace dqanim::scene {
namespace {

KeyframeTrackOptions trackOptions(const KeyframesSpec& spec) {
  KeyframeTrackOptions options;
  switch (spec.interpolation) {
    case Interpolation::kSclerp:
      options.interpolation = KeyframeInterpolation::kScLerp;
      break;
    case Interpolation::kSlerp:
      options.interpolation = KeyframeInterpolation::kSlerp;
      break;
    case Interpolation::kNlerp:
      options.interpolation = KeyframeInterpolation::kNLerp;
      break;
  }
  options.translation = spec.translation == TranslationCurve::kLagrange
                            ? TranslationInterpolation::kLagrange
                            : TranslationInterpolation::kLinear;
  options.shortest_path = spec.shortest_path;
  return options;
}

}  // namespace

Result<std::shared_ptr<const Motion>> makeMotion(const MotionSpec& spec, const TimeRange& time,
                                                 const std::string& pointer) {
  (void)time;
  return std::visit(
      [&](const auto& s) -> Result<std::shared_ptr<const Motion>> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, HelixSpec>) {
          return std::shared_ptr<const Motion>(
              std::make_shared<HelixMotion>(s.alpha, s.beta, s.period));
        } else if constexpr (std::is_same_v<S, StaticSpec>) {
          return std::shared_ptr<const Motion>(std::make_shared<ConstantMotion>(s.pose));
        } else if constexpr (std::is_same_v<S, KeyframesSpec>) {
          std::vector<dqanim::Keyframe> keys;
          keys.reserve(s.keys.size());
          for (const Keyframe& k : s.keys) keys.push_back({k.time, k.pose});
          // The parser checked the same preconditions; this keeps a hand-built Scene honest.
          if (const std::string problem = validateKeyframes(keys); !problem.empty()) {
            return Error{pointer + ": " + problem};
          }
          return std::shared_ptr<const Motion>(
              std::make_shared<KeyframeTrack>(std::move(keys), trackOptions(s)));
        } else {
          return Error{pointer +
                       ": \"motion_polynomial\" motions are not available in this build"};
        }
      },
      spec);
}

Result<SceneMotion> SceneMotion::build(const Scene& scene) {
  SceneMotion m;
  const std::size_t n = scene.bodies.size();
  m.local_.resize(n);
  m.world_.resize(n);
  m.parent_.assign(n, -1);
  m.order_ = parentsFirstOrder(scene);
  for (std::size_t i = 0; i < n; ++i) {
    auto motion = makeMotion(scene.bodies[i].motion, scene.time,
                             "/bodies/" + std::to_string(i) + "/motion");
    if (!motion) return motion.error();
    m.local_[i] = std::move(*motion);
    if (scene.bodies[i].parent_index) m.parent_[i] = static_cast<long>(*scene.bodies[i].parent_index);
  }
  for (std::size_t i : m.order_) {
    m.world_[i] = m.parent_[i] < 0 ? m.local_[i]
                                   : std::make_shared<ComposedMotion>(
                                         m.world_[static_cast<std::size_t>(m.parent_[i])],
                                         m.local_[i]);
  }
  return m;
}

const KeyframeTrack* SceneMotion::keyframeTrack(std::size_t i) const {
  return dynamic_cast<const KeyframeTrack*>(local_[i].get());
}

std::vector<DualQuaterniond> SceneMotion::worldPoses(double t) const {
  std::vector<DualQuaterniond> poses(local_.size());
  for (std::size_t i : order_) {
    const DualQuaterniond local = local_[i]->poseAt(t);
    // world_T_body = world_T_parent · parent_T_body
    poses[i] =
        parent_[i] < 0 ? local : poses[static_cast<std::size_t>(parent_[i])] * local;
  }
  return poses;
}

}  // namespace dqanim::scene
