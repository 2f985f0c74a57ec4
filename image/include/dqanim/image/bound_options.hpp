#pragma once
/// \file
/// The bounds of an image comparison as users write them: the options of `dqanim diff`
/// (--metric, --max-delta, --mean-delta, --max-pixels, --threshold, --min-ssim, --ignore-aa),
/// which golden manifests take too, per entry (preview/golden_manifest.hpp). One reading for both,
/// so that a bound means the same in a manifest as on the command line (docs/diff.md):
///
///   auto bounds = parseBoundOptions({"--threshold", "2", "--max-pixels", "0.25%"});
///   // bounds->options.threshold == 2, bounds->options.max_pixels->toString() == "0.25%"
///
/// The command line binds the same fields to its own parser (BoundArguments) and validates them
/// with compareOptions(); parseBoundOptions() reads words the way that parser does, with its
/// messages, so that a manifest entry and `dqanim diff` refuse the same values in the same words.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image_compare.hpp"

namespace dqanim::image {

/// The largest --max-delta and --mean-delta: a channel delta of 8-bit images.
inline constexpr int kMaxChannelDelta = 255;

/// The bound options as typed, before they are checked against each other (compareOptions()).
struct BoundArguments {
  std::optional<int> max_delta;
  std::optional<double> mean_delta;
  std::string max_pixels;           ///< "N" or "P%", empty when not given
  std::optional<double> threshold;  ///< a whole number 0-255 (delta, ssim) or 0-1 (yiq)
  bool ignore_aa = false;
  std::string metric = "delta";
  std::optional<double> min_ssim;
};

/// CompareOptions from the arguments. Errors name the option: an unknown metric (with a
/// did-you-mean), a threshold outside the metric's range ("--threshold 2: under --metric yiq the
/// threshold is a YIQ colour distance from 0 to 1 …"), --min-ssim without --metric ssim or
/// outside [-1, 1], a bad --max-pixels.
Result<CompareOptions> compareOptions(const BoundArguments& args);

/// parseBoundOptions()'s result.
struct ParsedBoundOptions {
  CompareOptions options;
  /// The values of the `text_options` given (e.g. a manifest's "--size" → "160x120").
  std::map<std::string, std::string> text;
  /// The bound options as given, in their order, e.g. "--threshold 2 --max-pixels 0.25%"; empty
  /// when none is given (an exact comparison).
  std::string bounds_text;
};

/// Reads option words, e.g. {"--threshold", "2", "--max-pixels", "0.25%"}: the bound options, each
/// at most once (--ignore-aa may repeat), a value as the word after its option; and
/// `text_options` (such as "--size"), each taking one text value, returned by name. Then
/// compareOptions(). Numbers are read as `dqanim diff` reads them: integers in C's notation
/// (base prefixes 0x and 0 included), decimals as strtod() does (inf and nan included).
///
/// Errors, in the order they are found (the first only): a word "--x" that is no option, with a
/// did-you-mean ("unknown option --treshold (did you mean --threshold?)"); an option at the end
/// without its value ("--threshold: 1 required FLOAT missing"); per option in the order above
/// (text options first): a value outside its range ("--max-delta: Value 300 not in range 0 to
/// 255"), an option given twice ("--threshold: At Most 1 required but received 2"), a value
/// that is no number ("Could not convert: --threshold = abc"); words that are no option nor a
/// value ("The following argument was not expected: foo"); then compareOptions()'s.
Result<ParsedBoundOptions> parseBoundOptions(const std::vector<std::string>& words,
                                             const std::vector<std::string>& text_options = {});

}  // namespace dqanim::image
