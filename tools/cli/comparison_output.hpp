#pragma once
/// \file
/// One comparison as text and as JSON, as `dqanim diff` prints it and `dqanim golden check`
/// repeats it per frame (docs/diff.md, "JSON output"): one wording and one set of JSON keys for
/// both.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "dqanim/image/image_compare.hpp"

namespace dqanim::cli {

/// The threshold of the pixel count in the JSON: the channel delta's (an integer) or, under
/// --metric yiq, the YIQ threshold.
nlohmann::json thresholdJson(const image::CompareOptions& o);
/// "threshold 2" or "YIQ threshold 0.1".
std::string thresholdText(const image::CompareOptions& o);
/// "160×120, max delta 37, mean delta 0.2, 12 pixels (0.06%) over threshold 2, PSNR 41.2 dB".
std::string measuresText(const image::ImageComparison& c, const image::CompareOptions& options);
/// One element of `images` in `dqanim diff --json`.
nlohmann::json imageJson(const std::string& name, const std::filesystem::path& expected,
                         const std::filesystem::path& actual, const image::ImageComparison& c,
                         const image::CompareOptions& options,
                         const std::optional<std::filesystem::path>& diff_path);
/// `options` in `dqanim diff --json`.
nlohmann::json optionsJson(const image::CompareOptions& o);

}  // namespace dqanim::cli
