// A factorization job, its reports and its URDF (see factor_report.hpp).
#include "dqanim/mechanism/factor_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dqanim/common/number_format.hpp"
#include "dqanim/kinematics/polynomial/polynomial_format.hpp"
#include "dqanim/mechanism/exact_number.hpp"
#include "dqanim/mechanism/urdf_writer.hpp"
#include "report_format.hpp"

namespace dqanim::mechanism {
namespace {

using nlohmann::ordered_json;

/// How many orderings the factors have, as text: n! / Π m_j! exactly while it fits in 64 bits;
/// beyond (analysis.orderingCount() saturates at 2^64 − 1 from degree 21 on) the count rounded,
/// "about 1.24e+61" for 48!, computed in double (degree ≤ 64 keeps it below 1.3e89).
std::string orderingCountText(const MotionPolynomialAnalysis<double>& analysis) {
  const std::size_t count = analysis.orderingCount();
  if (count < std::numeric_limits<std::size_t>::max()) return std::to_string(count);
  double orderings = 1;
  int k = 0;
  for (const auto& q : analysis.factors.quadratics) {
    for (int j = 1; j <= q.multiplicity; ++j) orderings = orderings * ++k / j;
  }
  return "about " + formatSignificant(orderings, 3);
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
  s << "\ngeneric: " << (report.analysis.generic ? "yes" : "no") << "\n";
  for (std::size_t k = 0; k < e.factorizations.size(); ++k) {
    const ExactFactorization& f = e.factorizations[k];
    s << "\nfactorization " << k + 1 << " of " << orderingCountText(report.analysis) << " (order "
      << orderText(f.order) << "): P = " << linearFactorsText(f.factors.size()) << ", exact\n";
    for (std::size_t i = 0; i < f.factors.size(); ++i) {
      s << "  H" << i + 1 << " = " << formatDualQuaternion(f.factors[i], rationalText) << "\n";
    }
  }
  return s.str();
}

/// "[2, 0.5, 0]": the numbers exactly (shortest round trip).
std::string joinNumbers(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out.append(i ? ", " : "").append(formatShortest(v[i]));
  return out + "]";
}

/// The error of an analysis that cannot be factored, naming the input; none for a factorizable
/// one.
std::optional<Error> analysisError(const MotionPolynomialAnalysis<double>& analysis,
                                   const std::string& name) {
  switch (analysis.status) {
    case MotionPolynomialStatus::kNotMotionPolynomial: {
      std::string message = name + ": not a motion polynomial: " + analysis.reason + ".\n";
      if (analysis.parameterExponent() == 0) {
        message += "dual part of the norm polynomial (ascending): " +
                   joinNumbers(analysis.input_norm.dual.coefficients());
      } else {
        // The residual was judged in u, where the coefficients are balanced.
        const NormalizedMotionPolynomial<double>& n = analysis.normalized;
        message +=
            "dual part of the norm polynomial of P(2^" + std::to_string(n.parameter_exponent) +
            " u) / 2^" +
            std::to_string(n.coefficient_exponent + n.polynomial.degree() * n.parameter_exponent) +
            " (ascending in u): " + joinNumbers(analysis.normalized_norm.dual.coefficients());
      }
      return Error{message, ErrorKind::kBadInput};
    }
    case MotionPolynomialStatus::kNotGeneric:
      return Error{name + ": the motion polynomial is not generic and cannot be factored: " +
                       analysis.reason + ".",
                   ErrorKind::kBadInput};
    case MotionPolynomialStatus::kOutOfRange:
      return Error{name + ": cannot be factored in double precision: " + analysis.reason + ".",
                   ErrorKind::kBadInput};
    case MotionPolynomialStatus::kFactorizable:
      break;
  }
  return std::nullopt;
}

/// The most factors H_i one job computes, over all its factorizations (a limit N of degree n asks
/// for N·n), is the resource policy's `factors_computed` (350,000 by default). Each factor costs
/// about 1.5 KB between the computation, the JSON tree and its text (measured: all 40320
/// factorizations of degree 8, 322560 factors, peak at 473 MB), so 350000 keep a run near 0.5 GB:
/// all 8! factorizations of degree 8 fit, the default 5040 fit at every degree up to 64, and n!
/// (12! ≈ 4.8e8) can no longer exhaust memory.
Result<void> checkFactorCount(const MotionPolynomialAnalysis<double>& analysis, std::size_t limit,
                              std::size_t ordering_count, const policy::Policy& policy) {
  const std::size_t per_factorization = static_cast<std::size_t>(std::max(1, analysis.degree()));
  const std::uint64_t max_factors = policy.get(policy::Limit::kFactorsComputed);
  if (std::min(limit, ordering_count) <= max_factors / per_factorization) return {};
  const std::uint64_t most = max_factors / per_factorization;
  return Error{"--limit: " + std::to_string(limit) + " factorizations of this degree-" +
                   std::to_string(analysis.degree()) + " polynomial (it has " +
                   orderingCountText(analysis) + ") exceed what one run computes: at most " +
                   std::to_string(max_factors) + " factors H_i in all (factors_computed), i.e. " +
                   std::to_string(most) + " factorizations; ask for fewer (--limit " +
                   std::to_string(most) + " or less) or for one (--order), or " +
                   policy::raiseHint(policy::Limit::kFactorsComputed),
               ErrorKind::kBadInput};
}

/// Numbers beyond double cannot be written (JSON has no ∞): a factorization whose factors or
/// expanded product overflowed (backward error +∞) is a numeric failure, not a result.
Result<void> checkFinite(const std::vector<Factorization<double>>& factorizations,
                         const std::string& name) {
  for (const Factorization<double>& f : factorizations) {
    const bool finite = std::isfinite(f.backward_error) &&
                        std::all_of(f.factors.begin(), f.factors.end(),
                                    [](const auto& h) { return h.coefficients().allFinite(); });
    if (!finite) {
      return Error{name + ": the factorization for order " + orderText(f.order) +
                   " failed numerically: its factors or their product exceed the range of double "
                   "(the polynomial is too badly conditioned for double precision)"};
    }
  }
  return {};
}

/// The exact analysis and one exact factorization per floating one (same orders), or the reason
/// the exact computation was given up (ExactFactorReport::fallback).
ExactFactorReport computeExact(const FactorInput& input,
                               const MotionPolynomialAnalysis<double>& analysis,
                               const std::vector<Factorization<double>>& factorizations) {
  ExactFactorReport e;
  e.analysis = analyzeExactly(input.exactPolynomial(), analysis);
  for (const Factorization<double>& f : factorizations) {
    if (!e.analysis.split) break;
    Result<ExactFactorization> x = factorizeExactlyInOrder(e.analysis, f.order);
    if (!x) {
      e.analysis.split = false;
      e.analysis.reason = "the exact factorization failed: " + x.error().message;
      e.factorizations.clear();
      break;
    }
    e.factorizations.push_back(std::move(x).value());
  }
  if (!e.analysis.split) e.fallback = e.analysis.reason + ": falling back to floating point";
  return e;
}

}  // namespace

FactorOutcome factorMotionPolynomial(const FactorInput& input, const FactorOptions& options,
                                     const policy::Policy& policy) {
  FactorReport report;
  report.parameters = input.parameters;
  report.analysis = analyzeMotionPolynomial(input.polynomial);
  if (std::optional<Error> error = analysisError(report.analysis, input.name)) {
    return {*error, report.analysis.status == MotionPolynomialStatus::kNotGeneric};
  }
  report.ordering_count = report.analysis.orderingCount();
  if (!options.order.empty()) {
    Result<Factorization<double>> f = factorizeInOrder(report.analysis, options.order);
    if (!f) return {Error{"--order: " + f.error().message, ErrorKind::kBadInput}};
    report.factorizations.push_back(std::move(f).value());
  } else {
    const std::size_t limit = options.limit > 0 ? options.limit : kDefaultFactorizationLimit;
    if (Result<void> ok = checkFactorCount(report.analysis, limit, report.ordering_count, policy);
        !ok) {
      return {ok.error()};
    }
    report.factorizations = factorizeAll(report.analysis, limit);
  }
  if (Result<void> ok = checkFinite(report.factorizations, input.name); !ok) return {ok.error()};
  if (options.exact) report.exact = computeExact(input, report.analysis, report.factorizations);
  return {std::move(report)};
}

std::string formatFactorJson(const FactorReport& report) {
  const MotionPolynomialAnalysis<double>& a = report.analysis;
  ordered_json out;
  out["degree"] = a.degree();
  ordered_json monic = ordered_json::array();
  for (const auto& c : a.monic.coefficients()) monic.push_back(dualQuaternionJson(c));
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
  for (const auto& f : report.factorizations) {
    factorizations.push_back(factorizationJson(f, report.parameters));
  }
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
      warnings.push_back("order " + orderText(f.order) + ": " + w);
    }
  }
  out["warnings"] = warnings;
  if (report.exact) out["exact"] = exactFactorJson(*report.exact);
  return formatJsonCompact(out);
}

std::string formatFactorText(const FactorReport& report) {
  if (report.exact && report.exact->analysis.split) return exactText(report);
  const MotionPolynomialAnalysis<double>& a = report.analysis;
  std::ostringstream s;
  if (report.exact) s << "exact: " << report.exact->fallback << "\n";
  const int n = a.degree();
  s << "P(t) =";
  for (int i = n; i >= 0; --i) {
    const auto& c = a.monic[static_cast<std::size_t>(i)];
    if (i == n) {
      s << " t^" << n;
      continue;
    }
    s << " + (" << formatDualQuaternionText(c) << ")";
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
    s << formatFactorizationText(report.factorizations[k], k, orderingCountText(a),
                                 report.parameters);
  }
  return s.str();
}

Result<std::vector<std::filesystem::path>> writeFactorUrdfs(const std::filesystem::path& file,
                                                            const FactorReport& report,
                                                            const std::vector<InputFile>& inputs) {
  std::vector<UrdfChain> chains;
  for (std::size_t k = 0; k < report.factorizations.size(); ++k) {
    UrdfChain chain{
        report.factorizations[k].factors, "dqanim_factorization_" + std::to_string(k + 1),
        "The open revolute chain of factorization " + std::to_string(k + 1) + " (order " +
            orderText(report.factorizations[k].order) + ") of a motion polynomial."};
    if (report.exact && report.exact->analysis.split) {
      chain.factors.clear();
      for (const auto& h : report.exact->factorizations[k].factors) {
        chain.factors.push_back(toDouble(h));
      }
    }
    chains.push_back(std::move(chain));
  }
  return writeChainUrdfs(file, chains, DualQuaterniond(), inputs);
}

}  // namespace dqanim::mechanism
