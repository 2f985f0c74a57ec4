// `dqanim render --shard` and `dqanim verify` end to end (GL): shards rendered at the same time
// into one folder add up to the bytes of one process and verify; verify's exits and messages for
// missing, damaged and foreign frames; `render --resume` redoes exactly what verify named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <regex>

#include "cli/cli_test_support.hpp"
#include "dqanim/image/png.hpp"

namespace dqanim {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

/// Frames of the test scene: few, so that every test renders it in a second or two.
constexpr int kFrames = 12;

class VerifyCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // The helix cube with 12 frames, in the scratch folder.
    std::ifstream in(test::sceneFile("helix_cube.json"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text = std::regex_replace(text, std::regex("\"frames\": 120"), "\"frames\": 12");
    text = std::regex_replace(text, std::regex("\"\\$schema\"[^\n]*\n"), "");
    std::ofstream(dir_ / "s.json") << text;
  }
  test::CliRun run(std::vector<std::string> args, const std::vector<std::string>& env = {}) {
    return test::runCli(args, {.cwd = dir_.path(), .env = env, .time_limit_s = 120});
  }
  /// `dqanim render s.json -o DIR` at a small size with `more` options.
  test::CliRun render(const std::string& dir, std::vector<std::string> more = {},
                      const std::vector<std::string>& env = {}) {
    std::vector<std::string> args = {"render", "s.json",    "-o", dir,  "--size",
                                     "32x24",  "--samples", "1",  "-j", "1"};
    args.insert(args.end(), more.begin(), more.end());
    return run(args, env);
  }
  std::vector<std::vector<std::uint8_t>> frames(const std::string& dir) {
    std::vector<std::vector<std::uint8_t>> all;
    for (int i = 0; i < kFrames; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", i);
      all.push_back(test::readBytes(dir_ / dir / name));
    }
    return all;
  }
  test::ScratchDir dir_;
};

TEST_F(VerifyCommandTest, ConcurrentShardsAddUpToOneProcessAndVerify) {
  ASSERT_EQ(render("one", {"-q"}).exit_code, 0);
  for (const int n : {2, 5, 8}) {
    SCOPED_TRACE(std::to_string(n) + " shards");
    const std::string dir = "shards" + std::to_string(n);
    // All N at once into one folder, manifest and records included.
    std::vector<std::unique_ptr<test::RunningProgram>> shards;
    for (int k = 0; k < n; ++k) {
      shards.push_back(
          test::startProgram(test::cliPath(),
                             {"render", "s.json", "-o", dir, "--size", "32x24", "--samples", "1",
                              "-j", "1", "--shard", std::to_string(k) + "/" + std::to_string(n)},
                             {.cwd = dir_.path(), .time_limit_s = 120}));
    }
    for (int k = 0; k < n; ++k) {
      const test::CliRun r = shards[k]->finish();
      ASSERT_EQ(r.exit_code, 0) << "shard " << k << ": " << r.err;
      EXPECT_THAT(r.err, HasSubstr("dqanim: shard " + std::to_string(k) + "/" + std::to_string(n) +
                                   " (--shard " + std::to_string(k) + "/" + std::to_string(n) +
                                   "): frames "));
    }
    EXPECT_EQ(frames(dir), frames("one"));
    // One record file per shard, none lost to another's write.
    int records = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_ / dir)) {
      records += e.path().filename().string().rfind(".dqanim-render.frames.", 0) == 0;
    }
    EXPECT_EQ(records, n);
    const test::CliRun v = run({"verify", dir, "s.json", "--size", "32x24", "--samples", "1"});
    EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
    EXPECT_EQ(v.out, dir + ": complete, all 12 frames\n");
  }
}

TEST_F(VerifyCommandTest, ShardAutoFromSlurmAndKubernetes) {
  test::CliRun r =
      render("slurm", {"--shard", "auto"},
             {"SLURM_ARRAY_TASK_ID=2", "SLURM_ARRAY_TASK_MIN=1", "SLURM_ARRAY_TASK_MAX=3",
              "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_STEP", "JOB_COMPLETION_INDEX"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("dqanim: shard 1/3 (SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=1 "
                               "SLURM_ARRAY_TASK_MAX=3): frames 4:7 of 0:11\n"));
  r = render("k8s", {"--shard", "auto/4"}, {"SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX=3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("dqanim: shard 3/4 (JOB_COMPLETION_INDEX=3): frames 9:11 of 0:11"));
  r = render("none", {"--shard", "auto"}, {"SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "dqanim: --shard auto: no SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX in the "
            "environment\n");
  // More shards than frames: the empty ones say so and succeed.
  r = render("many", {"--shard", "0/20"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("dqanim: shard 0/20 (--shard 0/20): no frames of 0:11"));
}

TEST_F(VerifyCommandTest, UnusableInputIsExit2) {
  test::CliRun r = run({"verify", "nowhere"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "dqanim: nowhere: not a directory\n");
  fs::create_directory(dir_ / "empty");
  r = run({"verify", "empty"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "dqanim: empty: no render manifest (.dqanim-render): not a folder dqanim rendered "
            "into\n");
  r = run({"verify", "empty", "--sample", "2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "dqanim: --sample renders frames again: it needs SCENE\n");
  std::ofstream(dir_ / "empty" / ".dqanim-render") << "not a manifest\n";
  r = run({"verify", "empty"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("not a render manifest"));
}

TEST_F(VerifyCommandTest, MissingAndDamagedFramesAreNamedAndResumeRedoesExactlyThem) {
  ASSERT_EQ(render("f", {"-q"}).exit_code, 0);
  const auto before = frames("f");
  fs::remove(dir_ / "f" / "frame_0003.png");
  // A damaged frame that is still a valid PNG of the right size (only its SHA-256 tells).
  auto image = image::readPng(dir_ / "f" / "frame_0007.png");
  ASSERT_TRUE(image.ok());
  image->pixels[0] ^= 0xff;
  ASSERT_TRUE(image::writePng(dir_ / "f" / "frame_0007.png", *image).ok());
  // A truncated one.
  fs::resize_file(dir_ / "f" / "frame_0008.png", 40);
  test::CliRun v = run({"verify", "f"});
  EXPECT_EQ(v.exit_code, 1) << v.err;
  EXPECT_EQ(v.out,
            "f: incomplete, 3 of 12 frames need rendering\n"
            "  missing (1): 3 (frame_0003.png)\n"
            "  damaged (2): 7:8 (frame_0007.png … frame_0008.png)\n"
            "redo them with: dqanim render SCENE -o f --size 32x24 --samples 1 --resume --frames "
            "3:8\n");
  const auto kept = fs::last_write_time(dir_ / "f" / "frame_0005.png");
  const test::CliRun r = render("f", {"--resume", "--frames", "3:8", "--stats"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("frames: 3 rendered, 3 kept (--resume)"));
  EXPECT_EQ(fs::last_write_time(dir_ / "f" / "frame_0005.png"), kept);
  EXPECT_EQ(frames("f"), before);
  v = run({"verify", "f", "s.json", "--size", "32x24", "--samples", "1", "--sample", "3"});
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
  EXPECT_EQ(v.out, "f: complete, all 12 frames, 3 rendered again\n");
}

TEST_F(VerifyCommandTest, FramesOfAnotherSceneOrOptionsAreForeign) {
  ASSERT_EQ(render("f", {"-q"}).exit_code, 0);
  test::CliRun v = run({"verify", "f", "s.json", "--size", "32x24"});  // samples: the scene's 4
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_THAT(v.out, HasSubstr("f: incomplete, 12 of 12 frames need rendering\n"
                               "  the manifest is of another render: samples was 1, now 4\n"
                               "  foreign (12): 0:11 (frame_0000.png … frame_0011.png)\n"
                               "redo them with: dqanim render s.json -o f --size 32x24 --force\n"));
  // Part of the folder rendered again with other options: the rest is another render's.
  ASSERT_EQ(render("f", {"-q", "--force", "--frames", "0:5", "--png", "small"}).exit_code, 0);
  v = run({"verify", "f"});
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_THAT(v.out,
              HasSubstr("  foreign (6): 6:11 (frame_0006.png … frame_0011.png)\n"
                        "redo them with: dqanim render SCENE -o f --size 32x24 --samples 1 --png "
                        "small --resume --frames 6:11\n"));
  ASSERT_EQ(render("f", {"-q", "--resume", "--png", "small"}).exit_code, 0);
  EXPECT_EQ(run({"verify", "f", "-q"}).exit_code, 0);
}

TEST_F(VerifyCommandTest, FramesWithoutRecordsAreCheckedByDecoding) {
  ASSERT_EQ(render("f", {"-q"}).exit_code, 0);
  for (const fs::directory_entry& e : fs::directory_iterator(dir_ / "f")) {
    if (e.path().filename().string().rfind(".dqanim-render.frames.", 0) == 0) fs::remove(e.path());
  }
  test::CliRun v = run({"verify", "f"});
  EXPECT_EQ(v.exit_code, 0) << v.out;
  EXPECT_EQ(v.out,
            "f: complete, all 12 frames (12 without a recorded SHA-256, checked by "
            "decoding)\n");
  // --resume records them (and renders nothing).
  const test::CliRun r = render("f", {"--resume", "--stats"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  v = run({"verify", "f"});
  EXPECT_EQ(v.out, "f: complete, all 12 frames\n");
}

}  // namespace
}  // namespace dqanim
