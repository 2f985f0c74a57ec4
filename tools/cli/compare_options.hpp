#pragma once
/// \file
/// The bounds of an image comparison as users write them: the options of `dqanim diff`
/// (--metric, --max-delta, --mean-delta, --max-pixels, --threshold, --min-ssim, --ignore-aa),
/// which golden manifests take too, per entry (golden_manifest.hpp). One parser for both, so a
/// bound means the same in a manifest as on the command line (docs/diff.md).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image_compare.hpp"

namespace dqanim::cli {

/// The bound options as typed (validated by compareOptions()).
struct BoundArguments {
  std::optional<int> max_delta;
  std::optional<double> mean_delta;
  std::string max_pixels;           // "N" or "P%", empty when not given
  std::optional<double> threshold;  // a whole number 0-255 (delta, ssim) or 0-1 (yiq)
  bool ignore_aa = false;
  std::string metric = "delta";
  std::optional<double> min_ssim;
};

/// Adds the bound options to `app`, storing into `args` (which must outlive the parse).
void addBoundOptions(CLI::App& app, BoundArguments& args);

/// CompareOptions from the arguments. Errors name the option: an unknown metric (with a
/// did-you-mean), a threshold outside the metric's range, --min-ssim without --metric ssim or
/// outside [-1, 1], a bad --max-pixels.
Result<image::CompareOptions> compareOptions(const BoundArguments& args);

}  // namespace dqanim::cli
