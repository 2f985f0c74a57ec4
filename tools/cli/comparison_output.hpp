#pragma once
/// \file
/// One comparison as text, as `dqanim diff` prints it (docs/diff.md). Its JSON is the library's
/// (preview/comparison_json.hpp), shared with `dqanim golden check --json`.

#include <string>

#include "dqanim/image/image_compare.hpp"

namespace dqanim::cli {

/// "threshold 2" or "YIQ threshold 0.1".
std::string thresholdText(const image::CompareOptions& o);
/// "160×120, max delta 37, mean delta 0.2, 12 pixels (0.06%) over threshold 2, PSNR 41.2 dB".
std::string measuresText(const image::ImageComparison& c, const image::CompareOptions& options);

}  // namespace dqanim::cli
