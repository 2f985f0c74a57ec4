// The pieces of the reports (see report_format.hpp).
#include "report_format.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "dqanim/common/number_format.hpp"
#include "dqanim/kinematics/polynomial/polynomial_format.hpp"
#include "dqanim/mechanism/exact_number.hpp"

namespace dqanim::mechanism {
namespace {

using nlohmann::ordered_json;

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

ordered_json finiteOrNull(double x) {
  return std::isfinite(x) ? ordered_json(clean(x)) : ordered_json();
}

ordered_json dualQuaternionJson(const DualQuaterniond& q) {
  ordered_json a = ordered_json::array();
  for (int i = 0; i < 8; ++i) a.push_back(clean(q.coefficients()[i]));
  return a;
}

ordered_json exactDualQuaternionJson(const RationalDualQuaternion& q) {
  ordered_json a = ordered_json::array();
  const auto c = q.coefficients();
  for (int i = 0; i < 8; ++i) a.push_back(rationalText(c[i]));
  return a;
}

ordered_json parameterJson(const ProjectiveParameter& t) {
  return t.isInfinite() ? ordered_json() : ordered_json(clean(t.value()));
}

std::string parameterText(const ProjectiveParameter& t) {
  return t.isInfinite() ? std::string("∞") : formatExactOrDecimal(t.value());
}

std::vector<std::vector<double>> jointAnglesAt(const Factorization<double>& f,
                                               const std::vector<ProjectiveParameter>& parameters) {
  std::vector<std::vector<double>> rows;
  for (const ProjectiveParameter& given : parameters) {
    // At t = value / 1 as the JSON output writes it, so that factor given design's "parameters"
    // gives design's angles to the last bit.
    const ProjectiveParameter t =
        given.isInfinite() ? given : ProjectiveParameter{clean(given.value()), 1};
    std::vector<double> row;
    for (const DualQuaterniond& h : f.factors) row.push_back(jointAngleOfParameter(h, t));
    rows.push_back(std::move(row));
  }
  return rows;
}

ordered_json factorizationJson(const Factorization<double>& f,
                               const std::vector<ProjectiveParameter>& parameters) {
  ordered_json item;
  item["order"] = f.order;
  ordered_json factors = ordered_json::array();
  for (const auto& h : f.factors) factors.push_back(dualQuaternionJson(h));
  item["factors"] = factors;
  item["backward_error"] = clean(f.backward_error);
  item["quadratic_of_factor"] = f.quadratic_of_factor;
  ordered_json conditioning = ordered_json::array();
  for (double c : f.conditioning) conditioning.push_back(clean(c));
  item["conditioning"] = conditioning;
  item["rotation_residual"] = finiteOrNull(f.rotation_residual);
  item["warnings"] = factorizationWarnings(f);
  if (!parameters.empty()) {
    ordered_json angles = ordered_json::array();
    for (const std::vector<double>& row : jointAnglesAt(f, parameters)) {
      ordered_json line = ordered_json::array();
      for (double theta : row) line.push_back(clean(theta));
      angles.push_back(std::move(line));
    }
    item["joint_angles"] = std::move(angles);
  }
  return item;
}

std::string formatJsonCompact(const nlohmann::ordered_json& j) {
  std::string text;
  writeCompact(j, 0, text);
  text += "\n";
  return text;
}

std::string linearFactorsText(std::size_t n) {
  std::string s;
  // Appended piece by piece: `"(t - H" + std::to_string(i)` trips a false -Wrestrict of GCC 12.
  for (std::size_t i = 0; i < n; ++i) {
    s += "(t - H";
    s += std::to_string(i + 1);
    s += ')';
  }
  return s;
}

std::string orderText(const std::vector<int>& order) {
  std::string s;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i) s += ',';
    s += std::to_string(order[i]);
  }
  return s;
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

std::string formatDualQuaternionText(const DualQuaterniond& q) {
  return formatDualQuaternion(q, formatExactOrDecimal);
}

std::string formatFactorizationText(const Factorization<double>& f, std::size_t index,
                                    const std::string& count,
                                    const std::vector<ProjectiveParameter>& parameters) {
  std::ostringstream s;
  s << "\nfactorization " << index + 1 << " of " << count << " (order " << orderText(f.order)
    << "): P = " << linearFactorsText(f.factors.size());
  s << ", backward error " << formatSignificant(f.backward_error, 3) << "\n";
  for (std::size_t i = 0; i < f.factors.size(); ++i) {
    s << "  H" << i + 1 << " = " << formatDualQuaternionText(f.factors[i]) << "   [M"
      << f.quadratic_of_factor[i] << ", conditioning " << formatSignificant(f.conditioning[i], 3)
      << "]\n";
  }
  const std::vector<std::vector<double>> angles = jointAnglesAt(f, parameters);
  for (std::size_t k = 0; k < angles.size(); ++k) {
    s << "  joint angles at t = " << parameterText(parameters[k]) << ":";
    for (std::size_t i = 0; i < angles[k].size(); ++i) {
      s << (i ? ", " : " ") << "θ" << i + 1 << " = "
        << formatSignificant(angles[k][i] * 180 / std::numbers::pi, 6) << "°";
    }
    s << "\n";
  }
  for (const std::string& w : factorizationWarnings(f)) s << "  warning: " << w << "\n";
  return s.str();
}

}  // namespace dqanim::mechanism
