// SIGINT and SIGTERM to the commands that write while they work (strobe, poses, export, diff,
// golden check and update): exit status 1 after cleaning up — no temporary file, no partial
// output —, as docs/cli.md promises for every command (render's own test is in
// render_command_test.cpp). Each case waits until the command has installed its handlers (its
// signal mask in /proc/PID/status catches both signals: it is past reading its input and in its
// work), then sends the signal; the work is made long enough (seconds on a loaded 2-core machine)
// that it is still running, and a command that ended before the signal fails the test.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "dqanim/image/png.hpp"
#include "support/scratch_dir.hpp"

namespace dqanim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// The parts one after another (appended piece by piece: GCC 12's -Wrestrict misfires on
/// "literal" + std::string + "literal").
std::string joined(std::initializer_list<std::string_view> parts) {
  std::string text;
  for (const std::string_view part : parts) text += part;
  return text;
}

/// Whether process `pid` catches both SIGINT and SIGTERM (the SigCgt mask of /proc/PID/status);
/// false once it has ended (no status, or a zombie).
bool catchesInterrupts(pid_t pid) {
  std::ifstream status(joined({"/proc/", std::to_string(pid), "/status"}));
  std::string line;
  bool caught = false;
  while (std::getline(status, line)) {
    if (line.rfind("State:", 0) == 0 && line.find('Z') != std::string::npos) return false;
    if (line.rfind("SigCgt:", 0) != 0) continue;
    const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
    caught = (mask >> (SIGINT - 1) & 1) != 0 && (mask >> (SIGTERM - 1) & 1) != 0;
  }
  return caught;
}

/// Whether process `pid` (a child not yet waited for) has ended: a zombie.
bool ended(pid_t pid) {
  std::ifstream status(joined({"/proc/", std::to_string(pid), "/status"}));
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("State:", 0) == 0) return line.find('Z') != std::string::npos;
  }
  return true;
}

/// Every file under `dir` whose name ends in ".tmp" (an atomic write's temporary).
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) {
      found.push_back(entry.path().string());
    }
  }
  return found;
}

/// A scene of `bodies` cubes on helices, `frames` frames of 320×240 pixels.
std::string manyBodies(int bodies, int frames) {
  std::ostringstream s;
  s << R"({"output": {"width": 320, "height": 240, "frames": )" << frames
    << R"(, "samples": 1}, "bodies": [)";
  for (int i = 0; i < bodies; ++i) {
    s << (i ? "," : "") << R"({"name": "b)" << i
      << R"(", "mesh": {"primitive": "cube"}, "motion": {"type": "helix", "alpha": )"
      << 1 + 0.01 * i << R"(, "beta": 0.1}})";
  }
  s << "]}";
  return s.str();
}

class InterruptTest : public ::testing::Test {
 protected:
  void put(const std::string& name, const std::string& text) {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name) << text;
  }

  /// Runs `args` in the scratch folder, sends `sig` once the command catches it, and returns
  /// what it left; fails when the command ended before.
  test::CliRun interruptWhileWorking(const std::vector<std::string>& args, int sig,
                                     const fs::path& stdout_path = {}) {
    const auto running = test::startCli(args, {.cwd = dir_.path(), .stdout_path = stdout_path});
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!catchesInterrupts(running->pid()) && !ended(running->pid()) &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    const bool working = catchesInterrupts(running->pid());
    kill(running->pid(), sig);
    test::CliRun r = running->finish();
    EXPECT_TRUE(working) << "the command ended before it was interrupted (make its work larger): "
                         << r.err;
    return r;
  }

  /// A golden suite of `entries` entries of a 100-body scene, one frame each, in suite/.
  void putSuite(int entries) {
    put("suite/big.json", manyBodies(100, 3));
    std::string manifest;
    for (int k = 0; k < entries; ++k) {
      manifest += joined({"big.json 1 --size 640x480 --name e", std::to_string(k), "\n"});
    }
    put("suite/manifest.txt", manifest);
  }

  test::ScratchDir dir_;
};

TEST_F(InterruptTest, StrobeExitsOneAndWritesNothing) {
  put("big.json", manyBodies(100, 3));
  const test::CliRun r =
      interruptWhileWorking({"strobe", "big.json", "-n", "200", "-q", "-o", "s.png"}, SIGINT);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("dqanim: interrupted by SIGINT; nothing written"));
  EXPECT_FALSE(fs::exists(dir_ / "s.png"));
  EXPECT_THAT(temporaries(dir_.path()), ::testing::IsEmpty());
}

TEST_F(InterruptTest, PosesExitsOneAtAWholeFrame) {
  put("big.json", manyBodies(300, 20000));
  const test::CliRun r =
      interruptWhileWorking({"poses", "big.json"}, SIGTERM, dir_ / "poses.jsonl");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("dqanim: interrupted by SIGTERM; the poses on standard output "
                               "stop before frame"));
  // The output ends with a whole frame's line (or the opening line), never inside one.
  std::ifstream in(dir_ / "poses.jsonl");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  ASSERT_FALSE(text.empty());
  EXPECT_TRUE(text.back() == '}' || text == "{\"frames\": [") << text.substr(text.size() - 80);
}

TEST_F(InterruptTest, ExportExitsOneAndWritesNothing) {
  put("big.json", manyBodies(300, 15000));
  const test::CliRun r =
      interruptWhileWorking({"export", "big.json", "-q", "-o", "big.glb"}, SIGINT);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("dqanim: interrupted by SIGINT; nothing written"));
  EXPECT_FALSE(fs::exists(dir_ / "big.glb"));
  EXPECT_THAT(temporaries(dir_.path()), ::testing::IsEmpty());
}

TEST_F(InterruptTest, DirectoryDiffExitsOneAndWritesNothing) {
  // 20000 pairs of frames that differ: hard links to two images, so no disk space is needed.
  const fs::path good = fs::path(DQANIM_SOURCE_DIR) / "tests" / "bad_inputs" / "diff" / "good";
  fs::create_directories(dir_ / "e");
  fs::create_directories(dir_ / "a");
  fs::copy_file(good / "reference.png", dir_ / "reference.png");
  fs::copy_file(good / "different.png", dir_ / "different.png");
  for (int i = 0; i < 20000; ++i) {
    const std::string name = joined({"f", std::to_string(10000 + i), ".png"});
    fs::create_hard_link(dir_ / "reference.png", dir_ / "e" / name);
    fs::create_hard_link(dir_ / "different.png", dir_ / "a" / name);
  }
  const test::CliRun r =
      interruptWhileWorking({"diff", "e", "a", "--diff", "d", "--report", "rep"}, SIGTERM);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("dqanim diff: interrupted by SIGTERM; nothing written"));
  EXPECT_FALSE(fs::exists(dir_ / "d"));
  EXPECT_FALSE(fs::exists(dir_ / "rep"));
}

TEST_F(InterruptTest, GoldenUpdateExitsOneWithCompleteGoldensOnly) {
  putSuite(40);
  const test::CliRun r =
      interruptWhileWorking({"golden", "update", "suite/manifest.txt", "-j", "1"}, SIGINT);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("dqanim golden: interrupted by SIGINT"));
  EXPECT_THAT(temporaries(dir_.path()), ::testing::IsEmpty());
  // The goldens written are complete PNGs; the last entries were never reached.
  for (int k = 0; k < 40; ++k) {
    const fs::path golden = dir_ / "suite" / joined({"e", std::to_string(k)}) / "frame_0001.png";
    if (fs::exists(golden)) {
      EXPECT_TRUE(image::readPng(golden).ok()) << golden;
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "suite" / "e39" / "frame_0001.png"));
}

TEST_F(InterruptTest, GoldenCheckExitsOneWithoutAReport) {
  putSuite(40);
  const test::CliRun r = interruptWhileWorking(
      {"golden", "check", "suite/manifest.txt", "-j", "1", "--report", "rep"}, SIGTERM);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("dqanim golden: interrupted by SIGTERM; no report written"));
  EXPECT_FALSE(fs::exists(dir_ / "rep" / "index.html"));
  EXPECT_THAT(temporaries(dir_.path()), ::testing::IsEmpty());
}

}  // namespace
}  // namespace dqanim
