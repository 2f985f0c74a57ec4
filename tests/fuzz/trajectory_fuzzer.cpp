// libFuzzer harness for the trajectory readers (scene/trajectory_file.hpp): any text, parsed as
// TUM and as CSV (quaternion or matrix columns), must give poses or be refused with a message of
// one line that starts with the file name, never crash, abort or hang; what is read has strictly
// increasing finite times and finite unit poses. Built by the `fuzz` preset (clang);
// tools/fuzz.sh runs it with the seeds tests/fuzz/seeds/trajectory, assets/trajectories and
// tests/bad_inputs/scene/trajectories.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "dqanim/scene/trajectory_file.hpp"
#include "fuzz_scratch.hpp"

namespace {

void check(std::string_view text, dqanim::scene::TrajectoryFormat format) {
  const auto read = dqanim::scene::parseTrajectory(text, format, "fuzz.txt");
  if (!read.ok()) {
    const std::string& message = read.error().message;
    if (message.rfind("fuzz.txt", 0) != 0 || !dqanim::fuzz::isOneCleanLine(message)) std::abort();
    return;
  }
  if (read->samples.empty()) std::abort();
  for (const std::string& warning : read->warnings) {
    if (!dqanim::fuzz::isOneCleanLine(warning)) std::abort();
  }
  double previous = -INFINITY;
  for (const dqanim::Keyframe& key : read->samples) {
    if (!std::isfinite(key.time) || !(key.time > previous)) std::abort();
    previous = key.time;
    if (!key.pose.coefficients().allFinite() || !key.pose.isUnitRelative(1e-6)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  check(text, dqanim::scene::TrajectoryFormat::kTum);
  check(text, dqanim::scene::TrajectoryFormat::kCsv);
  return 0;
}
