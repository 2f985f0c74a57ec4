#include "dqanim/image/image_compare.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <system_error>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/message_text.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/regular_file.hpp"
#include "dqanim/common/undoable_writes.hpp"
#include "dqanim/image/png.hpp"
#include "rgba_view.hpp"

namespace dqanim::image {

namespace {

using detail::antialiasedBy;
using detail::brightnessOverWhite;
using detail::drawDiffPixel;
using detail::RgbaView;
using detail::sameRgba;
using detail::toRgba;

void assertConsistent(const Image& image, const char* message) {
  DQANIM_ASSERT(
      (image.channels == 1 || image.channels == 3 || image.channels == 4) && image.width >= 0 &&
          image.height >= 0 &&
          image.pixels.size() == Image::byteCount(image.width, image.height, image.channels),
      message);
}

/// Brightness difference centre − neighbour over white, exactly 0 when the RGBA values are equal
/// (the channel-delta metric's detector; pixelmatch ≤ 6).
double brightnessDeltaOverWhite(const RgbaView& image, int x, int y, int nx, int ny) {
  const detail::Rgba centre = image.at(x, y);
  const detail::Rgba neighbour = image.at(nx, ny);
  if (sameRgba(centre, neighbour)) return 0.0;
  return brightnessOverWhite(centre) - brightnessOverWhite(neighbour);
}

bool antialiased(const RgbaView& image, int x, int y, const RgbaView& other) {
  return antialiasedBy(image, x, y, other, brightnessDeltaOverWhite);
}

/// A number for messages: up to 6 significant digits, no trailing zeros ("0.5", "12.3457").
std::string formatNumber(double value) { return formatSignificant(value, 6); }

std::string formatPercent(double percent) { return formatNumber(percent) + "%"; }

bool endsWithPngCaseInsensitive(const std::string& name) {
  if (name.size() < 4) return false;
  std::string tail = name.substr(name.size() - 4);
  std::transform(tail.begin(), tail.end(), tail.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return tail == ".png";
}

}  // namespace

const char* metricName(Metric metric) {
  switch (metric) {
    case Metric::kYiq:
      return "yiq";
    case Metric::kSsim:
      return "ssim";
    case Metric::kDelta:
      break;
  }
  return "delta";
}

double CompareOptions::effectiveYiqThreshold() const {
  return yiq_threshold.value_or(kDefaultYiqThreshold);
}

double CompareOptions::effectiveMinSsim() const { return min_ssim.value_or(kDefaultMinSsim); }

Result<PixelCountBound> PixelCountBound::parse(const std::string& text) {
  const std::string what = "invalid pixel bound " + quotedName(text) + ": ";
  if (text.empty()) return Error{what + "expected a pixel count N or a percentage P%"};
  PixelCountBound bound;
  std::string number = text;
  if (number.back() == '%') {
    bound.percent = true;
    number.pop_back();
  }
  double value = 0;
  const char* begin = number.data();
  const char* end = number.data() + number.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (number.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    return Error{what + "expected a pixel count N or a percentage P%, e.g. 10 or 0.5%"};
  }
  if (value < 0) return Error{what + "the bound must not be negative"};
  if (bound.percent && value > 100) return Error{what + "a percentage must be 0–100"};
  if (!bound.percent && value != std::floor(value)) {
    return Error{what + "a pixel count must be a whole number (write P% for a percentage)"};
  }
  bound.value = value;
  return bound;
}

std::string PixelCountBound::toString() const {
  return percent ? formatPercent(value) : formatNumber(value);
}

bool isAntialiased(const Image& image, int x, int y, const Image& other) {
  assertConsistent(image, "dqanim::image::isAntialiased(): the image is inconsistent");
  assertConsistent(other, "dqanim::image::isAntialiased(): the other image is inconsistent");
  DQANIM_ASSERT(image.width == other.width && image.height == other.height,
                "dqanim::image::isAntialiased(): the images differ in size");
  DQANIM_ASSERT(x >= 0 && y >= 0 && x < image.width && y < image.height,
                "dqanim::image::isAntialiased(): the pixel is outside the image");
  return antialiased(toRgba(image), x, y, toRgba(other));
}

namespace {

/// Mean delta, percentage over the threshold and PSNR from the sums of the pixel loop.
void finishMeasures(std::uint64_t delta_sum, std::uint64_t squared_error_sum, int psnr_channels,
                    ImageMeasures& m) {
  if (m.pixel_count > 0) {
    const double n = static_cast<double>(m.pixel_count);
    m.mean_delta = static_cast<double>(delta_sum) / n;
    m.percent_over_threshold = 100.0 * static_cast<double>(m.pixels_over_threshold) / n;
    // PSNR = 10 log10(255² / MSE), MSE over all compared channel values.
    const double mse = static_cast<double>(squared_error_sum) / (n * psnr_channels);
    m.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity()
                        : 10.0 * std::log10(255.0 * 255.0 / mse);
  } else {
    m.psnr = std::numeric_limits<double>::infinity();
  }
}

/// The verdict into result.failures: one sentence per exceeded bound.
void appendVerdict(const CompareOptions& options, int threshold, ImageComparison& result) {
  const ImageMeasures& m = result.measures;
  const std::string where = m.max_delta_x >= 0 ? " (first at x=" + std::to_string(m.max_delta_x) +
                                                     ", y=" + std::to_string(m.max_delta_y) + ")"
                                               : "";
  if (options.exact()) {
    if (m.max_delta > 0) {
      result.failures.push_back(
          "the images differ (exact comparison, no tolerance given): max delta " +
          std::to_string(m.max_delta) + where + ", " +
          countText(static_cast<std::uint64_t>(m.pixels_over_threshold), "pixel") + " (" +
          formatPercent(m.percent_over_threshold) +
          (m.pixels_over_threshold == 1 ? ") differs" : ") differ"));
    }
    return;
  }
  if (options.max_delta && m.max_delta > *options.max_delta) {
    result.failures.push_back("max delta " + std::to_string(m.max_delta) + where +
                              " exceeds max-delta " + std::to_string(*options.max_delta));
  }
  if (options.mean_delta && m.mean_delta > *options.mean_delta) {
    result.failures.push_back("mean delta " + formatNumber(m.mean_delta) + " exceeds mean-delta " +
                              formatNumber(*options.mean_delta));
  }
  const bool yiq = options.metric == Metric::kYiq;
  if (yiq || options.max_pixels || options.threshold) {
    const PixelCountBound bound = options.max_pixels.value_or(PixelCountBound{});
    const bool exceeded = bound.percent
                              ? m.percent_over_threshold > bound.value
                              : static_cast<double>(m.pixels_over_threshold) > bound.value;
    if (exceeded) {
      std::string sentence =
          countText(static_cast<std::uint64_t>(m.pixels_over_threshold), "pixel") + " (" +
          formatPercent(m.percent_over_threshold) +
          (m.pixels_over_threshold == 1 ? ") has" : ") have");
      if (yiq) {
        sentence += " YIQ difference > threshold ";
        sentence += formatNumber(options.effectiveYiqThreshold());
      } else {
        sentence += " delta > threshold ";
        sentence += std::to_string(threshold);
      }
      sentence += ", more than max-pixels ";
      sentence += bound.toString();
      result.failures.push_back(std::move(sentence));
    }
  }
  if (options.metric == Metric::kSsim && m.ssim && *m.ssim < options.effectiveMinSsim()) {
    result.failures.push_back("mean SSIM " + formatSsim(*m.ssim) + " is below min-ssim " +
                              formatNumber(options.effectiveMinSsim()));
  }
}

/// The channel-delta pixel loop: every measure but PSNR's final division into `m`, and the diff
/// image when given. With `ignore_aa` differing anti-aliasing pixels count as delta 0.
void measureChannelDeltas(const RgbaView& a, const RgbaView& b, int threshold, bool ignore_aa,
                          int psnr_channels, Image* diff_image, ImageMeasures& m) {
  std::uint64_t delta_sum = 0;
  std::uint64_t squared_error_sum = 0;
  for (int y = 0; y < a.height; ++y) {
    // Equal pixels add nothing to any measure: only the diff image needs every pixel.
    detail::visitRow(a, b, y, diff_image != nullptr, [&](int x) {
      const detail::Rgba pa = a.at(x, y);
      const detail::Rgba pb = b.at(x, y);
      int delta = 0;
      if (!sameRgba(pa, pb)) {
        for (int c = 0; c < 4; ++c) {
          const int d = std::abs(int{pa[c]} - int{pb[c]});
          delta = std::max(delta, d);
          if (c < psnr_channels) squared_error_sum += static_cast<std::uint64_t>(d * d);
        }
      }
      bool skipped = false;
      if (delta > 0) {
        ++m.differing_pixels;
        if (ignore_aa && (antialiased(a, x, y, b) || antialiased(b, x, y, a))) {
          skipped = true;
          ++m.aa_pixels_skipped;
          delta = 0;
        }
      }
      delta_sum += static_cast<std::uint64_t>(delta);
      if (delta > m.max_delta) {
        m.max_delta = delta;
        m.max_delta_x = x;
        m.max_delta_y = y;
      }
      const bool over = delta > threshold;
      if (over) ++m.pixels_over_threshold;
      if (diff_image) {
        drawDiffPixel(diff_image->pixel(x, y),
                      over      ? detail::DiffPixel::kOver
                      : skipped ? detail::DiffPixel::kAntialiasing
                                : detail::DiffPixel::kSame,
                      pa);
      }
    });
  }
  finishMeasures(delta_sum, squared_error_sum, psnr_channels, m);
}

}  // namespace

ImageComparison compareImages(const Image& expected, const Image& actual,
                              const CompareOptions& options, DiffImageRequest diff) {
  assertConsistent(expected, "dqanim::image::compareImages(): the expected image is inconsistent");
  assertConsistent(actual, "dqanim::image::compareImages(): the actual image is inconsistent");
  DQANIM_ASSERT(options.effectiveYiqThreshold() >= 0.0 && options.effectiveYiqThreshold() <= 1.0,
                "dqanim::image::compareImages(): yiq_threshold is outside [0, 1]");

  ImageComparison result;
  result.expected_width = expected.width;
  result.expected_height = expected.height;
  result.actual_width = actual.width;
  result.actual_height = actual.height;
  if (expected.width != actual.width || expected.height != actual.height) {
    result.size_mismatch = true;
    result.failures.push_back("size differs: expected " +
                              formatImageSize(expected.width, expected.height) + ", actual " +
                              formatImageSize(actual.width, actual.height));
    return result;
  }

  const RgbaView a = toRgba(expected);
  const RgbaView b = toRgba(actual);
  const int width = expected.width, height = expected.height;
  const int threshold = options.effectiveThreshold();
  const bool use_alpha = expected.channels == 4 || actual.channels == 4;
  const int psnr_channels = use_alpha ? 4 : 3;

  ImageMeasures& m = result.measures;
  m.width = width;
  m.height = height;
  m.pixel_count = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);

  if (diff == DiffImageRequest::kMake) result.diff_image = Image(width, height, 3);

  // Under kYiq the channel measures are the raw ones; the pixel count, the skipped anti-aliasing
  // pixels and the diff image are pixelmatch's.
  const bool yiq = options.metric == Metric::kYiq;
  Image* diff_image = result.diff_image ? &*result.diff_image : nullptr;
  measureChannelDeltas(a, b, threshold, options.ignore_aa && !yiq, psnr_channels,
                       yiq ? nullptr : diff_image, m);
  if (yiq) {
    const YiqCount count =
        detail::countYiq(a, b, options.effectiveYiqThreshold(), options.ignore_aa, diff_image);
    m.pixels_over_threshold = count.differing;
    m.aa_pixels_skipped = count.aa_skipped;
    if (m.pixel_count > 0) {
      m.percent_over_threshold =
          100.0 * static_cast<double>(m.pixels_over_threshold) / static_cast<double>(m.pixel_count);
    }
  }
  if (options.metric == Metric::kSsim) m.ssim = detail::meanSsim(a, b);
  appendVerdict(options, threshold, result);
  return result;
}

bool DirectoryComparison::passed() const {
  return missing.empty() && extra.empty() && failedFrames() == 0;
}

std::size_t DirectoryComparison::failedFrames() const {
  return static_cast<std::size_t>(
      std::count_if(frames.begin(), frames.end(),
                    [](const FrameComparison& f) { return !f.comparison.passed(); }));
}

namespace {

/// What the entry `path` (not a regular file, nor a link to one) is, for the message that
/// refuses it: "is a dangling symbolic link (to T)", "is not a regular file (a FIFO)", …
std::string notARegularFile(const std::filesystem::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    struct stat target {};
    if (::stat(path.c_str(), &target) != 0) {
      if (errno == ELOOP) return "is a symbolic link loop";
      std::error_code ec;
      const std::filesystem::path to = std::filesystem::read_symlink(path, ec);
      return "is a dangling symbolic link (to " + (ec ? std::string("?") : to.string()) + ")";
    }
    return "is a symbolic link to " + describeFileType(target.st_mode) + ", not a regular file";
  }
  return "is not a regular file (" + describeFileType(st.st_mode) + ")";
}

/// Writes the diff images of the failing frames of `result` into `diff_dir` (created when
/// missing), reading each failing pair again. All or nothing: after a failure the images written
/// so far and the folders created are removed again.
Result<void> writeDiffImages(DirectoryComparison& result, const CompareOptions& options,
                             const std::filesystem::path& diff_dir, const policy::Policy& policy) {
  // A failure half-way puts the folder back as it was: the diff images this call created go, the
  // ones of an earlier run it replaced come back, the folders it created go.
  UndoableWrites writes;
  writes.willCreate(diff_dir);
  bool started = false;
  for (FrameComparison& frame : result.frames) {
    if (frame.comparison.passed() || frame.comparison.size_mismatch) continue;
    if (!started) {
      started = true;
      std::error_code ec;
      std::filesystem::create_directories(diff_dir, ec);
      if (ec) {
        return writes.undo(
            Error{"cannot create the diff directory " + diff_dir.string() + ": " + ec.message()});
      }
      // The temporaries a killed diff left for the frame names it writes.
      std::set<std::string> names;
      for (const FrameComparison& f : result.frames) names.insert(f.name);
      auto removed = removeStaleAtomicTemporaries(
          diff_dir,
          [&names](const std::string& destination) { return names.contains(destination); });
      if (!removed) return writes.undo(removed.error());
    }
    auto expected = readPng(frame.expected_path, policy);
    if (!expected) return writes.undo(expected.error());
    auto actual = readPng(frame.actual_path, policy);
    if (!actual) return writes.undo(actual.error());
    const ImageComparison again =
        compareImages(*expected, *actual, options, DiffImageRequest::kMake);
    if (!again.diff_image) continue;
    const std::filesystem::path out = diff_dir / frame.name;
    auto bytes = encodePng(*again.diff_image);
    if (!bytes) return writes.undo(bytes.error());
    if (auto ok = writes.write(out, *bytes); !ok) return writes.undo(ok.error());
    frame.diff_path = out;
  }
  writes.commit();
  return {};
}

}  // namespace

Result<std::vector<std::string>> listPngFiles(const std::filesystem::path& directory) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) {
    if (!fs::exists(directory, ec)) return Error{directory.string() + ": no such directory"};
    return Error{directory.string() + ": not a directory"};
  }
  std::vector<std::string> names;
  fs::directory_iterator it(directory, ec);
  if (ec) return Error{directory.string() + ": cannot list the directory: " + ec.message()};
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (name.empty() || name.front() == '.' || !endsWithPngCaseInsensitive(name)) continue;
    std::error_code type_ec;
    if (!it->is_regular_file(type_ec))
      return Error{it->path().string() + ": " + notARegularFile(it->path())};
    names.push_back(name);
  }
  if (ec) return Error{directory.string() + ": cannot list the directory: " + ec.message()};
  std::sort(names.begin(), names.end());
  return names;
}

namespace {
std::string kindText(const PngInfo& info) {
  const char* channels = info.channels == 1 ? "grey" : info.channels == 3 ? "RGB" : "RGBA";
  return formatImageSize(info.width, info.height) + " " + channels;
}
}  // namespace

std::uint64_t comparisonBytes(const PngInfo& expected, const PngInfo& actual,
                              DiffImageRequest diff) {
  std::uint64_t bytes = expected.imageBytes() + actual.imageBytes();
  if (expected.width == actual.width && expected.height == actual.height) {
    const std::uint64_t pixels = std::uint64_t(expected.width) * std::uint64_t(expected.height);
    // Working memory, 8 bytes a pixel: an upper bound (the images are read in place; this is
    // what the RGBA-widened copies needed when the comparison still made them).
    bytes += 8 * pixels;
    if (diff == DiffImageRequest::kMake) bytes += 3 * pixels;  // the RGB diff image
  }
  return bytes;
}

Result<void> checkComparisonMemory(const PngFile& expected, const PngFile& actual,
                                   DiffImageRequest diff, const policy::Policy& policy) {
  const auto ok =
      policy.check(policy::Limit::kDiffBytes, comparisonBytes(expected.info, actual.info, diff),
                   "comparing " + kindText(expected.info) + " with " + kindText(actual.info));
  if (ok) return {};
  return Error{expected.path.string() + " vs " + actual.path.string() + ": " + ok.error().message,
               ErrorKind::kBadInput};
}

Result<DirectoryComparison> compareDirectories(const std::filesystem::path& expected_dir,
                                               const std::filesystem::path& actual_dir,
                                               const CompareOptions& options,
                                               const std::optional<std::filesystem::path>& diff_dir,
                                               const policy::Policy& policy,
                                               const std::function<bool()>& stop) {
  const Error interrupted{"interrupted: nothing written", ErrorKind::kFailure};
  auto expected_names = listPngFiles(expected_dir);
  if (!expected_names) return expected_names.error();
  auto actual_names = listPngFiles(actual_dir);
  if (!actual_names) return actual_names.error();
  if (expected_names->empty()) {
    return Error{expected_dir.string() + ": the directory contains no PNG files to compare"};
  }

  DirectoryComparison result;
  std::set_difference(expected_names->begin(), expected_names->end(), actual_names->begin(),
                      actual_names->end(), std::back_inserter(result.missing));
  std::set_difference(actual_names->begin(), actual_names->end(), expected_names->begin(),
                      expected_names->end(), std::back_inserter(result.extra));
  std::vector<std::string> common;
  std::set_intersection(expected_names->begin(), expected_names->end(), actual_names->begin(),
                        actual_names->end(), std::back_inserter(common));

  // Every pair first, so that an unusable file is reported before anything is written.
  for (const std::string& name : common) {
    if (stop && stop()) return interrupted;
    FrameComparison frame;
    frame.name = name;
    frame.expected_path = expected_dir / name;
    frame.actual_path = actual_dir / name;
    const DiffImageRequest request = diff_dir ? DiffImageRequest::kMake : DiffImageRequest::kNone;
    auto expected_file = openPng(frame.expected_path, policy);
    if (!expected_file) return expected_file.error();
    auto actual_file = openPng(frame.actual_path, policy);
    if (!actual_file) return actual_file.error();
    if (auto ok = checkComparisonMemory(*expected_file, *actual_file, request, policy); !ok) {
      return ok.error();
    }
    auto expected = decodePng(*expected_file, policy);
    if (!expected) return expected.error();
    auto actual = decodePng(*actual_file, policy);
    if (!actual) return actual.error();
    frame.comparison = compareImages(*expected, *actual, options, DiffImageRequest::kNone);
    result.frames.push_back(std::move(frame));
  }
  if (stop && stop()) return interrupted;
  if (diff_dir) {
    if (auto ok = writeDiffImages(result, options, *diff_dir, policy); !ok) return ok.error();
  }
  return result;
}

}  // namespace dqanim::image
