// libFuzzer harness for the glTF animation reader (scene/gltf_animation.hpp): any bytes, written
// to a file (.glb when they start with "glTF", else .gltf), must be read as animation 0 of the one
// node it moves or refused with a message of one line, never crash, abort, hang nor exhaust
// memory; what is read must play: the node's world pose at its key times (the first 64) and
// between them is a finite unit dual quaternion, its scale finite. Built by the `fuzz` preset
// (clang); tools/fuzz.sh runs it with the seeds tests/fuzz/seeds/gltf and assets/gltf.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/scene/gltf_animation.hpp"
#include "fuzz_scratch.hpp"

namespace {

/// The key times sampled: enough to reach every interpolation branch, few enough to stay fast.
constexpr std::size_t kMaxSampledKeys = 64;
/// What the reader may read: far above the seeds, far below what would be slow.
constexpr std::uintmax_t kMaxBytes = std::uintmax_t{1} << 20;

const std::filesystem::path& scratchDirectory() {
  static const dqanim::fuzz::ScratchDirectory dir("dqanim-gltf-fuzz");
  return dir.path();
}

void checkPoseAt(const dqanim::scene::GltfNodeAnimation& animation, double t) {
  const dqanim::scene::GltfSimilarity world = animation.worldAt(t);
  if (!std::isfinite(world.scale)) std::abort();
  const dqanim::DualQuaterniond pose = world.pose();
  if (!pose.coefficients().allFinite() || !pose.isUnitRelative(1e-6)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const bool glb = bytes.substr(0, 4) == "glTF";
  const std::filesystem::path path = scratchDirectory() / (glb ? "motion.glb" : "motion.gltf");
  dqanim::fuzz::writeInput(path, bytes);
  std::vector<std::string> warnings;
  const auto animation =
      dqanim::scene::readGltfNodeAnimation(path, std::size_t{0}, "", kMaxBytes, warnings);
  std::filesystem::remove(path);
  for (const std::string& warning : warnings) {
    if (!dqanim::fuzz::isOneCleanLine(warning)) std::abort();
  }
  if (!animation.ok()) {
    const std::string& message = animation.error().message;
    if (message.empty() || !dqanim::fuzz::isOneCleanLine(message)) std::abort();
    return 0;
  }
  const std::vector<double> times = animation->keyTimes();
  for (std::size_t i = 0; i < times.size() && i < kMaxSampledKeys; ++i) {
    checkPoseAt(*animation, times[i]);
    if (i + 1 < times.size()) checkPoseAt(*animation, 0.5 * times[i] + 0.5 * times[i + 1]);
  }
  if (times.empty()) checkPoseAt(*animation, 0);
  return 0;
}
