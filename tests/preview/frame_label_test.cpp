// A scene's label laid out (preview/frame_label.hpp) and the contact sheet's plan
// (preview/contact_sheet.hpp), without GL.
#include "dqanim/preview/frame_label.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "dqanim/preview/contact_sheet.hpp"

namespace dqanim::preview {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

scene::Scene labelled(scene::LabelSettings label, int frames = 120,
                      double end = 12.566370614359172) {
  scene::Scene s;
  s.output.frames = frames;
  s.time.end = end;
  s.label = std::move(label);
  return s;
}

scene::LabelSettings titled(std::string text, bool time, bool frame) {
  scene::LabelSettings label;
  label.text = std::move(text);
  label.time = time;
  label.frame = frame;
  return label;
}

TEST(FrameLabel, LinesAreTheTitleThenTheParts) {
  const FrameLabel label(labelled(titled("Helix", true, true)));
  EXPECT_THAT(label.frameLines(0), ElementsAre("Helix", "t = 0.0 s · frame 0 of 120"));
  EXPECT_THAT(label.frameLines(119), ElementsAre("Helix", "t = 12.6 s · frame 119 of 120"));
  EXPECT_THAT(label.strobeLines(7), ElementsAre("Helix", "t = 0.0 to 12.6 s · 7 poses"));
  EXPECT_THAT(FrameLabel(labelled(titled("", true, false))).frameLines(60),
              ElementsAre("t = 6.3 s"));
  EXPECT_THAT(FrameLabel(labelled(titled("Only", false, false))).frameLines(60),
              ElementsAre("Only"));
  EXPECT_THAT(FrameLabel(labelled(titled("", false, true))).strobeLines(1), ElementsAre("1 pose"));
}

TEST(FrameLabel, TimesHaveTheDecimalsThatTellFramesApart) {
  EXPECT_EQ(labelTimeDecimals({0, 12.566370614359172}, 120), 1);  // steps of 0.106
  EXPECT_EQ(labelTimeDecimals({0, 1}, 11), 1);                    // steps of exactly 0.1
  EXPECT_EQ(labelTimeDecimals({0, 1}, 101), 2);
  EXPECT_EQ(labelTimeDecimals({0, 1}, 31), 2);  // 1/30
  EXPECT_EQ(labelTimeDecimals({0, 100}, 3), 1);
  EXPECT_EQ(labelTimeDecimals({0, 1e-9}, 2), 6);  // at most 6
  EXPECT_EQ(labelTimeDecimals({2, 2}, 10), 2);    // one instant
  EXPECT_EQ(labelTimeDecimals({0, 1}, 1), 2);
  const FrameLabel label(labelled(titled("", true, false), 101, 1.0));
  EXPECT_THAT(label.frameLines(25), ElementsAre("t = 0.25 s"));
}

TEST(FrameLabel, ThePlateSitsInItsCornerWithTheMargin) {
  scene::LabelSettings settings = titled("Helix motion", true, true);
  const std::vector<std::string> lines = FrameLabel(labelled(settings)).frameLines(5);
  // 16 px at 480 high: margin round(0.6 · 16) = 10.
  settings.corner = scene::LabelCorner::kTopLeft;
  const image::PixelBox top_left = FrameLabel(labelled(settings)).plate(lines, 640, 480);
  EXPECT_EQ(top_left.x0, 10);
  EXPECT_EQ(top_left.y0, 10);
  settings.corner = scene::LabelCorner::kBottomRight;
  const image::PixelBox bottom_right = FrameLabel(labelled(settings)).plate(lines, 640, 480);
  EXPECT_EQ(bottom_right.x1, 630);
  EXPECT_EQ(bottom_right.y1, 470);
  EXPECT_EQ(bottom_right.x1 - bottom_right.x0, top_left.x1 - top_left.x0);
  settings.corner = scene::LabelCorner::kTopRight;
  const image::PixelBox top_right = FrameLabel(labelled(settings)).plate(lines, 640, 480);
  EXPECT_EQ(top_right.x1, 630);
  EXPECT_EQ(top_right.y0, 10);
  settings.corner = scene::LabelCorner::kBottomLeft;
  const image::PixelBox bottom_left = FrameLabel(labelled(settings)).plate(lines, 640, 480);
  EXPECT_EQ(bottom_left.x0, 10);
  EXPECT_EQ(bottom_left.y1, 470);
  // Two lines of 16 px: about 2 × 19 px of lines and 2 × 6 px of padding.
  EXPECT_NEAR(top_left.y1 - top_left.y0, 2 * 19 + 2 * 6, 2);
}

TEST(FrameLabel, TheSizeScalesWithTheImageHeight) {
  scene::LabelSettings settings = titled("Helix", false, false);
  settings.size_px = 20;
  const FrameLabel label(labelled(settings));
  EXPECT_FLOAT_EQ(label.fontSize(480), 20);
  EXPECT_FLOAT_EQ(label.fontSize(960), 40);
  // Issue 26: below 480 high the size falls with the square root of the height, so that small
  // images stay readable (linearly, 16 px was 8 px at 320×240).
  EXPECT_FLOAT_EQ(label.fontSize(120), 10);
  EXPECT_FLOAT_EQ(FrameLabel(labelled(titled("Helix", false, false))).fontSize(240),
                  static_cast<float>(16 * std::sqrt(0.5)));
  const image::PixelBox small = label.plate({"Helix"}, 640, 480);
  const image::PixelBox large = label.plate({"Helix"}, 1280, 960);
  EXPECT_NEAR(large.x1 - large.x0, 2 * (small.x1 - small.x0), 2);
}

TEST(FrameLabel, TheDefaultColourContrastsWithTheBackground) {
  scene::Scene s = labelled(titled("T", false, false));
  EXPECT_EQ(FrameLabel(s).textColor(), (image::Rgb8{28, 28, 32}));  // white background
  s.output.background = scene::Rgb(0.1, 0.1, 0.2);
  EXPECT_EQ(FrameLabel(s).textColor(), (image::Rgb8{240, 240, 240}));
  s.label->color = scene::Rgb(1, 0, 0.5);
  EXPECT_EQ(FrameLabel(s).textColor(), (image::Rgb8{255, 0, 128}));
}

TEST(FrameLabel, DrawingTouchesOnlyThePlate) {
  const FrameLabel label(labelled(titled("Helix motion", true, true)));
  image::Image image(320, 240, 3);
  std::fill(image.pixels.begin(), image.pixels.end(), 255);
  const std::vector<std::string> lines = label.frameLines(3);
  const image::PixelBox plate = label.draw(image, lines);
  EXPECT_EQ(plate, label.plate(lines, 320, 240));
  int dark = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const bool in = x >= plate.x0 && x < plate.x1 && y >= plate.y0 && y < plate.y1;
      if (!in) {
        ASSERT_EQ(image.pixel(x, y)[0], 255) << x << "," << y;
      }
      if (in && image.pixel(x, y)[0] < 100) ++dark;
    }
  }
  EXPECT_GT(dark, 50);
}

TEST(ContactSheet, FramesAreEvenlySpacedFirstAndLastIncluded) {
  EXPECT_THAT(sheetFrames(4, 4), ElementsAre(0, 1, 2, 3));
  EXPECT_THAT(sheetFrames(10, 3), ElementsAre(0, 5, 9));  // 4.5 rounds up
  EXPECT_THAT(sheetFrames(7, 1), ElementsAre(0));
  EXPECT_THAT(sheetFrames(120, 12), ElementsAre(0, 11, 22, 32, 43, 54, 65, 76, 87, 97, 108, 119));
  // Distinct and increasing whenever the tiles are at most the frames.
  for (int n = 1; n <= 40; ++n) {
    for (int tiles = 1; tiles <= n; ++tiles) {
      const std::vector<int> frames = sheetFrames(n, tiles);
      ASSERT_EQ(frames.size(), static_cast<std::size_t>(tiles));
      EXPECT_EQ(frames.front(), 0);
      EXPECT_EQ(frames.back(), tiles == 1 ? 0 : n - 1);  // one tile: the first frame
      for (int k = 1; k < tiles; ++k) ASSERT_LT(frames[k - 1], frames[k]) << n << " " << tiles;
    }
  }
}

TEST(ContactSheet, DefaultTilesKeepTheSheetWithin1920Pixels) {
  const TileSize tile = defaultSheetTile({4, 3}, 640, 480);
  EXPECT_EQ(tile.width, 472);  // (1920 − 5 · 6) / 4
  EXPECT_EQ(tile.height, 354);
  EXPECT_EQ(planSheet({4, 3}, tile, false).width, 1918);
  const TileSize small = defaultSheetTile({2, 2}, 320, 240);
  EXPECT_EQ(small.width, 320);  // small tiles are kept
  EXPECT_EQ(small.height, 240);
  const TileSize thin = defaultSheetTile({100, 1}, 640, 10);
  EXPECT_EQ(thin.width, 13);
  EXPECT_EQ(thin.height, 1);  // at least 1
}

TEST(ContactSheet, TheLayoutAddsGapsCaptionsAndTheTitle) {
  const SheetLayout plain = planSheet({3, 2}, {100, 80}, false);
  EXPECT_EQ(plain.width, 3 * 100 + 4 * kSheetGap);
  EXPECT_EQ(plain.height, 2 * (80 + plain.caption_height) + 3 * kSheetGap);
  EXPECT_EQ(plain.caption_height, 17);  // round(1.7 · 10): captions of 10 px at least
  EXPECT_EQ(plain.tileBox(0), (image::PixelBox{6, 6, 106, 86}));
  EXPECT_EQ(plain.tileBox(4), (image::PixelBox{112, 86 + 17 + 6, 212, 86 + 17 + 6 + 80}));
  EXPECT_EQ(plain.captionBox(0), (image::PixelBox{6, 86, 106, 103}));
  const SheetLayout titled_sheet = planSheet({3, 2}, {100, 80}, true);
  EXPECT_GT(titled_sheet.title_height, 0);
  EXPECT_EQ(titled_sheet.height, plain.height + titled_sheet.title_height);
  EXPECT_EQ(titled_sheet.tileBox(0).y0, plain.tileBox(0).y0 + titled_sheet.title_height);
}

TEST(ContactSheet, ChecksTheFramesAndThePolicy) {
  const SheetLayout layout = planSheet({4, 3}, {100, 80}, false);
  EXPECT_TRUE(checkSheet(layout, 12, policy::Policy()));
  auto too_many = checkSheet(layout, 10, policy::Policy());
  ASSERT_FALSE(too_many);
  EXPECT_EQ(too_many.error().message, "12 tiles, but the scene has 10 frames");
  policy::Policy tight;
  tight.set(policy::Limit::kPngPixels, 1000);
  auto too_large = checkSheet(layout, 12, tight);
  ASSERT_FALSE(too_large);
  EXPECT_THAT(too_large.error().message, HasSubstr("the sheet, 430×"));
  EXPECT_THAT(too_large.error().message, HasSubstr("(png_pixels)"));
  EXPECT_EQ(too_large.error().kind, ErrorKind::kBadInput);
}

TEST(ContactSheet, CaptionsSayTheFrameAndItsTime) {
  scene::Scene s;
  s.output.frames = 101;
  s.time.end = 1;
  EXPECT_THAT(sheetCaption(s, 25), ElementsAre("frame 25", "t = 0.25 s"));
}

TEST(ContactSheet, NarrowTilesGetTwoLineCaptions) {
  scene::Scene s;
  s.output.frames = 120;
  s.output.width = 320;
  s.output.height = 240;
  auto wide = planContactSheet(s, {2, 2});
  ASSERT_TRUE(wide.ok());
  EXPECT_THAT(wide->frames, ElementsAre(0, 40, 79, 119));
  EXPECT_THAT(wide->captions[1], ElementsAre("frame 40 · t = 0.336 s"));
  EXPECT_EQ(wide->layout.caption_height, 17);
  EXPECT_EQ(wide->title, "");
  s.output.width = 64;
  s.output.height = 48;
  s.label = scene::LabelSettings{};
  s.label->text = "Title";
  auto narrow = planContactSheet(s, {2, 2});
  ASSERT_TRUE(narrow.ok());
  EXPECT_THAT(narrow->captions[3], ElementsAre("frame 119", "t = 1.000 s"));
  EXPECT_EQ(narrow->layout.caption_height, 2 * 17);
  EXPECT_EQ(narrow->title, "Title");
  EXPECT_GT(narrow->layout.title_height, 0);
  auto too_many = planContactSheet(s, {11, 11});
  ASSERT_FALSE(too_many);
  EXPECT_EQ(too_many.error().message, "121 tiles, but the scene has 120 frames");
}

}  // namespace
}  // namespace dqanim::preview
