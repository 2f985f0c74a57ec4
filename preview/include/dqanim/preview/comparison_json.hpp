#pragma once
/// \file
/// An image comparison as JSON: the keys of `dqanim diff --json` (docs/diff.md, "--json"), which
/// `dqanim golden check --json` repeats per frame. One copy of the keys for every user: the
/// command line, the golden suite and the Python package (whose diff() returns this object as a
/// dict). Here and not in image/ because the image module has no JSON (docs/layers.txt); the
/// comparison itself is image/image_compare.hpp.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "dqanim/image/image_compare.hpp"

namespace dqanim::preview {

/// One element of `images` in `dqanim diff --json`: name, expected, actual, result,
/// size_mismatch, expected_size, actual_size, max_delta, max_delta_x, max_delta_y, mean_delta,
/// pixels_over_threshold, percent_over_threshold, threshold (the channel delta's, an integer, or
/// under Metric::kYiq the YIQ threshold), psnr (null when identical), differing_pixels,
/// aa_pixels_skipped, ssim (only when computed), failures, diff_image (`diff_path` or null). The
/// measures are null for sizes that differ.
nlohmann::json comparisonJson(const std::string& name, const std::filesystem::path& expected,
                              const std::filesystem::path& actual,
                              const image::ImageComparison& comparison,
                              const image::CompareOptions& options,
                              const std::optional<std::filesystem::path>& diff_path);

/// `options` in `dqanim diff --json`: max_delta, mean_delta, max_pixels ("12" or "0.5%"),
/// threshold (as given: the channel delta, or under kYiq the YIQ threshold), ignore_aa, exact,
/// metric, min_ssim (the bound in effect under kSsim, else null); bounds not given are null.
nlohmann::json compareOptionsJson(const image::CompareOptions& options);

/// The document of `dqanim diff --json` before anything is compared: expected, actual, options
/// (compareOptionsJson()), and empty images, missing, extra and failures, report null; the
/// comparison then adds mode, the images, result and exit_code.
nlohmann::json diffDocument(const std::string& expected, const std::string& actual,
                            const image::CompareOptions& options);

}  // namespace dqanim::preview
