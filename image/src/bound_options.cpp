// The bounds of an image comparison as options (see bound_options.hpp).
#include "dqanim/image/bound_options.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "dqanim/common/message_text.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/suggest.hpp"

namespace dqanim::image {
namespace {

/// The metric named by --metric: "delta", "yiq" or "ssim".
Result<Metric> parseMetric(const std::string& name) {
  for (const Metric metric : {Metric::kDelta, Metric::kYiq, Metric::kSsim}) {
    if (name == metricName(metric)) return metric;
  }
  std::string message = "--metric: unknown metric " + quotedName(name);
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
Result<void> applyThreshold(double threshold, CompareOptions& options) {
  const std::string given = "--threshold " + formatSignificant(threshold, 6) + ": ";
  if (options.metric == Metric::kYiq) {
    if (!(threshold >= 0.0 && threshold <= 1.0)) {
      return Error{given +
                   "under --metric yiq the threshold is a YIQ colour distance from 0 to 1 "
                   "(pixelmatch's threshold; default 0.1)"};
    }
    options.yiq_threshold = threshold;
    return {};
  }
  if (!(threshold >= 0.0 && threshold <= 255.0) || threshold != std::floor(threshold)) {
    return Error{given + "under --metric " + metricName(options.metric) +
                 " the threshold is a whole channel delta from 0 to 255"};
  }
  options.threshold = static_cast<int>(threshold);
  return {};
}

// ---------------------------------------------------------------------------------------------
// Option words, read as the command line's parser (CLI11) reads `dqanim diff`'s options.

enum class ValueType { kNone, kInt, kFloat, kText };

/// An option of the words: its value's type and, for --max-delta and --mean-delta, the range.
struct OptionSpec {
  std::string name;
  ValueType type;
  bool ranged = false;
};

/// The bound options in the order their values are judged (that of `dqanim diff`'s options).
const std::vector<OptionSpec>& boundSpecs() {
  static const std::vector<OptionSpec> kSpecs = {
      {"--max-delta", ValueType::kInt, true},    {"--mean-delta", ValueType::kFloat, true},
      {"--max-pixels", ValueType::kText, false}, {"--threshold", ValueType::kFloat, false},
      {"--metric", ValueType::kText, false},     {"--min-ssim", ValueType::kFloat, false},
      {"--ignore-aa", ValueType::kNone, false}};
  return kSpecs;
}

/// An integer as C reads it (strtoll, base 0: 0x1f and 017 too), the whole word.
std::optional<int> intValue(const std::string& word) {
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(word.c_str(), &end, 0);
  if (end != word.c_str() + word.size() || errno == ERANGE || value != static_cast<int>(value)) {
    return std::nullopt;
  }
  return static_cast<int>(value);
}

/// A decimal as strtold reads it (inf and nan too; out of range: ±inf or 0), the whole word.
std::optional<double> floatValue(const std::string& word) {
  char* end = nullptr;
  const long double value = std::strtold(word.c_str(), &end);
  if (end != word.c_str() + word.size()) return std::nullopt;
  return static_cast<double>(value);
}

/// "1 required FLOAT missing": the value's type as the message names it.
std::string typeName(const OptionSpec& spec) {
  const std::string range = " in [0 - " + std::to_string(kMaxChannelDelta) + "]";
  switch (spec.type) {
    case ValueType::kInt:
      return spec.ranged ? "INT:INT" + range : "INT";
    case ValueType::kFloat:
      return spec.ranged ? "FLOAT:FLOAT" + range : "FLOAT";
    default:
      return "TEXT";
  }
}

/// "--max-delta: Value 300 not in range 0 to 255" unless the value is in the option's range.
Result<void> checkRange(const OptionSpec& spec, const std::string& value) {
  bool in_range = false;
  std::string range;
  if (spec.type == ValueType::kInt) {
    const auto v = intValue(value);
    in_range = v && *v >= 0 && *v <= kMaxChannelDelta;
    range = "0 to " + std::to_string(kMaxChannelDelta);
  } else {
    const auto v = floatValue(value);
    in_range = v && !(*v < 0.0 || *v > kMaxChannelDelta);  // NaN passes, as on the command line
    range = std::to_string(0.0) + " to " + std::to_string(double{kMaxChannelDelta});
  }
  if (in_range) return {};
  return Error{spec.name + ": Value " + nameForMessage(value) + " not in range " + range};
}

/// The words split into each option's values (in the words' order) and the words left over.
struct SplitWords {
  std::map<std::string, std::vector<std::string>> values;
  std::vector<std::string> extras;
  std::vector<std::string> bound_words;
};

Result<SplitWords> splitWords(const std::vector<std::string>& words,
                              const std::vector<OptionSpec>& specs) {
  std::vector<std::string> names;
  for (const OptionSpec& spec : specs) names.push_back(spec.name);
  for (const std::string& word : words) {
    if (word.rfind("--", 0) != 0 || std::find(names.begin(), names.end(), word) != names.end()) {
      continue;
    }
    std::string message = "unknown option " + nameForMessage(word);
    if (auto near = closestMatch(word, names)) message += " (did you mean " + *near + "?)";
    return Error{message};
  }
  SplitWords split;
  for (std::size_t k = 0; k < words.size(); ++k) {
    const auto spec = std::find_if(specs.begin(), specs.end(),
                                   [&](const OptionSpec& s) { return s.name == words[k]; });
    if (spec == specs.end()) {
      split.extras.push_back(words[k]);
      continue;
    }
    const bool bound = std::any_of(boundSpecs().begin(), boundSpecs().end(),
                                   [&](const OptionSpec& s) { return s.name == spec->name; });
    if (bound) split.bound_words.push_back(words[k]);
    if (spec->type == ValueType::kNone) {
      split.values[spec->name].push_back("");
      continue;
    }
    if (k + 1 == words.size()) {
      return Error{spec->name + ": 1 required " + typeName(*spec) + " missing"};
    }
    split.values[spec->name].push_back(words[++k]);
    if (bound) split.bound_words.push_back(words[k]);
  }
  return split;
}

/// One option's value: its range, once, its type. Nothing when the option is not given.
Result<std::optional<std::string>> singleValue(const OptionSpec& spec, const SplitWords& split) {
  const auto it = split.values.find(spec.name);
  if (it == split.values.end()) return std::optional<std::string>();
  const std::vector<std::string>& values = it->second;
  if (spec.ranged) {
    for (const std::string& value : values) {
      if (auto ok = checkRange(spec, value); !ok) return ok.error();
    }
  }
  if (spec.type == ValueType::kNone) return std::optional<std::string>("");
  if (values.size() > 1) {
    return Error{spec.name + ": At Most 1 required but received " + std::to_string(values.size())};
  }
  const bool number = spec.type == ValueType::kInt
                          ? intValue(values[0]).has_value()
                          : spec.type != ValueType::kFloat || floatValue(values[0]).has_value();
  if (!number) return Error{"Could not convert: " + spec.name + " = " + nameForMessage(values[0])};
  return std::optional<std::string>(values[0]);
}

/// The bound arguments of the split words (each judged by singleValue()).
Result<BoundArguments> boundArguments(const SplitWords& split) {
  BoundArguments args;
  for (const OptionSpec& spec : boundSpecs()) {
    auto value = singleValue(spec, split);
    if (!value) return value.error();
    if (!*value) continue;
    const std::string& v = **value;
    if (spec.name == "--max-delta") args.max_delta = intValue(v);
    if (spec.name == "--mean-delta") args.mean_delta = floatValue(v);
    if (spec.name == "--max-pixels") args.max_pixels = v;
    if (spec.name == "--threshold") args.threshold = floatValue(v);
    if (spec.name == "--metric") args.metric = v;
    if (spec.name == "--min-ssim") args.min_ssim = floatValue(v);
    if (spec.name == "--ignore-aa") args.ignore_aa = true;
  }
  return args;
}

/// "The following argument was not expected: foo"; several are listed last first, as the
/// command line's parser lists them.
Error unexpected(const std::vector<std::string>& extras) {
  std::string message = extras.size() == 1 ? "The following argument was not expected:"
                                           : "The following arguments were not expected:";
  for (auto it = extras.rbegin(); it != extras.rend(); ++it) message += " " + nameForMessage(*it);
  return Error{message};
}

}  // namespace

Result<CompareOptions> compareOptions(const BoundArguments& args) {
  CompareOptions options;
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
    if (options.metric != Metric::kSsim) {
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
    auto bound = PixelCountBound::parse(args.max_pixels);
    if (!bound) return Error{"--max-pixels: " + bound.error().message};
    options.max_pixels = *bound;
  }
  return options;
}

Result<ParsedBoundOptions> parseBoundOptions(const std::vector<std::string>& words,
                                             const std::vector<std::string>& text_options) {
  std::vector<OptionSpec> specs;
  for (const std::string& name : text_options) specs.push_back({name, ValueType::kText});
  specs.insert(specs.end(), boundSpecs().begin(), boundSpecs().end());
  auto split = splitWords(words, specs);
  if (!split) return split.error();
  ParsedBoundOptions parsed;
  for (const std::string& name : text_options) {
    auto value = singleValue({name, ValueType::kText}, *split);
    if (!value) return value.error();
    if (*value) parsed.text[name] = **value;
  }
  auto args = boundArguments(*split);
  if (!args) return args.error();
  if (!split->extras.empty()) return unexpected(split->extras);
  auto options = compareOptions(*args);
  if (!options) return options.error();
  parsed.options = *options;
  for (const std::string& word : split->bound_words) {
    if (!parsed.bounds_text.empty()) parsed.bounds_text += ' ';
    parsed.bounds_text += word;
  }
  return parsed;
}

}  // namespace dqanim::image
