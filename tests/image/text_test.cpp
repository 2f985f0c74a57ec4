// Text drawn into images (image/text.hpp): where the ink goes, that it is the same every time,
// and how it blends with what is under it.
#include "dqanim/image/text.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace dqanim::image {
namespace {

Image filled(int w, int h, int channels, std::vector<std::uint8_t> value) {
  Image image(w, h, channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = value[i % channels];
  return image;
}

bool inside(const PixelBox& box, int x, int y) {
  return x >= box.x0 && x < box.x1 && y >= box.y0 && y < box.y1;
}

PixelBox moved(PixelBox box, Point origin) {
  return {box.x0 + origin.x, box.y0 + origin.y, box.x1 + origin.x, box.y1 + origin.y};
}

const Font& font() { return Font::dejaVuSans(); }

TEST(Text, InkLiesInTheMeasuredBoxAndNowhereElse) {
  const std::string text = "Helix t = 1.25 s";
  const Point origin{12, 30};
  Image image = filled(240, 48, 3, {255, 255, 255});
  drawText(image, font(), text, origin, 16, {0, 0, 0});
  const TextMetrics m = measureText(font(), text, 16);
  const PixelBox box = moved(m.ink, origin);
  int dark = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (!inside(box, x, y)) {
        ASSERT_EQ(p[0] + p[1] + p[2], 3 * 255) << "ink outside the box at " << x << "," << y;
      } else if (p[0] < 100) {
        ++dark;
      }
    }
  }
  // Dark pixels: the strokes of 13 glyphs at 16 px, at least a few per glyph.
  EXPECT_GT(dark, 60);
  // The box is where a 16-px line of this text goes: from about the origin to the advance, from
  // the capitals' top (about 12 px up) to the baseline (no descenders here).
  EXPECT_LE(std::abs(m.ink.x0), 2);
  EXPECT_NEAR(m.ink.x1, m.advance, 2);
  EXPECT_GT(m.advance, 100);
  EXPECT_LT(m.advance, 140);
  EXPECT_NEAR(-m.ink.y0, 12, 1);
  EXPECT_LE(m.ink.y1, 1);
  EXPECT_GE(m.ascent, -m.ink.y0);
  EXPECT_GT(m.line_height, m.ascent);
}

TEST(Text, TheSameTextGivesTheSameBytes) {
  const auto draw = [] {
    Image image = filled(200, 40, 3, {240, 240, 240});
    drawText(image, font(), "frame 12 · t = 0.63 s", {5, 28}, 17.5f, {20, 30, 40});
    return image;
  };
  const Image first = draw();
  EXPECT_EQ(first, draw());
  // Another origin moves the same pixels (the sub-pixel shifts do not depend on it).
  Image shifted = filled(200, 40, 3, {240, 240, 240});
  drawText(shifted, font(), "frame 12 · t = 0.63 s", {8, 31}, 17.5f, {20, 30, 40});
  for (int y = 0; y + 3 < 40; ++y) {
    for (int x = 0; x + 3 < 200; ++x) {
      ASSERT_TRUE(std::equal(first.pixel(x, y), first.pixel(x, y) + 3, shifted.pixel(x + 3, y + 3)))
          << x << "," << y;
    }
  }
}

TEST(Text, BlendsOverAColouredBackground) {
  const Rgb8 background{0, 40, 200}, color{255, 230, 0};
  Image image = filled(120, 70, 3, {background.r, background.g, background.b});
  drawText(image, font(), "IH", {10, 60}, 56, color);
  int full = 0, partial = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (Rgb8{p[0], p[1], p[2]} == color) ++full;
      if (Rgb8{p[0], p[1], p[2]} == background || Rgb8{p[0], p[1], p[2]} == color) continue;
      ++partial;
      // p = bg + (c − bg)·a/255 with one coverage a for all three channels (±1 for rounding).
      const double a = (p[0] - background.r) / double(color.r - background.r);
      EXPECT_NEAR(p[1], background.g + (color.g - background.g) * a, 1.0) << x << "," << y;
      EXPECT_NEAR(p[2], background.b + (color.b - background.b) * a, 1.0) << x << "," << y;
    }
  }
  // The stems of I and H at 56 px are several pixels wide: fully covered, exactly the colour.
  EXPECT_GT(full, 300);
  // Antialiased edges.
  EXPECT_GT(partial, 40);
}

TEST(Text, RgbaImagesGetCoverageInTheirAlpha) {
  Image image = filled(60, 40, 4, {0, 0, 0, 0});
  drawText(image, font(), "I", {10, 30}, 30, {255, 255, 255});
  int opaque = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      EXPECT_EQ(p[0], p[3]) << "white over transparent black: colour and alpha rise together";
      opaque += p[3] == 255;
    }
  }
  EXPECT_GT(opaque, 20);
}

TEST(Text, PixelsOutsideTheImageAreSkipped) {
  Image image = filled(30, 10, 3, {255, 255, 255});
  drawText(image, font(), "Clipped text", {-20, 5}, 20, {0, 0, 0});
  drawText(image, font(), "gone", {-500, -500}, 20, {0, 0, 0});
  EXPECT_NE(image, filled(30, 10, 3, {255, 255, 255}));  // the part inside was drawn
}

TEST(Text, BlendBoxMixesByItsOpacity) {
  Image image = filled(10, 10, 3, {0, 0, 0});
  blendBox(image, {2, 3, 5, 7}, {255, 255, 255}, 0.5f);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) {
      const bool in = x >= 2 && x < 5 && y >= 3 && y < 7;
      EXPECT_EQ(image.pixel(x, y)[1], in ? 128 : 0) << x << "," << y;  // round(255·0.5) = 128
    }
  }
  blendBox(image, {-5, -5, 100, 1}, {255, 255, 255}, 1.0f);  // clipped to the image
  EXPECT_EQ(image.pixel(9, 0)[0], 255);
}

TEST(Text, EmptyTextHasNoInk) {
  const TextMetrics m = measureText(font(), "", 16);
  EXPECT_TRUE(m.ink.empty());
  EXPECT_EQ(m.advance, 0);
  EXPECT_GT(m.ascent, 0);
  EXPECT_TRUE(measureText(font(), "   ", 16).ink.empty());
  EXPECT_GT(measureText(font(), "   ", 16).advance, 0);
}

TEST(Text, MissingCharactersStillTakeRoom) {
  // U+E000 (private use) is not in DejaVu Sans: the missing-glyph box is drawn.
  EXPECT_GT(measureText(font(), "\uE000", 16).advance, 0);
  EXPECT_FALSE(measureText(font(), "\uE000", 16).ink.empty());
}

TEST(Text, DecodeUtf8) {
  EXPECT_EQ(decodeUtf8("a·ω—😀"), std::u32string(U"a·ω—😀"));
  EXPECT_EQ(decodeUtf8("\x80"), std::u32string(U"\uFFFD"));            // stray continuation
  EXPECT_EQ(decodeUtf8("\xC0\xAF"), std::u32string(U"\uFFFD\uFFFD"));  // overlong '/'
  EXPECT_EQ(decodeUtf8("\xED\xA0\x80"), std::u32string(U"\uFFFD\uFFFD\uFFFD"));  // surrogate
  EXPECT_EQ(decodeUtf8("a\xE2\x82"), std::u32string(U"a\uFFFD\uFFFD"));          // truncated
  EXPECT_EQ(decodeUtf8("\xF4\x90\x80\x80"),
            std::u32string(U"\uFFFD\uFFFD\uFFFD\uFFFD"));  // above U+10FFFF
}

TEST(Text, FontFromBytesRefusesWhatIsNotAFont) {
  const std::vector<std::uint8_t> junk(64, 0x41);
  EXPECT_FALSE(Font::fromBytes(junk));
  EXPECT_FALSE(Font::fromBytes({}));
}

}  // namespace
}  // namespace dqanim::image
