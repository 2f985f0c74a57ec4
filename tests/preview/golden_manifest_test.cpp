// Golden manifests (preview/golden_manifest.hpp): both forms, defaults, and the errors that name
// the line or the JSON pointer.
#include "dqanim/preview/golden_manifest.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "image/image_test_support.hpp"

namespace dqanim::preview {
namespace {

using ::testing::HasSubstr;

class GoldenManifestTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto path = dir_.path() / name;
    std::ofstream(path) << text;
    return path;
  }
  std::string errorOf(const std::string& name, const std::string& text) {
    auto read = readGoldenManifest(write(name, text));
    EXPECT_FALSE(read.ok());
    return read ? std::string() : read.error().message;
  }
  test::ScratchDir dir_;
};

TEST_F(GoldenManifestTest, PlainLinesGiveEntriesWithTheirBoundsAndDefaults) {
  const auto path = write("suite.txt",
                          "# the suite\n"
                          "\n"
                          "scenes/a.json 0,59,119 --size 160x120 --threshold 2 --max-pixels 0.25%  "
                          "# why\n"
                          "b.json 3:5,1 --name bee --metric ssim --min-ssim 0.995\n"
                          "c.json 7\n");
  auto read = readGoldenManifest(path);
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_EQ(read->entries.size(), 3u);
  EXPECT_EQ(read->golden_dir, dir_.path());
  const GoldenEntry& a = read->entries[0];
  EXPECT_EQ(a.scene, dir_.path() / "scenes/a.json");
  EXPECT_EQ(a.name, "a");
  EXPECT_EQ(a.frames, (std::vector<int>{0, 59, 119}));
  EXPECT_EQ(a.size, "160x120");
  EXPECT_EQ(a.bounds.threshold, 2);
  ASSERT_TRUE(a.bounds.max_pixels.has_value());
  EXPECT_EQ(a.bounds.max_pixels->toString(), "0.25%");
  EXPECT_EQ(a.bounds_text, "--threshold 2 --max-pixels 0.25%");
  EXPECT_EQ(a.where, path.string() + ":3");
  const GoldenEntry& b = read->entries[1];
  EXPECT_EQ(b.name, "bee");
  EXPECT_EQ(b.frames, (std::vector<int>{1, 3, 4, 5})) << "sorted, each once";
  EXPECT_EQ(b.bounds.metric, image::Metric::kSsim);
  EXPECT_EQ(b.bounds.min_ssim, 0.995);
  EXPECT_TRUE(read->entries[2].bounds.exact()) << "no bound: exact";
}

TEST_F(GoldenManifestTest, JsonTakesTheKeysOfDiffJsonAndTopLevelDefaults) {
  const auto path = write("suite.json", R"({
    // comments are allowed
    "golden": "goldens", "size": "80x60", "bounds": {"threshold": 3},
    "entries": [
      {"scene": "a.json", "frames": [0, 40, 80]},
      {"scene": "b.json", "frames": "2:3", "size": "32x24", "name": "bee",
       "bounds": {"metric": "yiq", "threshold": 0.05, "ignore_aa": true, "max_pixels": 10}}
    ]})");
  auto read = readGoldenManifest(path);
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->golden_dir, dir_.path() / "goldens");
  ASSERT_EQ(read->entries.size(), 2u);
  EXPECT_EQ(read->entries[0].size, "80x60");
  EXPECT_EQ(read->entries[0].bounds.threshold, 3);
  EXPECT_EQ(read->entries[0].where, path.string() + ": /entries/0");
  const GoldenEntry& b = read->entries[1];
  EXPECT_EQ(b.size, "32x24");
  EXPECT_EQ(b.frames, (std::vector<int>{2, 3}));
  EXPECT_EQ(b.bounds.metric, image::Metric::kYiq);
  EXPECT_EQ(b.bounds.yiq_threshold, 0.05);
  EXPECT_TRUE(b.bounds.ignore_aa);
  EXPECT_EQ(b.bounds.max_pixels->toString(), "10");
}

TEST_F(GoldenManifestTest, ErrorsNameTheLineOrThePointer) {
  EXPECT_THAT(errorOf("a.txt", "# nothing\n"), HasSubstr("a.txt: no entries"));
  EXPECT_THAT(errorOf("b.txt", "x.json\n"), HasSubstr("b.txt:1: expected SCENE FRAMES"));
  EXPECT_THAT(errorOf("c.txt", "\nx.json 0,x\n"),
              HasSubstr("c.txt:2: frames \"0,x\": \"x\" is not a frame number"));
  EXPECT_THAT(errorOf("d.txt", "x.json 5:2\n"), HasSubstr("runs backwards"));
  EXPECT_THAT(errorOf("e.txt", "x.json 0 --treshold 2\n"),
              HasSubstr("e.txt:1: unknown option --treshold (did you mean --threshold?)"));
  EXPECT_THAT(errorOf("f.txt", "x.json 0 --metric yiq --threshold 2\n"),
              HasSubstr("f.txt:1: --threshold 2: under --metric yiq"));
  EXPECT_THAT(errorOf("g.txt", "x.json 0\ny/x.json 1\n"),
              HasSubstr("g.txt:2: a second entry named \"x\""));
  EXPECT_THAT(
      errorOf("h.json", R"({"entries": [{"scene": "x.json", "frames": [0],
                                    "bounds": {"treshold": 2}}]})"),
      HasSubstr("h.json: /entries/0/bounds/treshold: unknown key (did you mean threshold?)"));
  EXPECT_THAT(errorOf("i.json", R"({"entries": [{"scene": "x.json"}]})"),
              HasSubstr("i.json: /entries/0: missing \"frames\""));
  EXPECT_THAT(errorOf("j.json", R"({"entries": [{"scene": "x.json", "frames": [0.5]}]})"),
              HasSubstr("/entries/0/frames: expected whole frame numbers"));
  EXPECT_THAT(errorOf("k.json", R"({"entires": []})"),
              HasSubstr("k.json: /entires: unknown key (did you mean entries?)"));
  EXPECT_THAT(errorOf("l.json", "{\"entries\": [}"), HasSubstr("l.json:1:"));
}

// A bad --size was only found when the entry was rendered, and its message did not say where.
TEST_F(GoldenManifestTest, RegressionABadSizeNamesTheManifestLine) {
  EXPECT_THAT(errorOf("s.txt", "# sizes\nx.json 0 --size 160x120\nx.json 1 --size 0x0 --name b\n"),
              HasSubstr("s.txt:3: --size '0x0': "));
  EXPECT_THAT(errorOf("t.txt", "x.json 0 --size 12\n"),
              HasSubstr("t.txt:1: --size '12': expected WxH, e.g. 640x480"));
  EXPECT_THAT(
      errorOf("u.json", R"({"size": "1x", "entries": [{"scene": "x.json", "frames": [0]}]})"),
      HasSubstr("u.json: /entries/0: --size '1x': expected WxH"));
}

// Entry names, frame lists and option values come from the file: a newline or an ESC in them
// would forge lines or drive the terminal (names are folder names, so only '/' is refused).
TEST_F(GoldenManifestTest, NamesFromTheFileAreEscapedAndCut) {
  EXPECT_THAT(
      errorOf("n.json", R"({"entries": [{"scene": "a.json", "frames": [0], "name": "a\n\u001b[2Jb"},
                                    {"scene": "b.json", "frames": [0], "name": "a\n\u001b[2Jb"}]})"),
      HasSubstr("n.json: /entries/1: a second entry named \"a\\n\\x1B[2Jb\""));
  const std::string message = errorOf("f.txt", "x.json 0,\x1b[2J" + std::string(100, '9') + "\n");
  EXPECT_THAT(message, HasSubstr("f.txt:1: frames \"0,\\x1B[2J" + std::string(34, '9') + "…\""));
  EXPECT_EQ(message.find('\x1b'), std::string::npos);
  EXPECT_THAT(errorOf("o.txt", "x.json 0 --metric \x1b[31mred\n"),
              HasSubstr("o.txt:1: --metric: unknown metric \"\\x1B[31mred\""));
}

TEST(GoldenFrameList, NumbersAndRangesSortedOnce) {
  EXPECT_EQ(*parseFrameList("0,59,119"), (std::vector<int>{0, 59, 119}));
  EXPECT_EQ(*parseFrameList("3:5,4,0"), (std::vector<int>{0, 3, 4, 5}));
  EXPECT_FALSE(parseFrameList("").ok());
  EXPECT_FALSE(parseFrameList("-1").ok());
  EXPECT_FALSE(parseFrameList("1,,2").ok());
  EXPECT_FALSE(parseFrameList("0:200000").ok()) << "a range longer than 100000 frames";
}

}  // namespace
}  // namespace dqanim::preview
