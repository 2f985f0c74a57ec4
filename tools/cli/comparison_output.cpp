// Comparisons as text and JSON (see comparison_output.hpp).
#include "cli/comparison_output.hpp"

#include <cmath>
#include <cstdio>

#include "dqanim/common/number_format.hpp"

namespace dqanim::cli {

namespace fs = std::filesystem;
using nlohmann::json;

json thresholdJson(const image::CompareOptions& o) {
  if (o.metric == image::Metric::kYiq) return json(o.effectiveYiqThreshold());
  return json(o.effectiveThreshold());
}

std::string thresholdText(const image::CompareOptions& o) {
  if (o.metric == image::Metric::kYiq) {
    return "YIQ threshold " + formatSignificant(o.effectiveYiqThreshold(), 6);
  }
  return "threshold " + std::to_string(o.effectiveThreshold());
}

std::string measuresText(const image::ImageComparison& c, const image::CompareOptions& options) {
  if (c.size_mismatch) {
    return "expected " + std::to_string(c.expected_width) + "×" +
           std::to_string(c.expected_height) + ", actual " + std::to_string(c.actual_width) + "×" +
           std::to_string(c.actual_height);
  }
  const image::ImageMeasures& m = c.measures;
  std::string text =
      std::to_string(m.width) + "×" + std::to_string(m.height) + ", max delta " +
      std::to_string(m.max_delta) + ", mean delta " + formatSignificant(m.mean_delta, 6) + ", " +
      countText(static_cast<std::uint64_t>(m.pixels_over_threshold), "pixel") + " (" +
      formatSignificant(m.percent_over_threshold, 6) + "%) over " + thresholdText(options) +
      ", PSNR " + (std::isinf(m.psnr) ? std::string("inf") : formatSignificant(m.psnr, 6) + " dB");
  if (m.ssim) {
    char ssim[32];
    std::snprintf(ssim, sizeof ssim, "%.6f", *m.ssim);
    text += ", SSIM ";
    text += ssim;
  }
  if (m.aa_pixels_skipped > 0) {
    text += ", " + std::to_string(m.aa_pixels_skipped) + " anti-aliasing pixels skipped";
  }
  return text;
}

json imageJson(const std::string& name, const fs::path& expected, const fs::path& actual,
               const image::ImageComparison& c, const image::CompareOptions& options,
               const std::optional<fs::path>& diff_path) {
  json j;
  j["name"] = name;
  j["expected"] = expected.string();
  j["actual"] = actual.string();
  j["result"] = c.passed() ? "pass" : "different";
  j["size_mismatch"] = c.size_mismatch;
  j["expected_size"] = {c.expected_width, c.expected_height};
  j["actual_size"] = {c.actual_width, c.actual_height};
  const image::ImageMeasures& m = c.measures;
  const bool measured = !c.size_mismatch;
  auto measure = [&](auto value) { return measured ? json(value) : json(nullptr); };
  j["max_delta"] = measure(m.max_delta);
  j["max_delta_x"] = m.max_delta_x >= 0 ? json(m.max_delta_x) : json(nullptr);
  j["max_delta_y"] = m.max_delta_y >= 0 ? json(m.max_delta_y) : json(nullptr);
  j["mean_delta"] = measure(m.mean_delta);
  j["pixels_over_threshold"] = measure(m.pixels_over_threshold);
  j["percent_over_threshold"] = measure(m.percent_over_threshold);
  j["threshold"] = thresholdJson(options);
  j["psnr"] = measure(m.psnr);  // identical images: ∞, written as null
  j["differing_pixels"] = measure(m.differing_pixels);
  j["aa_pixels_skipped"] = measure(m.aa_pixels_skipped);
  if (m.ssim) j["ssim"] = *m.ssim;  // only where computed (--metric ssim)
  j["failures"] = c.failures;
  j["diff_image"] = diff_path ? json(diff_path->string()) : json(nullptr);
  return j;
}

json optionsJson(const image::CompareOptions& o) {
  json j;
  j["max_delta"] = o.max_delta ? json(*o.max_delta) : json(nullptr);
  j["mean_delta"] = o.mean_delta ? json(*o.mean_delta) : json(nullptr);
  j["max_pixels"] = o.max_pixels ? json(o.max_pixels->toString()) : json(nullptr);
  if (o.metric == image::Metric::kYiq) {
    j["threshold"] = o.yiq_threshold ? json(*o.yiq_threshold) : json(nullptr);
  } else {
    j["threshold"] = o.threshold ? json(*o.threshold) : json(nullptr);
  }
  j["ignore_aa"] = o.ignore_aa;
  j["exact"] = o.exact();
  j["metric"] = image::metricName(o.metric);
  j["min_ssim"] = o.metric == image::Metric::kSsim ? json(o.effectiveMinSsim()) : json(nullptr);
  return j;
}

}  // namespace dqanim::cli
