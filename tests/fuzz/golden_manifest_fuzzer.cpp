// libFuzzer harness for the golden manifest reader (preview/golden_manifest.hpp): any bytes,
// written to a file, must be read as a manifest or refused with a message of one line that names
// the file, never crash, abort or hang; a manifest read has entries, each with a folder name
// (unique, no '/', not "." or ".."), increasing frames and a size that parses. Built by the
// `fuzz` preset (clang); tools/fuzz.sh runs it with the seeds tests/fuzz/seeds/golden.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>

#include "dqanim/preview/golden_manifest.hpp"
#include "fuzz_scratch.hpp"

namespace {

const std::filesystem::path& scratchDirectory() {
  static const dqanim::fuzz::ScratchDirectory dir("dqanim-golden-fuzz");
  return dir.path();
}

void checkEntry(const dqanim::preview::GoldenEntry& entry) {
  if (entry.name.empty() || entry.name == "." || entry.name == ".." ||
      entry.name.find('/') != std::string::npos || entry.frames.empty()) {
    std::abort();
  }
  for (std::size_t i = 1; i < entry.frames.size(); ++i) {
    if (entry.frames[i] <= entry.frames[i - 1]) std::abort();
  }
  if (entry.frames.front() < 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path path = scratchDirectory() / "manifest";
  dqanim::fuzz::writeInput(path, bytes);
  const auto manifest = dqanim::preview::readGoldenManifest(path);
  std::filesystem::remove(path);
  if (!manifest.ok()) {
    const std::string& message = manifest.error().message;
    if (message.rfind(path.string(), 0) != 0 || !dqanim::fuzz::isOneCleanLine(message)) {
      std::abort();
    }
    return 0;
  }
  if (manifest->entries.empty()) std::abort();
  std::set<std::string> names;
  for (const dqanim::preview::GoldenEntry& entry : manifest->entries) {
    checkEntry(entry);
    if (!names.insert(entry.name).second) std::abort();
  }
  return 0;
}
