// `dqanim golden check|update` end to end (GL): a suite updated then checked in one process, a
// changed golden caught with its frame named, missing goldens, exit codes and the JSON.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "dqanim/image/png.hpp"
#include "image/image_test_support.hpp"
#include "support/run_cli.hpp"

namespace dqanim {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using ::testing::HasSubstr;

class GoldenCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_.path() / "cube.json") << R"({
      "output": {"width": 40, "height": 30, "frames": 10, "samples": 4},
      "time": {"start": 0, "end": 3},
      "bodies": [{"name": "cube", "mesh": {"primitive": "cube", "size": 2},
                  "motion": {"type": "helix", "alpha": 2, "beta": 0.5, "T": 6.283185307179586}}]})";
    manifest_ = dir_.path() / "suite.txt";
    std::ofstream(manifest_) << "cube.json 0,4,9 --threshold 2 --max-pixels 1%\n"
                             << "cube.json 2 --name small --size 20x16\n";
  }
  CliRun golden(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"golden"};
    all.insert(all.end(), args.begin(), args.end());
    return test::runCli(all);
  }
  std::string path(const std::string& name) const { return (dir_.path() / name).string(); }
  test::ScratchDir dir_;
  fs::path manifest_;
};

TEST_F(GoldenCommandTest, RegressionTheTemporaryOfAKilledUpdateIsRemovedByTheNextOne) {
  // What a SIGKILL during a golden's write leaves: the temporary of a process that is gone.
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  fs::create_directories(dir_.path() / "cube");
  const fs::path stale =
      dir_.path() / "cube" / (std::string(".frame_0004.png.") += std::to_string(child) += ".3.tmp");
  std::ofstream(stale) << "partial";
  CliRun update = golden({"update", manifest_.string(), "-j", "1"});
  ASSERT_EQ(update.exit_code, 0) << update.err;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(dir_.path() / "cube" / "frame_0004.png"));
}

TEST_F(GoldenCommandTest, UpdateThenCheckPassesAndAChangedGoldenIsCaught) {
  CliRun update = golden({"update", manifest_.string()});
  ASSERT_EQ(update.exit_code, 0) << update.err;
  EXPECT_THAT(update.out, HasSubstr("dqanim golden: 4 added, 0 changed, 0 removed, 0 unchanged"));
  ASSERT_TRUE(fs::exists(path("cube/frame_0009.png")));
  ASSERT_TRUE(fs::exists(path("small/frame_0002.png")));
  auto small = image::readPng(path("small/frame_0002.png"));
  ASSERT_TRUE(small.ok());
  EXPECT_EQ(small->width, 20) << "the entry's --size";

  CliRun check = golden({"check", manifest_.string()});
  ASSERT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_THAT(check.out, HasSubstr("dqanim golden: 2 entries, 4 frames: all within their bounds"));

  // Frame 4's golden turned into another image: caught, named, kept under --out.
  auto frame = image::readPng(path("cube/frame_0004.png"));
  ASSERT_TRUE(frame.ok());
  for (std::uint8_t& v : frame->pixels) v = static_cast<std::uint8_t>(255 - v);
  ASSERT_TRUE(image::writePng(path("cube/frame_0004.png"), *frame).ok());
  CliRun different = golden({"check", manifest_.string(), "--out", path("out")});
  EXPECT_EQ(different.exit_code, 1) << different.out << different.err;
  EXPECT_THAT(different.out, HasSubstr("cube: DIFFERENT"));
  EXPECT_THAT(different.out, HasSubstr("frame_0004.png: "));
  EXPECT_THAT(different.out, HasSubstr("1 entry differs (1 frame)"));
  EXPECT_TRUE(fs::exists(path("out/cube/frame_0004.png")));
  EXPECT_TRUE(fs::exists(path("out/cube/diff/frame_0004.png")));
  EXPECT_FALSE(fs::exists(path("out/cube/frame_0000.png"))) << "only failing frames are kept";

  CliRun json = golden({"check", manifest_.string(), "--json"});
  EXPECT_EQ(json.exit_code, 1);
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["result"], "different");
  EXPECT_EQ(j["exit_code"], 1);
  ASSERT_EQ(j["entries"].size(), 2u);
  EXPECT_EQ(j["entries"][0]["name"], "cube");
  EXPECT_EQ(j["entries"][0]["result"], "different");
  EXPECT_EQ(j["entries"][0]["images"][1]["result"], "different");
  EXPECT_EQ(j["entries"][1]["result"], "pass");
  EXPECT_THAT(j["failures"][0].get<std::string>(), HasSubstr("cube: frame_0004.png: "));

  // The report: the page, the failing frame's three images, and the JSON's pointer to it.
  CliRun report = golden({"check", manifest_.string(), "--report", path("report"), "--json"});
  EXPECT_EQ(report.exit_code, 1);
  EXPECT_EQ(nlohmann::json::parse(report.out)["report"], path("report/index.html"));
  std::ifstream page(path("report/index.html"));
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_THAT(html, HasSubstr("frame_0004.png"));
  EXPECT_THAT(html, HasSubstr("small"));
  EXPECT_TRUE(fs::exists(path("report/images/001-frame_0004-diff.png")));
  EXPECT_TRUE(fs::exists(path("report/frames/cube/frame_0004.png"))) << "kept without --out";

  // A second update restores it and says which one changed.
  CliRun again = golden({"update", manifest_.string()});
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_THAT(again.out, HasSubstr("changed: " + path("cube/frame_0004.png")));
  EXPECT_THAT(again.out, HasSubstr("0 added, 1 changed, 0 removed, 3 unchanged"));
}

TEST_F(GoldenCommandTest, AMissingGoldenIsAFailureThatSaysHowToMakeIt) {
  CliRun check = golden({"check", manifest_.string()});
  EXPECT_EQ(check.exit_code, 1);
  EXPECT_THAT(check.out, HasSubstr("frame_0000.png: no golden frame"));
  EXPECT_THAT(check.out, HasSubstr("dqanim golden update"));
}

TEST_F(GoldenCommandTest, BadInputIsExitTwoBeforeAnythingIsRendered) {
  std::ofstream(path("beyond.txt")) << "cube.json 0,10\n";
  CliRun beyond = golden({"check", path("beyond.txt")});
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_THAT(beyond.err, HasSubstr("beyond.txt:1: frame 10 is beyond"));
  std::ofstream(path("bad.txt")) << "cube.json 0 --max-pixel 3\n";
  CliRun bad = golden({"check", path("bad.txt")});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err,
              HasSubstr("bad.txt:1: unknown option --max-pixel (did you mean --max-pixels?)"));
  CliRun onto = golden({"check", manifest_.string(), "--out", dir_.path().string()});
  EXPECT_EQ(onto.exit_code, 2);
  EXPECT_THAT(onto.err, HasSubstr("--out " + dir_.path().string() + ": is or contains the golden"));
  CliRun missing = golden({"check", path("none.txt")});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("none.txt"));
  EXPECT_FALSE(fs::exists(path("cube"))) << "nothing written";
}

TEST(TopLevelHelp, ListsEachCommandOnOneLine) {
  const CliRun help = test::runCli({"--help"});
  ASSERT_EQ(help.exit_code, 0);
  for (const char* command : {"diff", "factor", "golden", "render", "strobe", "poses"}) {
    EXPECT_THAT(help.out, HasSubstr(std::string("\n  ") + command + " ")) << command;
  }
  EXPECT_LT(std::count(help.out.begin(), help.out.end(), '\n'), 25)
      << "the full descriptions belong to each command's own --help:\n"
      << help.out;
  const CliRun golden = test::runCli({"golden", "--help"});
  EXPECT_THAT(golden.out, HasSubstr("compare each frame with its golden image.\n"));
}

}  // namespace
}  // namespace dqanim
