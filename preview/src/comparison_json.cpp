// Image comparisons as JSON (see comparison_json.hpp).
#include "dqanim/preview/comparison_json.hpp"

namespace dqanim::preview {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// The threshold of the pixel count: the channel delta's (an integer) or, under --metric yiq,
/// the YIQ threshold.
json thresholdJson(const image::CompareOptions& o) {
  if (o.metric == image::Metric::kYiq) return json(o.effectiveYiqThreshold());
  return json(o.effectiveThreshold());
}

}  // namespace

json comparisonJson(const std::string& name, const fs::path& expected, const fs::path& actual,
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

json diffDocument(const std::string& expected, const std::string& actual,
                  const image::CompareOptions& options) {
  json document;
  document["expected"] = expected;
  document["actual"] = actual;
  document["options"] = compareOptionsJson(options);
  document["images"] = json::array();
  document["missing"] = json::array();
  document["extra"] = json::array();
  document["failures"] = json::array();
  document["report"] = nullptr;
  return document;
}

json compareOptionsJson(const image::CompareOptions& o) {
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

}  // namespace dqanim::preview
