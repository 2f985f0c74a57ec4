// The HTML report of a comparison (diff_report.hpp): the order worst first, escaping, the names of
// the images, a page without any URL outside its folder, identical bytes for the same report, and
// nothing left behind by a report that could not be written. What a browser makes of the page is
// tests/cli/diff_report_browser_test.py.
#include "dqanim/image/diff_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dqanim/image/png.hpp"
#include "image/image_test_support.hpp"

namespace dqanim::image {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

/// An entry whose comparison has the given measures and verdict (no files behind it).
ReportEntry entry(const std::string& name, bool passed, double percent, int max_delta,
                  double mean_delta = 0) {
  ReportEntry e;
  e.name = name;
  e.comparison.measures.width = 4;
  e.comparison.measures.height = 4;
  e.comparison.measures.percent_over_threshold = percent;
  e.comparison.measures.max_delta = max_delta;
  e.comparison.measures.mean_delta = mean_delta;
  if (!passed) e.comparison.failures.push_back("max delta exceeds max-delta 0");
  return e;
}

std::vector<std::string> orderedNames(const DiffReport& report) {
  std::vector<std::string> names;
  for (std::size_t i : reportOrder(report)) names.push_back(report.entries[i].name);
  return names;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ReportOrder, FailingBeforePassingSizeMismatchFirstThenPercentMaxAndMeanDelta) {
  DiffReport report;
  report.entries = {
      entry("pass_small.png", true, 0.1, 1),           entry("fail_few.png", false, 0.5, 90),
      entry("fail_many.png", false, 7.0, 10),          entry("pass_large.png", true, 0.2, 1),
      entry("fail_few_mean.png", false, 0.5, 90, 3.0), entry("fail_few_small.png", false, 0.5, 20)};
  ReportEntry mismatch = entry("fail_size.png", false, 0, 0);
  mismatch.comparison.size_mismatch = true;
  report.entries.push_back(mismatch);
  EXPECT_THAT(orderedNames(report),
              ElementsAre("fail_size.png", "fail_many.png", "fail_few_mean.png", "fail_few.png",
                          "fail_few_small.png", "pass_large.png", "pass_small.png"));
}

TEST(ReportOrder, TiesGoByGroupThenName) {
  DiffReport report;
  report.entries = {entry("b.png", false, 1, 5), entry("a.png", false, 1, 5),
                    entry("a.png", false, 1, 5)};
  report.entries[1].group = "zeta";
  report.entries[2].group = "alpha";
  const std::vector<std::size_t> order = reportOrder(report);
  EXPECT_THAT(order, ElementsAre(0, 2, 1));  // "" < "alpha" < "zeta"
}

TEST(ReportOrder, UnderSsimTheLowestSsimComesFirst) {
  DiffReport report;
  report.metric = Metric::kSsim;
  report.entries = {entry("high.png", false, 9.0, 50), entry("low.png", false, 1.0, 5),
                    entry("mid.png", false, 5.0, 20)};
  report.entries[0].comparison.measures.ssim = 0.98;
  report.entries[1].comparison.measures.ssim = 0.80;
  report.entries[2].comparison.measures.ssim = 0.95;
  EXPECT_THAT(orderedNames(report), ElementsAre("low.png", "mid.png", "high.png"));
  report.metric = Metric::kDelta;  // the same entries by the pixel count
  EXPECT_THAT(orderedNames(report), ElementsAre("high.png", "mid.png", "low.png"));
}

TEST(HtmlEscape, ReplacesTheFiveSpecialCharacters) {
  EXPECT_EQ(htmlEscape("a<b>&\"c\"'d'"), "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;");
  EXPECT_EQ(htmlEscape("frame_0001.png ×"), "frame_0001.png ×");
}

TEST(ReportImageName, RankStemAndKindWithUnsafeCharactersReplaced) {
  EXPECT_EQ(reportImageName(1, "frame_0003.png", "expected"), "001-frame_0003-expected.png");
  EXPECT_EQ(reportImageName(12, "dir/a b<c>.PNG", "diff"), "012-a_b_c_-diff.png");
  EXPECT_EQ(reportImageName(1234, "x.png", "actual"), "1234-x-actual.png");
  EXPECT_EQ(reportImageName(2, ".png", "actual"), "002-frame-actual.png");
}

TEST(DiffReportHtml, EscapesNamesGroupsBoundsAndFailures) {
  DiffReport report;
  report.title = "T<i>";
  report.description = "a & b";
  ReportEntry e = entry("<b>&\"x\".png", false, 1, 5);
  e.group = "<script>alert(1)</script>";
  e.bounds = "--max-delta <3>";
  e.comparison.failures = {"max delta 5 > \"3\" & more"};
  report.entries.push_back(e);
  report.missing.push_back({"g<1>", "m&.png"});
  const std::string html = diffReportHtml(report);
  EXPECT_THAT(html, HasSubstr("&lt;b&gt;&amp;&quot;x&quot;.png"));
  EXPECT_THAT(html, HasSubstr("&lt;script&gt;alert(1)&lt;/script&gt;"));
  EXPECT_THAT(html, HasSubstr("--max-delta &lt;3&gt;"));
  EXPECT_THAT(html, HasSubstr("max delta 5 &gt; &quot;3&quot; &amp; more"));
  EXPECT_THAT(html, HasSubstr("<title>T&lt;i&gt;</title>"));
  EXPECT_THAT(html, HasSubstr("m&amp;.png"));
  EXPECT_THAT(html, Not(HasSubstr("<b>")));
  EXPECT_THAT(html, Not(HasSubstr("<script>alert")));
}

TEST(DiffReportHtml, HasNoUrlOutsideItsFolderAndNoDate) {
  DiffReport report;
  report.entries = {entry("a.png", false, 1, 5), entry("b.png", true, 0, 0)};
  const std::string html = diffReportHtml(report, {true, false});
  EXPECT_THAT(html, Not(HasSubstr("http")));
  EXPECT_THAT(html, Not(HasSubstr("//")));  // no protocol-relative URL either
  EXPECT_THAT(html, Not(HasSubstr("url(")));
  EXPECT_THAT(html, Not(HasSubstr("@import")));
  EXPECT_THAT(html, HasSubstr("src=\"images/001-a-expected.png\""));
  EXPECT_THAT(html, HasSubstr("src=\"images/001-a-diff.png\""));
  EXPECT_THAT(html, Not(HasSubstr("b-expected")));  // a passing entry has no images
  EXPECT_THAT(html, HasSubstr("<td class=\"name\"><a href=\"#f1\">a.png</a>"));
  EXPECT_THAT(html, HasSubstr("id=\"f1\""));
  report.timestamp = "2026-12-17 08:00 UTC";
  EXPECT_THAT(diffReportHtml(report), HasSubstr("2026-12-17 08:00 UTC"));
}

TEST(DiffReportHtml, MissingAndExtraFilesAreFailingRowsBeforeTheEntries) {
  DiffReport report;
  report.entries = {entry("a.png", false, 1, 5)};
  report.missing.push_back({"", "gone.png"});
  report.extra.push_back({"", "new.png"});
  const std::string html = diffReportHtml(report);
  const auto gone = html.find("data-name=\"gone.png\" data-result=\"missing\"");
  const auto added = html.find("data-name=\"new.png\" data-result=\"extra\"");
  const auto a = html.find("data-name=\"a.png\" data-result=\"different\"");
  ASSERT_NE(gone, std::string::npos) << html;
  ASSERT_NE(added, std::string::npos);
  ASSERT_NE(a, std::string::npos);
  EXPECT_LT(gone, added);
  EXPECT_LT(added, a);
  EXPECT_THAT(html, HasSubstr("1 of 1 image differs, 1 missing, 1 extra"));
  EXPECT_THAT(html, HasSubstr("src=\"images/003-a-expected.png\""));  // ranks count every row
}

class DiffReportFilesTest : public ::testing::Test {
 protected:
  /// A failing pair under `group`/`name`, written into the scratch directory.
  ReportEntry pair(const std::string& group, const std::string& name, std::uint8_t red) {
    const fs::path folder = dir_ / "in" / (group.empty() ? "plain" : group);
    fs::create_directories(folder);
    const Image expected = test::solidImage(8, 6, 3, {10, 20, 30, 255});
    const Image actual = test::solidImage(8, 6, 3, {red, 20, 30, 255});
    EXPECT_TRUE(writePng(folder / ("e-" + name), expected).ok());
    EXPECT_TRUE(writePng(folder / ("a-" + name), actual).ok());
    ReportEntry e;
    e.group = group;
    e.name = name;
    e.expected_path = folder / ("e-" + name);
    e.actual_path = folder / ("a-" + name);
    e.comparison = compareImages(expected, actual);
    return e;
  }
  test::ScratchDir dir_;
};

TEST_F(DiffReportFilesTest, TwoGroupsWithTheSameFrameNameGetDistinctImages) {
  DiffReport report;
  report.diff_options = CompareOptions{};
  report.entries = {pair("orbit", "frame_0000.png", 90), pair("helix", "frame_0000.png", 50)};
  const fs::path out = dir_ / "report";
  const auto ok = writeDiffReport(out, report);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_THAT(test::directoryEntries(out), ElementsAre("images", "index.html"));
  EXPECT_THAT(test::directoryEntries(out / "images"),
              ElementsAre("001-frame_0000-actual.png", "001-frame_0000-diff.png",
                          "001-frame_0000-expected.png", "002-frame_0000-actual.png",
                          "002-frame_0000-diff.png", "002-frame_0000-expected.png"));
  // The copies are the input files' bytes; the diff image is the comparison's, made here.
  EXPECT_EQ(test::readBytes(out / "images" / "001-frame_0000-actual.png"),
            test::readBytes(report.entries[0].actual_path));  // orbit: red 90, the worse one
  auto diff = readPng(out / "images" / "002-frame_0000-diff.png");
  ASSERT_TRUE(diff.ok());
  EXPECT_EQ(diff->pixel(0, 0)[0], 255);  // every pixel over the threshold: red
  EXPECT_EQ(diff->pixel(0, 0)[1], 0);
  const std::string html = readText(out / "index.html");
  EXPECT_THAT(html, HasSubstr("<span class=\"group\">orbit /</span> frame_0000.png"));
  EXPECT_THAT(html, HasSubstr("<th>Group</th>"));
}

TEST_F(DiffReportFilesTest, TheSameReportGivesTheSameBytes) {
  DiffReport report;
  report.diff_options = CompareOptions{};
  report.entries = {pair("", "a.png", 90)};
  ASSERT_TRUE(writeDiffReport(dir_ / "one", report).ok());
  ASSERT_TRUE(writeDiffReport(dir_ / "two", report).ok());
  for (const char* file : {"index.html", "images/001-a-expected.png", "images/001-a-diff.png"}) {
    EXPECT_EQ(test::readBytes(dir_ / "one" / file), test::readBytes(dir_ / "two" / file)) << file;
  }
}

TEST_F(DiffReportFilesTest, AnUnreadableInputLeavesNothingBehind) {
  DiffReport report;
  report.entries = {pair("", "a.png", 90), pair("", "b.png", 50)};
  test::writeBytes(report.entries[1].actual_path, {1, 2, 3});  // not a PNG
  const fs::path out = dir_ / "deep" / "report";
  const auto ok = writeDiffReport(out, report);
  ASSERT_FALSE(ok.ok());
  EXPECT_THAT(ok.error().message, HasSubstr(report.entries[1].actual_path.string()));
  EXPECT_FALSE(fs::exists(dir_ / "deep"));  // a's images were written, then removed
}

TEST_F(DiffReportFilesTest, AnIndexThatCannotBeWrittenRemovesTheImagesButNotAFolderGiven) {
  DiffReport report;
  report.entries = {pair("", "a.png", 90)};
  const fs::path out = dir_ / "report";
  fs::create_directories(out / "index.html");  // a directory where the page goes
  const auto ok = writeDiffReport(out, report);
  ASSERT_FALSE(ok.ok());
  EXPECT_THAT(ok.error().message, HasSubstr("index.html"));
  EXPECT_THAT(test::directoryEntries(out), ElementsAre("index.html"));  // images/ removed
}

TEST_F(DiffReportFilesTest, RegressionAFullDiskHalfWayPutsTheEarlierReportBack) {
  // A report, then one over it whose page meets a full disk after its images replaced the first
  // report's: the first report's files come back byte for byte (they were removed), and nothing
  // of the second one, nor a temporary, stays.
  const fs::path out = dir_ / "report";
  DiffReport first;
  first.diff_options = CompareOptions{};
  first.entries = {pair("", "a.png", 90)};
  ASSERT_TRUE(writeDiffReport(out, first).ok());
  std::map<std::string, std::vector<std::uint8_t>> before;
  for (const char* file : {"index.html", "images/001-a-expected.png", "images/001-a-actual.png",
                           "images/001-a-diff.png"}) {
    before[file] = test::readBytes(out / file);
  }
  DiffReport second;
  second.diff_options = CompareOptions{};
  second.entries = {pair("", "a.png", 50)};
  const WriteCall full_at_the_page = [](const fs::path& destination, int fd, const void* data,
                                        std::size_t size) -> ssize_t {
    if (destination.filename() == "index.html") {
      errno = ENOSPC;
      return -1;
    }
    return ::write(fd, data, size);
  };
  const auto ok = writeDiffReport(out, second, {}, full_at_the_page);
  ASSERT_FALSE(ok.ok());
  EXPECT_THAT(ok.error().message, HasSubstr("No space left on device"));
  for (const auto& [file, bytes] : before) EXPECT_EQ(test::readBytes(out / file), bytes) << file;
  EXPECT_THAT(test::directoryEntries(out), ElementsAre("images", "index.html"));
  EXPECT_THAT(test::directoryEntries(out / "images"),
              ElementsAre("001-a-actual.png", "001-a-diff.png", "001-a-expected.png"));
}

TEST_F(DiffReportFilesTest, AnImagesFolderLinkingToAComparedFolderIsRefused) {
  DiffReport report;
  report.entries = {pair("", "a.png", 90)};
  const fs::path out = dir_ / "report";
  fs::create_directories(out);
  fs::create_directory_symlink(dir_ / "in" / "plain", out / "images");
  const auto ok = writeDiffReport(out, report);
  ASSERT_FALSE(ok.ok());
  EXPECT_EQ(ok.error().message,
            (out / "images").string() + ": is or contains the folder of the compared image " +
                report.entries[0].expected_path.string() + "; an output never replaces an input");
  EXPECT_THAT(test::directoryEntries(dir_ / "in" / "plain"), ElementsAre("a-a.png", "e-a.png"));
}

TEST_F(DiffReportFilesTest, APassingReportIsOnlyThePage) {
  DiffReport report;
  report.entries = {pair("", "a.png", 10)};  // identical
  ASSERT_TRUE(report.entries[0].comparison.passed());
  const fs::path out = dir_ / "report";
  ASSERT_TRUE(writeDiffReport(out, report).ok());
  EXPECT_THAT(test::directoryEntries(out), ElementsAre("index.html"));
  EXPECT_THAT(readText(out / "index.html"), HasSubstr("The image is within tolerance"));
}

TEST_F(DiffReportFilesTest, ADiffImageInTheComparisonIsEncodedAndADiffFileCopied) {
  DiffReport report;  // no diff_options: only what the entries bring
  report.entries = {pair("", "a.png", 90), pair("", "b.png", 80), pair("", "c.png", 70)};
  report.entries[0].comparison.diff_image = test::solidImage(8, 6, 3, {1, 2, 3, 255});
  const Image stored = test::solidImage(8, 6, 3, {4, 5, 6, 255});
  ASSERT_TRUE(writePng(dir_ / "stored.png", stored).ok());
  report.entries[1].diff_path = dir_ / "stored.png";
  const fs::path out = dir_ / "report";
  ASSERT_TRUE(writeDiffReport(out, report).ok());
  auto encoded = readPng(out / "images" / "001-a-diff.png");
  ASSERT_TRUE(encoded.ok());
  EXPECT_EQ(*encoded, *report.entries[0].comparison.diff_image);
  EXPECT_EQ(test::readBytes(out / "images" / "002-b-diff.png"),
            test::readBytes(dir_ / "stored.png"));
  EXPECT_FALSE(fs::exists(out / "images" / "003-c-diff.png"));
  EXPECT_THAT(readText(out / "index.html"), Not(HasSubstr("003-c-diff.png")));
}

TEST_F(DiffReportFilesTest, AnEntrysOwnDiffOptionsComeBeforeTheReports) {
  DiffReport report;
  report.diff_options = CompareOptions{};  // threshold 0: every pixel of both pairs is over it
  report.entries = {pair("", "a.png", 90), pair("", "b.png", 80)};
  CompareOptions lenient;
  lenient.threshold = 200;  // b's delta 70: under it
  report.entries[1].diff_options = lenient;
  const fs::path out = dir_ / "report";
  ASSERT_TRUE(writeDiffReport(out, report).ok());
  auto a = readPng(out / "images" / "001-a-diff.png");
  auto b = readPng(out / "images" / "002-b-diff.png");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->pixel(3, 3)[1], 0);  // red
  EXPECT_EQ(b->pixel(3, 3)[0], b->pixel(3, 3)[1]) << "faded grey";
}

}  // namespace
}  // namespace dqanim::image
