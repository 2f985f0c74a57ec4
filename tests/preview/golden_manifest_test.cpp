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
