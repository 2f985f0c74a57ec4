// Comparisons as text (see comparison_output.hpp).
#include "cli/comparison_output.hpp"

#include <cmath>
#include <cstdio>

#include "dqanim/common/number_format.hpp"

namespace dqanim::cli {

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

}  // namespace dqanim::cli
