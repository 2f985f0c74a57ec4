// Replays files through a libFuzzer harness without libFuzzer: every seed and every regression
// input (tests/fuzz/regressions/<harness>/, the crashes and hangs fuzzing found) becomes one test
// in the ordinary and the sanitizer builds. The harness aborts on a wrong result; a crash or an
// abort fails the test named after the file, and so does an input that uses more CPU time than
// fuzzing allows one (a CPU limit, not a clock: a loaded machine slows the clock, not the count).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

/// The fuzzing runs count an input as hanging after 10 s (tools/fuzz.sh); the replay allows as
/// much CPU time.
constexpr rlim_t kCpuSecondsPerInput = 10;

/// Directories separated by ':', relative to the source tree.
std::vector<fs::path> directories(const char* list) {
  std::vector<fs::path> dirs;
  std::stringstream in(list);
  for (std::string dir; std::getline(in, dir, ':');)
    dirs.push_back(fs::path(DQANIM_SOURCE_DIR) / dir);
  return dirs;
}

/// The seed directories (DQANIM_REPLAY_DIRS; each must exist, ReplayInputs.SeedFoldersExist)
/// and the harness's regression inputs (DQANIM_REPLAY_REGRESSIONS; absent until fuzzing finds
/// something).
std::vector<fs::path> inputFiles() {
  std::vector<fs::path> files;
  std::vector<fs::path> dirs = directories(DQANIM_REPLAY_DIRS);
  dirs.push_back(fs::path(DQANIM_SOURCE_DIR) / DQANIM_REPLAY_REGRESSIONS);
  for (const fs::path& path : dirs) {
    if (!fs::is_directory(path)) continue;  // a missing seed folder fails SeedFoldersExist
    for (const auto& entry : fs::directory_iterator(path)) {
      if (entry.is_regular_file() && entry.path().filename().string().front() != '.') {
        files.push_back(entry.path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// The SIGXCPU handler's message, naming the input being replayed (written before: the handler
/// may not allocate or format).
char g_cpu_limit_message[1024];

extern "C" void onCpuLimit(int) {
  [[maybe_unused]] const ssize_t n =
      ::write(STDERR_FILENO, g_cpu_limit_message, std::strlen(g_cpu_limit_message));
  ::_exit(1);
}

/// RLIMIT_CPU at kCpuSecondsPerInput past the CPU time used so far, for the lifetime of the
/// object: exceeding it ends the process with SIGXCPU (onCpuLimit names the input); the limit
/// before is restored after.
class CpuLimit {
 public:
  explicit CpuLimit(const fs::path& input) {
    std::snprintf(g_cpu_limit_message, sizeof g_cpu_limit_message,
                  "replay: the harness used more than %d s of CPU time on %s\n",
                  static_cast<int>(kCpuSecondsPerInput), input.c_str());
    ::signal(SIGXCPU, onCpuLimit);
    ::getrlimit(RLIMIT_CPU, &before_);
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    const rlim_t used =
        static_cast<rlim_t>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) + 1;  // rounded up
    rlimit limit = before_;
    limit.rlim_cur = std::min(used + kCpuSecondsPerInput, before_.rlim_max);
    ::setrlimit(RLIMIT_CPU, &limit);
  }
  ~CpuLimit() { ::setrlimit(RLIMIT_CPU, &before_); }
  CpuLimit(const CpuLimit&) = delete;
  CpuLimit& operator=(const CpuLimit&) = delete;

 private:
  rlimit before_{};
};

class Replay : public ::testing::TestWithParam<fs::path> {};

TEST_P(Replay, TheHarnessAcceptsOrRefusesCleanlyWithinItsCpuTime) {
  std::ifstream in(GetParam(), std::ios::binary);
  ASSERT_TRUE(in) << GetParam();
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  const CpuLimit limit(GetParam());
  EXPECT_EQ(LLVMFuzzerTestOneInput(bytes.data(), bytes.size()), 0);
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

// A seed folder that was moved or renamed would otherwise drop its inputs from the replay unseen.
TEST(ReplayInputs, SeedFoldersExist) {
  for (const fs::path& dir : directories(DQANIM_REPLAY_DIRS)) {
    EXPECT_TRUE(fs::is_directory(dir)) << dir << " (a seed folder of this harness) is missing";
  }
}

}  // namespace
