// Replays files through a libFuzzer harness without libFuzzer: every seed and every regression
// input (tests/fuzz/regressions/<harness>/, the crashes and hangs fuzzing found) becomes one test
// in the ordinary and the sanitizer builds. The harness aborts on a wrong result; a crash or an
// abort fails the test named after the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

/// DQANIM_REPLAY_DIRS: directories separated by ':' (relative to the source tree).
std::vector<fs::path> inputFiles() {
  std::vector<fs::path> files;
  std::stringstream dirs(DQANIM_REPLAY_DIRS);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path path = fs::path(DQANIM_SOURCE_DIR) / dir;
    if (!fs::is_directory(path)) continue;
    for (const auto& entry : fs::directory_iterator(path)) {
      if (entry.is_regular_file() && entry.path().filename().string().front() != '.') {
        files.push_back(entry.path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

class Replay : public ::testing::TestWithParam<fs::path> {};

TEST_P(Replay, TheHarnessAcceptsOrRefusesCleanlyAndQuickly) {
  std::ifstream in(GetParam(), std::ios::binary);
  ASSERT_TRUE(in) << GetParam();
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(LLVMFuzzerTestOneInput(bytes.data(), bytes.size()), 0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The fuzzing runs count an input as hanging after 10 s; the replay allows the same.
  EXPECT_LT(seconds, 10.0) << GetParam() << " took " << seconds << " s";
}

std::string testName(const ::testing::TestParamInfo<fs::path>& param_info) {
  std::string name = param_info.param.parent_path().filename().string() + "_" +
                     param_info.param.filename().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name + "_" + std::to_string(param_info.index);
}

INSTANTIATE_TEST_SUITE_P(Files, Replay, ::testing::ValuesIn(inputFiles()), testName);

TEST(ReplayInputs, AreThere) { EXPECT_GE(inputFiles().size(), 5u); }

}  // namespace
