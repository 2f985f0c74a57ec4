// Input and output of `dqanim factor` (see factor_io.hpp).
#include "cli/factor_io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "dqanim/common/number_format.hpp"
#include "dqanim/kinematics/polynomial/polynomial_format.hpp"
#include "dqanim/scene/json_document.hpp"
#include "dqanim/scene/suggest.hpp"

namespace dqanim::cli {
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

std::optional<std::int64_t> parseInteger(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

// Parses an array of 8 numbers at `pointer`.
Result<DualQuaterniond> parseEight(const ordered_json& v, const std::string& pointer) {
  if (!v.is_array() || v.size() != 8) {
    std::string got = v.is_array() ? "an array of " + std::to_string(v.size()) : typeName(v);
    return Error{pointer + ": expected an array of 8 numbers [w, x, y, z, dw, dx, dy, dz], got " +
                 got};
  }
  Eigen::Matrix<double, 8, 1> c;
  for (std::size_t i = 0; i < 8; ++i) {
    const std::string p = pointer + "/" + std::to_string(i);
    const ordered_json& x = v[i];
    if (x.is_number()) {
      c[static_cast<Eigen::Index>(i)] = x.get<double>();
    } else if (x.is_string()) {
      Result<double> r = parseNumber(x.get<std::string>(), p);
      if (!r) return r.error();
      c[static_cast<Eigen::Index>(i)] = *r;
    } else {
      return Error{p + ": expected a number or a string like \"-3/7\", got " + typeName(x)};
    }
    if (!std::isfinite(c[static_cast<Eigen::Index>(i)])) {
      return Error{p + ": the number is not finite"};
    }
  }
  return DualQuaterniond::fromCoefficients(c);
}

Result<std::vector<DualQuaterniond>> parseList(const ordered_json& v, const std::string& pointer,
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
  std::vector<DualQuaterniond> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    Result<DualQuaterniond> q = parseEight(v[i], pointer + "/" + std::to_string(i));
    if (!q) return q.error();
    out.push_back(*q);
  }
  return out;
}

// No "-0.0" in the output. (NaN and ±∞ need nothing: nlohmann writes them as null.)
double clean(double x) { return x == 0.0 ? 0.0 : x; }

/// A measure as JSON: null when it is not finite (JSON has no ∞; an overflowing factorization's
/// measures are +∞).
ordered_json finiteOrNull(double x) {
  return std::isfinite(x) ? ordered_json(clean(x)) : ordered_json();
}

ordered_json eight(const DualQuaterniond& q) {
  ordered_json a = ordered_json::array();
  for (int i = 0; i < 8; ++i) a.push_back(clean(q.coefficients()[i]));
  return a;
}

std::string joinInts(const std::vector<int>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += ',';
    s += std::to_string(v[i]);
  }
  return s;
}

// A dual quaternion in the thesis's notation with small fractions recognised.
std::string thesisStyle(const DualQuaterniond& q) {
  return formatDualQuaternion(q, formatExactOrDecimal);
}

}  // namespace

Result<double> parseNumber(const std::string& text, const std::string& pointer) {
  const auto fail = [&]() {
    return Error{pointer + ": \"" + text +
                 "\" is not a number (expected e.g. 2, \"-3/7\", \"0.25\" or \"1e-3\")"};
  };
  std::string s = text;
  s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); }),
          s.end());
  if (s.empty()) return fail();
  const std::size_t slash = s.find('/');
  if (slash != std::string::npos) {
    const auto p = parseInteger(std::string_view(s).substr(0, slash));
    const auto q = parseInteger(std::string_view(s).substr(slash + 1));
    if (!p || !q) return fail();
    if (*q == 0) return Error{pointer + ": \"" + text + "\" divides by zero"};
    // One correctly rounded division (exact operands up to 2^53).
    return static_cast<double>(*p) / static_cast<double>(*q);
  }
  std::string_view v(s);
  if (v.front() == '+') v.remove_prefix(1);
  double x = 0.0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(x)) return fail();
  return x;
}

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
  static const std::vector<std::string> kKeys = {"coefficients", "factors", "comment"};
  for (const auto& [key, value] : doc.items()) {
    if (std::find(kKeys.begin(), kKeys.end(), key) != kKeys.end()) continue;
    std::string message = name + ": /" +
                          scene::sanitizeForMessage(scene::escapeJsonPointerToken(key)) +
                          ": unknown key \"" + scene::sanitizeForMessage(key) + "\"";
    if (const auto match = scene::closestMatch(key, kKeys)) {
      message += "; did you mean \"" + *match + "\"?";
    }
    return Error{message + " (accepted: \"coefficients\", \"factors\", \"comment\")"};
  }
  if (doc.contains("comment") && !doc.at("comment").is_string()) {
    return Error{name + ": /comment: expected a string, got " + typeName(doc.at("comment"))};
  }
  const bool has_c = doc.contains("coefficients"), has_f = doc.contains("factors");
  if (has_c == has_f) {
    return Error{name + ": /: expected exactly one of \"coefficients\" and \"factors\", got " +
                 (has_c ? std::string("both") : std::string("neither"))};
  }
  FactorInput input;
  if (has_c) {
    Result<std::vector<DualQuaterniond>> c =
        parseList(doc.at("coefficients"), "/coefficients", max_degree + 1, max_degree);
    if (!c) return Error{name + ": " + c.error().message};
    input.polynomial = DualQuaternionPolynomiald(std::move(c).value());
  } else {
    Result<std::vector<DualQuaterniond>> f =
        parseList(doc.at("factors"), "/factors", max_degree, max_degree);
    if (!f) return Error{name + ": " + f.error().message};
    input.factors = std::move(f).value();
    input.polynomial = DualQuaternionPolynomiald::fromLinearFactors(input.factors);
    if (!input.polynomial.allFinite()) {
      return Error{name +
                   ": /factors: the product (t - H1)...(t - Hn) of the factors has "
                   "coefficients beyond the range of double"};
    }
  }
  return input;
}

std::optional<std::pair<std::int64_t, std::int64_t>> recognizeFraction(double x,
                                                                       std::int64_t max_denominator,
                                                                       double tolerance) {
  if (!std::isfinite(x) || std::abs(x) > 1e15) return std::nullopt;
  const double allowed = tolerance * std::max(1.0, std::abs(x));
  // Convergents h/k of the continued fraction of x: h_n = a_n h_{n−1} + h_{n−2}, same for k.
  std::int64_t h_prev = 1, h = static_cast<std::int64_t>(std::floor(x));
  std::int64_t k_prev = 0, k = 1;
  double rest = x - std::floor(x);
  std::optional<std::pair<std::int64_t, std::int64_t>> best;
  if (std::abs(x - static_cast<double>(h)) <= allowed) return std::make_pair(h, std::int64_t{1});
  for (int iteration = 0; iteration < 64 && rest > 0.0; ++iteration) {
    const double inv = 1.0 / rest;
    const double a_real = std::floor(inv);
    if (a_real > static_cast<double>(max_denominator)) break;
    const auto a = static_cast<std::int64_t>(a_real);
    rest = inv - a_real;
    const std::int64_t h_next = a * h + h_prev, k_next = a * k + k_prev;
    if (k_next > max_denominator) break;
    h_prev = h;
    h = h_next;
    k_prev = k;
    k = k_next;
    if (std::abs(x - static_cast<double>(h) / static_cast<double>(k)) <= allowed) {
      best = std::make_pair(h, k);
      break;
    }
  }
  return best;
}

std::string formatExactOrDecimal(double x) {
  if (const auto f = recognizeFraction(x, 1000, 1e-9)) {
    if (f->first == 0) return "0";
    return f->second == 1 ? std::to_string(f->first)
                          : std::to_string(f->first) + "/" + std::to_string(f->second);
  }
  return formatSignificant(x, 12);
}

namespace {

// JSON text with arrays of scalars on one line ("[1.0, -2.0]") and everything else indented by
// two spaces per level; scalars as nlohmann writes them (shortest round-trip form).
void writeCompact(const ordered_json& j, int indent, std::string& out) {
  const auto pad = [&](int level) { out.append(static_cast<std::size_t>(2 * level), ' '); };
  if (j.is_object()) {
    if (j.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    std::size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
      pad(indent + 1);
      out += ordered_json(it.key()).dump();
      out += ": ";
      writeCompact(it.value(), indent + 1, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    pad(indent);
    out += "}";
  } else if (j.is_array()) {
    const bool flat =
        std::all_of(j.begin(), j.end(), [](const ordered_json& e) { return e.is_primitive(); });
    if (j.empty()) {
      out += "[]";
    } else if (flat) {
      out += "[";
      for (std::size_t i = 0; i < j.size(); ++i) {
        if (i) out += ", ";
        out += j[i].dump();
      }
      out += "]";
    } else {
      out += "[\n";
      for (std::size_t i = 0; i < j.size(); ++i) {
        pad(indent + 1);
        writeCompact(j[i], indent + 1, out);
        out += i + 1 < j.size() ? ",\n" : "\n";
      }
      pad(indent);
      out += "]";
    }
  } else {
    out += j.dump();
  }
}

}  // namespace

nlohmann::ordered_json dualQuaternionJson(const DualQuaterniond& q) { return eight(q); }

nlohmann::ordered_json factorizationJson(const Factorization<double>& f) {
  ordered_json item;
  item["order"] = f.order;
  ordered_json factors = ordered_json::array();
  for (const auto& h : f.factors) factors.push_back(eight(h));
  item["factors"] = factors;
  item["backward_error"] = clean(f.backward_error);
  item["quadratic_of_factor"] = f.quadratic_of_factor;
  ordered_json conditioning = ordered_json::array();
  for (double c : f.conditioning) conditioning.push_back(clean(c));
  item["conditioning"] = conditioning;
  item["rotation_residual"] = finiteOrNull(f.rotation_residual);
  item["warnings"] = factorizationWarnings(f);
  return item;
}

std::string formatJsonCompact(const nlohmann::ordered_json& j) {
  std::string text;
  writeCompact(j, 0, text);
  text += "\n";
  return text;
}

std::string formatFactorJson(const FactorReport& report) {
  const MotionPolynomialAnalysis<double>& a = *report.analysis;
  ordered_json out;
  out["degree"] = a.degree();
  ordered_json monic = ordered_json::array();
  for (const auto& c : a.monic.coefficients()) monic.push_back(eight(c));
  out["monic"] = monic;
  ordered_json norm = ordered_json::array();
  for (double x : a.norm.real.coefficients()) norm.push_back(clean(x));
  out["norm_polynomial"] = norm;
  ordered_json quadratics = ordered_json::array(), multiplicities = ordered_json::array();
  for (const auto& q : a.factors.quadratics) {
    quadratics.push_back({clean(q.c0), clean(q.c1)});
    multiplicities.push_back(q.multiplicity);
  }
  out["quadratic_factors"] = quadratics;
  out["generic"] = a.generic;
  ordered_json factorizations = ordered_json::array();
  for (const auto& f : report.factorizations) factorizations.push_back(factorizationJson(f));
  out["factorizations"] = factorizations;
  // Extra keys (accuracy measures); the keys above are the fixed interface.
  out["multiplicities"] = multiplicities;
  out["study_residual"] = clean(a.normalized_norm.relativeResidual());
  out["separation"] = finiteOrNull(a.factors.separation);
  out["distance_to_real_axis"] = finiteOrNull(a.factors.distance_to_real_axis);
  out["primal_factor_measure"] = finiteOrNull(a.primal_factor_measure);
  out["ordering_count"] = report.ordering_count;
  // norm_polynomial and quadratic_factors are in u = t / parameter_scale (a power of two).
  out["parameter_scale"] = std::ldexp(1.0, a.parameterExponent());
  std::vector<std::string> warnings = a.warnings;
  for (const auto& f : report.factorizations) {
    for (const std::string& w : factorizationWarnings(f)) {
      warnings.push_back("order " + joinInts(f.order) + ": " + w);
    }
  }
  out["warnings"] = warnings;
  return formatJsonCompact(out);
}

std::string formatFactorizationText(const Factorization<double>& f, std::size_t index,
                                    std::size_t count) {
  std::ostringstream s;
  s << "\nfactorization " << index + 1 << " of " << count << " (order " << joinInts(f.order)
    << "): P = ";
  for (std::size_t i = 0; i < f.factors.size(); ++i) s << "(t - H" << i + 1 << ")";
  s << ", backward error " << formatSignificant(f.backward_error, 3) << "\n";
  for (std::size_t i = 0; i < f.factors.size(); ++i) {
    s << "  H" << i + 1 << " = " << thesisStyle(f.factors[i]) << "   [M" << f.quadratic_of_factor[i]
      << ", conditioning " << formatSignificant(f.conditioning[i], 3) << "]\n";
  }
  for (const std::string& w : factorizationWarnings(f)) s << "  warning: " << w << "\n";
  return s.str();
}

std::string formatDualQuaternionText(const DualQuaterniond& q) { return thesisStyle(q); }

std::string formatFactorText(const FactorReport& report) {
  const MotionPolynomialAnalysis<double>& a = *report.analysis;
  std::ostringstream s;
  const int n = a.degree();
  s << "P(t) =";
  for (int i = n; i >= 0; --i) {
    const auto& c = a.monic[static_cast<std::size_t>(i)];
    if (i == n) {
      s << " t^" << n;
      continue;
    }
    s << " + (" << thesisStyle(c) << ")";
    if (i > 1) s << " t^" << i;
    if (i == 1) s << " t";
  }
  s << "   (monic, degree " << n << ")\n";
  if (a.parameterExponent() != 0) {
    s << "parameter: t = 2^" << a.parameterExponent()
      << " u (the norm polynomial and the quadratic factors below are in u, written t)\n";
  }
  s << "norm polynomial: " << formatPolynomial(a.norm.real.coefficients(), formatExactOrDecimal)
    << "\n";
  s << "quadratic factors:";
  for (std::size_t j = 0; j < a.factors.quadratics.size(); ++j) {
    const auto& q = a.factors.quadratics[j];
    s << (j ? "," : "") << " M" << j << " = t^2";
    const std::string c1 = formatExactOrDecimal(q.c1), c0 = formatExactOrDecimal(q.c0);
    if (c1 != "0") s << (c1.front() == '-' ? " - " + c1.substr(1) : " + " + c1) << " t";
    s << (c0.front() == '-' ? " - " + c0.substr(1) : " + " + c0);
    if (q.multiplicity > 1) s << " (multiplicity " << q.multiplicity << ")";
  }
  s << "\ngeneric: " << (a.generic ? "yes" : "no") << "\n";
  for (const std::string& w : a.warnings) s << "warning: " << w << "\n";
  for (std::size_t k = 0; k < report.factorizations.size(); ++k) {
    s << formatFactorizationText(report.factorizations[k], k, report.ordering_count);
  }
  return s.str();
}

}  // namespace dqanim::cli
