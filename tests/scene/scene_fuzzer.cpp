// libFuzzer harness for the scene loader: any byte string must be parsed or refused with a message
// naming the file, never crash, throw or abort. Built with -DDQANIM_BUILD_FUZZERS=ON and clang:
//   build/fuzz/tests/scene/scene_fuzzer tests/scene/good tests/scene/bad
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "scene/scene_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const dqanim::Result<dqanim::scene::LoadedScene> result =
      dqanim::scene::parseScene(text, "fuzz.json", DQANIM_SCENE_TEST_DIR "/good");
  if (!result.ok() && result.error().message.rfind("fuzz.json", 0) != 0) std::abort();
  return 0;
}
