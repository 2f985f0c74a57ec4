// The bound options of image comparisons (see compare_options.hpp).
#include "cli/compare_options.hpp"

#include <cmath>

#include "dqanim/common/number_format.hpp"
#include "dqanim/common/suggest.hpp"

namespace dqanim::cli {
namespace {

/// The metric named by --metric: "delta", "yiq" or "ssim".
Result<image::Metric> parseMetric(const std::string& name) {
  for (const image::Metric metric :
       {image::Metric::kDelta, image::Metric::kYiq, image::Metric::kSsim}) {
    if (name == image::metricName(metric)) return metric;
  }
  std::string message = "--metric: unknown metric \"" + name + "\"";
  if (auto near = closestMatch(name, {"delta", "yiq", "ssim"})) {
    message += " (did you mean ";
    message += *near;
    message += "?)";
  }
  message += "; expected delta, yiq or ssim";
  return Error{message};
}

/// The metric's reading of --threshold: a whole channel delta 0-255 (delta, ssim) or pixelmatch's
/// YIQ threshold 0-1 (yiq).
Result<void> applyThreshold(double threshold, image::CompareOptions& options) {
  const std::string given = "--threshold " + formatSignificant(threshold, 6) + ": ";
  if (options.metric == image::Metric::kYiq) {
    if (!(threshold >= 0.0 && threshold <= 1.0)) {
      return Error{given +
                   "under --metric yiq the threshold is a YIQ colour distance from 0 to 1 "
                   "(pixelmatch's threshold; default 0.1)"};
    }
    options.yiq_threshold = threshold;
    return {};
  }
  if (!(threshold >= 0.0 && threshold <= 255.0) || threshold != std::floor(threshold)) {
    return Error{given + "under --metric " + image::metricName(options.metric) +
                 " the threshold is a whole channel delta from 0 to 255"};
  }
  options.threshold = static_cast<int>(threshold);
  return {};
}

}  // namespace

void addBoundOptions(CLI::App& app, BoundArguments& args) {
  app.add_option("--max-delta", args.max_delta, "largest allowed per-pixel delta (0-255)")
      ->check(CLI::Range(0, 255));
  app.add_option("--mean-delta", args.mean_delta, "largest allowed mean delta (0-255)")
      ->check(CLI::Range(0.0, 255.0));
  app.add_option("--max-pixels", args.max_pixels,
                 "most pixels allowed over the threshold: a count N or a percentage P%");
  app.add_option("--threshold", args.threshold,
                 "a pixel differs above this: channel delta 0-255 (default 0), or with "
                 "--metric yiq YIQ distance 0-1 (default 0.1)");
  app.add_option("--metric", args.metric,
                 "what decides a pixel or an image differs: delta (default), yiq or ssim");
  app.add_option("--min-ssim", args.min_ssim,
                 "with --metric ssim: smallest allowed mean SSIM (-1 to 1, default 0.99)");
  app.add_flag("--ignore-aa", args.ignore_aa,
               "skip pixels that differ only because an anti-aliased edge moved");
}

Result<image::CompareOptions> compareOptions(const BoundArguments& args) {
  image::CompareOptions options;
  options.max_delta = args.max_delta;
  options.mean_delta = args.mean_delta;
  options.ignore_aa = args.ignore_aa;
  auto metric = parseMetric(args.metric);
  if (!metric) return metric.error();
  options.metric = *metric;
  if (args.threshold) {
    if (auto ok = applyThreshold(*args.threshold, options); !ok) return ok.error();
  }
  if (args.min_ssim) {
    if (options.metric != image::Metric::kSsim) {
      return Error{
          "--min-ssim: bounds the mean SSIM, which only --metric ssim computes (add "
          "--metric ssim)"};
    }
    if (!(*args.min_ssim >= -1.0 && *args.min_ssim <= 1.0)) {
      return Error{"--min-ssim " + formatSignificant(*args.min_ssim, 6) +
                   ": the mean SSIM lies between -1 and 1"};
    }
    options.min_ssim = args.min_ssim;
  }
  if (!args.max_pixels.empty()) {
    auto bound = image::PixelCountBound::parse(args.max_pixels);
    if (!bound) return Error{"--max-pixels: " + bound.error().message};
    options.max_pixels = *bound;
  }
  return options;
}

}  // namespace dqanim::cli
