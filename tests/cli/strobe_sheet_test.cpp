// `dqanim strobe --sheet CxR` end to end (GL): the sheet's size, its tiles in time order and equal
// to the frames `render` writes, the output path, and bad values (exit 2, nothing written).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "cli/cli_test_support.hpp"
#include "dqanim/image/png.hpp"

namespace dqanim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

class StrobeSheetTest : public ::testing::Test {
 protected:
  test::CliRun run(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
    return test::runCli(args, {.cwd = dir_.path(), .env = env});
  }
  /// Whether tile (x0, y0) of the sheet holds exactly `frame`.
  static bool tileIs(const image::Image& sheet, int x0, int y0, const image::Image& frame) {
    for (int y = 0; y < frame.height; ++y) {
      if (!std::equal(frame.pixel(0, y), frame.pixel(0, y) + frame.width * 3,
                      sheet.pixel(x0, y0 + y))) {
        return false;
      }
    }
    return true;
  }
  test::ScratchDir dir_;
};

// The default scene (scenes/helix_cube.json, 120 frames, no label), tiles of 64×48: gaps of 6,
// captions of two lines ("frame 119" over "t = 12.6 s": one would not fit 64 pixels) of
// round(1.7 · 10) = 17 pixels each.
TEST_F(StrobeSheetTest, WritesCxRTilesInTimeOrder) {
  const test::CliRun r = run({"strobe", "--sheet", "3x2", "--size", "64x48", "--samples", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "dqanim: wrote out/helix_cube_sheet.png (3x2 frames, 216x182)\n");
  EXPECT_THAT(test::fileNames(dir_ / "out"), ElementsAre("helix_cube_sheet.png"));
  auto sheet = image::readPng(dir_ / "out" / "helix_cube_sheet.png");
  ASSERT_TRUE(sheet.ok()) << sheet.error().message;
  EXPECT_EQ(sheet->width, 3 * 64 + 4 * 6);
  EXPECT_EQ(sheet->height, 2 * (48 + 34) + 3 * 6);

  // Tiles 0 and 5 are frames 0 and 119, as `render` draws them; they differ (the cube moved).
  ASSERT_EQ(run({"render", "--frames", "0", "--size", "64x48", "--samples", "1", "-q", "-o", "f"})
                .exit_code,
            0);
  ASSERT_EQ(run({"render", "--frames", "119", "--size", "64x48", "--samples", "1", "-q", "-o", "f"})
                .exit_code,
            0);
  auto first = image::readPng(dir_ / "f" / "frame_0000.png");
  auto last = image::readPng(dir_ / "f" / "frame_0119.png");
  ASSERT_TRUE(first.ok() && last.ok());
  EXPECT_NE(*first, *last);
  EXPECT_TRUE(tileIs(*sheet, 6, 6, *first)) << "tile 0 is not frame 0";
  EXPECT_TRUE(tileIs(*sheet, 6 + 2 * 70, 6 + 82 + 6, *last)) << "tile 5 is not frame 119";
  EXPECT_FALSE(tileIs(*sheet, 6, 6, *last));
  // Captions: dark text in the band under each tile.
  int dark = 0;
  for (int y = 6 + 48; y < 6 + 82; ++y) {
    for (int x = 6; x < 70; ++x) dark += sheet->pixel(x, y)[0] < 100;
  }
  EXPECT_GT(dark, 20);
}

TEST_F(StrobeSheetTest, OutputPathAndDefaultTileSize) {
  const test::CliRun r = run({"strobe", "--sheet", "4x3", "--samples", "1", "-o", "s/sheet.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto sheet = image::readPng(dir_ / "s" / "sheet.png");
  ASSERT_TRUE(sheet.ok()) << sheet.error().message;
  // 640×480 tiles made 472×354 so that the sheet is at most 1920 wide.
  EXPECT_EQ(sheet->width, 1918);
  EXPECT_EQ(sheet->height, 3 * (354 + 25) + 4 * 6);
}

TEST_F(StrobeSheetTest, BadValuesExit2NamingTheOption) {
  for (const char* value : {"0x3", "4x", "x3", "101x1", "1000000x1", "4*3", "-1x2"}) {
    const test::CliRun r = run({"strobe", "--sheet", value});
    EXPECT_EQ(r.exit_code, 2) << value;
    EXPECT_EQ(r.err, "dqanim: --sheet '" + std::string(value) +
                         "': expected CxR, columns and rows from 1 to 100, e.g. 4x3\n");
  }
  const test::CliRun too_many = run({"strobe", "--sheet", "20x20"});
  EXPECT_EQ(too_many.exit_code, 2);
  EXPECT_EQ(too_many.err, "dqanim: --sheet 20x20: 400 tiles, but the scene has 120 frames\n");
  const test::CliRun with_count = run({"strobe", "--sheet", "2x2", "-n", "3"});
  EXPECT_EQ(with_count.exit_code, 2);
  EXPECT_THAT(with_count.err, HasSubstr("--count excludes --sheet"));
  EXPECT_TRUE(test::fileNames(dir_.path()).empty()) << "nothing is written on exit 2";
}

TEST_F(StrobeSheetTest, TheWholeSheetCountsAgainstThePixelLimits) {
  // Each tile is small enough; the sheet of 10 × 10 tiles of 640×480 (6466×5016) is not.
  const test::CliRun r = run({"strobe", "--sheet", "10x10", "--size", "640x480"},
                             {"DQANIM_LIMIT_PNG_PIXELS=30000000"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("dqanim: --sheet 10x10: the sheet, 6466×"));
  EXPECT_THAT(r.err, HasSubstr("(png_pixels)"));
  const test::CliRun pixels = run({"strobe", "--sheet", "10x10", "--size", "640x480"},
                                  {"DQANIM_LIMIT_IMAGE_PIXELS=30000000"});
  EXPECT_EQ(pixels.exit_code, 2);
  EXPECT_THAT(pixels.err, HasSubstr("(image_pixels)"));
  EXPECT_TRUE(test::fileNames(dir_.path()).empty());
}

}  // namespace
}  // namespace dqanim
