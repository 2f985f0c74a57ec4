// One budget per resource, measured on the built `dqanim`: the peak resident memory of the child
// process (wait4()'s ru_maxrss, test::CliRun::peak_rss_bytes) for inputs made at test time by
// tests/bad_inputs/make_memory_cases.py. tests/benchmarks/memory_cases.py measures the issue's
// full sizes; these are small enough to run in a few seconds and still tell one copy from ten.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "support/gl_probe.hpp"

namespace dqanim {
namespace {

constexpr double kMegabyte = 1e6;

class MemoryBudgetTest : public ::testing::Test {
 protected:
  /// Makes case `kind` with size `n` in the scratch directory.
  void make(const std::string& kind, int n) {
    const test::CliRun made =
        test::runProgram("/usr/bin/python3",
                         {std::string(DQANIM_SOURCE_DIR) + "/tests/bad_inputs/make_memory_cases.py",
                          kind, dir_.path().string(), std::to_string(n)});
    ASSERT_EQ(made.exit_code, 0) << made.err;
  }
  test::CliRun run(const std::vector<std::string>& args) {
    return test::runCli(args, {.cwd = dir_.path(), .time_limit_s = 120});
  }
  /// The scene's JSON with only its first body.
  void keepFirstBody(const std::string& from, const std::string& to) {
    std::ifstream in(dir_ / from);
    std::string text(std::istreambuf_iterator<char>(in), {});
    const std::size_t second = text.find("}, {\"name\": \"b1\"");
    ASSERT_NE(second, std::string::npos);
    text = text.substr(0, second) + "}]}";
    test::writeBytes(dir_ / to, std::vector<std::uint8_t>(text.begin(), text.end()));
  }
  void expectTenBodiesCostAboutOne(const std::string& kind, int rows);
  test::ScratchDir dir_;
};

/// Case `kind` of make_memory_cases.py names one file from ten bodies: `poses` of it must peak
/// below 1.25 times the same scene with its first body alone.
void MemoryBudgetTest::expectTenBodiesCostAboutOne(const std::string& kind, int rows) {
  make(kind, rows);
  keepFirstBody("scene.json", "one.json");
  const test::CliRun one = run({"poses", "one.json", "--frames", "0"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const test::CliRun ten = run({"poses", "scene.json", "--frames", "0"});
  ASSERT_EQ(ten.exit_code, 0) << ten.err;
  EXPECT_LT(static_cast<double>(ten.peak_rss_bytes), 1.25 * static_cast<double>(one.peak_rss_bytes))
      << "one body: " << one.peak_rss_bytes / kMegabyte
      << " MB, ten bodies: " << ten.peak_rss_bytes / kMegabyte << " MB";
}

// Issue 28: 10 bodies naming one 10^6-row TUM file took 3.8 GB, each body reading and keeping its
// own copy; now the rows and their track are held once for the scene.
TEST_F(MemoryBudgetTest, RegressionATrajectoryNamedByTenBodiesIsHeldOnce) {
  // One body's copy is about 90 MB (450 bytes a row); ten copies were 900 MB.
  expectTenBodiesCostAboutOne("tum_shared_by_10_bodies", 200000);
}

// The same for a glTF animation: the file is read once, the node's animation shared.
TEST_F(MemoryBudgetTest, AGltfFileNamedByTenBodiesIsHeldOnce) {
  expectTenBodiesCostAboutOne("gltf_shared_by_10_bodies", 500000);
}

// Issue 28: golden check / update held every frame of an entry (2000 × 1024×768 took 3.3 GB); a
// frame is now compared or written as it is drawn. 30 frames of 1024×768 RGBA are 94 MB held.
TEST_F(MemoryBudgetTest, RegressionGoldenUpdateAndCheckHoldOneFrameAtATime) {
  DQANIM_SKIP_WITHOUT_GL();
  make("golden_long_entry", 30);
  const test::CliRun update = run({"golden", "update", "golden.json", "-j", "1"});
  ASSERT_EQ(update.exit_code, 0) << update.err;
  const test::CliRun check = run({"golden", "check", "golden.json", "-j", "1"});
  ASSERT_EQ(check.exit_code, 0) << check.err;
  make("golden_long_entry", 2);  // the same entry with 2 frames: the pool, the scene, 2 frames
  const test::CliRun two_update = run({"golden", "update", "golden.json", "-j", "1"});
  ASSERT_EQ(two_update.exit_code, 0) << two_update.err;
  const test::CliRun two_check = run({"golden", "check", "golden.json", "-j", "1"});
  ASSERT_EQ(two_check.exit_code, 0) << two_check.err;
  for (const auto& [long_run, short_run] :
       {std::pair{&update, &two_update}, {&check, &two_check}}) {
    EXPECT_LT(static_cast<double>(long_run->peak_rss_bytes),
              static_cast<double>(short_run->peak_rss_bytes) + 40 * kMegabyte)
        << "30 frames: " << long_run->peak_rss_bytes / kMegabyte
        << " MB, 2 frames: " << short_run->peak_rss_bytes / kMegabyte << " MB";
  }
}

}  // namespace
}  // namespace dqanim
