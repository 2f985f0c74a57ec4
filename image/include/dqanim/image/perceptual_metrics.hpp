#pragma once
/// \file
/// Perceptual measures beside the channel delta of image_compare.hpp: pixelmatch's YIQ colour
/// distance with its count of differing pixels (`dqanim diff --metric yiq`) and the mean SSIM
/// (`--metric ssim`). docs/diff.md explains when to use which.
///
/// YIQ (pixelmatch 7.2, after Y. Kotsarenko and F. Ramos, "Measuring perceived color difference
/// using YIQ NTSC transmission color space in mobile applications", 2010). For two RGBA pixels
/// with channel differences dr, dg, db (translucent pixels blended first, see yiqColorDelta):
///     y = 0.29889531 dr + 0.58662247 dg + 0.11448223 db
///     i = 0.59597799 dr − 0.27417610 dg − 0.32180189 db
///     q = 0.21147017 dr − 0.52261711 dg + 0.31114694 db
///     delta = 0.5053 y² + 0.299 i² + 0.1957 q²          (0 … 35215, black against white)
/// A pixel differs when delta > 35215 · t² for the threshold t ∈ [0, 1] (pixelmatch's default
/// 0.1), unless, with ignore_aa, it is part of an anti-aliased edge in either image. Every
/// formula is evaluated in double precision in pixelmatch's order of operations (and the file is
/// compiled without floating-point contraction), so the count equals pixelmatch 7.2's for the
/// same images and threshold, bit for bit; tests/image/pixelmatch_crosscheck_test.cpp checks it
/// against pixelmatch itself.
///
/// SSIM (Z. Wang, A. C. Bovik, H. R. Sheikh, E. P. Simoncelli, "Image quality assessment: from
/// error visibility to structural similarity", IEEE TIP 13(4), 2004, eq. 13–14), on luma
///     Y = 0.299 R + 0.587 G + 0.114 B  (ITU-R BT.601), channels blended over white by alpha,
/// in every 8×8 window (stride 1, windows inside the image only; an image narrower or lower than
/// 8 has one window that wide or high) with uniform weights:
///     μ = (1/N) Σ Y,   σ² = (1/(N−1)) Σ (Y − μ)²,   σ_xy = (1/(N−1)) Σ (Y_x − μ_x)(Y_y − μ_y)
///     SSIM = (2 μ_x μ_y + C1)(2 σ_xy + C2) / ((μ_x² + μ_y² + C1)(σ_x² + σ_y² + C2))
/// with N = 64 (the window's pixels; σ = 0 when N = 1), C1 = (K1 L)², C2 = (K2 L)², K1 = 0.01,
/// K2 = 0.03, L = 255. The mean SSIM is the average over all windows: 1 for images of equal luma,
/// lower the less alike their local structure is (it can be negative). Window sums are exact
/// integers (luma in units of 1/255000), so the result does not depend on summation order.

#include <cstddef>
#include <cstdint>
#include <string>

#include "dqanim/image/image.hpp"

namespace dqanim::image {

/// The largest possible yiqColorDelta (black against white): pixelmatch's normaliser.
inline constexpr double kYiqMaxDelta = 35215.0;
/// pixelmatch's default threshold, dqanim's default under `--metric yiq`.
inline constexpr double kDefaultYiqThreshold = 0.1;

/// The squared YIQ distance of two RGBA pixels (pixelmatch 7.2's `colorDelta`), negative when
/// the first pixel is the brighter (y > 0): only its magnitude is compared with the bound.
/// When either alpha is below 255 both are blended over pixelmatch 7's checkerboard background
/// for the pixel at `pixel_index` (row-major index, k = 4 · pixel_index its byte offset):
///     background = (48 + 159 · (k mod 2), 48 + 159 · (⌊k / φ⌋ mod 2), 48 + 159 · (⌊k / φ²⌋ mod 2))
/// with φ = 1.618033988749895 (k mod 2 is 0, so red is always 48), and
///     dr = (r1 a1 − r2 a2 − r_background (a1 − a2)) / 255   (likewise dg, db).
/// Opaque pixels use dr = r1 − r2. Equal pixels give 0.
double yiqColorDelta(const std::uint8_t* first_rgba, const std::uint8_t* second_rgba,
                     std::size_t pixel_index);

/// The bound on yiqColorDelta for threshold t: 35215 · t · t (evaluated in that order).
inline double yiqMaxSquaredDelta(double threshold) { return kYiqMaxDelta * threshold * threshold; }

/// pixelmatch's result on two images of equal size.
struct YiqCount {
  std::uint64_t differing = 0;   ///< pixels with |delta| > 35215 t², not anti-aliasing
  std::uint64_t aa_skipped = 0;  ///< pixels over the bound skipped as anti-aliasing (ignore_aa)
};

/// The pixels that differ by more than `threshold` in YIQ distance:
/// pixelmatch(expected, actual, output, width, height, {threshold, includeAA: !ignore_aa}) of
/// pixelmatch 7.2 with its other options at their defaults. With `diff_image` (an RGB image of the
/// same size) each pixel is drawn as in image_compare.hpp's diff image: differing red, skipped
/// anti-aliasing yellow, the rest EXPECTED's faded luminance.
/// The anti-aliasing test is isAntialiased()'s with pixelmatch 7.2's brightness difference
/// (0.29889531 dr + 0.58662247 dg + 0.11448223 db, translucent pixels blended as in yiqColorDelta
/// over the centre pixel's background), for either image.
/// Preconditions: same size, consistent images (any channel counts: read as RGBA), threshold in
/// [0, 1]; checked with DQANIM_ASSERT. Runs on two threads for large images.
YiqCount countYiqDifferences(const Image& expected, const Image& actual, double threshold,
                             bool ignore_aa, Image* diff_image = nullptr);

/// The side of SSIM's square window (pixels).
inline constexpr int kSsimWindow = 8;
/// SSIM's constants: C1 = (K1 L)², C2 = (K2 L)².
inline constexpr double kSsimK1 = 0.01;
inline constexpr double kSsimK2 = 0.03;
inline constexpr double kSsimL = 255.0;

/// The mean SSIM of two images of equal size (the definition in the file comment). 1 for two
/// images without pixels.
/// Preconditions: same size, consistent images; checked with DQANIM_ASSERT.
double meanSsim(const Image& expected, const Image& actual);

/// An SSIM for messages and the diff report: 6 decimals, printf's "%.6f" ("0.995476",
/// "1.000000"), so that 0.999999 does not print as 1 the way a rounded number would.
std::string formatSsim(double ssim);

}  // namespace dqanim::image
