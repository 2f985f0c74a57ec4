// The YIQ count (pixelmatch 7.2) and the mean SSIM: formulas in perceptual_metrics.hpp.
// Compiled with -ffp-contract=off (image/CMakeLists.txt): pixelmatch's counts depend on every
// product being rounded on its own, as JavaScript does.
#include "dqanim/image/perceptual_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "dqanim/common/assert.hpp"
#include "rgba_view.hpp"

namespace dqanim::image {
namespace {

using detail::RgbaView;

/// pixelmatch 7's background behind translucent pixels at byte offset k = 4 · index:
/// (48 + 159 (k mod 2), 48 + 159 (⌊k/φ⌋ mod 2), 48 + 159 (⌊k/φ²⌋ mod 2)), φ = 1.618033988749895.
/// JavaScript's `x | 0` truncates towards zero; k < 2^31 for every image the PNG reader accepts.
struct Checkerboard {
  int r, g, b;
  explicit Checkerboard(std::size_t k)
      : r(48 + 159 * static_cast<int>(k % 2)),
        g(48 +
          159 * static_cast<int>(
                    static_cast<std::int64_t>(static_cast<double>(k) / 1.618033988749895) % 2)),
        b(48 +
          159 * static_cast<int>(
                    static_cast<std::int64_t>(static_cast<double>(k) / 2.618033988749895) % 2)) {}
};

/// The channel differences of two pixels, blended over the checkerboard of byte offset `k` when
/// either is translucent: d = (c1 a1 − c2 a2 − background · (a1 − a2)) / 255, else d = c1 − c2.
struct ChannelDifferences {
  double r, g, b;
};

inline ChannelDifferences channelDifferences(const detail::Rgba& p1, const detail::Rgba& p2,
                                             std::size_t k) {
  const int a1 = p1[3], a2 = p2[3];
  if (a1 < 255 || a2 < 255) {
    const Checkerboard bg(k);
    const int da = a1 - a2;
    return {static_cast<double>(p1[0] * a1 - p2[0] * a2 - bg.r * da) / 255.0,
            static_cast<double>(p1[1] * a1 - p2[1] * a2 - bg.g * da) / 255.0,
            static_cast<double>(p1[2] * a1 - p2[2] * a2 - bg.b * da) / 255.0};
  }
  return {static_cast<double>(p1[0] - p2[0]), static_cast<double>(p1[1] - p2[1]),
          static_cast<double>(p1[2] - p2[2])};
}

inline double colorDeltaAt(const detail::Rgba& p1, const detail::Rgba& p2, std::size_t k) {
  const ChannelDifferences d = channelDifferences(p1, p2, k);
  // y = 0.29889531 dr + 0.58662247 dg + 0.11448223 db
  const double y = d.r * 0.29889531 + d.g * 0.58662247 + d.b * 0.11448223;
  // i = 0.59597799 dr − 0.27417610 dg − 0.32180189 db
  const double i = d.r * 0.59597799 - d.g * 0.27417610 - d.b * 0.32180189;
  // q = 0.21147017 dr − 0.52261711 dg + 0.31114694 db
  const double q = d.r * 0.21147017 - d.g * 0.52261711 + d.b * 0.31114694;
  // delta = 0.5053 y² + 0.299 i² + 0.1957 q², negative when the second pixel is brighter.
  const double delta = 0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q;
  return y > 0 ? -delta : delta;
}

/// pixelmatch 7.2's `brightnessDelta`: the luma of the channel differences of the centre (x, y)
/// and a neighbour, both blended over the centre's checkerboard when either is translucent;
/// exactly 0 for equal RGBA values.
double brightnessDelta72(const RgbaView& image, int x, int y, int nx, int ny) {
  const detail::Rgba centre = image.at(x, y);
  const detail::Rgba neighbour = image.at(nx, ny);
  if (detail::sameRgba(centre, neighbour)) return 0.0;
  const ChannelDifferences d = channelDifferences(centre, neighbour, 4 * image.index(x, y));
  return d.r * 0.29889531 + d.g * 0.58662247 + d.b * 0.11448223;
}

bool antialiased72(const RgbaView& image, int x, int y, const RgbaView& other) {
  return detail::antialiasedBy(image, x, y, other, brightnessDelta72);
}

/// pixelmatch's pixel loop over rows [y0, y1).
YiqCount countRows(const RgbaView& a, const RgbaView& b, double max_delta, bool ignore_aa,
                   Image* diff_image, int y0, int y1) {
  YiqCount count;
  for (int y = y0; y < y1; ++y) {
    detail::visitRow(a, b, y, diff_image != nullptr, [&](int x) {
      const std::size_t i = a.index(x, y);
      const detail::Rgba pa = a.rgba(i), pb = b.rgba(i);
      detail::DiffPixel kind = detail::DiffPixel::kSame;
      // Equal pixels are delta 0 without computing it, as in pixelmatch.
      if (pa != pb && std::abs(colorDeltaAt(pa, pb, 4 * i)) > max_delta) {
        if (ignore_aa && (antialiased72(a, x, y, b) || antialiased72(b, x, y, a))) {
          ++count.aa_skipped;
          kind = detail::DiffPixel::kAntialiasing;
        } else {
          ++count.differing;
          kind = detail::DiffPixel::kOver;
        }
      }
      if (diff_image) detail::drawDiffPixel(diff_image->pixel(x, y), kind, pa);
    });
  }
  return count;
}

/// Rows of at least this many pixels in all are split between two threads.
constexpr std::uint64_t kThreadedPixels = std::uint64_t{1} << 18;

void assertComparable(const Image& expected, const Image& actual, const char* function) {
  const auto consistent = [](const Image& image) {
    return (image.channels == 1 || image.channels == 3 || image.channels == 4) &&
           image.width >= 0 && image.height >= 0 &&
           image.pixels.size() == Image::byteCount(image.width, image.height, image.channels);
  };
  DQANIM_ASSERT(consistent(expected) && consistent(actual) && expected.width == actual.width &&
                    expected.height == actual.height,
                function);
}

// ---- SSIM ----

/// Luma scaled by 255000 so that it is an integer: with Yc = 299 R + 587 G + 114 B,
///     255000 · Y = Yc · a + 255000 · (255 − a)
/// (Y = 0.299 R + 0.587 G + 0.114 B of the channels blended over white, c·a/255 + 255 (1 − a/255)).
constexpr std::int64_t kLumaScale = 255000;

std::int64_t scaledLuma(const RgbaView& view, std::size_t i) {
  const detail::Rgba p = view.rgba(i);
  const std::int64_t yc = 299 * std::int64_t{p[0]} + 587 * std::int64_t{p[1]} + 114 * p[2];
  return yc * p[3] + kLumaScale * (255 - p[3]);  // at most 255 · 255000 = 65025000
}

/// Σx, Σy, Σx², Σy², Σxy over a column of a window, or over a window.
struct WindowSums {
  std::int64_t x = 0, y = 0, xx = 0, yy = 0, xy = 0;

  void add(const WindowSums& o, int sign) {
    x += sign * o.x, y += sign * o.y, xx += sign * o.xx, yy += sign * o.yy, xy += sign * o.xy;
  }
};

/// SSIM of one window of `n` pixels from its sums (formula in perceptual_metrics.hpp).
double windowSsim(const WindowSums& s, std::int64_t n) {
  constexpr double kC1 = (kSsimK1 * kSsimL) * (kSsimK1 * kSsimL);
  constexpr double kC2 = (kSsimK2 * kSsimL) * (kSsimK2 * kSsimL);
  const double scale = static_cast<double>(kLumaScale);
  const double nd = static_cast<double>(n);
  // μ = Σ Y / N
  const double mx = static_cast<double>(s.x) / (nd * scale);
  const double my = static_cast<double>(s.y) / (nd * scale);
  double vx = 0, vy = 0, cov = 0;
  if (n > 1) {
    // σ² = (N Σ Y² − (Σ Y)²) / (N (N − 1)) from the exact integer sums, in double: the
    // numerators (up to ~1.8e19) carry an absolute error of a few thousand units of 1/255000²,
    // below 1e-10 in luma² (C2 is 58.5). Equal images give bit-identical terms, so SSIM 1.
    const double denominator = nd * (nd - 1) * scale * scale;
    const double sx = static_cast<double>(s.x), sy = static_cast<double>(s.y);
    vx = (nd * static_cast<double>(s.xx) - sx * sx) / denominator;
    vy = (nd * static_cast<double>(s.yy) - sy * sy) / denominator;
    cov = (nd * static_cast<double>(s.xy) - sx * sy) / denominator;
  }
  // SSIM = (2 μx μy + C1)(2 σxy + C2) / ((μx² + μy² + C1)(σx² + σy² + C2))
  return ((2 * mx * my + kC1) * (2 * cov + kC2)) / ((mx * mx + my * my + kC1) * (vx + vy + kC2));
}

/// The image and window sizes of a mean SSIM.
struct SsimGeometry {
  int width, height;
  int ww, wh;  ///< the window: min(8, width) × min(8, height)
};

/// The sum of the SSIM of the windows whose top row is in [top_begin, top_end).
double ssimBand(const RgbaView& a, const RgbaView& b, const SsimGeometry& g, int top_begin,
                int top_end) {
  const std::int64_t n = std::int64_t{g.ww} * g.wh;
  // columns[c]: the sums of column c over the rows of the current band of windows.
  std::vector<WindowSums> columns(static_cast<std::size_t>(g.width));
  const auto addRow = [&](int row, int sign) {
    const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(g.width);
    for (int c = 0; c < g.width; ++c) {
      const std::size_t i = base + static_cast<std::size_t>(c);
      const std::int64_t x = scaledLuma(a, i), y = scaledLuma(b, i);
      columns[c].add(WindowSums{x, y, x * x, y * y, x * y}, sign);
    }
  };
  for (int row = top_begin; row < top_begin + g.wh; ++row) addRow(row, +1);
  double total = 0;
  for (int top = top_begin; top < top_end; ++top) {
    if (top > top_begin) {
      addRow(top - 1, -1);
      addRow(top - 1 + g.wh, +1);
    }
    WindowSums sums;
    for (int c = 0; c < g.ww; ++c) sums.add(columns[c], +1);
    for (int left = 0;; ++left) {
      total += windowSsim(sums, n);
      if (left + g.ww == g.width) break;
      sums.add(columns[left + g.ww], +1);
      sums.add(columns[left], -1);
    }
  }
  return total;
}

}  // namespace

double yiqColorDelta(const std::uint8_t* first_rgba, const std::uint8_t* second_rgba,
                     std::size_t pixel_index) {
  const detail::Rgba a{first_rgba[0], first_rgba[1], first_rgba[2], first_rgba[3]};
  const detail::Rgba b{second_rgba[0], second_rgba[1], second_rgba[2], second_rgba[3]};
  if (a == b) return 0.0;
  return colorDeltaAt(a, b, 4 * pixel_index);
}

namespace detail {

YiqCount countYiq(const RgbaView& a, const RgbaView& b, double threshold, bool ignore_aa,
                  Image* diff_image) {
  const double max_delta = yiqMaxSquaredDelta(threshold);
  const std::uint64_t pixels = std::uint64_t(a.width) * std::uint64_t(a.height);
  if (pixels < kThreadedPixels || a.height < 2 || std::thread::hardware_concurrency() < 2) {
    return countRows(a, b, max_delta, ignore_aa, diff_image, 0, a.height);
  }
  // Two halves: each row's count depends only on the (read-only) images around it, and the
  // halves write different rows of the diff image.
  const int middle = a.height / 2;
  YiqCount top;
  std::thread worker([&] { top = countRows(a, b, max_delta, ignore_aa, diff_image, 0, middle); });
  const YiqCount bottom = countRows(a, b, max_delta, ignore_aa, diff_image, middle, a.height);
  worker.join();
  return {top.differing + bottom.differing, top.aa_skipped + bottom.aa_skipped};
}

double meanSsim(const RgbaView& a, const RgbaView& b) {
  const int width = a.width, height = a.height;
  if (width == 0 || height == 0) return 1.0;
  const SsimGeometry g{width, height, std::min(kSsimWindow, width), std::min(kSsimWindow, height)};
  const int tops = height - g.wh + 1;  // rows of windows
  const std::uint64_t windows = std::uint64_t(tops) * std::uint64_t(width - g.ww + 1);
  double total = 0;
  if (windows < kThreadedPixels || tops < 2) {
    total = ssimBand(a, b, g, 0, tops);
  } else {
    // Two bands of window rows, each with its own column sums, added in this order whether or
    // not a second thread computes the first: the result does not depend on the machine.
    double first = 0;
    if (std::thread::hardware_concurrency() >= 2) {
      std::thread worker([&] { first = ssimBand(a, b, g, 0, tops / 2); });
      const double second = ssimBand(a, b, g, tops / 2, tops);
      worker.join();
      total = first + second;
    } else {
      first = ssimBand(a, b, g, 0, tops / 2);
      total = first + ssimBand(a, b, g, tops / 2, tops);
    }
  }
  return total / static_cast<double>(windows);
}

}  // namespace detail

YiqCount countYiqDifferences(const Image& expected, const Image& actual, double threshold,
                             bool ignore_aa, Image* diff_image) {
  assertComparable(expected, actual,
                   "dqanim::image::countYiqDifferences(): the images are inconsistent or differ "
                   "in size");
  DQANIM_ASSERT(threshold >= 0.0 && threshold <= 1.0,
                "dqanim::image::countYiqDifferences(): the threshold is outside [0, 1]");
  DQANIM_ASSERT(!diff_image || (diff_image->width == expected.width &&
                                diff_image->height == expected.height && diff_image->channels == 3),
                "dqanim::image::countYiqDifferences(): the diff image is not RGB of the same size");
  return detail::countYiq(detail::toRgba(expected), detail::toRgba(actual), threshold, ignore_aa,
                          diff_image);
}

double meanSsim(const Image& expected, const Image& actual) {
  assertComparable(expected, actual,
                   "dqanim::image::meanSsim(): the images are inconsistent or differ in size");
  return detail::meanSsim(detail::toRgba(expected), detail::toRgba(actual));
}

std::string formatSsim(double ssim) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", ssim);
  return text;
}

}  // namespace dqanim::image
