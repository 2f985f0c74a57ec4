// libFuzzer harness for the scene loader: any byte string must be parsed or refused with a message
// naming the file, never crash, throw, abort or hang. Built by the `fuzz` preset (clang);
// tools/fuzz.sh runs it with the seeds tests/scene/good and tests/bad_inputs/scene.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "dqanim/scene/scene_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const dqanim::Result<dqanim::scene::LoadedScene> result =
      dqanim::scene::parseScene(text, "fuzz.json", DQANIM_SOURCE_DIR "/tests/scene/good");
  if (!result.ok() && result.error().message.rfind("fuzz.json", 0) != 0) std::abort();
  return 0;
}
