// The golden suite (preview/golden_suite.hpp) on a tiny manifest in a temporary folder: an update
// that writes every golden and then rewrites none, a check that passes, a missing golden, a
// changed golden caught with its actual frame and diff image kept, the report, and entries
// refused before anything renders. GL tests: skipped only where no context can be made at all.
#include "dqanim/preview/golden_suite.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "dqanim/image/png.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "image/image_test_support.hpp"
#include "support/gl_probe.hpp"

namespace dqanim::preview {
namespace {

namespace fs = std::filesystem;

/// A 10-frame scene of one cube at 40×30 and a manifest of two entries: frames 0 and 9 with a
/// bound, frame 4 exact under the name "mid".
class GoldenSuiteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_ / "cube.json") << R"({
      "output": {"width": 40, "height": 30, "frames": 10, "samples": 1},
      "time": {"start": 0, "end": 3},
      "bodies": [{"name": "cube", "mesh": {"primitive": "cube", "size": 2},
                  "motion": {"type": "helix", "alpha": 2, "beta": 0.5, "T": 6.283185307179586}}]})";
    manifest_ = dir_ / "suite.txt";
    std::ofstream(manifest_) << "cube.json 0,9 --threshold 2 --max-pixels 1%\n"
                             << "cube.json 4 --name mid\n";
  }

  GoldenSuite open() {
    auto suite = GoldenSuite::open(manifest_);
    EXPECT_TRUE(suite.ok()) << suite.error().message;
    return std::move(*suite);
  }

  test::ScratchDir dir_;
  fs::path manifest_;
};

TEST_F(GoldenSuiteTest, UpdateWritesEveryGoldenThenRewritesNone) {
  DQANIM_SKIP_WITHOUT_GL();
  GoldenSuite suite = open();
  std::vector<fs::path> changed;
  GoldenCallbacks callbacks;
  callbacks.file_changed = [&](const GoldenFileChange& file) { changed.push_back(file.path); };
  auto first = suite.update(callbacks);
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_FALSE(first->write_error);
  EXPECT_EQ(first->added, 3);
  EXPECT_EQ(first->unchanged, 0);
  EXPECT_EQ(changed,
            (std::vector<fs::path>{dir_ / "cube/frame_0000.png", dir_ / "cube/frame_0009.png",
                                   dir_ / "mid/frame_0004.png"}));
  EXPECT_EQ(suite.goldenPath(1, 4), dir_ / "mid/frame_0004.png");
  const auto written = fs::last_write_time(dir_ / "cube/frame_0009.png");

  // A frame the manifest no longer lists is removed; the listed ones keep their bytes and times.
  ASSERT_TRUE(image::writePng(dir_ / "mid/frame_0007.png", image::Image(4, 4, 3)).ok());
  auto second = suite.update();
  ASSERT_TRUE(second.ok()) << second.error().message;
  EXPECT_EQ(second->added + second->changed, 0);
  EXPECT_EQ(second->unchanged, 3);
  EXPECT_EQ(second->removed, 1);
  ASSERT_EQ(second->files.size(), 1u);
  EXPECT_EQ(second->files[0].kind, GoldenFileChange::Kind::kRemoved);
  EXPECT_FALSE(fs::exists(dir_ / "mid/frame_0007.png"));
  EXPECT_EQ(fs::last_write_time(dir_ / "cube/frame_0009.png"), written) << "not rewritten";
}

TEST_F(GoldenSuiteTest, CheckPassesFindsMissingGoldensAndKeepsDifferentFrames) {
  DQANIM_SKIP_WITHOUT_GL();
  GoldenSuite suite = open();
  ASSERT_TRUE(suite.update().ok());

  auto passing = suite.check();
  ASSERT_TRUE(passing.ok()) << passing.error().message;
  EXPECT_TRUE(passing->passed());
  EXPECT_EQ(passing->frameCount(), 3u);
  EXPECT_FALSE(passing->report);

  // Frame 9's golden inverted, mid's removed.
  auto golden = image::readPng(dir_ / "cube/frame_0009.png");
  ASSERT_TRUE(golden.ok());
  for (std::uint8_t& v : golden->pixels) v = static_cast<std::uint8_t>(255 - v);
  ASSERT_TRUE(image::writePng(dir_ / "cube/frame_0009.png", *golden).ok());
  fs::remove(dir_ / "mid/frame_0004.png");

  std::vector<std::string> checked;
  GoldenCallbacks callbacks;
  callbacks.entry_checked = [&](const GoldenEntryCheck& e) { checked.push_back(e.entry->name); };
  auto check = suite.check({.keep_failures = dir_ / "out", .report = dir_ / "report"}, callbacks);
  ASSERT_TRUE(check.ok()) << check.error().message;
  EXPECT_EQ(checked, (std::vector<std::string>{"cube", "mid"}));
  EXPECT_FALSE(check->passed());
  EXPECT_EQ(check->failedEntries(), 2u);
  EXPECT_EQ(check->failedFrames(), 2u);

  const GoldenEntryCheck& cube = check->entries[0];
  ASSERT_EQ(cube.frames.size(), 2u);
  EXPECT_TRUE(cube.frames[0].passed());
  EXPECT_FALSE(cube.frames[0].actual_path) << "passing frames are not kept";
  const GoldenFrameCheck& different = cube.frames[1];
  EXPECT_EQ(different.frame, 9);
  EXPECT_FALSE(different.missing);
  EXPECT_FALSE(different.comparison.passed());
  EXPECT_FALSE(different.comparison.failures.empty());
  EXPECT_EQ(different.actual_path, dir_ / "out/cube/frame_0009.png");
  EXPECT_EQ(different.diff_path, dir_ / "out/cube/diff/frame_0009.png");
  EXPECT_TRUE(fs::exists(*different.actual_path));
  EXPECT_TRUE(fs::exists(*different.diff_path));

  const GoldenFrameCheck& missing = check->entries[1].frames.at(0);
  EXPECT_TRUE(missing.missing);
  EXPECT_EQ(missing.golden, dir_ / "mid/frame_0004.png");
  EXPECT_FALSE(missing.actual_path) << "nothing to compare, nothing kept";

  EXPECT_EQ(check->report, dir_ / "report/index.html");
  EXPECT_TRUE(fs::exists(dir_ / "report/index.html"));
}

TEST_F(GoldenSuiteTest, AReportWithoutAFolderForFailuresKeepsThemBesideThePage) {
  DQANIM_SKIP_WITHOUT_GL();
  GoldenSuite suite = open();
  GoldenCheckOptions options;
  options.report = dir_ / "report";
  auto check = suite.check(options);
  ASSERT_TRUE(check.ok()) << check.error().message;
  EXPECT_EQ(check->failedFrames(), 3u) << "every golden is missing";
  EXPECT_TRUE(fs::exists(dir_ / "report/index.html"));
}

TEST_F(GoldenSuiteTest, OutputsThatWouldReplaceGoldensAreRefused) {
  GoldenSuite suite = open();
  GoldenCheckOptions options;
  options.keep_failures = dir_.path();
  auto check = suite.check(options);
  ASSERT_FALSE(check.ok());
  EXPECT_EQ(check.error().kind, ErrorKind::kBadInput);
  EXPECT_NE(check.error().message.find("is or contains the golden folder"), std::string::npos)
      << check.error().message;
  EXPECT_FALSE(fs::exists(dir_ / "cube")) << "nothing rendered or written";
}

TEST_F(GoldenSuiteTest, EntriesAreLoadedBeforeAnythingRenders) {
  std::ofstream(dir_ / "beyond.txt") << "cube.json 0\ncube.json 10 --name late\n";
  auto beyond = GoldenSuite::open(dir_ / "beyond.txt");
  ASSERT_FALSE(beyond.ok());
  EXPECT_EQ(beyond.error().message, (dir_ / "beyond.txt").string() + ":2: frame 10 is beyond " +
                                        (dir_ / "cube.json").string() + "'s frames 0:9");
  std::ofstream(dir_ / "size.txt") << "cube.json 0 --size 40by30\n";
  auto size = GoldenSuite::open(dir_ / "size.txt");
  ASSERT_FALSE(size.ok());
  EXPECT_EQ(size.error().message,
            (dir_ / "size.txt").string() + ":1: --size '40by30': expected WxH, e.g. 640x480");

  // Another golden folder than the manifest's.
  GoldenSuiteOptions options;
  options.golden_dir = dir_ / "elsewhere";
  auto suite = GoldenSuite::open(manifest_, options);
  ASSERT_TRUE(suite.ok()) << suite.error().message;
  EXPECT_EQ(suite->manifest().golden_dir, dir_ / "elsewhere");
  EXPECT_EQ(suite->goldenPath(0, 9), dir_ / "elsewhere/cube/frame_0009.png");
}

}  // namespace
}  // namespace dqanim::preview
