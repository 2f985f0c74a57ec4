// libFuzzer harness beyond the parser: a scene that parses must build its motion or be refused
// with a message naming the JSON location, and every pose it then gives — at the frame times, in
// the trails, bounds and ghosts of the scene view (preview/scene_view.hpp, no GL) — must be a
// finite unit dual quaternion; nothing may crash, throw, abort or hang. Built by the `fuzz` preset
// (clang); tools/fuzz.sh runs it with the example scenes and the scene corpus as seeds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/preview/scene_view.hpp"
#include "dqanim/scene/scene_motion.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace {

using dqanim::DualQuaterniond;

/// Scenes larger than this are parsed and built but not viewed (the view samples every body
/// hundreds of times; the fuzzer looks for wrong answers, not for slow large inputs).
constexpr std::size_t kMaxViewedBodies = 16;

/// Finite, unit primal and on the Study quadric (a rigid transform, not a shear): |Q1|² − 1 and
/// 2⟨Q1, Q2⟩ within 1e-6, the residual relative to |Q2| (rounding alone gives ε·|t| for a pose
/// far from the origin). 1e-6 is far above the rounding of a parent chain of the fuzzer's depth
/// and far below any pose that went wrong.
bool finiteUnit(const DualQuaterniond& q) {
  return q.coefficients().allFinite() && q.isUnitRelative(1e-6);
}

void checkPoses(const dqanim::scene::Scene& scene, const dqanim::scene::SceneMotion& motion) {
  const int frames = scene.output.frames;
  for (int i : {0, frames / 2, frames - 1}) {
    for (const DualQuaterniond& q : motion.worldPoses(dqanim::scene::frameTime(scene, i))) {
      if (!finiteUnit(q)) std::abort();
    }
  }
}

void checkView(const dqanim::scene::Scene& scene, const dqanim::scene::SceneMotion& motion) {
  const std::size_t n = scene.bodies.size();
  std::vector<dqanim::renderer::MeshHandle> handles;
  for (std::size_t i = 0; i < n; ++i) handles.push_back({static_cast<std::uint32_t>(i + 1)});
  const std::vector<dqanim::renderer::Bounds> bounds(
      n, dqanim::renderer::Bounds{glm::vec3(-0.5f), glm::vec3(0.5f)});
  const dqanim::preview::SceneView view(
      scene, motion, handles, bounds,
      static_cast<double>(scene.output.width) / scene.output.height);
  const dqanim::renderer::DrawList frame = view.frameAt(scene.time.end);
  // A moving camera is placed at every frame: finite, like the poses that carry it.
  for (const glm::vec3& p : {frame.camera.position, frame.camera.target, frame.camera.up}) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) std::abort();
  }
  for (const auto& mesh : frame.meshes) {
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        if (!std::isfinite(mesh.world_from_body[c][r])) std::abort();
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto loaded =
      dqanim::scene::parseScene(text, "fuzz.json", DQANIM_SOURCE_DIR "/tests/scene/good");
  if (!loaded.ok()) return 0;  // the parser's own harness checks refusals
  const dqanim::scene::Scene& scene = loaded->scene;
  const auto motion = dqanim::scene::SceneMotion::build(scene);
  if (!motion.ok()) {
    const std::string& message = motion.error().message;
    if (message.rfind("/bodies/", 0) != 0 && message.rfind("/camera/motion: ", 0) != 0) {
      std::abort();
    }
    return 0;
  }
  checkPoses(scene, *motion);
  if (scene.bodies.size() <= kMaxViewedBodies) checkView(scene, *motion);
  return 0;
}
