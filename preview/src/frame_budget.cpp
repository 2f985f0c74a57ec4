// A frame's size judged by the resource policy (see frame_budget.hpp).
#include "dqanim/preview/frame_budget.hpp"

#include <string>

#include "dqanim/preview/scene_view.hpp"
#include "dqanim/scene/image_size.hpp"

namespace dqanim::preview {

std::uint64_t meshDraws(const scene::Scene& scene, std::optional<int> strobe_count) {
  if (strobe_count) {
    return policy::saturatingProduct(scene.bodies.size(),
                                     static_cast<std::uint64_t>(std::max(*strobe_count, 0)));
  }
  std::uint64_t draws = 0;
  for (const scene::BodySpec& body : scene.bodies) {
    draws += 1 + static_cast<std::uint64_t>(std::max(body.ghosts, 0));
  }
  return draws;
}

std::uint64_t trailPoints(const scene::Scene& scene) {
  std::uint64_t points = 0;
  for (const scene::BodySpec& body : scene.bodies) {
    if (body.trail) points += kTrailSamples + 2;
  }
  return points;
}

Result<void> checkFrameBudget(const scene::Scene& scene, const policy::Policy& policy,
                              std::optional<int> strobe_count) {
  const scene::OutputSettings& out = scene.output;
  if (auto ok = scene::checkImagePixels(out.width, out.height, out.samples, policy); !ok) {
    return Error{"/output: " + ok.error().message, ErrorKind::kBadInput};
  }
  const std::string bodies = std::to_string(scene.bodies.size()) + " bodies";
  const std::string what = strobe_count ? bodies + " × " + std::to_string(*strobe_count) + " poses"
                                        : bodies + " with their ghosts";
  if (auto ok = policy.check(policy::Limit::kDrawsPerFrame, meshDraws(scene, strobe_count), what);
      !ok) {
    return Error{"/bodies: " + ok.error().message, ErrorKind::kBadInput};
  }
  if (auto ok =
          policy.check(policy::Limit::kTrailPoints, trailPoints(scene), "the trails of " + bodies);
      !ok) {
    return Error{"/bodies: " + ok.error().message, ErrorKind::kBadInput};
  }
  return {};
}

}  // namespace dqanim::preview
