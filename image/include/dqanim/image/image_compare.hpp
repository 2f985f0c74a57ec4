#pragma once
/// \file
/// Comparing rendered images with golden images: the measures, the tolerance check and the diff
/// image behind `dqanim diff` (docs/diff.md) and dqanim's own golden tests.
///
/// Per-pixel delta. Both images are read as RGBA (grey g → (g, g, g, 255); RGB → alpha 255), so
/// an RGB golden and an RGBA rendering with opaque alpha compare equal. The delta of a pixel is
/// the largest absolute difference of its four channels, in 0–255 units:
///     delta(p) = max over c ∈ {R, G, B, A} of |expected_c(p) − actual_c(p)|.
/// Measures over an image of N pixels:
///     max delta              max over p of delta(p) (and the first pixel, in row order, where
///                            it occurs)
///     mean delta             (1/N) Σ_p delta(p)
///     pixels over threshold  #{p : delta(p) > threshold}, and that count as a percentage of N
///     PSNR                   10·log10(255² / MSE) dB with MSE the mean squared channel difference
///                            over R, G, B (and A when either image has alpha); +∞ when identical
///     AA pixels skipped      pixels that differ only because an anti-aliased edge moved (only
///                            with ignore_aa; see isAntialiased)
/// With ignore_aa, a skipped pixel counts as delta 0 in max delta, mean delta and the pixel count;
/// PSNR is always computed on the raw pixels.
///
/// Tolerance: each bound in CompareOptions that is set is checked; a bound that is not set is not
/// checked; when none of max_delta, mean_delta, max_pixels and threshold is set, the comparison is
/// exact (as if max_delta = 0): any difference fails. Setting threshold or max_pixels enables the
/// pixel-count check (threshold defaults to 0, max_pixels to 0 pixels).
///
/// Metrics (CompareOptions::metric, `dqanim diff --metric`): kDelta is all of the above. kYiq
/// replaces the pixel count and the anti-aliasing pixels skipped by pixelmatch 7.2's
/// (countYiqDifferences() in perceptual_metrics.hpp, threshold yiq_threshold, default 0.1) and
/// always checks it (max_pixels default 0); max delta, mean delta, PSNR and differing_pixels are
/// then the raw channel measures (no pixel skipped), and the max_delta / mean_delta bounds apply
/// when set. kSsim adds the mean SSIM (meanSsim()) to the kDelta measures and fails when it is below
/// min_ssim (default kDefaultMinSsim); the delta bounds that are set are checked too, and it is
/// never exact. Precondition: yiq_threshold in [0, 1] (DQANIM_ASSERT).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/image/perceptual_metrics.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::image {

/// A bound on the number of pixels over the threshold: an absolute count or a percentage of the
/// image's pixels.
struct PixelCountBound {
  double value = 0;      ///< pixels, or percent when `percent`
  bool percent = false;  ///< value is a percentage 0–100 of the image's pixels

  /// Parses "N" (a whole number of pixels) or "P%" (a percentage 0–100, e.g. "0.5%").
  /// Errors: empty, not a number, negative, a fractional count, or a percentage above 100.
  static Result<PixelCountBound> parse(const std::string& text);
  /// "12" or "0.5%".
  std::string toString() const;
};

/// What decides whether a pixel differs (`dqanim diff --metric`).
enum class Metric {
  kDelta,  ///< the channel delta (the file comment): the default
  kYiq,    ///< pixelmatch 7.2's YIQ colour distance (perceptual_metrics.hpp)
  kSsim,   ///< channel delta as kDelta, and the mean SSIM bounded by min_ssim
};

/// "delta", "yiq" or "ssim".
const char* metricName(Metric metric);

struct CompareOptions {
  std::optional<int> max_delta = std::nullopt;      ///< fail if max delta > this (0–255)
  std::optional<double> mean_delta = std::nullopt;  ///< fail if mean delta > this (0–255)
  std::optional<PixelCountBound> max_pixels = std::nullopt;  ///< fail if pixels over > this
  std::optional<int> threshold = std::nullopt;  ///< a pixel is over when delta > this (0–255)
  bool ignore_aa = false;                       ///< skip pixels of a moved anti-aliased edge
  Metric metric = Metric::kDelta;
  /// kYiq: a pixel is over when its YIQ distance > 35215 · t² (t in 0–1; kDefaultYiqThreshold
  /// when not set). Unused by the other metrics.
  std::optional<double> yiq_threshold = std::nullopt;
  /// kSsim: fail if the mean SSIM < this (kDefaultMinSsim when not set). Unused otherwise.
  std::optional<double> min_ssim = std::nullopt;

  /// True when the metric is kDelta and no bound is set: the comparison is exact.
  bool exact() const {
    return metric == Metric::kDelta && !max_delta && !mean_delta && !max_pixels && !threshold;
  }
  /// The threshold in effect for the channel-delta pixel count: `threshold` or 0.
  int effectiveThreshold() const { return threshold.value_or(0); }
  /// kYiq's threshold in effect: `yiq_threshold` or 0.1.
  double effectiveYiqThreshold() const;
  /// kSsim's bound in effect: `min_ssim` or kDefaultMinSsim.
  double effectiveMinSsim() const;
};

/// The bound on the mean SSIM under Metric::kSsim when none is given. 0.99, from dqanim's golden
/// frames (160×120): rendered by another rasterizer (Mesa softpipe instead of llvmpipe) they keep
/// an SSIM of 0.9998 or more, while one frame of motion (1/120 of the scene) lowers it to
/// 0.92–0.98. SSIM is blind to colour changes that keep the structure: every channel + 5/255
/// gives 0.998–0.9995, blue + 5/255 alone 0.99997 — bound those with the channel delta.
inline constexpr double kDefaultMinSsim = 0.99;

/// The measures of one image pair of equal size (see the file comment for their definitions).
struct ImageMeasures {
  int width = 0;
  int height = 0;
  std::uint64_t pixel_count = 0;
  int max_delta = 0;
  int max_delta_x = -1;  ///< first pixel (row order) with delta == max_delta; -1 when identical
  int max_delta_y = -1;
  double mean_delta = 0;
  std::uint64_t pixels_over_threshold = 0;
  double percent_over_threshold = 0;  ///< 100 · pixels_over_threshold / pixel_count
  double psnr = 0;                    ///< dB; +infinity when the images are identical
  std::uint64_t aa_pixels_skipped = 0;
  std::uint64_t differing_pixels = 0;  ///< pixels with raw delta > 0 (before skipping AA pixels)
  std::optional<double> ssim;          ///< the mean SSIM, computed under Metric::kSsim only
};

/// Whether compareImages should also produce the diff image.
enum class DiffImageRequest { kNone, kMake };

/// The result of comparing one pair of images.
struct ImageComparison {
  bool size_mismatch = false;  ///< the sizes differ: no measures, and one failure that says so
  int expected_width = 0, expected_height = 0;
  int actual_width = 0, actual_height = 0;
  ImageMeasures measures;  ///< valid when !size_mismatch
  /// Why the comparison failed, one sentence per exceeded bound, e.g. "max delta 37 (first at
  /// x=12, y=40) exceeds max-delta 3". Empty when within tolerance.
  std::vector<std::string> failures;
  /// With DiffImageRequest::kMake and equal sizes: an RGB image of the same size showing
  /// EXPECTED's luminance faded towards white (v = 255 − 0.3·(255 − Y)), with the pixels whose
  /// delta exceeds the threshold (0 when not set) in red (255, 0, 0) and the skipped
  /// anti-aliasing pixels in yellow (255, 255, 0).
  std::optional<Image> diff_image;

  bool passed() const { return failures.empty(); }
};

/// Compares ACTUAL with EXPECTED under `options`: measures, verdict and, on request, the diff
/// image. Deterministic and pure (no I/O).
///
/// Sizes that differ give size_mismatch and the failure "size differs: expected W×H, actual
/// W×H". Channel counts may differ (both are read as RGBA). Images with zero pixels of equal
/// size pass.
/// Precondition: both images are consistent (pixels.size() == width × height × channels,
/// channels 1, 3 or 4); checked with DQANIM_ASSERT.
ImageComparison compareImages(const Image& expected, const Image& actual,
                              const CompareOptions& options = {},
                              DiffImageRequest diff = DiffImageRequest::kNone);

/// Whether pixel (x, y) of `image` looks like part of an anti-aliased edge that moved between
/// `image` and `other` — pixelmatch's test (after V. Vyšniauskas, "Anti-aliased pixel and
/// intensity slope detector", 2009):
///  1. Among the up to 8 neighbours, compare brightness (YIQ luma Y = 0.29889531 R + 0.58662247 G
///     + 0.11448223 B, RGB blended over white by alpha) with the centre. If more than 2
///     neighbours are exactly as bright (pixels on the image border start with one such
///     neighbour counted), it is not anti-aliasing.
///  2. It needs both a darker and a brighter neighbour; take the darkest and the brightest.
///  3. It is anti-aliasing if the darkest or the brightest neighbour "has many siblings" in both
///     images: 3 or more of its own neighbours have exactly its RGBA value (border pixels again
///     start at one) — i.e. that neighbour sits in a flat area, so the centre is an edge pixel
///     between two flat areas.
/// compareImages with ignore_aa skips a differing pixel when this holds in either direction
/// (isAntialiased(expected, x, y, actual) || isAntialiased(actual, x, y, expected)).
/// Precondition: same size, (x, y) inside.
bool isAntialiased(const Image& image, int x, int y, const Image& other);

/// One frame of a directory comparison.
struct FrameComparison {
  std::string name;  ///< file name, e.g. "frame_0003.png"
  std::filesystem::path expected_path;
  std::filesystem::path actual_path;
  ImageComparison comparison;  ///< diff_image is not kept here (see compareDirectories)
  std::optional<std::filesystem::path> diff_path;  ///< where the diff image was written
};

/// The result of comparing two directories of frames.
struct DirectoryComparison {
  std::vector<FrameComparison> frames;  ///< files present in both, sorted by name
  std::vector<std::string> missing;     ///< in EXPECTED but not in ACTUAL
  std::vector<std::string> extra;       ///< in ACTUAL but not in EXPECTED

  bool passed() const;
  /// Number of frames whose comparison failed.
  std::size_t failedFrames() const;
};

/// The PNG files of a directory, by file name, sorted: regular files (or links to them) directly
/// inside `directory` whose name ends in ".png" (any case) and does not start with "." (hidden
/// files, e.g. the temporaries of an interrupted atomic write, are ignored).
/// Errors: the directory is missing or unreadable; an entry with such a name is not a regular
/// file nor a link to one ("DIR/NAME: is a dangling symbolic link (to TARGET)", "DIR/NAME: is
/// not a regular file (a FIFO)", "… (a directory)", "DIR/NAME: is a symbolic link loop"), so
/// that it is named as what it is instead of counting as missing or extra.
Result<std::vector<std::string>> listPngFiles(const std::filesystem::path& directory);

/// Compares every PNG of `expected_dir` with the file of the same name in `actual_dir`
/// (listPngFiles); missing and extra files are failures of the directory comparison.
/// Every pair is read and compared first; only then, when `diff_dir` is given, it is created if
/// needed and, for every frame that fails (and has equal sizes), the pair is read again and the
/// diff image written there under the frame's file name (atomically). So an unusable file anywhere
/// is reported with nothing written, and a diff image that cannot be written removes the ones
/// written before it (and the folders created for them): an error leaves no output.
/// Images are read one pair at a time (memory stays at one pair plus one diff image).
/// Errors (unusable input): either directory missing or unreadable, EXPECTED has no PNG files,
/// any PNG that cannot be read or decoded (the message names the file), an entry that is not a
/// regular file (listPngFiles()), or a diff image that cannot be written.
/// Every pair is judged by the policy's `diff_bytes` (checkComparisonMemory()) before either image
/// is decoded, and each PNG by its `png_pixels`. `stop` (when given) is asked before each pair
/// and before the diff images: when it says true, the comparison ends with nothing written and
/// the error "interrupted: nothing written" (ErrorKind::kFailure) — SIGINT to `dqanim diff`.
Result<DirectoryComparison> compareDirectories(
    const std::filesystem::path& expected_dir, const std::filesystem::path& actual_dir,
    const CompareOptions& options = {},
    const std::optional<std::filesystem::path>& diff_dir = std::nullopt,
    const policy::Policy& policy = {}, const std::function<bool()>& stop = {});

/// The bytes compareImages() holds for two images of these kinds: both decoded images, and for
/// equal sizes 8 bytes a pixel of working memory (an upper bound: the comparison reads both images
/// in place and SSIM keeps only per-column sums; the bound is that of the RGBA copies the
/// comparison made before, kept so that the limits read as documented) and the RGB diff image
/// when `diff` is kMake. (Decoding a
/// 16-bit grey file briefly needs 3 bytes a pixel more; that is within the working memory.)
std::uint64_t comparisonBytes(const PngInfo& expected, const PngInfo& actual,
                              DiffImageRequest diff);

/// Refuses a comparison of `expected` with `actual` that would hold more than the policy's
/// `diff_bytes` (kind kBadInput): "EXPECTED vs ACTUAL: comparing 16384×16384 RGBA with
/// 16384×16384 RGBA is 4294967296 bytes to compare, above the limit of 2147483648 (diff_bytes);
/// raise it …". Call it before decoding either file.
Result<void> checkComparisonMemory(const PngFile& expected, const PngFile& actual,
                                   DiffImageRequest diff, const policy::Policy& policy);

}  // namespace dqanim::image
