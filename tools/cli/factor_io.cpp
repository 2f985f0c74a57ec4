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
#include "dqanim/common/number_text.hpp"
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

/// M = t^2 + c1 t + c0 with signs joined (" - 2 t + 3"), numbers written by `number`.
template <class T, class NumberText>
std::string quadraticText(const T& c0, const T& c1, const NumberText& number) {
  std::string s = "t^2";
  const std::string a = number(c1), b = number(c0);
  if (a != "0") s += (a.front() == '-' ? " - " + a.substr(1) : " + " + a) + " t";
  return s + (b.front() == '-' ? " - " + b.substr(1) : " + " + b);
}

/// The text output of a split exact report: everything in fractions.
std::string exactText(const FactorReport& report) {
  const ExactFactorReport& e = *report.exact;
  std::ostringstream s;
  const auto& monic = e.analysis.monic;
  const int n = monic.degree();
  s << "P(t) = t^" << n;
  for (int i = n - 1; i >= 0; --i) {
    s << " + (" << formatDualQuaternion(monic[static_cast<std::size_t>(i)], rationalText) << ")";
    if (i > 1) s << " t^" << i;
    if (i == 1) s << " t";
  }
  s << "   (monic, degree " << n << ", exact rational arithmetic)\n";
  s << "norm polynomial: " << formatPolynomial(e.analysis.norm, rationalText) << "\n";
  s << "quadratic factors:";
  for (std::size_t j = 0; j < e.analysis.quadratics.size(); ++j) {
    const auto& q = e.analysis.quadratics[j];
    s << (j ? "," : "") << " M" << j << " = " << quadraticText(q.c0, q.c1, rationalText);
    if (q.multiplicity > 1) s << " (multiplicity " << q.multiplicity << ")";
  }
  s << "\ngeneric: " << (report.analysis->generic ? "yes" : "no") << "\n";
  for (std::size_t k = 0; k < e.factorizations.size(); ++k) {
    const ExactFactorization& f = e.factorizations[k];
    s << "\nfactorization " << k + 1 << " of " << report.ordering_count << " (order "
      << joinInts(f.order) << "): P = ";
    for (std::size_t i = 0; i < f.factors.size(); ++i) s << "(t - H" << i + 1 << ")";
    s << ", exact\n";
    for (std::size_t i = 0; i < f.factors.size(); ++i) {
      s << "  H" << i + 1 << " = " << formatDualQuaternion(f.factors[i], rationalText) << "\n";
    }
  }
  return s.str();
}

// A dual quaternion in the thesis's notation with small fractions recognised.
std::string thesisStyle(const DualQuaterniond& q) {
  return formatDualQuaternion(q, formatExactOrDecimal);
}

}  // namespace

std::string rationalText(const mpq_class& x) { return x.get_str(); }

ordered_json exactDualQuaternionJson(const RationalDualQuaternion& q) {
  ordered_json a = ordered_json::array();
  const auto c = q.coefficients();
  for (int i = 0; i < 8; ++i) a.push_back(rationalText(c[i]));
  return a;
}

ordered_json exactFactorJson(const ExactFactorReport& e) {
  ordered_json out;
  out["split"] = e.analysis.split;
  if (!e.analysis.split) {
    out["message"] = e.fallback;
    return out;
  }
  ordered_json monic = ordered_json::array();
  for (const auto& c : e.analysis.monic.coefficients()) monic.push_back(exactDualQuaternionJson(c));
  out["monic"] = monic;
  ordered_json norm = ordered_json::array();
  for (const mpq_class& x : e.analysis.norm) norm.push_back(rationalText(x));
  out["norm_polynomial"] = norm;
  ordered_json quadratics = ordered_json::array();
  for (const auto& q : e.analysis.quadratics) {
    quadratics.push_back({rationalText(q.c0), rationalText(q.c1)});
  }
  out["quadratic_factors"] = quadratics;
  ordered_json factorizations = ordered_json::array();
  for (const ExactFactorization& f : e.factorizations) {
    ordered_json item;
    item["order"] = f.order;
    ordered_json factors = ordered_json::array();
    for (const auto& h : f.factors) factors.push_back(exactDualQuaternionJson(h));
    item["factors"] = factors;
    factorizations.push_back(item);
  }
  out["factorizations"] = factorizations;
  return out;
}

Result<double> parseNumber(const std::string& text, const std::string& pointer) {
  Result<double> value = parseNumberText(text);
  if (!value) return Error{pointer + ": " + value.error().message};
  return value;
}

mpq_class exactNumber(const std::string& text, double value) {
  std::string s = text;
  s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); }),
          s.end());
  if (!s.empty() && s.front() == '+') s.erase(0, 1);
  const std::size_t slash = s.find('/');
  if (slash != std::string::npos) {
    const auto p = parseIntegerText(std::string_view(s).substr(0, slash));
    const auto q = parseIntegerText(std::string_view(s).substr(slash + 1));
    if (p && q && *q != 0) {
      mpq_class r(mpz_class(std::to_string(*p), 10), mpz_class(std::to_string(*q), 10));
      r.canonicalize();
      return r;
    }
    return mpq_class(value);
  }
  // [-] digits [. digits] [e [±] digits]: mantissa digits as an integer times 10^(exponent −
  // number of fraction digits).
  std::size_t i = 0;
  const bool negative = i < s.size() && s[i] == '-';
  if (negative) ++i;
  std::string digits;
  long long exponent = 0;
  bool any_digit = false;
  for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i, any_digit = true)
    digits += s[i];
  if (i < s.size() && s[i] == '.') {
    for (++i; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) {
      digits += s[i];
      --exponent;
      any_digit = true;
    }
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    const std::optional<std::int64_t> e = parseIntegerText(std::string_view(s).substr(i + 1));
    if (!e || *e > 1000 || *e < -1000) return mpq_class(value);
    exponent += *e;
    i = s.size();
  }
  if (!any_digit || i != s.size() || exponent > 2000 || exponent < -2000) return mpq_class(value);
  // Base 10 explicitly: GMP's default (base 0) would read "025" as octal.
  mpz_class mantissa(digits.empty() ? std::string("0") : digits, 10), power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10,
                static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
  mpq_class r = exponent < 0 ? mpq_class(mantissa, power) : mpq_class(mantissa * power);
  r.canonicalize();
  return negative ? mpq_class(-r) : r;
}

mpq_class exactJsonNumber(const ordered_json& x) {
  if (x.is_number_unsigned()) return mpq_class(std::to_string(x.get<std::uint64_t>()), 10);
  if (x.is_number_integer()) return mpq_class(std::to_string(x.get<std::int64_t>()), 10);
  const double d = x.get<double>();
  return exactNumber(formatShortest(d), d);
}

std::optional<mpq_class> exactJsonValue(const ordered_json& x) {
  if (x.is_number()) {
    if (!std::isfinite(x.get<double>())) return std::nullopt;
    return exactJsonNumber(x);
  }
  if (!x.is_string()) return std::nullopt;
  const Result<double> value = parseNumberText(x.get<std::string>());
  if (!value) return std::nullopt;
  return exactNumber(x.get<std::string>(), *value);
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
  const std::string key = has_c ? "coefficients" : "factors";
  Result<std::vector<ParsedEight>> list =
      parseList(doc.at(key), "/" + key, max_degree + (has_c ? 1 : 0), max_degree);
  if (!list) return Error{name + ": " + list.error().message};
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
  if (report.exact != nullptr) out["exact"] = exactFactorJson(*report.exact);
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
  if (report.exact != nullptr && report.exact->analysis.split) return exactText(report);
  const MotionPolynomialAnalysis<double>& a = *report.analysis;
  std::ostringstream s;
  if (report.exact != nullptr) s << "exact: " << report.exact->fallback << "\n";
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
    s << (j ? "," : "") << " M" << j << " = " << quadraticText(q.c0, q.c1, formatExactOrDecimal);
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
