// `dqanim render` and `dqanim strobe` end to end (GL): every example scene renders, existing
// frames are refused without --force/--resume, --resume completes byte-identically, --no-write
// writes nothing, SIGINT leaves only complete PNGs, bad input exits 2 with nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <regex>
#include <thread>

#include "cli/cli_test_support.hpp"
#include "dqanim/image/png.hpp"

namespace dqanim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

class RenderCommandTest : public ::testing::Test {
 protected:
  test::CliRun run(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
    return test::runCli(args, {.cwd = dir_.path(), .env = env});
  }
  static std::vector<std::string> small(std::vector<std::string> args) {
    args.insert(args.end(), {"--size", "64x48", "--samples", "1", "-q"});
    return args;
  }
  void put(const std::string& name, const std::string& text) {
    test::writeBytes(dir_ / name, std::vector<std::uint8_t>(text.begin(), text.end()));
  }
  void expectCompleteFrames(const fs::path& dir, int width, int height) {
    for (const std::string& name : test::fileNames(dir)) {
      ASSERT_EQ(name.rfind("frame_", 0), 0u) << "unexpected file " << name;
      auto image = image::readPng(dir / name);
      ASSERT_TRUE(image.ok()) << name << ": " << image.error().message;
      EXPECT_EQ(image->width, width);
      EXPECT_EQ(image->height, height);
    }
  }
  test::ScratchDir dir_;
};

class ExampleSceneTest : public RenderCommandTest,
                         public ::testing::WithParamInterface<const char*> {};

TEST_P(ExampleSceneTest, RendersSmall) {
  const std::string scene = test::sceneFile(std::string(GetParam()) + ".json");
  const test::CliRun r = run(small({"render", scene, "--frames", "0:2", "-o", "frames"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(test::fileNames(dir_ / "frames"),
              ElementsAre("frame_0000.png", "frame_0001.png", "frame_0002.png"));
  expectCompleteFrames(dir_ / "frames", 64, 48);
  // Something besides the background was drawn.
  auto image = image::readPng(dir_ / "frames" / "frame_0001.png");
  ASSERT_TRUE(image.ok());
  int non_white = 0;
  for (std::uint8_t v : image->pixels) non_white += v < 250;
  EXPECT_GT(non_white, 50);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExampleSceneTest,
                         ::testing::Values("helix_cube", "sclerp_keyframes",
                                           "interpolation_compare", "mesh_keyframes",
                                           "parent_child", "motion_polynomial_6_24", "bennett_6_24",
                                           "follow_helix"),
                         [](const ::testing::TestParamInfo<const char*>& param_info) {
                           return std::string(param_info.param);  // the scene's name
                         });

TEST_F(RenderCommandTest, DefaultSceneAndDirectory) {
  // No SCENE: scenes/helix_cube.json is found in the source tree; DIR is out/helix_cube/.
  const test::CliRun r = run(small({"render", "--frames", "3"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(test::fileNames(dir_ / "out" / "helix_cube"), ElementsAre("frame_0003.png"));
}

TEST_F(RenderCommandTest, SeveralScenesRenderIntoAFolderEachWithTheBytesOfOneAtATime) {
  const std::string cube = test::sceneFile("helix_cube.json");
  const std::string parent = test::sceneFile("parent_child.json");
  const test::CliRun both = run(small({"render", cube, parent, "--frames", "0:1", "-o", "all"}));
  ASSERT_EQ(both.exit_code, 0) << both.err;
  for (const auto& [scene, stem] : {std::pair{cube, "helix_cube"}, {parent, "parent_child"}}) {
    SCOPED_TRACE(stem);
    EXPECT_THAT(test::fileNames(dir_ / "all" / stem),
                ElementsAre("frame_0000.png", "frame_0001.png"));
    ASSERT_EQ(run(small({"render", scene, "--frames", "0:1", "-o", std::string("one_") + stem}))
                  .exit_code,
              0);
    for (const char* frame : {"frame_0000.png", "frame_0001.png"}) {
      EXPECT_EQ(test::readBytes(dir_ / "all" / stem / frame),
                test::readBytes(dir_ / (std::string("one_") + stem) / frame))
          << frame << ": not the bytes of a render of this scene alone";
    }
  }
  const test::CliRun twice = run(small({"render", cube, cube}));
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_THAT(twice.err, HasSubstr("two scenes named helix_cube"));
  const test::CliRun video = run(small({"render", cube, parent, "--video", "v.mp4"}));
  EXPECT_EQ(video.exit_code, 2);
  EXPECT_THAT(video.err, HasSubstr("--video takes one scene"));
}

TEST_F(RenderCommandTest, DashRendersTheSceneOnStandardInputIntoOutStdin) {
  // Issue 26: `render -` looked for a file named "-". Relative paths resolve against the
  // current directory; the manifest fingerprints the text, so a second run renders nothing.
  put("run.tum", "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0.7071068 0.7071068\n");
  const std::string scene = R"({"output": {"frames": 2}, "bodies": [{"name": "r",
      "mesh": {"primitive": "cube"}, "motion": {"type": "trajectory", "file": "run.tum"}}]})";
  put("scene.json", scene);
  const auto piped = [&](const std::vector<std::string>& args) {
    return test::runCli(small(args), {.cwd = dir_.path(), .stdin_text = scene});
  };
  const test::CliRun first = piped({"render", "-"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_THAT(test::fileNames(dir_ / "out" / "stdin"),
              ElementsAre("frame_0000.png", "frame_0001.png"));
  ASSERT_EQ(run(small({"render", "scene.json", "-o", "from_file"})).exit_code, 0);
  EXPECT_EQ(test::readBytes(dir_ / "out" / "stdin" / "frame_0001.png"),
            test::readBytes(dir_ / "from_file" / "frame_0001.png"));
  const test::CliRun again = test::runCli({"render", "-", "--size", "64x48", "--samples", "1"},
                                          {.cwd = dir_.path(), .stdin_text = scene});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("nothing to render"));
  const test::CliRun among = piped({"render", "-", "scene.json"});
  EXPECT_EQ(among.exit_code, 2);
  EXPECT_THAT(among.err, HasSubstr("renders alone"));
}

TEST_F(RenderCommandTest, HelpNamesWhereTheDefaultSceneIsFound) {
  // Issue 26: the help named only the source tree; an installed binary reads PREFIX/share/dqanim.
  const test::CliRun help = run({"render", "--help"});
  ASSERT_EQ(help.exit_code, 0) << help.err;
  EXPECT_THAT(help.out, HasSubstr("PREFIX/share/dqanim for an installed PREFIX/bin/dqanim"));
  EXPECT_THAT(help.out, HasSubstr("then in the source tree dqanim was"));
}

TEST_F(RenderCommandTest, SeveralScenesWithABadOneRenderNothing) {
  // Every scene is read before the first frame: a bad scene late in the list costs no partial run.
  const std::string cube = test::sceneFile("helix_cube.json");
  const fs::path bad = dir_ / "broken.json";
  { std::ofstream(bad) << "{\"bodies\": [}"; }
  const test::CliRun r = run(small({"render", cube, bad.string(), "--frames", "0:1", "-o", "all"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("broken.json"));
  EXPECT_FALSE(fs::exists(dir_ / "all" / "helix_cube")) << "the good scene was rendered first";
}

TEST_F(RenderCommandTest, RefusesExistingFramesWithoutForceOrResume) {
  ASSERT_EQ(run(small({"render", "--frames", "0:1", "-o", "f"})).exit_code, 0);
  const auto before = test::readBytes(dir_ / "f" / "frame_0000.png");
  // Without the manifest nothing says whose frames these are (another program, an older dqanim).
  fs::remove(dir_ / "f" / preview::kManifestName);
  test::CliRun r = run(small({"render", "--frames", "0:1", "-o", "f"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("already holds 2 frames"));
  EXPECT_THAT(r.err, HasSubstr("--force"));
  // A range without existing frames is fine (splitting a render over several runs).
  r = run(small({"render", "--frames", "2:3", "-o", "f"}));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run(small({"render", "--frames", "0:1", "-o", "f", "--force"}));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::readBytes(dir_ / "f" / "frame_0000.png"), before);  // deterministic
  r = run(small({"render", "--frames", "0:1", "-o", "f", "--force", "--resume"}));
  EXPECT_EQ(r.exit_code, 2);
}

// The README's first command, run twice: the second run finds its own frames complete (the
// manifest beside them names this scene and these options) and renders nothing.
TEST_F(RenderCommandTest, ReRunOfTheSameSceneAndOptionsRendersNothing) {
  ASSERT_EQ(run(small({"render", "--frames", "0:3", "-o", "f"})).exit_code, 0);
  const auto frame = test::readBytes(dir_ / "f" / "frame_0002.png");
  const auto manifest = test::readBytes(dir_ / "f" / preview::kManifestName);
  const auto written = fs::last_write_time(dir_ / "f" / "frame_0002.png");
  test::CliRun r =
      test::runCli({"render", "--frames", "0:3", "-o", "f", "--size", "64x48", "--samples", "1"},
                   {.cwd = dir_.path()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err,
            "dqanim: f already holds the 4 frames of this scene and these options; nothing to "
            "render\n");
  EXPECT_EQ(fs::last_write_time(dir_ / "f" / "frame_0002.png"), written);  // not rewritten
  EXPECT_EQ(test::readBytes(dir_ / "f" / preview::kManifestName), manifest);
  EXPECT_EQ(test::readBytes(dir_ / "f" / "frame_0002.png"), frame);
}

// Missing and damaged frames of this render are rendered again, byte for byte as the first time;
// the complete ones are kept.
TEST_F(RenderCommandTest, ReRunRendersMissingAndDamagedFramesByteIdentically) {
  ASSERT_EQ(run(small({"render", "--frames", "0:5", "-o", "f"})).exit_code, 0);
  const auto frame1 = test::readBytes(dir_ / "f" / "frame_0001.png");
  const auto frame4 = test::readBytes(dir_ / "f" / "frame_0004.png");
  fs::remove(dir_ / "f" / "frame_0001.png");
  test::writeBytes(dir_ / "f" / "frame_0004.png",
                   std::vector<std::uint8_t>(frame4.begin(), frame4.begin() + 60));
  const test::CliRun r =
      test::runCli({"render", "--frames", "0:5", "-o", "f", "--size", "64x48", "--samples", "1"},
                   {.cwd = dir_.path()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rendered 2 frames"));
  EXPECT_THAT(r.err, HasSubstr("kept 4 complete"));
  EXPECT_EQ(test::readBytes(dir_ / "f" / "frame_0001.png"), frame1);
  EXPECT_EQ(test::readBytes(dir_ / "f" / "frame_0004.png"), frame4);
}

// Frames of another scene or other options are refused, naming what changed, until --force.
TEST_F(RenderCommandTest, ReRunWithOtherOptionsOrAnotherSceneIsRefusedNamingTheDifference) {
  ASSERT_EQ(run(small({"render", "--frames", "0:1", "-o", "f"})).exit_code, 0);
  const auto before = test::readBytes(dir_ / "f" / "frame_0000.png");
  test::CliRun r = test::runCli(
      {"render", "--frames", "0:1", "-o", "f", "--size", "80x60", "--samples", "1", "-q"},
      {.cwd = dir_.path()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "dqanim: f holds 2 frames of another render (f/frame_0000.png, ...): the size was "
            "64x48, now 80x60; use --force to replace them\n");
  r = run(
      small({"render", test::sceneFile("sclerp_keyframes.json"), "--frames", "0:1", "-o", "f"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("the scene file or one of its meshes changed"));
  r = run(small({"render", "--frames", "0:1", "-o", "f", "--png", "small", "--resume"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--png was fast, now small"));
  EXPECT_EQ(test::readBytes(dir_ / "f" / "frame_0000.png"), before);  // nothing written
  r = run(small({"render", test::sceneFile("sclerp_keyframes.json"), "--frames", "0:1", "-o", "f",
                 "--force"}));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(test::readBytes(dir_ / "f" / "frame_0000.png"), before);
}

TEST_F(RenderCommandTest, ResumeCompletesByteIdentically) {
  ASSERT_EQ(run(small({"render", "--frames", "0:5", "-o", "full"})).exit_code, 0);
  ASSERT_EQ(run(small({"render", "--frames", "0:1", "-o", "part"})).exit_code, 0);
  // A truncated frame and a frame of the wrong size are rendered again.
  auto bytes = test::readBytes(dir_ / "full" / "frame_0003.png");
  bytes.resize(bytes.size() / 2);
  test::writeBytes(dir_ / "part" / "frame_0003.png", bytes);
  ASSERT_EQ(
      run({"render", "--frames", "4", "-o", "other", "--size", "32x24", "--samples", "1", "-q"})
          .exit_code,
      0);
  fs::copy_file(dir_ / "other" / "frame_0004.png", dir_ / "part" / "frame_0004.png");
  const test::CliRun r = run(small({"render", "--frames", "0:5", "-o", "part", "--resume"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto names = test::fileNames(dir_ / "full");
  ASSERT_EQ(test::fileNames(dir_ / "part"), names);
  for (const std::string& name : names) {
    EXPECT_EQ(test::readBytes(dir_ / "part" / name), test::readBytes(dir_ / "full" / name)) << name;
  }
}

TEST_F(RenderCommandTest, RegressionResumeRemovesTheTemporariesOfAKilledRender) {
  // A render killed by SIGKILL in the middle of a write leaves .frame_NNNN.png.PID.N.tmp, which
  // --resume never removed.
  ASSERT_EQ(run(small({"render", "--frames", "0:1", "-o", "f"})).exit_code, 0);
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  ::waitpid(dead, nullptr, 0);
  put("f/.frame_0002.png." + std::to_string(dead) + ".0.tmp", "partial");
  put("f/.frame_0003.png.1.4.tmp", "a live process's");  // PID 1 runs
  const test::CliRun r = run(small({"render", "--frames", "0:3", "-o", "f", "--resume"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(test::fileNames(dir_ / "f"),
              ElementsAre(".frame_0003.png.1.4.tmp", "frame_0000.png", "frame_0001.png",
                          "frame_0002.png", "frame_0003.png"));
}

TEST_F(RenderCommandTest, RegressionStatsToAFullDiskExitsOne) {
  // Exit 0 before: the figures were lost without a word.
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  const test::CliRun r = test::runCli({"render", "--frames", "0", "--size", "32x24", "--samples",
                                       "1", "--no-write", "--stats", "-q"},
                                      {.cwd = dir_.path(), .stdout_path = "/dev/full"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "dqanim: cannot write to standard output: No space left on device\n");
}

/// A tmpfs of `size` mounted on `dir` for the scope (unmounted by the destructor); mounted() is
/// false where the machine does not allow it (not root, no CAP_SYS_ADMIN, a container).
class SmallFileSystem {
 public:
  SmallFileSystem(const fs::path& dir, const std::string& size) : dir_(dir) {
    fs::create_directories(dir);
    const test::CliRun r = test::runProgram(
        "/bin/mount", {"-t", "tmpfs", "-o", "size=" + size, "tmpfs", dir.string()});
    mounted_ = r.exit_code == 0;
    why_ = r.err;
  }
  ~SmallFileSystem() {
    if (mounted_) test::runProgram("/bin/umount", {"-l", dir_.string()});
  }
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }
  /// Makes room: the same file system, grown to `size`.
  bool grow(const std::string& size) {
    return test::runProgram("/bin/mount", {"-o", "remount,size=" + size, dir_.string()})
               .exit_code == 0;
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string why_;
};

TEST_F(RenderCommandTest, FullDiskExitsOneNamingTheFrameAndResumeFinishesByteIdentically) {
  // A 64 KiB tmpfs holds 5 frames of 160x120 (about 9 KB each); the sixth fills it.
  if (!fs::exists("/bin/mount")) GTEST_SKIP() << "no /bin/mount here";
  SmallFileSystem disk(dir_ / "disk", "64k");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here: " << disk.why();
  const std::vector<std::string> args = {"render", "--size", "160x120", "--samples",
                                         "1",      "-q",     "-j",      "1"};
  std::vector<std::string> full = args, resume = args, clean = args;
  full.insert(full.end(), {"-o", (dir_ / "disk" / "f").string()});
  const test::CliRun r = run(full);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, ::testing::MatchesRegex("dqanim: cannot write .*/disk/f/frame_[0-9]+\\.png: "
                                             ".*No space left on device\n"));
  // Only complete frames, no temporary file.
  const std::vector<std::string> left = test::fileNames(dir_ / "disk" / "f");
  ASSERT_FALSE(left.empty());
  EXPECT_LT(left.size(), 120u);
  expectCompleteFrames(dir_ / "disk" / "f", 160, 120);
  // The frame named in the message is not there (with one writer thread it is the first one
  // missing; more threads may have finished a smaller later frame).
  std::smatch named;
  ASSERT_TRUE(std::regex_search(r.err, named, std::regex("frame_[0-9]+\\.png")));
  EXPECT_THAT(left, ::testing::Not(::testing::Contains(named.str())));

  ASSERT_TRUE(disk.grow("16m"));
  resume.insert(resume.end(), {"-o", (dir_ / "disk" / "f").string(), "--resume"});
  const test::CliRun resumed = run(resume);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  clean.insert(clean.end(), {"-o", (dir_ / "clean").string()});
  ASSERT_EQ(run(clean).exit_code, 0);
  const std::vector<std::string> names = test::fileNames(dir_ / "clean");
  ASSERT_EQ(names.size(), 120u);
  EXPECT_EQ(test::fileNames(dir_ / "disk" / "f"), names);
  for (const std::string& name : names) {
    EXPECT_EQ(test::readBytes(dir_ / "disk" / "f" / name), test::readBytes(dir_ / "clean" / name))
        << name;
  }
}

TEST_F(RenderCommandTest, NoWriteWritesNothing) {
  const test::CliRun r =
      run({"render", "--frames", "0:2", "--size", "64x48", "--no-write", "--stats"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::fileNames(dir_.path()).empty());
  EXPECT_THAT(r.out, HasSubstr("pose evaluation:"));
  EXPECT_THAT(r.out, HasSubstr("readback:"));
  EXPECT_THAT(r.out, HasSubstr("peak RSS:"));
  EXPECT_THAT(r.err, HasSubstr("rendered (not written) 3 frames"));
}

TEST_F(RenderCommandTest, SigintLeavesOnlyCompletePngsAndResumeFinishes) {
  const std::vector<std::string> args = {"render", "-o",        "f", "--size",
                                         "64x48",  "--samples", "1", "-q"};
  const auto running = test::startCli(args, {.cwd = dir_.path()});
  // Wait for the first frames, then interrupt.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (test::fileNames(dir_ / "f").size() < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(running->pid(), SIGINT);
  const test::CliRun r = running->finish();
  const std::size_t written = test::fileNames(dir_ / "f").size();
  if (written == 120) {
    GTEST_SKIP() << "the render finished before the signal arrived";
  }
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("interrupted by SIGINT"));
  expectCompleteFrames(dir_ / "f", 64, 48);  // no temporary or partial files
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  ASSERT_EQ(run(resume).exit_code, 0);
  ASSERT_EQ(test::fileNames(dir_ / "f").size(), 120u);
  ASSERT_EQ(run({"render", "-o", "g", "--size", "64x48", "--samples", "1", "-q"}).exit_code, 0);
  for (const std::string& name : test::fileNames(dir_ / "g")) {
    EXPECT_EQ(test::readBytes(dir_ / "f" / name), test::readBytes(dir_ / "g" / name)) << name;
  }
}

TEST_F(RenderCommandTest, BadInputExitsTwoAndWritesNothing) {
  put("bad.json", R"({"bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "ghosts": -1}]})");
  test::CliRun r = run({"render", "bad.json", "-o", "f"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "dqanim: bad.json: /bodies/0/ghosts: expected an integer in [0, 1000], got -1\n");
  EXPECT_FALSE(fs::exists(dir_ / "f"));
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"render", "-o", "f", "--size", "0x10"},
        std::vector<std::string>{"render", "-o", "f", "--frames", "7:3"},
        std::vector<std::string>{"render", "-o", "f", "--samples", "2"},
        std::vector<std::string>{"render", "-o", "f", "--gl", "vulkan"},
        std::vector<std::string>{"render", "-o", "f", "--video", "x.avi"},
        std::vector<std::string>{"render", "-o", "f", "--jobs", "0"},
        std::vector<std::string>{"render", "-o", "f", "-j", "5"},
        std::vector<std::string>{"render", "-o", "f", "--png", "medium"},
        std::vector<std::string>{"strobe", "bad.json", "-o", "f/s.png"}}) {
    r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args[3] << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "f")) << args[3];
  }
}

TEST_F(RenderCommandTest, VideoNeedsFfmpeg) {
  const test::CliRun r = run(small({"render", "--frames", "0:1", "-o", "f", "--video", "v.mp4"}),
                             {"PATH=/nonexistent"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("--video needs ffmpeg, which is not on PATH"));
  EXPECT_FALSE(fs::exists(dir_ / "f"));
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
}

TEST_F(RenderCommandTest, VideoPipesRawFramesToFfmpeg) {
  // A stand-in ffmpeg that stores its standard input as the output file (its last argument).
  fs::create_directories(dir_ / "bin");
  put("bin/ffmpeg", "#!/bin/sh\nfor last; do :; done\ncat > \"$last\"\n");
  fs::permissions(dir_ / "bin" / "ffmpeg", fs::perms::owner_all);
  const test::CliRun r = run(small({"render", "--frames", "0:2", "-o", "f", "--video", "v.gif"}),
                             {"PATH=" + (dir_ / "bin").string() + ":/usr/bin:/bin"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir_ / "v.gif"));
  EXPECT_EQ(fs::file_size(dir_ / "v.gif"), 3u * 64 * 48 * 3);
  // The piped bytes are the frames' pixels.
  auto frame1 = image::readPng(dir_ / "f" / "frame_0001.png");
  ASSERT_TRUE(frame1.ok());
  const auto video = test::readBytes(dir_ / "v.gif");
  EXPECT_TRUE(
      std::equal(frame1->pixels.begin(), frame1->pixels.end(), video.begin() + 64 * 48 * 3));
}

TEST_F(RenderCommandTest, VideoWithRealFfmpegIsAnMp4OfEveryFrame) {
  // ffmpeg is optional (not in tools/debian-packages.txt); where it is installed, the pipe and
  // its arguments must give a real video.
  if (test::runProgram("/bin/sh", {"-c", "command -v ffmpeg"}).exit_code != 0) {
    GTEST_SKIP() << "ffmpeg is not installed (apt-get install ffmpeg to run this test)";
  }
  const test::CliRun r = run(small({"render", "--frames", "0:2", "-o", "f", "--video", "v.mp4"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto video = test::readBytes(dir_ / "v.mp4");
  ASSERT_GT(video.size(), 12u);
  // An ISO media file starts with its 'ftyp' box.
  EXPECT_EQ(std::string(video.begin() + 4, video.begin() + 8), "ftyp");
  for (const fs::directory_entry& e : fs::directory_iterator(dir_.path())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST_F(RenderCommandTest, StrobeWritesOnePng) {
  const test::CliRun r = run({"strobe", "-n", "4", "--size", "80x60", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(test::fileNames(dir_ / "out"), ElementsAre("helix_cube_strobe.png"));
  auto image = image::readPng(dir_ / "out" / "helix_cube_strobe.png");
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->width, 80);
  EXPECT_EQ(image->height, 60);
}

TEST_F(RenderCommandTest, EglBackendWorksOrSkips) {
  const test::CliRun r = run(small({"render", "--frames", "0", "-o", "f", "--gl", "egl"}));
  if (r.exit_code == 1 && r.err.find("EGL") != std::string::npos) {
    GTEST_SKIP() << "no EGL context here: " << r.err;
  }
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expectCompleteFrames(dir_ / "f", 64, 48);
}

TEST_F(RenderCommandTest, JobsGiveTheBytesOfOneRenderer) {
  // Two renderers on private library copies draw alternate frames; every file must be the one a
  // single renderer writes. 4 samples at 160×120: several bands per frame as well.
  const std::vector<std::string> common = {"--frames", "0:5", "--size", "160x120", "-q"};
  std::vector<std::string> one = {"render", "-o", "one", "-j", "1"};
  std::vector<std::string> two = {"render", "-o", "two", "--jobs", "2", "--stats"};
  one.insert(one.end(), common.begin(), common.end());
  two.insert(two.end(), common.begin(), common.end());
  ASSERT_EQ(run(one).exit_code, 0);
  const test::CliRun r = run(two);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("renderers: 2 at once ("));  // private copies: not under ASan
  const std::vector<std::string> names = test::fileNames(dir_ / "one");
  ASSERT_EQ(names.size(), 6u);
  EXPECT_EQ(test::fileNames(dir_ / "two"), names);
  for (const std::string& name : names) {
    EXPECT_EQ(test::readBytes(dir_ / "one" / name), test::readBytes(dir_ / "two" / name)) << name;
  }
}

TEST_F(RenderCommandTest, PngSmallIsZlibWithTheSamePixels) {
  ASSERT_EQ(run(small({"render", "--frames", "0:1", "-o", "fast"})).exit_code, 0);
  ASSERT_EQ(run(small({"render", "--frames", "0:1", "-o", "small", "--png", "small"})).exit_code,
            0);
  for (const char* name : {"frame_0000.png", "frame_0001.png"}) {
    auto fast = image::readPng(dir_ / "fast" / name);
    auto zlib = image::readPng(dir_ / "small" / name);
    ASSERT_TRUE(fast.ok() && zlib.ok());
    EXPECT_EQ(fast->pixels, zlib->pixels) << name;
    EXPECT_LT(fs::file_size(dir_ / "small" / name), fs::file_size(dir_ / "fast" / name)) << name;
  }
}

}  // namespace
}  // namespace dqanim
