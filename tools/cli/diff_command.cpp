// `dqanim diff EXPECTED ACTUAL`: compares rendered PNG frames with golden images (docs/diff.md).
// The comparison itself is dqanim::image::compareImages / compareDirectories (image/), the same
// code dqanim's own golden tests use; this file parses options and prints.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.hpp"
#include "cli/compare_options.hpp"
#include "cli/comparison_output.hpp"
#include "cli/scene_support.hpp"
#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/message_text.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/common/suggest.hpp"
#include "dqanim/common/undoable_writes.hpp"
#include "dqanim/image/diff_report.hpp"
#include "dqanim/image/image_compare.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/preview/comparison_json.hpp"

namespace dqanim::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct DiffArguments {
  std::string expected;
  std::string actual;
  image::BoundArguments bounds;
  std::string diff_output;    // empty when not given
  std::string report_output;  // empty when not given
  bool json = false;
  bool verbose = false;  // directories: a line for every frame, not only the failing ones
};

constexpr const char* kDiffDescription =
    "Compare rendered PNG frames with expected (golden) ones.\n"
    "\n"
    "EXPECTED and ACTUAL are two PNG files or two directories; directories are matched by file\n"
    "name (*.png directly inside, hidden files ignored) and a frame missing from ACTUAL or extra\n"
    "in it is a failure that names the file.\n"
    "\n"
    "Per-pixel delta: both images are read as RGBA (grey and RGB get alpha 255); the delta of a\n"
    "pixel is the largest absolute difference of its R, G, B and A values, in 0-255 units\n"
    "(delta 1 = one step of one 8-bit channel). Per image dqanim reports: max delta (and where it\n"
    "first occurs), mean delta over all pixels, the number and percentage of pixels whose delta\n"
    "exceeds the threshold, PSNR in dB (inf when identical) and, with --ignore-aa, the number of\n"
    "anti-aliasing pixels skipped. Images of different sizes always fail.\n"
    "\n"
    "Bounds: each bound you give is checked; a bound you do not give is not. With no bound at\n"
    "all the comparison is exact: any difference fails.\n"
    "  --max-delta D    fail when some pixel's delta exceeds D\n"
    "  --mean-delta M   fail when the mean delta exceeds M (e.g. 0.5)\n"
    "  --threshold T    a pixel counts as different when its delta exceeds T (default 0;\n"
    "                   under --metric yiq a YIQ threshold 0-1, default 0.1);\n"
    "                   giving T alone allows no such pixel\n"
    "  --max-pixels N   fail when more than N pixels (or P% of them, e.g. 0.1%) exceed the\n"
    "                   threshold; default 0 when --threshold is given\n"
    "  --ignore-aa      do not count pixels that differ only because an anti-aliased edge moved\n"
    "                   (pixelmatch's detector: a pixel between a darker and a brighter\n"
    "                   neighbour, one of which lies in a flat area in both images); they count\n"
    "                   as delta 0 in every bound\n"
    "\n"
    "Metrics (--metric): what decides that a pixel, or an image, differs.\n"
    "  delta (default)  the channel delta above; --threshold T is a delta 0-255. Every changed\n"
    "                   step of every channel counts: for golden frames of the same renderer.\n"
    "  yiq              pixelmatch's perceptual colour distance (the YIQ difference of\n"
    "                   Kotsarenko and Ramos, 0.5053 dY^2 + 0.299 dI^2 + 0.1957 dQ^2, translucent\n"
    "                   pixels blended over pixelmatch 7's checkerboard): a pixel differs when it\n"
    "                   exceeds 35215*T^2, T = --threshold from 0 to 1 (default 0.1, "
    "pixelmatch's).\n"
    "                   The count is exactly pixelmatch 7.2's for the same images and threshold;\n"
    "                   --ignore-aa is pixelmatch's default (includeAA: false). Fails when more\n"
    "                   than --max-pixels (default 0) pixels differ; --max-delta and --mean-delta\n"
    "                   still bound the raw channel delta. For suites written against pixelmatch\n"
    "                   or odiff, and where colour changes the eye barely sees should pass.\n"
    "  ssim             also the mean SSIM of the luma (0.299 R + 0.587 G + 0.114 B over white),\n"
    "                   8x8 windows, K1 0.01, K2 0.03, L 255: 1 when the luma is the same, lower\n"
    "                   the less alike the local structure. Fails when below --min-ssim S\n"
    "                   (default 0.99); delta bounds given beside it are checked too. For frames\n"
    "                   of another rasterizer or resampled frames, where many pixels move a\n"
    "                   little but the picture keeps its shapes.\n"
    "\n"
    "Limits: at most 268435456 pixels a PNG and 2147483648 bytes a comparison (both images\n"
    "decoded, 8 bytes a pixel of working memory, and the diff image); DQANIM_POLICY=FILE or\n"
    "DQANIM_LIMIT_<NAME>=N raise them (docs/robustness.md, \"Resource policy\").\n"
    "\n"
    "Exit status: 0 within tolerance, 1 different (each failure names the file, the measure and\n"
    "the bound) or standard output not writable, 2 unusable input (missing, unreadable or not a "
    "PNG; a dangling symbolic link or\n"
    "a FIFO where a frame should be; bad options; a --diff or --report that is an input; a diff\n"
    "image or a report that cannot be written). Nothing is written on exit 2.\n"
    "\n"
    "--diff OUT.png writes, when the images differ beyond tolerance, EXPECTED's luminance faded\n"
    "towards white with the pixels over the threshold in red and skipped anti-aliasing pixels\n"
    "in yellow. For directories OUT is a folder that receives one diff image per failing frame,\n"
    "under the frame's name, written after every frame was read. OUT must not be EXPECTED or\n"
    "ACTUAL (nor, for directories, either one's folder or a folder above it): an output never\n"
    "replaces an input.\n"
    "\n"
    "--report DIR writes an HTML page for a person to look at, DIR/index.html, with the images it\n"
    "shows in DIR/images (self-contained: no network). Its table lists every image worst first\n"
    "(missing and extra files, then failing before passing frames: sizes that differ, then under\n"
    "--metric ssim the lowest SSIM, then the most pixels over the threshold, the largest max\n"
    "delta); each failing row links to the frame's section: expected, actual and diff image side\n"
    "by side, a slider and a button between expected and actual, the measures and the bounds.\n"
    "Written after the comparison, also when everything passes; DIR must not be EXPECTED or\n"
    "ACTUAL nor a folder above either.\n"
    "\n"
    "--json prints one JSON object on stdout instead of text. Keys: result (\"pass\",\n"
    "\"different\" or \"error\"), exit_code, expected, actual, mode (\"file\" or \"directory\"),\n"
    "error (only with result \"error\"), options {max_delta, mean_delta, max_pixels, threshold,\n"
    "ignore_aa, exact, metric, min_ssim}, images [{name, expected, actual, result,\n"
    "size_mismatch, expected_size, actual_size, max_delta, max_delta_x, max_delta_y, mean_delta,\n"
    "pixels_over_threshold, percent_over_threshold, threshold, psnr (null when identical),\n"
    "differing_pixels, aa_pixels_skipped, ssim (--metric ssim only), failures, diff_image}],\n"
    "missing, extra, failures, report (the page written, or null). See docs/diff.md.\n"
    "\n"
    "Examples:\n"
    "  dqanim diff golden/ out/\n"
    "      every frame must be identical\n"
    "  dqanim diff golden/ out/ --max-delta 24 --threshold 4 --max-pixels 0.1% --diff diffs/\n"
    "      no pixel may differ by more than 24, at most 0.1% of pixels by more than 4; diff\n"
    "      images of failing frames go to diffs/\n"
    "  dqanim diff golden.png out.png --metric yiq --ignore-aa --max-pixels 20\n"
    "      pixelmatch's verdict at its default threshold 0.1, allowing 20 differing pixels\n"
    "  dqanim diff golden/ out/ --metric ssim --min-ssim 0.995\n"
    "      every frame's mean SSIM at least 0.995\n"
    "  dqanim diff golden/ out/ --threshold 2 --max-pixels 0.25% --report report/\n"
    "      open report/index.html in a browser to see what differs";

/// Prints the outcome (text or JSON) and returns the exit code.
class Reporter {
 public:
  Reporter(const DiffArguments& args, const image::CompareOptions& options)
      : args_(args),
        options_(&options),
        out_(preview::diffDocument(args.expected, args.actual, options)) {}

  void setMode(const char* mode) { out_["mode"] = mode; }

  /// The options once they are parsed and valid (until then the JSON shows none given).
  void setOptions(const image::CompareOptions& options) {
    options_ = &options;
    out_["options"] = preview::compareOptionsJson(options);
  }

  int error(const std::string& message) {
    // Frame names and paths in the message are file names, data: escaped on the terminal.
    std::cerr << "dqanim diff: " << sanitizeForMessage(message) << "\n";
    if (args_.json) {
      out_["result"] = "error";
      out_["exit_code"] = kExitBadInput;
      out_["error"] = message;
      std::cout << out_.dump(2) << "\n";
    }
    return kExitBadInput;
  }

  /// One comparison: into the JSON, and as a line unless it passed and `quiet_when_passed`.
  void image(const std::string& name, const fs::path& expected, const fs::path& actual,
             const image::ImageComparison& c, const std::optional<fs::path>& diff_path,
             bool quiet_when_passed = false) {
    out_["images"].push_back(
        preview::comparisonJson(name, expected, actual, c, *options_, diff_path));
    for (const std::string& failure : c.failures) out_["failures"].push_back(name + ": " + failure);
    if (args_.json || (quiet_when_passed && c.passed())) return;
    // A frame's name is a file name, data: escaped and cut in the text (exact in the JSON).
    std::cout << nameForMessage(name) << ": " << (c.passed() ? "ok" : "DIFFERENT") << " ("
              << measuresText(c, *options_) << ")\n";
    for (const std::string& failure : c.failures) std::cout << "  " << failure << "\n";
    if (diff_path) std::cout << "  diff image: " << sanitizeForMessage(diff_path->string()) << "\n";
  }

  void missing(const std::string& name) {
    out_["missing"].push_back(name);
    const std::string where = ": missing: in " + args_.expected + " but not in " + args_.actual;
    out_["failures"].push_back(name + where);
    if (!args_.json) std::cout << nameForMessage(name) << sanitizeForMessage(where) << "\n";
  }

  void extra(const std::string& name) {
    out_["extra"].push_back(name);
    const std::string where = ": extra: in " + args_.actual + " but not in " + args_.expected;
    out_["failures"].push_back(name + where);
    if (!args_.json) std::cout << nameForMessage(name) << sanitizeForMessage(where) << "\n";
  }

  /// The --report page was written (its index.html): in the JSON, and a line before the summary.
  void reportWritten(const fs::path& index) {
    out_["report"] = index.string();
    report_index_ = index;
  }

  int finish(bool passed, const std::string& summary) {
    const int code = passed ? kExitSuccess : kExitFailure;
    if (args_.json) {
      out_["result"] = passed ? "pass" : "different";
      out_["exit_code"] = code;
      std::cout << out_.dump(2) << "\n";
    } else {
      if (report_index_) std::cout << "report: " << report_index_->string() << "\n";
      std::cout << "dqanim diff: " << summary << "\n";
    }
    return code;
  }

 private:
  const DiffArguments& args_;
  const image::CompareOptions* options_;
  json out_;
  std::optional<fs::path> report_index_;
};

/// Refuses a --diff OUT that would replace or hold an input: for files, OUT is EXPECTED or ACTUAL
/// (by identity: common/output_path.hpp); for directories, OUT cannot be a directory, or it is
/// EXPECTED's or ACTUAL's directory or one above it.
Result<void> diffOutputUsable(const DiffArguments& args, const fs::path& out, bool directories) {
  const std::pair<const char*, const std::string*> inputs[] = {{"EXPECTED", &args.expected},
                                                               {"ACTUAL", &args.actual}};
  for (const auto& [role, path] : inputs) {
    const bool clash = directories ? isSameOrAncestor(out, *path) : sameFile(out, *path);
    if (!clash) continue;
    return Error{"--diff " + out.string() + ": " +
                 (directories ? std::string("is or contains the ") + role + " directory"
                              : std::string("is ") + role) +
                 " (" + *path + "); an output never replaces an input"};
  }
  if (directories) {
    if (auto ok = checkOutputDirectory(out); !ok) {
      return Error{"--diff: " + ok.error().message};
    }
  }
  return {};
}

/// Refuses a --report DIR that is EXPECTED or ACTUAL or a folder above either (writing into it
/// could replace an input), or that cannot be a directory.
Result<void> reportOutputUsable(const DiffArguments& args, const fs::path& dir) {
  const std::pair<const char*, const std::string*> inputs[] = {{"EXPECTED", &args.expected},
                                                               {"ACTUAL", &args.actual}};
  for (const auto& [role, path] : inputs) {
    if (!isSameOrAncestor(dir, *path)) continue;
    std::string message = "--report " + dir.string() + ": is or contains ";
    message += role;
    message += " (" + *path + "); an output never replaces an input";
    return Error{message};
  }
  // DIR/images, where the copies of the failing images go, must not lead into an input's folder
  // (a link to ACTUAL would have them written among its frames).
  const fs::path images = dir / "images";
  for (const auto& [role, path] : inputs) {
    std::error_code ec;
    const fs::path given(*path);
    const fs::path folder = fs::is_directory(given, ec) ? given
                            : given.has_parent_path()   ? given.parent_path()
                                                        : fs::path(".");
    if (!isSameOrAncestor(images, folder)) continue;
    std::string message = "--report " + dir.string() + ": its images folder " + images.string() +
                          " is or contains the folder of ";
    message += role;
    message += " (" + folder.string() + "); an output never replaces an input";
    return Error{message};
  }
  if (!args.diff_output.empty() && sameFile(dir, args.diff_output)) {
    return Error{"--report " + dir.string() + ": is also the --diff output"};
  }
  if (auto ok = checkOutputDirectory(dir); !ok) return Error{"--report: " + ok.error().message};
  return {};
}

/// The bounds as options on the command line ("--threshold 2 --max-pixels 0.25%"), for the
/// report; "none: the comparison is exact" when no bound is given.
std::string boundsText(const image::CompareOptions& o) {
  std::string text;
  auto add = [&text](const std::string& option) {
    if (!text.empty()) text += ' ';
    text += option;
  };
  if (o.metric != image::Metric::kDelta)
    add(std::string("--metric ") + image::metricName(o.metric));
  if (o.max_delta) add("--max-delta " + std::to_string(*o.max_delta));
  if (o.mean_delta) add("--mean-delta " + formatSignificant(*o.mean_delta, 6));
  if (o.metric == image::Metric::kYiq) {
    add("--threshold " + formatSignificant(o.effectiveYiqThreshold(), 6));
  } else if (o.threshold) {
    add("--threshold " + std::to_string(*o.threshold));
  }
  if (o.max_pixels) add("--max-pixels " + o.max_pixels->toString());
  if (o.metric == image::Metric::kSsim) {
    add("--min-ssim " + formatSignificant(o.effectiveMinSsim(), 6));
  }
  if (o.ignore_aa) add("--ignore-aa");
  if (o.exact()) return "none: the comparison is exact (any difference fails)";
  return text;
}

/// The report's frame of an entry: what was compared and under which bounds.
image::DiffReport reportFrame(const DiffArguments& args, const image::CompareOptions& options) {
  image::DiffReport report;
  report.title = "dqanim diff";
  report.metric = options.metric;
  report.description = args.expected + " (expected) vs " + args.actual + " (actual)\nmetric " +
                       image::metricName(options.metric) + "; bounds: " + boundsText(options);
  return report;
}

/// Both files decoded side by side (decoding is most of the time of a comparison); the first
/// error in the order EXPECTED, ACTUAL. An exception on the decoding thread (std::bad_alloc) is
/// rethrown here, after the join.
Result<std::pair<image::Image, image::Image>> decodeBoth(const image::PngFile& expected,
                                                         const image::PngFile& actual,
                                                         const policy::Policy& limits) {
  std::optional<Result<image::Image>> decoded_actual;
  std::exception_ptr decoder_failure;
  std::thread decoder([&] {
    try {
      decoded_actual.emplace(image::decodePng(actual, limits));
    } catch (...) {
      decoder_failure = std::current_exception();
    }
  });
  std::optional<Result<image::Image>> decoded_expected;
  try {
    decoded_expected.emplace(image::decodePng(expected, limits));
  } catch (...) {
    decoder.join();
    throw;
  }
  decoder.join();
  if (decoder_failure) std::rethrow_exception(decoder_failure);
  if (!*decoded_expected) return decoded_expected->error();
  if (!*decoded_actual) return decoded_actual->error();
  return std::pair(std::move(**decoded_expected), std::move(**decoded_actual));
}

/// The folders writing into `path` would create: `path` and those of its parents that do not
/// exist, the deepest last.
std::vector<fs::path> missingFolders(const fs::path& path) {
  std::vector<fs::path> missing;
  for (fs::path p = path; !p.empty(); p = p.parent_path()) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(p, ec))) break;
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  return missing;
}

/// One compared pair of the --report page (no group: a plain comparison).
image::ReportEntry reportEntry(const std::string& name, const fs::path& expected,
                               const fs::path& actual, const image::ImageComparison& comparison,
                               const std::optional<fs::path>& diff_path,
                               const std::string& bounds) {
  image::ReportEntry entry;
  entry.name = name;
  entry.expected_path = expected;
  entry.actual_path = actual;
  entry.comparison = comparison;
  entry.diff_path = diff_path;
  entry.bounds = bounds;
  return entry;
}

/// Writes the --report page, or returns the error (the page then left nothing behind).
Result<void> writeReport(Reporter& report, const DiffArguments& args, image::DiffReport page) {
  const fs::path dir(args.report_output);
  if (auto ok = image::writeDiffReport(dir, page, commandPolicy()); !ok) return ok.error();
  report.reportWritten(dir / "index.html");
  return {};
}

int runDirectories(const DiffArguments& args, const image::CompareOptions& options,
                   Reporter& report, const std::optional<fs::path>& diff_output) {
  report.setMode("directory");
  const std::vector<fs::path> diff_folders =
      diff_output ? missingFolders(*diff_output) : std::vector<fs::path>{};
  auto result = image::compareDirectories(args.expected, args.actual, options, diff_output,
                                          commandPolicy(), interrupted);
  // Nothing is written on exit 2, nor when interrupted: the diff images go again, with the
  // folders made for them.
  const auto drop_diff_images = [&] {
    std::error_code ec;
    for (const image::FrameComparison& frame : result->frames) {
      if (frame.diff_path) fs::remove(*frame.diff_path, ec);
    }
    for (auto it = diff_folders.rbegin(); it != diff_folders.rend(); ++it) fs::remove(*it, ec);
  };
  if (interrupted()) {
    // Asked before every pair and before the diff images; a signal while they were written.
    if (result) drop_diff_images();
    return reportInterrupted("nothing written", "diff");
  }
  if (!result) return report.error(result.error().message);
  if (!args.report_output.empty()) {
    image::DiffReport page = reportFrame(args, options);
    page.diff_options = options;  // the diff images of failing frames, made one pair at a time
    const std::string bounds = boundsText(options);
    for (const image::FrameComparison& frame : result->frames) {
      page.entries.push_back(reportEntry(frame.name, frame.expected_path, frame.actual_path,
                                         frame.comparison, frame.diff_path, bounds));
    }
    for (const std::string& name : result->missing) page.missing.push_back({"", name});
    for (const std::string& name : result->extra) page.extra.push_back({"", name});
    if (auto ok = writeReport(report, args, std::move(page)); !ok) {
      drop_diff_images();
      return report.error(ok.error().message);
    }
  }
  for (const image::FrameComparison& frame : result->frames) {
    // A folder of 120 frames prints its failing frames and the summary, unless --verbose.
    report.image(frame.name, frame.expected_path, frame.actual_path, frame.comparison,
                 frame.diff_path, !args.verbose);
  }
  for (const std::string& name : result->missing) report.missing(name);
  for (const std::string& name : result->extra) report.extra(name);
  std::string summary = args.expected + " vs " + args.actual + ": " +
                        std::to_string(result->failedFrames()) + " of " +
                        countText(result->frames.size(), "frame") +
                        (result->failedFrames() == 1 ? " differs" : " differ");
  if (!result->missing.empty())
    summary += ", " + std::to_string(result->missing.size()) + " missing";
  if (!result->extra.empty()) summary += ", " + std::to_string(result->extra.size()) + " extra";
  summary += result->passed() ? " — within tolerance" : " — DIFFERENT";
  return report.finish(result->passed(), summary);
}

int runFiles(const DiffArguments& args, const image::CompareOptions& options, Reporter& report,
             const std::optional<fs::path>& diff_output) {
  report.setMode("file");
  const fs::path expected(args.expected), actual(args.actual);
  const policy::Policy& limits = commandPolicy();
  const bool make_diff = diff_output || !args.report_output.empty();
  const image::DiffImageRequest request =
      make_diff ? image::DiffImageRequest::kMake : image::DiffImageRequest::kNone;
  auto expected_file = image::openPng(expected, limits);
  if (!expected_file) return report.error(expected_file.error().message);
  auto actual_file = image::openPng(actual, limits);
  if (!actual_file) return report.error(actual_file.error().message);
  if (auto ok = image::checkComparisonMemory(*expected_file, *actual_file, request, limits); !ok) {
    return report.error(ok.error().message);
  }
  auto images = decodeBoth(*expected_file, *actual_file, limits);
  if (!images) return report.error(images.error().message);
  const image::Image& expected_image = images->first;
  const image::Image& actual_image = images->second;
  image::ImageComparison comparison =
      image::compareImages(expected_image, actual_image, options, request);
  if (interrupted()) return reportInterrupted("nothing written", "diff");
  std::optional<fs::path> written;
  UndoableWrites writes;  // a --report that fails puts an earlier --diff file back
  if (diff_output && !comparison.passed() && comparison.diff_image) {
    auto bytes = image::encodePng(*comparison.diff_image);
    if (!bytes) return report.error(bytes.error().message);
    if (auto removed = removeStaleTemporariesOf(*diff_output); !removed) {
      return report.error(removed.error().message);
    }
    if (auto ok = writes.write(*diff_output, *bytes); !ok) return report.error(ok.error().message);
    written = diff_output;
  }
  if (!args.report_output.empty()) {
    image::DiffReport page = reportFrame(args, options);
    page.entries.push_back(
        reportEntry(args.actual, expected, actual, comparison, std::nullopt, boundsText(options)));
    if (auto ok = writeReport(report, args, std::move(page)); !ok) {
      return report.error(writes.undo(ok.error()).message);  // nothing is written on exit 2
    }
  }
  writes.commit();
  report.image(args.actual, expected, actual, comparison, written);
  return report.finish(comparison.passed(),
                       args.expected + " vs " + args.actual + ": " +
                           (comparison.passed() ? "within tolerance" : "DIFFERENT"));
}

int runDiff(const DiffArguments& args) {
  const image::CompareOptions given;
  Reporter report(args, given);
  auto parsed = image::compareOptions(args.bounds);
  if (!parsed) return report.error(parsed.error().message);
  const image::CompareOptions& options = *parsed;
  report.setOptions(options);

  std::error_code ec;
  const fs::path expected(args.expected), actual(args.actual);
  const bool expected_is_dir = fs::is_directory(expected, ec);
  const bool actual_is_dir = fs::is_directory(actual, ec);
  if (!fs::exists(expected, ec)) return report.error(args.expected + ": no such file or directory");
  if (!fs::exists(actual, ec)) return report.error(args.actual + ": no such file or directory");
  if (expected_is_dir != actual_is_dir) {
    return report.error("EXPECTED and ACTUAL must both be PNG files or both be directories, but " +
                        (expected_is_dir ? args.expected : args.actual) + " is a directory and " +
                        (expected_is_dir ? args.actual : args.expected) + " is not");
  }
  std::optional<fs::path> diff_output;
  if (!args.diff_output.empty()) diff_output = fs::path(args.diff_output);
  if (diff_output) {
    if (auto usable = diffOutputUsable(args, *diff_output, expected_is_dir); !usable) {
      return report.error(usable.error().message);
    }
  }
  if (!args.report_output.empty()) {
    if (auto usable = reportOutputUsable(args, args.report_output); !usable) {
      return report.error(usable.error().message);
    }
  }
  // SIGINT/SIGTERM: the comparison stops before its next pair or write, nothing is written
  // (what was is removed), and the exit status is 1.
  const InterruptGuard guard;
  if (expected_is_dir) return runDirectories(args, options, report, diff_output);
  return runFiles(args, options, report, diff_output);
}

}  // namespace

void addDiffCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<DiffArguments>();
  CLI::App* sub = app.add_subcommand("diff", kDiffDescription);
  sub->add_option("EXPECTED", args->expected, "golden PNG file or directory of PNG files")
      ->required();
  sub->add_option("ACTUAL", args->actual, "rendered PNG file or directory of PNG files")
      ->required();
  addBoundOptions(*sub, args->bounds);
  sub->add_option("--diff", args->diff_output,
                  "write a diff image (a folder of them for directories) when images differ");
  sub->add_option("--report", args->report_output,
                  "write an HTML report (DIR/index.html and its images) for a person to look at");
  sub->add_flag("--json", args->json, "print the measures as one JSON object on stdout");
  sub->add_flag("--verbose", args->verbose,
                "directories: print a line for every frame, also those within the bounds");
  sub->callback([args, &exit_code] { exit_code = runDiff(*args); });
}

}  // namespace dqanim::cli
