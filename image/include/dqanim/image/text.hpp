#pragma once
/// \file
/// Text drawn into an Image on the CPU: glyphs of a TrueType font rasterised with antialiasing
/// (stb_truetype) and alpha-blended over the pixels. What frame labels and contact-sheet captions
/// are drawn with; what they say and where they go is the caller's (preview/frame_label.hpp).
///
/// The default font is DejaVu Sans (Debian's fonts-dejavu-core), embedded into the library when it
/// is built: the pixels never depend on the fonts installed where dqanim runs, and the same text,
/// size, colour and position give the same bytes on every run of one build (the rasteriser is
/// deterministic and the blend is integer arithmetic).
///
/// Coordinates are pixels of the image, x to the right, y down; a text's origin is the left end
/// of its baseline. Sizes are the font size in pixels (the em square, as CSS's font-size): at
/// 16 px, DejaVu Sans's capitals are about 12 px high.
///
///   const image::Font& font = image::Font::dejaVuSans();
///   const image::TextMetrics m = image::measureText(font, "t = 1.25 s", 16);
///   image::drawText(frame, font, "t = 1.25 s", {10, 10 + m.ascent}, 16, {26, 26, 26});

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"

namespace dqanim::image {

/// An sRGB colour of 8 bits a channel.
struct Rgb8 {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  bool operator==(const Rgb8&) const = default;
};

/// A pixel position.
struct Point {
  int x = 0;
  int y = 0;
};

/// A rectangle of pixels [x0, x1) × [y0, y1); empty when x1 ≤ x0 or y1 ≤ y0.
struct PixelBox {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool operator==(const PixelBox&) const = default;
};

/// A TrueType font, ready to rasterise. Copies share the font data; a Font may be used from
/// several threads at once (rasterising only reads it).
class Font {
 public:
  /// DejaVu Sans, embedded into the library at build time (made once, on first use).
  static const Font& dejaVuSans();
  /// The font in `bytes` (a .ttf file's content; the first font of a collection). The bytes are
  /// not copied: they must outlive every copy of the Font. Errors: not a TrueType font.
  static Result<Font> fromBytes(std::span<const std::uint8_t> bytes);

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  explicit Font(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

/// The size of one line of text at a size, in whole pixels.
struct TextMetrics {
  /// From the origin to the pen position after the last glyph (advances plus kerning): where the
  /// next text would start. Alignments use it.
  int advance = 0;
  /// The font's ascent above and descent below the baseline (the same for any text: lines of one
  /// size have one height), and the distance between the baselines of consecutive lines.
  int ascent = 0;
  int descent = 0;
  int line_height = 0;
  /// The pixels drawText() may touch, relative to the origin (the union of the glyphs' bitmap
  /// boxes); empty for text without ink (spaces, "").
  PixelBox ink;
};

/// The metrics of `utf8` at `size_px` (see TextMetrics). Invalid UTF-8 bytes count as U+FFFD;
/// characters the font lacks are its missing-glyph box. Precondition: size_px > 0.
TextMetrics measureText(const Font& font, std::string_view utf8, float size_px);

/// Draws `utf8` with its origin (left end of the baseline) at `origin`, at `size_px`, in `color`:
/// each glyph's coverage a ∈ [0, 255] blends the pixel as p ← p + (c − p)·a/255 (rounded, per
/// channel; alpha, in a 4-channel image, as α ← α + (255 − α)·a/255). Glyphs are placed at
/// fractional pen positions (sub-pixel shifts), the baseline on a pixel row. Pixels outside the
/// image are skipped. The pixels touched are measureText().ink moved to `origin`.
/// Precondition: image.channels is 3 or 4, size_px > 0.
void drawText(Image& image, const Font& font, std::string_view utf8, Point origin, float size_px,
              Rgb8 color);

/// Blends `box` (clipped to the image) with `color` at `opacity` ∈ [0, 1], like drawText() with
/// coverage round(255·opacity) everywhere: a plate that keeps text readable over a picture.
/// Precondition: image.channels is 3 or 4.
void blendBox(Image& image, PixelBox box, Rgb8 color, float opacity);

/// The code points of `utf8`; each byte that does not start a valid sequence (a stray
/// continuation byte, an overlong form, a surrogate, a truncated sequence) becomes U+FFFD.
std::u32string decodeUtf8(std::string_view utf8);

}  // namespace dqanim::image
