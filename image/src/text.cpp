// Glyphs rasterised by stb_truetype and blended into images (see text.hpp).
#include "dqanim/image/text.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dqanim/common/assert.hpp"
#include "embedded_font.hpp"

#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC  // the rasteriser's symbols stay in this file
#include <stb/stb_truetype.h>

namespace dqanim::image {

struct Font::Impl {
  stbtt_fontinfo info{};
};

namespace {

/// A glyph and its pen position (pixels from the origin, fractional).
struct PlacedGlyph {
  int glyph = 0;
  float x = 0;
};

/// Where the glyphs of `utf8` go at `scale` (font units to pixels); `end_x` gets the pen position
/// after the last one. Kerning pairs of the font's kern or GPOS table apply.
std::vector<PlacedGlyph> placeGlyphs(const stbtt_fontinfo& info, std::string_view utf8, float scale,
                                     float& end_x) {
  std::vector<PlacedGlyph> placed;
  float x = 0;
  int previous = 0;
  for (const char32_t c : decodeUtf8(utf8)) {
    const int glyph = stbtt_FindGlyphIndex(&info, static_cast<int>(c));
    if (previous != 0)
      x += scale * static_cast<float>(stbtt_GetGlyphKernAdvance(&info, previous, glyph));
    placed.push_back({glyph, x});
    int advance = 0, left_bearing = 0;
    stbtt_GetGlyphHMetrics(&info, glyph, &advance, &left_bearing);
    x += scale * static_cast<float>(advance);
    previous = glyph;
  }
  end_x = x;
  return placed;
}

/// A placed glyph's whole-pixel column and the sub-pixel shift the rasteriser takes.
struct GlyphPixels {
  int column = 0;
  float shift = 0;
  PixelBox box;  // relative to the origin
};

GlyphPixels glyphPixels(const stbtt_fontinfo& info, const PlacedGlyph& g, float scale) {
  GlyphPixels out;
  out.column = static_cast<int>(std::floor(g.x));
  out.shift = g.x - static_cast<float>(out.column);
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  stbtt_GetGlyphBitmapBoxSubpixel(&info, g.glyph, scale, scale, out.shift, 0, &x0, &y0, &x1, &y1);
  out.box = PixelBox{out.column + x0, y0, out.column + x1, y1};
  return out;
}

float scaleFor(const stbtt_fontinfo& info, float size_px) {
  DQANIM_ASSERT(size_px > 0, "dqanim::image::measureText(): the size must be positive");
  return stbtt_ScaleForMappingEmToPixels(&info, size_px);
}

/// p ← p + (c − p)·a/255, rounded: (p·(255 − a) + c·a + 127) / 255.
std::uint8_t blend(std::uint8_t p, std::uint8_t c, unsigned a) {
  return static_cast<std::uint8_t>((p * (255u - a) + c * a + 127u) / 255u);
}

void blendPixel(std::uint8_t* px, int channels, Rgb8 color, unsigned a) {
  px[0] = blend(px[0], color.r, a);
  px[1] = blend(px[1], color.g, a);
  px[2] = blend(px[2], color.b, a);
  if (channels == 4) px[3] = blend(px[3], 255, a);
}

/// The assertion messages name the function (drawText, blendBox).
#define DQANIM_REQUIRE_COLOUR(image, function)                  \
  DQANIM_ASSERT((image).channels == 3 || (image).channels == 4, \
                "dqanim::image::" function "(): the image must be RGB or RGBA")

/// Blends an 8-bit coverage bitmap of w × h whose top-left pixel lands on (left, top).
void blendCoverage(Image& image, const std::vector<std::uint8_t>& coverage, int w, int h, int left,
                   int top, Rgb8 color) {
  const int y_begin = std::max(0, -top), y_end = std::min(h, image.height - top);
  const int x_begin = std::max(0, -left), x_end = std::min(w, image.width - left);
  for (int y = y_begin; y < y_end; ++y) {
    for (int x = x_begin; x < x_end; ++x) {
      const unsigned a = coverage[static_cast<std::size_t>(y) * w + x];
      if (a != 0) blendPixel(image.pixel(left + x, top + y), image.channels, color, a);
    }
  }
}

}  // namespace

const Font& Font::dejaVuSans() {
  static const Font font = [] {
    auto loaded = fromBytes(detail::embeddedFontBytes());
    DQANIM_ASSERT(static_cast<bool>(loaded),
                  "dqanim::image::Font::dejaVuSans(): the embedded font does not load");
    return *loaded;
  }();
  return font;
}

Result<Font> Font::fromBytes(std::span<const std::uint8_t> bytes) {
  auto impl = std::make_shared<Impl>();
  const int offset = bytes.empty() ? -1 : stbtt_GetFontOffsetForIndex(bytes.data(), 0);
  if (offset < 0 || !stbtt_InitFont(&impl->info, bytes.data(), offset)) {
    return Error{"not a TrueType font (" + std::to_string(bytes.size()) + " bytes)",
                 ErrorKind::kBadInput};
  }
  return Font(std::move(impl));
}

TextMetrics measureText(const Font& font, std::string_view utf8, float size_px) {
  const stbtt_fontinfo& info = font.impl().info;
  const float scale = scaleFor(info, size_px);
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  TextMetrics m;
  m.ascent = static_cast<int>(std::ceil(scale * static_cast<float>(ascent)));
  m.descent = static_cast<int>(std::ceil(-scale * static_cast<float>(descent)));
  m.line_height = static_cast<int>(std::lround(scale * static_cast<float>(ascent - descent + gap)));
  float end_x = 0;
  for (const PlacedGlyph& g : placeGlyphs(info, utf8, scale, end_x)) {
    const PixelBox box = glyphPixels(info, g, scale).box;
    if (box.empty()) continue;
    m.ink = m.ink.empty() ? box
                          : PixelBox{std::min(m.ink.x0, box.x0), std::min(m.ink.y0, box.y0),
                                     std::max(m.ink.x1, box.x1), std::max(m.ink.y1, box.y1)};
  }
  m.advance = static_cast<int>(std::lround(end_x));
  return m;
}

void drawText(Image& image, const Font& font, std::string_view utf8, Point origin, float size_px,
              Rgb8 color) {
  DQANIM_REQUIRE_COLOUR(image, "drawText");
  const stbtt_fontinfo& info = font.impl().info;
  const float scale = scaleFor(info, size_px);
  float end_x = 0;
  std::vector<std::uint8_t> coverage;
  for (const PlacedGlyph& g : placeGlyphs(info, utf8, scale, end_x)) {
    const GlyphPixels p = glyphPixels(info, g, scale);
    if (p.box.empty()) continue;
    const int w = p.box.x1 - p.box.x0, h = p.box.y1 - p.box.y0;
    coverage.assign(static_cast<std::size_t>(w) * h, 0);
    stbtt_MakeGlyphBitmapSubpixel(&info, coverage.data(), w, h, w, scale, scale, p.shift, 0,
                                  g.glyph);
    blendCoverage(image, coverage, w, h, origin.x + p.box.x0, origin.y + p.box.y0, color);
  }
}

void blendBox(Image& image, PixelBox box, Rgb8 color, float opacity) {
  DQANIM_REQUIRE_COLOUR(image, "blendBox");
  const unsigned a = static_cast<unsigned>(std::lround(255.0f * std::clamp(opacity, 0.0f, 1.0f)));
  const int x0 = std::max(box.x0, 0), x1 = std::min(box.x1, image.width);
  const int y0 = std::max(box.y0, 0), y1 = std::min(box.y1, image.height);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) blendPixel(image.pixel(x, y), image.channels, color, a);
  }
}

std::u32string decodeUtf8(std::string_view utf8) {
  std::u32string out;
  std::size_t i = 0;
  while (i < utf8.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(utf8[k]); };
    const unsigned lead = byte(i);
    // Sequence length and the smallest code point it may encode (shorter forms are overlong).
    const int length = lead < 0x80           ? 1
                       : (lead >> 5) == 0x6  ? 2
                       : (lead >> 4) == 0xE  ? 3
                       : (lead >> 3) == 0x1E ? 4
                                             : 0;
    const char32_t minimum = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
    bool valid = length > 0 && i + static_cast<std::size_t>(length) <= utf8.size();
    char32_t c = length == 1 ? lead : lead & (0x7Fu >> length);
    for (int k = 1; valid && k < length; ++k) {
      valid = (byte(i + k) & 0xC0) == 0x80;
      c = (c << 6) | (byte(i + k) & 0x3F);
    }
    if (valid && length > 1) {
      valid = c >= minimum && c <= 0x10FFFF && !(c >= 0xD800 && c <= 0xDFFF);
    }
    out.push_back(valid ? c : U'\uFFFD');
    i += valid ? static_cast<std::size_t>(length) : 1;
  }
  return out;
}

}  // namespace dqanim::image
