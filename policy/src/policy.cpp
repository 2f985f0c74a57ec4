// The resource policy (see policy.hpp).
#include "dqanim/policy/policy.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>

#include "dqanim/common/message_text.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/common/suggest.hpp"

extern char** environ;  // POSIX

namespace dqanim::policy {
namespace {

using nlohmann::json;

/// The largest value a limit takes: 2^63, so that sums of a few limited counts cannot wrap.
constexpr std::uint64_t kLargestValue = std::uint64_t{1} << 63;
/// The largest policy file read (a policy is a few lines).
constexpr std::uintmax_t kMaxPolicyFileBytes = std::uintmax_t{1} << 20;

Error badInput(std::string message) { return Error{std::move(message), ErrorKind::kBadInput}; }

std::string unknownLimit(std::string_view name) {
  std::string text = "unknown limit " + quotedName(name, '\'');
  if (const auto match = closestMatch(name, limitNames())) {
    text += " — did you mean '" + *match + "'?";
  } else {
    text += " (the limits are listed in docs/robustness.md, \"Resource policy\")";
  }
  return text;
}

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// A value for "got …", never longer than about 120 bytes: dump() formats nested values
/// recursively, and 10^5 nested arrays in a policy file overflowed the stack (every command
/// reads the policy). Short arrays of scalars as written, else the kind of value; strings cut
/// at 40 bytes, as the scene parser does.
std::string describeValue(const json& value) {
  constexpr std::size_t kMaxShown = 120;
  if (value.is_string()) return quotedName(value.get_ref<const std::string&>());
  if (value.is_object()) return value.empty() ? "an empty object" : "an object";
  if (value.is_array()) {
    bool scalars = value.size() <= 9;
    for (std::size_t i = 0; scalars && i < value.size(); ++i) scalars = !value[i].is_structured();
    if (scalars) {
      std::string out = "[";
      for (std::size_t i = 0; i < value.size(); ++i)
        out += (i ? ", " : "") + describeValue(value[i]);
      out += "]";
      if (out.size() <= kMaxShown) return out;
    }
    return value.empty() ? "an empty array"
                         : "an array of " + std::to_string(value.size()) +
                               (value.size() == 1 ? " element" : " elements");
  }
  return value.dump();  // null, a boolean or a number
}

/// A JSON number as a limit value (parseLimitValue()'s rules).
Result<std::uint64_t> limitValue(const json& value) {
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    if (v > kLargestValue) return Error{std::to_string(v) + " is above 2^63"};
    return v;
  }
  if (value.is_number_integer()) {
    return Error{"expected a whole number ≥ 0, got " + std::to_string(value.get<std::int64_t>())};
  }
  if (value.is_number_float()) return parseLimitValue(value.dump());
  return Error{"expected a whole number ≥ 0, got " + describeValue(value)};
}

/// Duplicate keys, which nlohmann would let the last one win: the pointer of the first one found
/// (the key each enclosing object was reached by, then the duplicate).
struct DuplicateKeyFinder {
  std::vector<std::set<std::string>> keys;  // per open object: its keys so far
  std::vector<std::string> names;           // per open object: its latest key
  std::string duplicate;

  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) {
      keys.emplace_back();
      names.emplace_back();
    } else if (event == json::parse_event_t::object_end && !keys.empty()) {
      keys.pop_back();
      names.pop_back();
    } else if (event == json::parse_event_t::key && !keys.empty()) {
      const std::string key = parsed.get<std::string>();
      if (!keys.back().insert(key).second && duplicate.empty()) {
        for (std::size_t i = 0; i + 1 < names.size(); ++i) duplicate += "/" + names[i];
        duplicate += "/" + key;
      }
      names.back() = key;
    }
    return true;
  }
};

}  // namespace

std::optional<Limit> limitNamed(std::string_view name) {
  for (const LimitInfo& info : kLimits) {
    if (info.name == name) return info.limit;
  }
  return std::nullopt;
}

std::vector<std::string> limitNames() {
  std::vector<std::string> names;
  for (const LimitInfo& info : kLimits) names.emplace_back(info.name);
  return names;
}

Policy::Policy() {
  for (std::size_t i = 0; i < kLimitCount; ++i) values_[i] = kLimits[i].default_value;
}

Policy& Policy::set(Limit limit, std::uint64_t value) {
  values_[static_cast<std::size_t>(limit)] = value;
  return *this;
}

std::string raiseHint(Limit limit) {
  std::string upper(limitInfo(limit).name);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return "raise it with DQANIM_POLICY or DQANIM_LIMIT_" + upper +
         " (docs/robustness.md, \"Resource policy\")";
}

std::string limitExceeded(Limit limit, std::uint64_t value, std::uint64_t maximum,
                          std::string_view what) {
  const LimitInfo& info = limitInfo(limit);
  const std::string amount = value == UINT64_MAX ? "more than 2^64" : std::to_string(value);
  return std::string(what) + " is " + amount + " " + std::string(info.counts) +
         ", above the limit of " + std::to_string(maximum) + " (" + std::string(info.name) + "); " +
         raiseHint(limit);
}

Result<void> Policy::check(Limit limit, std::uint64_t value, std::string_view what) const {
  if (value <= get(limit)) return {};
  return badInput(limitExceeded(limit, value, get(limit), what));
}

Result<std::uint64_t> parseLimitValue(std::string_view text) {
  const std::string s(text);
  const auto refuse = [&] { return Error{"expected a whole number ≥ 0, got \"" + s + "\""}; };
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front())) || s.front() == '+') {
    return refuse();
  }
  if (s.find_first_not_of("0123456789") == std::string::npos) {
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (errno == ERANGE || v > kLargestValue) return Error{s + " is above 2^63"};
    return static_cast<std::uint64_t>(v);
  }
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || std::isnan(v)) return refuse();
  if (v < 0) return Error{"expected a whole number ≥ 0, got " + s};
  if (v > static_cast<double>(kLargestValue)) return Error{s + " is above 2^63"};
  if (v != std::floor(v)) return Error{"expected a whole number ≥ 0, got " + s};
  return static_cast<std::uint64_t>(v);
}

Result<Policy> parsePolicyFile(std::string_view text, std::string_view display_name, Policy base) {
  const std::string name(display_name);
  DuplicateKeyFinder duplicates;
  json doc;
  try {
    doc = json::parse(text, std::ref(duplicates), true, true);
  } catch (const json::exception& e) {
    return badInput(name + ": not valid JSON: " + sanitizeForMessage(e.what()));
  }
  if (!duplicates.duplicate.empty()) {
    return badInput(name + ": " + nameForMessage(duplicates.duplicate, 200) + ": duplicate key");
  }
  if (!doc.is_object()) return badInput(name + ": expected an object {\"limits\": {…}}");
  for (const auto& [key, value] : doc.items()) {
    if (key != "limits") {
      return badInput(name + ": /" + nameForMessage(key) + ": unknown key " +
                      quotedName(key, '\'') + " (a policy file has only \"limits\")");
    }
    if (!value.is_object()) {
      return badInput(name + ": /limits: expected an object of limits, got " +
                      describeValue(value));
    }
  }
  if (!doc.contains("limits")) return base;
  for (const auto& [key, value] : doc.at("limits").items()) {
    const std::string where = name + ": /limits/" + nameForMessage(key) + ": ";
    const std::optional<Limit> limit = limitNamed(key);
    if (!limit) return badInput(where + unknownLimit(key));
    const Result<std::uint64_t> v = limitValue(value);
    if (!v) return badInput(where + v.error().message);
    base.set(*limit, *v);
  }
  return base;
}

Result<Policy> readPolicyFile(const std::filesystem::path& path, Policy base) {
  const Result<std::string> text = readFileBounded(path, kMaxPolicyFileBytes, "a policy file");
  if (!text) return badInput(text.error().message);
  return parsePolicyFile(*text, path.string(), base);
}

Result<Policy> loadPolicy(const std::vector<std::string>& environment) {
  Policy policy;
  const std::string file_prefix = std::string(kPolicyFileVariable) + "=";
  for (const std::string& entry : environment) {
    if (entry.rfind(file_prefix, 0) == 0 && entry.size() > file_prefix.size()) {
      auto read = readPolicyFile(entry.substr(file_prefix.size()), policy);
      if (!read) return read.error();
      policy = *read;
    }
  }
  for (const std::string& entry : environment) {
    if (entry.rfind(kLimitVariablePrefix, 0) != 0) continue;
    const std::size_t equals = entry.find('=');
    if (equals == std::string::npos) continue;
    const std::string variable = entry.substr(0, equals);
    const std::string name = lowercase(variable.substr(kLimitVariablePrefix.size()));
    const std::optional<Limit> limit = limitNamed(name);
    if (!limit) return badInput(nameForMessage(variable, 200) + ": " + unknownLimit(name));
    const Result<std::uint64_t> v = parseLimitValue(entry.substr(equals + 1));
    if (!v) return badInput(variable + ": " + v.error().message);
    policy.set(*limit, *v);
  }
  return policy;
}

std::vector<std::string> processEnvironment() {
  std::vector<std::string> out;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) out.emplace_back(*e);
  return out;
}

}  // namespace dqanim::policy
