// `dqanim diff` end to end: the built binary's exit codes (0 within tolerance, 1 different,
// 2 unusable input), its messages and its JSON.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "dqanim/image/png.hpp"
#include "image/image_test_support.hpp"
#include "support/run_cli.hpp"

namespace dqanim {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

using test::CliRun;

class DiffCommandTest : public ::testing::Test {
 protected:
  CliRun diff(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"diff"};
    all.insert(all.end(), args.begin(), args.end());
    return test::runCli(all);
  }
  std::string path(const std::string& name) { return (dir_ / name).string(); }
  void put(const std::string& name, const image::Image& image) {
    std::filesystem::create_directories((dir_ / name).parent_path());
    ASSERT_TRUE(image::writePng(dir_ / name, image).ok());
  }
  static image::Image base() { return test::solidImage(16, 12, 3, {40, 50, 60, 255}); }
  static image::Image onePixelOff(int amount) {
    image::Image image = base();
    image.pixel(5, 4)[0] = static_cast<std::uint8_t>(40 + amount);
    return image;
  }
  test::ScratchDir dir_;
};

TEST_F(DiffCommandTest, IdenticalFilesExitZero) {
  put("a.png", base());
  put("b.png", base());
  const CliRun run = diff({path("a.png"), path("b.png")});
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_THAT(run.out, HasSubstr("within tolerance"));
}

TEST_F(DiffCommandTest, OnePixelOffExitsOneNamingFileMeasureAndBound) {
  put("a.png", base());
  put("b.png", onePixelOff(9));
  const CliRun exact = diff({path("a.png"), path("b.png")});
  EXPECT_EQ(exact.exit_code, 1) << exact.out << exact.err;
  EXPECT_THAT(exact.out, HasSubstr(path("b.png") + ": DIFFERENT"));
  EXPECT_THAT(exact.out, HasSubstr("max delta 9 (first at x=5, y=4)"));
  EXPECT_THAT(exact.out, HasSubstr("exact comparison"));

  const CliRun bounded = diff({path("a.png"), path("b.png"), "--max-delta", "8"});
  EXPECT_EQ(bounded.exit_code, 1);
  EXPECT_THAT(bounded.out, HasSubstr("max delta 9 (first at x=5, y=4) exceeds max-delta 8"));

  EXPECT_EQ(diff({path("a.png"), path("b.png"), "--max-delta", "9"}).exit_code, 0);
  EXPECT_EQ(diff({path("a.png"), path("b.png"), "--threshold", "9"}).exit_code, 0);
  EXPECT_EQ(diff({path("a.png"), path("b.png"), "--max-pixels", "1"}).exit_code, 0);
  // 1 of 16×12 = 192 pixels is 0.52%.
  EXPECT_EQ(diff({path("a.png"), path("b.png"), "--max-pixels", "0.6%"}).exit_code, 0);
  const CliRun percent = diff({path("a.png"), path("b.png"), "--max-pixels", "0.5%"});
  EXPECT_EQ(percent.exit_code, 1);
  EXPECT_THAT(percent.out, HasSubstr("1 pixel (0.520833%) has delta > threshold 0, more than "
                                     "max-pixels 0.5%"));
  EXPECT_EQ(diff({path("a.png"), path("b.png"), "--mean-delta", "0.05"}).exit_code, 0);
  const CliRun mean = diff({path("a.png"), path("b.png"), "--mean-delta", "0.04"});
  EXPECT_EQ(mean.exit_code, 1);
  EXPECT_THAT(mean.out, HasSubstr("exceeds mean-delta 0.04"));
}

TEST_F(DiffCommandTest, DifferentSizesExitOneStatingBoth) {
  put("a.png", base());
  put("b.png", test::solidImage(17, 12, 3, {40, 50, 60, 255}));
  const CliRun run = diff({path("a.png"), path("b.png"), "--max-delta", "255"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.out, HasSubstr("size differs: expected 16×12, actual 17×12"));
}

TEST_F(DiffCommandTest, UnusableInputExitsTwoNamingTheFileAndReason) {
  put("a.png", base());
  auto bytes = test::readBytes(dir_ / "a.png");
  test::writeBytes(dir_ / "cut.png", {bytes.begin(), bytes.begin() + 40});
  test::writeBytes(dir_ / "text.png", {'h', 'e', 'l', 'l', 'o', '!', '!', '!', '!'});
  test::writeBytes(dir_ / "empty.png", {});

  const CliRun cut = diff({path("a.png"), path("cut.png")});
  EXPECT_EQ(cut.exit_code, 2);
  EXPECT_THAT(cut.err, HasSubstr(path("cut.png") + ": the file is truncated"));
  const CliRun text = diff({path("text.png"), path("a.png")});
  EXPECT_EQ(text.exit_code, 2);
  EXPECT_THAT(text.err, HasSubstr(path("text.png") + ": not a PNG file"));
  const CliRun empty = diff({path("a.png"), path("empty.png")});
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_THAT(empty.err, HasSubstr("the file is empty"));
  const CliRun missing = diff({path("a.png"), path("nope.png")});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr(path("nope.png") + ": no such file or directory"));
  std::filesystem::create_directory(dir_ / "d");
  const CliRun mixed = diff({path("a.png"), path("d")});
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_THAT(mixed.err, HasSubstr("both be PNG files or both be directories"));
}

TEST_F(DiffCommandTest, BadOptionsExitTwo) {
  put("a.png", base());
  const CliRun pixels = diff({path("a.png"), path("a.png"), "--max-pixels", "lots"});
  EXPECT_EQ(pixels.exit_code, 2);
  EXPECT_THAT(pixels.err, HasSubstr("--max-pixels: invalid pixel bound \"lots\""));
  EXPECT_EQ(diff({path("a.png"), path("a.png"), "--max-delta", "256"}).exit_code, 2);
  EXPECT_EQ(diff({path("a.png")}).exit_code, 2);
}

TEST_F(DiffCommandTest, DirectoriesWithMissingAndExtraFramesExitOneNamingThem) {
  put("golden/f0.png", base());
  put("golden/f1.png", base());
  put("out/f0.png", base());
  put("out/f2.png", base());
  const CliRun run = diff({path("golden"), path("out")});
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  // The frame within the bounds has no line of its own, unless --verbose.
  EXPECT_THAT(run.out, Not(HasSubstr("f0.png")));
  EXPECT_THAT(diff({path("golden"), path("out"), "--verbose"}).out, HasSubstr("f0.png: ok ("));
  EXPECT_THAT(run.out,
              HasSubstr("f1.png: missing: in " + path("golden") + " but not in " + path("out")));
  EXPECT_THAT(run.out, HasSubstr("f2.png: extra: in " + path("out")));
  EXPECT_THAT(run.out, HasSubstr("1 missing, 1 extra"));
}

TEST_F(DiffCommandTest, DirectoryDiffWritesOneImagePerFailingFrame) {
  put("golden/f0.png", base());
  put("golden/f1.png", base());
  put("out/f0.png", base());
  put("out/f1.png", onePixelOff(30));
  const CliRun run = diff({path("golden"), path("out"), "--diff", path("diffs")});
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_EQ(test::directoryEntries(dir_ / "diffs"), std::vector<std::string>{"f1.png"});
  EXPECT_THAT(run.out, HasSubstr("diff image: " + path("diffs/f1.png")));
  auto diff_image = image::readPng(dir_ / "diffs" / "f1.png");
  ASSERT_TRUE(diff_image.ok());
  EXPECT_EQ(diff_image->pixel(5, 4)[0], 255);
  EXPECT_EQ(diff_image->pixel(5, 4)[1], 0);
}

TEST_F(DiffCommandTest, SingleFileDiffImageIsWrittenOnlyWhenDifferent) {
  put("a.png", base());
  put("b.png", onePixelOff(30));
  EXPECT_EQ(diff({path("a.png"), path("a.png"), "--diff", path("same.png")}).exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "same.png"));
  EXPECT_EQ(diff({path("a.png"), path("b.png"), "--diff", path("d.png")}).exit_code, 1);
  auto diff_image = image::readPng(dir_ / "d.png");
  ASSERT_TRUE(diff_image.ok());
  EXPECT_EQ(diff_image->pixel(5, 4)[0], 255);
  EXPECT_EQ(diff_image->pixel(0, 0)[0], diff_image->pixel(0, 0)[1]) << "faded grey elsewhere";
}

TEST_F(DiffCommandTest, UnwritableDiffLocationExitsTwoWithoutAPartialFile) {
  put("a.png", base());
  put("b.png", onePixelOff(30));
  test::writeBytes(dir_ / "file", {1});
  const CliRun run = diff({path("a.png"), path("b.png"), "--diff", path("file/d.png")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("cannot write " + path("file/d.png")));
  EXPECT_THAT(run.err, HasSubstr("Not a directory"));
  EXPECT_EQ(test::directoryEntries(dir_.path()),
            (std::vector<std::string>{"a.png", "b.png", "file"}));
}

TEST_F(DiffCommandTest, RegressionDiffOverTheGoldenIsRefusedAndTheGoldenKept) {
  // `dqanim diff gold.png act.png --diff gold.png` overwrote the golden image.
  put("gold.png", base());
  put("act.png", onePixelOff(30));
  const auto golden = test::readBytes(dir_ / "gold.png");
  std::filesystem::create_symlink(dir_ / "gold.png", dir_ / "link.png");
  for (const std::string& out : {path("gold.png"), path("link.png"), path("./x/../gold.png")}) {
    const CliRun run = diff({path("gold.png"), path("act.png"), "--diff", out});
    EXPECT_EQ(run.exit_code, 2) << out;
    EXPECT_EQ(run.err, "dqanim diff: --diff " + out + ": is EXPECTED (" + path("gold.png") +
                           "); an output never replaces an input\n");
    EXPECT_EQ(run.out, "");
  }
  EXPECT_EQ(test::readBytes(dir_ / "gold.png"), golden);
  EXPECT_EQ(test::directoryEntries(dir_.path()),
            (std::vector<std::string>{"act.png", "gold.png", "link.png"}));
}

TEST_F(DiffCommandTest, RegressionDirectoryDiffValidatesEveryFrameBeforeWritingDiffImages) {
  // A failing f0 and a truncated f1: the diff image of f0 was written, then the command exited 2.
  put("golden/f0.png", base());
  put("golden/f1.png", base());
  put("out/f0.png", onePixelOff(30));
  put("out/f1.png", base());
  auto bytes = test::readBytes(dir_ / "out" / "f1.png");
  bytes.resize(bytes.size() / 2);
  test::writeBytes(dir_ / "out" / "f1.png", bytes);
  const CliRun run = diff({path("golden"), path("out"), "--diff", path("diffs/deeper")});
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_THAT(run.err, HasSubstr(path("out/f1.png") + ": "));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "diffs"));
}

TEST_F(DiffCommandTest, RegressionDanglingLinkAndFifoInActualAreNamedNotMissing) {
  put("golden/f0.png", base());
  put("golden/f1.png", base());
  put("out/f0.png", base());
  std::filesystem::create_symlink(dir_ / "nowhere", dir_ / "out" / "f1.png");
  CliRun run = diff({path("golden"), path("out"), "--diff", path("diffs")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "dqanim diff: " + path("out/f1.png") + ": is a dangling symbolic link (to " +
                         path("nowhere") + ")\n");
  std::filesystem::remove(dir_ / "out" / "f1.png");
  ASSERT_EQ(::mkfifo((dir_ / "out" / "f1.png").c_str(), 0600), 0);
  run = diff({path("golden"), path("out")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "dqanim diff: " + path("out/f1.png") + ": is not a regular file (a FIFO)\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "diffs"));
}

TEST_F(DiffCommandTest, DiffDirectoryThatIsOrHoldsAnInputIsRefused) {
  put("golden/f0.png", base());
  put("out/f0.png", onePixelOff(30));
  const auto actual = test::readBytes(dir_ / "out" / "f0.png");
  for (const auto& [out, what] :
       {std::pair{path("out"), "ACTUAL directory (" + path("out") + ")"},
        std::pair{path("."), "EXPECTED directory (" + path("golden") + ")"}}) {
    const CliRun run = diff({path("golden"), path("out"), "--diff", out});
    EXPECT_EQ(run.exit_code, 2) << out;
    EXPECT_EQ(run.err, "dqanim diff: --diff " + out + ": is or contains the " + what +
                           "; an output never replaces an input\n");
  }
  EXPECT_EQ(test::readBytes(dir_ / "out" / "f0.png"), actual);
  EXPECT_EQ(test::directoryEntries(dir_ / "out"), std::vector<std::string>{"f0.png"});
}

TEST_F(DiffCommandTest, DiffImageThatCannotBeWrittenLeavesNoneOfTheOthers) {
  // f0's diff image is written, f1's cannot be (a directory stands at its name): the command
  // exits 2 and removes f0's again, so that exit 2 leaves no output.
  put("golden/f0.png", base());
  put("golden/f1.png", base());
  put("out/f0.png", onePixelOff(30));
  put("out/f1.png", onePixelOff(30));
  std::filesystem::create_directories(dir_ / "diffs" / "f1.png");
  const CliRun run = diff({path("golden"), path("out"), "--diff", path("diffs")});
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_THAT(run.err, HasSubstr("cannot write " + path("diffs/f1.png")));
  EXPECT_EQ(test::directoryEntries(dir_ / "diffs"), std::vector<std::string>{"f1.png"});
}

TEST_F(DiffCommandTest, JsonHasTheDocumentedKeys) {
  put("a.png", base());
  put("b.png", onePixelOff(9));
  const CliRun run = diff({path("a.png"), path("b.png"), "--threshold", "2", "--json"});
  EXPECT_EQ(run.exit_code, 1);
  const auto j = nlohmann::json::parse(run.out);
  for (const char* key : {"result", "exit_code", "expected", "actual", "mode", "options", "images",
                          "missing", "extra", "failures", "report"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["result"], "different");
  EXPECT_EQ(j["exit_code"], 1);
  EXPECT_EQ(j["mode"], "file");
  EXPECT_EQ(j["options"]["threshold"], 2);
  EXPECT_TRUE(j["options"]["max_delta"].is_null());
  EXPECT_EQ(j["options"]["exact"], false);
  ASSERT_EQ(j["images"].size(), 1u);
  const auto& image = j["images"][0];
  for (const char* key : {"name", "expected", "actual", "result", "size_mismatch", "expected_size",
                          "actual_size", "max_delta", "max_delta_x", "max_delta_y", "mean_delta",
                          "pixels_over_threshold", "percent_over_threshold", "threshold", "psnr",
                          "differing_pixels", "aa_pixels_skipped", "failures", "diff_image"}) {
    EXPECT_TRUE(image.contains(key)) << key;
  }
  EXPECT_EQ(image["max_delta"], 9);
  EXPECT_EQ(image["max_delta_x"], 5);
  EXPECT_EQ(image["pixels_over_threshold"], 1);
  EXPECT_EQ(image["expected_size"], nlohmann::json::array({16, 12}));
  EXPECT_TRUE(image["psnr"].is_number());
  EXPECT_EQ(j["failures"].size(), 1u);

  const CliRun same = diff({path("a.png"), path("a.png"), "--json"});
  EXPECT_EQ(same.exit_code, 0);
  const auto s = nlohmann::json::parse(same.out);
  EXPECT_EQ(s["result"], "pass");
  EXPECT_TRUE(s["images"][0]["psnr"].is_null()) << "identical: PSNR is infinite";
}

TEST_F(DiffCommandTest, JsonReportsUnusableInputAsError) {
  put("a.png", base());
  const CliRun run = diff({path("a.png"), path("nope.png"), "--json"});
  EXPECT_EQ(run.exit_code, 2);
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["result"], "error");
  EXPECT_EQ(j["exit_code"], 2);
  EXPECT_THAT(j["error"].get<std::string>(), HasSubstr("nope.png"));
}

TEST_F(DiffCommandTest, IgnoreAaFlagReachesTheComparison) {
  // A vertical edge between two flat areas whose edge column changes shade: anti-aliasing.
  image::Image a = test::solidImage(12, 8, 3, {20, 20, 20, 255});
  for (int y = 0; y < 8; ++y) {
    for (int x = 6; x < 12; ++x) std::fill_n(a.pixel(x, y), 3, std::uint8_t{220});
  }
  image::Image b = a;
  for (int y = 0; y < 8; ++y) {
    std::fill_n(a.pixel(5, y), 3, std::uint8_t{80});
    std::fill_n(b.pixel(5, y), 3, std::uint8_t{160});
  }
  put("a.png", a);
  put("b.png", b);
  EXPECT_EQ(diff({path("a.png"), path("b.png")}).exit_code, 1);
  const CliRun run = diff({path("a.png"), path("b.png"), "--ignore-aa"});
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_THAT(run.out, HasSubstr("8 anti-aliasing pixels skipped"));
}

TEST_F(DiffCommandTest, JsonOptionsNameTheMetricAndTheMaxPixelsGiven) {
  put("a.png", base());
  put("b.png", onePixelOff(9));
  const CliRun run = diff({path("a.png"), path("b.png"), "--max-pixels", "0.5%", "--json"});
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["options"]["metric"], "delta");
  EXPECT_TRUE(j["options"]["min_ssim"].is_null());
  EXPECT_EQ(j["options"]["max_pixels"], "0.5%");
  EXPECT_FALSE(j["images"][0].contains("ssim")) << "only computed under --metric ssim";
}

TEST_F(DiffCommandTest, MetricYiqCountsPixelmatchsDifferencesWithItsThreshold) {
  put("a.png", base());
  put("b.png", onePixelOff(60));  // red 40 → 100: YIQ delta ≈ 574, above 0.1's 352
  put("c.png", onePixelOff(9));   // red 40 → 49: YIQ delta ≈ 13, below 0.1
  const CliRun run = diff({path("a.png"), path("b.png"), "--metric", "yiq", "--json"});
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["options"]["metric"], "yiq");
  EXPECT_TRUE(j["options"]["threshold"].is_null());
  EXPECT_EQ(j["options"]["exact"], false);
  const auto& image = j["images"][0];
  EXPECT_EQ(image["threshold"], 0.1);
  EXPECT_EQ(image["pixels_over_threshold"], 1);
  EXPECT_EQ(image["max_delta"], 60);
  EXPECT_THAT(j["failures"][0].get<std::string>(),
              HasSubstr("1 pixel (0.520833%) has YIQ difference > threshold 0.1, more than "
                        "max-pixels 0"));

  EXPECT_EQ(diff({path("a.png"), path("c.png"), "--metric", "yiq"}).exit_code, 0);
  const CliRun strict =
      diff({path("a.png"), path("c.png"), "--metric", "yiq", "--threshold", "0.01"});
  EXPECT_EQ(strict.exit_code, 1);
  EXPECT_THAT(strict.out, HasSubstr("over YIQ threshold 0.01"));
  const CliRun loose =
      diff({path("a.png"), path("b.png"), "--metric", "yiq", "--threshold", "0.5", "--json"});
  EXPECT_EQ(loose.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(loose.out)["options"]["threshold"], 0.5);
  EXPECT_EQ(diff({path("a.png"), path("b.png"), "--metric", "yiq", "--max-pixels", "1"}).exit_code,
            0);
}

TEST_F(DiffCommandTest, MetricSsimReportsItAndMinSsimDecidesTheExitCode) {
  put("a.png", test::randomImage(40, 30, 3, 11));
  image::Image changed = test::randomImage(40, 30, 3, 11);
  for (int x = 0; x < 40; ++x) changed.pixel(x, 15)[1] = 0;
  put("b.png", changed);
  const CliRun run = diff({path("a.png"), path("b.png"), "--metric", "ssim", "--json"});
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["options"]["metric"], "ssim");
  EXPECT_EQ(j["options"]["min_ssim"], 0.99);
  ASSERT_TRUE(j["images"][0].contains("ssim")) << run.out;
  const double ssim = j["images"][0]["ssim"];
  EXPECT_GT(ssim, 0.5);
  EXPECT_LT(ssim, 0.99);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(j["failures"][0].get<std::string>(), HasSubstr("is below min-ssim 0.99"));

  EXPECT_EQ(diff({path("a.png"), path("b.png"), "--metric", "ssim", "--min-ssim", "0.5"}).exit_code,
            0);
  const CliRun fails =
      diff({path("a.png"), path("b.png"), "--metric", "ssim", "--min-ssim", "0.999"});
  EXPECT_EQ(fails.exit_code, 1);
  EXPECT_THAT(fails.out, HasSubstr("SSIM 0."));
  const CliRun same = diff({path("a.png"), path("a.png"), "--metric", "ssim", "--json"});
  EXPECT_EQ(same.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(same.out)["images"][0]["ssim"], 1.0);
}

TEST_F(DiffCommandTest, BadMetricValuesExitTwoNamingTheOption) {
  put("a.png", base());
  const std::string a = path("a.png");
  const auto expectRefused = [&](std::vector<std::string> extra, const std::string& message) {
    std::vector<std::string> args = {a, a};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun run = diff(args);
    EXPECT_EQ(run.exit_code, 2) << run.out;
    EXPECT_THAT(run.err, HasSubstr(message));
    EXPECT_EQ(run.out, "");
  };
  expectRefused(
      {"--metric", "yqi"},
      "--metric: unknown metric \"yqi\" (did you mean yiq?); expected delta, yiq or ssim");
  expectRefused({"--threshold", "0.5"},
                "--threshold 0.5: under --metric delta the threshold is a whole channel delta");
  expectRefused({"--threshold", "300"}, "--threshold 300:");
  expectRefused({"--metric", "yiq", "--threshold", "2"},
                "--threshold 2: under --metric yiq the threshold is a YIQ colour distance from 0 "
                "to 1");
  expectRefused({"--min-ssim", "0.9"},
                "--min-ssim: bounds the mean SSIM, which only --metric "
                "ssim computes");
  expectRefused({"--metric", "ssim", "--min-ssim", "1.5"},
                "--min-ssim 1.5: the mean SSIM lies between -1 and 1");
  expectRefused({"--metric", "ssim", "--min-ssim", "high"}, "--min-ssim");
}

TEST_F(DiffCommandTest, ReportOfDirectoriesHasEveryFrameAndTheImagesOfTheFailingOnes) {
  put("golden/f0.png", base());
  put("golden/f1.png", base());
  put("golden/f2.png", base());
  put("out/f0.png", base());
  put("out/f1.png", onePixelOff(30));
  const CliRun run = diff({path("golden"), path("out"), "--report", path("report")});
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  // The text output is as without --report, with the page's line before the summary.
  EXPECT_THAT(run.out, HasSubstr("report: " + path("report/index.html") + "\ndqanim diff: " +
                                 path("golden") + " vs " + path("out") + ": 1 of 2 frames differ"));
  EXPECT_EQ(test::directoryEntries(dir_ / "report"),
            (std::vector<std::string>{"images", "index.html"}));
  // f2 missing is row 1, f1 row 2: its expected, actual and diff image (made without --diff).
  EXPECT_EQ(
      test::directoryEntries(dir_ / "report" / "images"),
      (std::vector<std::string>{"002-f1-actual.png", "002-f1-diff.png", "002-f1-expected.png"}));
  EXPECT_EQ(test::readBytes(dir_ / "report" / "images" / "002-f1-actual.png"),
            test::readBytes(dir_ / "out" / "f1.png"));
  std::ifstream in(dir_ / "report" / "index.html");
  const std::string page{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_THAT(page, HasSubstr("data-name=\"f0.png\" data-result=\"pass\""));
  EXPECT_THAT(page, HasSubstr("data-name=\"f2.png\" data-result=\"missing\""));
  EXPECT_THAT(page, HasSubstr("none: the comparison is exact"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "diffs"));
}

TEST_F(DiffCommandTest, ReportOfFilesIsNamedInTheJsonAndAPassIsThePageAlone) {
  put("a.png", base());
  put("b.png", onePixelOff(9));
  CliRun run = diff(
      {path("a.png"), path("b.png"), "--threshold", "2", "--report", path("r/deep"), "--json"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["report"], path("r/deep/index.html"));
  EXPECT_EQ(test::directoryEntries(dir_ / "r" / "deep" / "images"),
            (std::vector<std::string>{"001-b-actual.png", "001-b-diff.png", "001-b-expected.png"}));
  run = diff({path("a.png"), path("a.png"), "--report", path("same"), "--json"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["report"], path("same/index.html"));
  EXPECT_EQ(test::directoryEntries(dir_ / "same"), std::vector<std::string>{"index.html"});
  // Without --report the key is there, null.
  run = diff({path("a.png"), path("b.png"), "--json"});
  EXPECT_TRUE(nlohmann::json::parse(run.out)["report"].is_null());
}

TEST_F(DiffCommandTest, ReportThatIsOrHoldsAnInputIsRefusedWithNothingWritten) {
  put("golden/f0.png", base());
  put("out/f0.png", onePixelOff(30));
  for (const auto& [out, what] : {std::pair{path("out"), "ACTUAL (" + path("out") + ")"},
                                  std::pair{path("."), "EXPECTED (" + path("golden") + ")"}}) {
    const CliRun run = diff({path("golden"), path("out"), "--report", out, "--diff", path("d")});
    EXPECT_EQ(run.exit_code, 2) << out;
    EXPECT_EQ(run.err, "dqanim diff: --report " + out + ": is or contains " + what +
                           "; an output never replaces an input\n");
  }
  const CliRun file = diff({path("golden/f0.png"), path("out/f0.png"), "--report", path("out")});
  EXPECT_EQ(file.exit_code, 2);
  EXPECT_THAT(file.err, HasSubstr("--report " + path("out") + ": is or contains ACTUAL"));
  EXPECT_EQ(test::directoryEntries(dir_.path()), (std::vector<std::string>{"golden", "out"}));
  EXPECT_EQ(test::directoryEntries(dir_ / "out"), std::vector<std::string>{"f0.png"});
}

TEST_F(DiffCommandTest, AReportThatCannotBeWrittenRemovesTheDiffImagesAndExitsTwo) {
  put("golden/f0.png", base());
  put("out/f0.png", onePixelOff(30));
  std::filesystem::create_directories(dir_ / "report" / "index.html");  // where the page goes
  CliRun run = diff(
      {path("golden"), path("out"), "--diff", path("diffs/deeper"), "--report", path("report")});
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_THAT(run.err, HasSubstr("cannot write " + path("report/index.html")));
  EXPECT_EQ(run.out, "");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "diffs"));
  EXPECT_EQ(test::directoryEntries(dir_ / "report"), std::vector<std::string>{"index.html"});
  // Files: the --diff image goes again too.
  run = diff({path("golden/f0.png"), path("out/f0.png"), "--diff", path("d.png"), "--report",
              path("report")});
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "d.png"));
}

TEST_F(DiffCommandTest, HelpDefinesTheDeltaAndGivesExamples) {
  const CliRun run = diff({"--help"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_THAT(run.out, HasSubstr("largest absolute difference of its R, G, B and A values"));
  EXPECT_THAT(run.out, HasSubstr("Examples:"));
  EXPECT_THAT(run.out, HasSubstr("--ignore-aa"));
  EXPECT_THAT(run.out, HasSubstr("--metric yiq"));
  EXPECT_THAT(run.out, HasSubstr("--metric ssim"));
  EXPECT_THAT(run.out, Not(HasSubstr("TODO")));
}

}  // namespace
}  // namespace dqanim
