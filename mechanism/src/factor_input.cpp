// The input of a factorization (see factor_input.hpp).
#include "dqanim/mechanism/factor_input.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "dqanim/common/message_text.hpp"
#include "dqanim/common/number_text.hpp"
#include "dqanim/mechanism/exact_number.hpp"
#include "dqanim/scene/json_document.hpp"
#include "dqanim/scene/suggest.hpp"

namespace dqanim::mechanism {
namespace {

using nlohmann::ordered_json;

const char* typeName(const ordered_json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

/// One number of the input at JSON pointer `pointer`: a string holding an integer ("5"), a
/// fraction of integers ("-3/7", converted by one correctly rounded division) or a decimal
/// ("0.25", "1e-3"). Errors name the pointer and what was found.
Result<double> parseNumber(const std::string& text, const std::string& pointer) {
  Result<double> value = parseNumberText(text);
  if (!value) return Error{pointer + ": " + value.error().message};
  return value;
}

/// One coefficient [8 numbers], as doubles and exactly.
struct ParsedEight {
  DualQuaterniond value;
  RationalDualQuaternion exact;
};

// Parses an array of 8 numbers at `pointer`.
Result<ParsedEight> parseEight(const ordered_json& v, const std::string& pointer) {
  if (!v.is_array() || v.size() != 8) {
    std::string got = v.is_array() ? "an array of " + std::to_string(v.size()) : typeName(v);
    return Error{pointer + ": expected an array of 8 numbers [w, x, y, z, dw, dx, dy, dz], got " +
                 got};
  }
  Eigen::Matrix<double, 8, 1> c;
  Eigen::Matrix<mpq_class, 8, 1> e;
  for (std::size_t i = 0; i < 8; ++i) {
    const std::string p = pointer + "/" + std::to_string(i);
    const ordered_json& x = v[i];
    const auto k = static_cast<Eigen::Index>(i);
    if (x.is_number()) {
      c[k] = x.get<double>();
      if (std::isfinite(c[k])) e[k] = exactJsonNumber(x);
    } else if (x.is_string()) {
      Result<double> r = parseNumber(x.get<std::string>(), p);
      if (!r) return r.error();
      c[k] = *r;
      e[k] = exactNumber(x.get<std::string>(), *r);
    } else {
      return Error{p + ": expected a number or a string like \"-3/7\", got " + typeName(x)};
    }
    if (!std::isfinite(c[k])) {
      return Error{p + ": the number is not finite"};
    }
  }
  return ParsedEight{DualQuaterniond::fromCoefficients(c),
                     RationalDualQuaternion::fromCoefficients(e)};
}

/// The optional "parameters": where to report the joint angles. Each a number, a string like
/// "-3/7", or null for t = ∞ (design's output writes them so).
Result<std::vector<ProjectiveParameter>> parseParameters(const ordered_json& v) {
  constexpr std::size_t kMaxParameters = 1000;
  if (!v.is_array() || v.size() > kMaxParameters) {
    return Error{"/parameters: expected an array of at most " + std::to_string(kMaxParameters) +
                 " parameters (numbers, strings like \"-3/7\", null for ∞), got " +
                 (v.is_array() ? std::to_string(v.size()) + " entries" : std::string(typeName(v)))};
  }
  std::vector<ProjectiveParameter> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string pointer = "/parameters/" + std::to_string(i);
    const ordered_json& x = v[i];
    double t = 0;
    if (x.is_null()) {
      out.push_back(ProjectiveParameter{1, 0});
      continue;
    }
    if (x.is_number()) {
      t = x.get<double>();
    } else if (x.is_string()) {
      Result<double> r = parseNumber(x.get<std::string>(), pointer);
      if (!r) return r.error();
      t = *r;
    } else {
      return Error{pointer + ": expected a number, a string like \"-3/7\" or null (∞), got " +
                   typeName(x)};
    }
    if (!std::isfinite(t)) return Error{pointer + ": the number is not finite (null is ∞)"};
    out.push_back(ProjectiveParameter{t, 1});
  }
  return out;
}

Result<std::vector<ParsedEight>> parseList(const ordered_json& v, const std::string& pointer,
                                           std::size_t max_size, std::uint64_t max_degree) {
  if (!v.is_array() || v.empty()) {
    return Error{pointer + ": expected a non-empty array of arrays of 8 numbers, got " +
                 (v.is_array() ? std::string("an empty array") : std::string(typeName(v)))};
  }
  if (v.size() > max_size) {
    return Error{pointer + ": " + std::to_string(v.size()) + " entries are too many (at most " +
                 std::to_string(max_size) + ", i.e. degree " + std::to_string(max_degree) +
                 ", the limit polynomial_degree; " +
                 policy::raiseHint(policy::Limit::kPolynomialDegree) + ")"};
  }
  std::vector<ParsedEight> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    Result<ParsedEight> q = parseEight(v[i], pointer + "/" + std::to_string(i));
    if (!q) return q.error();
    out.push_back(*q);
  }
  return out;
}

/// Every top-level key is one factor reads: "coefficients" or "factors" and "comment", or the keys
/// of a `dqanim design` output (`design`).
Result<void> checkTopLevelKeys(const ordered_json& doc, const std::string& name, bool design) {
  static const std::vector<std::string> kKeys = {"coefficients", "factors", "parameters",
                                                 "comment"};
  static const std::vector<std::string> kDesignKeys = {
      "polynomial", "parameters", "factorizations", "linkage", "free_parameter",
      "warnings",   "exact",      "joint_angles",   "comment"};
  const std::vector<std::string>& keys = design ? kDesignKeys : kKeys;
  for (const auto& [key, value] : doc.items()) {
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    std::string message = name + ": /" + sanitizeForMessage(scene::escapeJsonPointerToken(key)) +
                          ": unknown key " + quotedName(key);
    if (const auto match = scene::closestMatch(key, keys)) {
      message += "; did you mean \"" + *match + "\"?";
    }
    return Error{message + (design ? " (a `dqanim design` output: \"polynomial\" and what design "
                                     "writes beside it)"
                                   : " (accepted: \"coefficients\", \"factors\", \"parameters\", "
                                     "\"comment\"; or a `dqanim design` output with "
                                     "\"polynomial\")")};
  }
  return {};
}

}  // namespace

Result<FactorInput> parseFactorInput(const std::string& text, const std::string& source,
                                     const policy::Policy& policy) {
  const std::string name = source == "-" ? "<stdin>" : source;
  const std::uint64_t max_degree = policy.get(policy::Limit::kPolynomialDegree);
  // The scenes' reader: comments allowed, duplicate keys refused, errors at line:column.
  Result<ordered_json> parsed = scene::parseJsonDocument(text, name);
  if (!parsed) return parsed.error();
  const ordered_json& doc = *parsed;
  if (!doc.is_object()) {
    return Error{name +
                 ": /: expected an object {\"coefficients\": [...]} or {\"factors\": [...]}, got " +
                 typeName(doc)};
  }
  // `dqanim design`'s output is input as it stands: its "polynomial" is the coefficients (those of
  // "exact" when the design was exact, so that `factor --exact` keeps the fractions); the rest is
  // what design derived from them, read by nobody here.
  const bool design = doc.contains("polynomial");
  if (Result<void> keys = checkTopLevelKeys(doc, name, design); !keys) return keys.error();
  if (doc.contains("comment") && !doc.at("comment").is_string()) {
    return Error{name + ": /comment: expected a string, got " + typeName(doc.at("comment"))};
  }
  const bool has_c = design || doc.contains("coefficients"), has_f = doc.contains("factors");
  if (has_c == has_f) {
    return Error{name + ": /: expected exactly one of \"coefficients\" and \"factors\", got " +
                 (has_c ? std::string("both") : std::string("neither"))};
  }
  FactorInput input;
  input.name = name;
  std::string key = has_c ? "coefficients" : "factors";
  if (design) {
    const bool exact = doc.contains("exact") && doc.at("exact").is_object() &&
                       doc.at("exact").contains("polynomial") &&
                       doc.at("exact").at("polynomial").is_array();
    key = exact ? "exact/polynomial" : "polynomial";
  }
  const ordered_json& list_node =
      key == "exact/polynomial" ? doc.at("exact").at("polynomial") : doc.at(key);
  Result<std::vector<ParsedEight>> list =
      parseList(list_node, "/" + key, max_degree + (has_c ? 1 : 0), max_degree);
  if (!list) return Error{name + ": " + list.error().message};
  if (doc.contains("parameters")) {
    Result<std::vector<ProjectiveParameter>> parameters = parseParameters(doc.at("parameters"));
    if (!parameters) return Error{name + ": " + parameters.error().message};
    input.parameters = std::move(*parameters);
  }
  std::vector<DualQuaterniond> values;
  for (ParsedEight& e : *list) {
    values.push_back(e.value);
    input.exact_entries.push_back(std::move(e.exact));
  }
  if (has_c) {
    input.polynomial = DualQuaternionPolynomiald(std::move(values));
  } else {
    input.factors = std::move(values);
    input.polynomial = DualQuaternionPolynomiald::fromLinearFactors(input.factors);
    if (!input.polynomial.allFinite()) {
      return Error{name +
                   ": /factors: the product (t - H1)...(t - Hn) of the factors has "
                   "coefficients beyond the range of double"};
    }
  }
  return input;
}

}  // namespace dqanim::mechanism
