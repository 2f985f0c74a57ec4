#pragma once
/// \file
/// Private to image/: an image widened to RGBA and pixelmatch's anti-aliasing detector, shared by
/// the channel-delta comparison (image_compare.cpp) and the YIQ metric (perceptual_metrics.cpp).
/// The two differ only in the brightness difference the detector compares (see antialiasedBy).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "dqanim/image/image.hpp"
#include "dqanim/image/perceptual_metrics.hpp"

namespace dqanim::image::detail {

/// One pixel as RGBA.
using Rgba = std::array<std::uint8_t, 4>;

/// An image read as RGBA (grey g → g, g, g, 255; RGB → alpha 255) in place: pixels are widened
/// as they are read, never copied (a widened copy of a 1920×1080 frame is 8 MB to allocate and
/// fault in, more than the comparison itself costs).
struct RgbaView {
  int width = 0;
  int height = 0;
  int channels = 4;                    ///< 1, 3 or 4
  const std::uint8_t* data = nullptr;  ///< width · height · channels bytes, rows top to bottom

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
  /// Pixel i (row-major) as RGBA.
  Rgba rgba(std::size_t i) const {
    switch (channels) {
      case 4: {
        const std::uint8_t* p = data + 4 * i;
        return {p[0], p[1], p[2], p[3]};
      }
      case 3: {
        const std::uint8_t* p = data + 3 * i;
        return {p[0], p[1], p[2], 255};
      }
      default:
        return {data[i], data[i], data[i], 255};
    }
  }
  Rgba at(int x, int y) const { return rgba(index(x, y)); }
};

/// `image` viewed as RGBA. Precondition: the image is consistent (checked by the callers).
inline RgbaView toRgba(const Image& image) {
  return RgbaView{image.width, image.height, image.channels, image.pixels.data()};
}

inline bool sameRgba(const Rgba& a, const Rgba& b) { return a == b; }

/// Calls visit(x) for the pixels of row y that can differ between `a` and `b`: every pixel when
/// `every_pixel` or the two channel counts differ; otherwise only the pixels of the runs of 32
/// whose bytes differ (memcmp), so that the identical parts of two frames cost a memory compare.
/// Skipping is exact for any measure that equal pixels leave unchanged.
template <class Visit>
void visitRow(const RgbaView& a, const RgbaView& b, int y, bool every_pixel, Visit visit) {
  if (every_pixel || a.channels != b.channels) {
    for (int x = 0; x < a.width; ++x) visit(x);
    return;
  }
  constexpr int kRun = 32;
  const std::size_t c = static_cast<std::size_t>(a.channels);
  const std::uint8_t* row_a = a.data + a.index(0, y) * c;
  const std::uint8_t* row_b = b.data + b.index(0, y) * c;
  for (int x = 0; x < a.width; x += kRun) {
    const int end = std::min(x + kRun, a.width);
    const std::size_t offset = static_cast<std::size_t>(x) * c;
    if (std::memcmp(row_a + offset, row_b + offset, static_cast<std::size_t>(end - x) * c) == 0) {
      continue;
    }
    for (int i = x; i < end; ++i) visit(i);
  }
}

/// YIQ luma of an RGBA pixel blended over white, the brightness of the channel-delta metric's
/// detector and of the diff image's background: each channel 255 + (c − 255)·a/255 (pixelmatch
/// ≤ 6's `blend`), then Y = 0.29889531 R + 0.58662247 G + 0.11448223 B (Kotsarenko & Ramos 2010).
inline double brightnessOverWhite(const Rgba& p) {
  double r = p[0], g = p[1], b = p[2];
  if (p[3] < 255) {
    const double a = p[3] / 255.0;
    r = 255.0 + (r - 255.0) * a;
    g = 255.0 + (g - 255.0) * a;
    b = 255.0 + (b - 255.0) * a;
  }
  return r * 0.29889531 + g * 0.58662247 + b * 0.11448223;
}

/// One pixel of the diff image (RGB, `out`): red for a pixel over the threshold, yellow for a
/// skipped anti-aliasing pixel, else EXPECTED's luminance faded towards white,
/// v = 255 − 0.3 (255 − Y) with Y = brightnessOverWhite(expected_rgba).
enum class DiffPixel { kSame, kOver, kAntialiasing };
inline void drawDiffPixel(std::uint8_t* out, DiffPixel kind, const Rgba& expected_rgba) {
  if (kind == DiffPixel::kOver) {
    out[0] = 255, out[1] = 0, out[2] = 0;
  } else if (kind == DiffPixel::kAntialiasing) {
    out[0] = 255, out[1] = 255, out[2] = 0;
  } else {
    const double v = 255.0 - 0.3 * (255.0 - brightnessOverWhite(expected_rgba));
    const auto grey = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
    out[0] = out[1] = out[2] = grey;
  }
}

/// 3 or more of the (up to 8) neighbours of (x, y) have exactly its RGBA value; a pixel on the
/// border starts with one counted (pixelmatch's `hasManySiblings`).
inline bool hasManySiblings(const RgbaView& image, int x, int y) {
  const int x0 = std::max(x - 1, 0), y0 = std::max(y - 1, 0);
  const int x2 = std::min(x + 1, image.width - 1), y2 = std::min(y + 1, image.height - 1);
  int equal = (x == x0 || x == x2 || y == y0 || y == y2) ? 1 : 0;
  const Rgba centre = image.at(x, y);
  for (int nx = x0; nx <= x2; ++nx) {
    for (int ny = y0; ny <= y2; ++ny) {
      if (nx == x && ny == y) continue;
      if (sameRgba(centre, image.at(nx, ny))) ++equal;
      if (equal > 2) return true;
    }
  }
  return false;
}

/// pixelmatch's `antialiased` (the steps are in image_compare.hpp, isAntialiased), with the
/// brightness difference `delta(image, x, y, nx, ny)` = brightness(centre) − brightness(neighbour),
/// exactly 0 when both RGBA values are equal. Neighbours are visited column by column (x outer, y
/// inner), as pixelmatch does: the first darkest and brightest neighbour found are the ones kept.
template <class BrightnessDelta>
bool antialiasedBy(const RgbaView& image, int x, int y, const RgbaView& other,
                   BrightnessDelta delta_of) {
  const int x0 = std::max(x - 1, 0), y0 = std::max(y - 1, 0);
  const int x2 = std::min(x + 1, image.width - 1), y2 = std::min(y + 1, image.height - 1);
  int equal = (x == x0 || x == x2 || y == y0 || y == y2) ? 1 : 0;
  double darkest = 0.0, brightest = 0.0;  // most negative / most positive centre − neighbour
  int min_x = -1, min_y = -1, max_x = -1, max_y = -1;
  for (int nx = x0; nx <= x2; ++nx) {
    for (int ny = y0; ny <= y2; ++ny) {
      if (nx == x && ny == y) continue;
      const double delta = delta_of(image, x, y, nx, ny);
      if (delta == 0.0) {
        // Step 1: more than 2 equally bright neighbours: not an edge pixel.
        if (++equal > 2) return false;
      } else if (delta < darkest) {
        darkest = delta;
        min_x = nx, min_y = ny;
      } else if (delta > brightest) {
        brightest = delta;
        max_x = nx, max_y = ny;
      }
    }
  }
  // Step 2: an edge pixel lies between a brighter and a darker neighbour.
  if (min_x < 0 || max_x < 0) return false;
  // Step 3: one of those extremes sits in a flat area in both images.
  return (hasManySiblings(image, min_x, min_y) && hasManySiblings(other, min_x, min_y)) ||
         (hasManySiblings(image, max_x, max_y) && hasManySiblings(other, max_x, max_y));
}

/// countYiqDifferences() on views (compareImages() has them already).
YiqCount countYiq(const RgbaView& expected, const RgbaView& actual, double threshold,
                  bool ignore_aa, Image* diff_image);

/// meanSsim() on views.
double meanSsim(const RgbaView& expected, const RgbaView& actual);

}  // namespace dqanim::image::detail
