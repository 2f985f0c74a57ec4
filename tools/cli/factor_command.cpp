// `dqanim factor`: every factorization of a motion polynomial into linear rotation factors
// (thesis §6.2; docs/motion-polynomials.md).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/factor_io.hpp"
#include "cli/urdf_writer.hpp"
#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"

namespace dqanim::cli {
namespace {

/// `factor` exits 3 when the polynomial is a motion polynomial but not generic and not factorable.
constexpr int kExitNotGeneric = 3;
/// The default number of factorizations: all n! up to n = 7, the first 7! = 5040 beyond.
constexpr std::size_t kDefaultLimit = 5040;
// The most factors H_i one run computes, over all its factorizations (--limit N of degree n asks
// for N·n), is the resource policy's `factors_computed` (350,000 by default). Each factor costs
// about 1.5 KB between the computation, the JSON tree and its text (measured: all 40320
// factorizations of degree 8, 322560 factors, peak at 473 MB), so 350000 keep a run near 0.5 GB:
// all 8! factorizations of degree 8 fit, the default 5040 fit at every degree up to 64, and n!
// (12! ≈ 4.8e8) can no longer exhaust memory.

constexpr const char* kHelpFooter = R"(Input (a JSON file, or - / nothing for stdin), one of
  {"coefficients": [[w,x,y,z,dw,dx,dy,dz], ...]}   ascending powers, c0 first: P = sum c_i t^i
  {"factors": [[w,x,y,z,dw,dx,dy,dz], ...]}        P = (t - H1)(t - H2)...(t - Hn), expanded first
and optionally "comment": "...". Numbers are JSON numbers or strings: "-3/7", "2", "0.25", "1e-3".
Example (thesis Example 6.24):
  {"coefficients": [[-1,1,0,2,-2,0,-1,-1], [-1,1,-1,-2,0,-1,1,-2], [1,0,0,0,0,0,0,0]]}

Output (--format json, the default) has the stable keys
  degree             n
  monic              the coefficients of A_n^-1 P, ascending, 8 numbers each
  norm_polynomial    P P* of the monic polynomial, ascending (2n+1 numbers)
  quadratic_factors  [c0, c1] for each distinct factor t^2 + c1 t + c0 of the norm polynomial,
                     sorted by the real part of its root; indices below refer to this list
  generic            whether the n quadratic factors are distinct (Def. 6.10)
  factorizations     [{"order": [...], "factors": [[8], ...], "backward_error": e}, ...]
                     order: the sequence in which the algorithm divides off the quadratic factors;
                     order[0] gives the rightmost factor Hn. factors: H1..Hn with
                     P = (t - H1)...(t - Hn). backward_error: largest coefficient error of the
                     expanded product relative to the largest coefficient of P.
and accuracy measures: per factorization quadratic_of_factor, conditioning (|primal(R1)|/|R1| of
each factor's step, 1 is ideal), rotation_residual, warnings; overall multiplicities,
study_residual, separation, distance_to_real_axis, primal_factor_measure, ordering_count,
warnings.
By default all n! factorizations for n <= 7, otherwise the first 5040; --limit N gives the first N,
--order i,j,... the one for that order (0-based indices into quadratic_factors).
--format text writes the factors the way the thesis does, with small fractions recognised.
--exact also computes in exact rational arithmetic (inputs "p/q", integers and decimals taken as
written): when the norm polynomial splits into quadratics over Q, the JSON gets the key "exact"
{"split": true, "monic", "norm_polynomial", "quadratic_factors", "factorizations": [{"order",
"factors"}]} with every number a string "p/q", and --format text prints fractions; otherwise
stderr and "exact": {"split": false, "message"} say "... falling back to floating point".
--urdf FILE writes each factorization's open chain of revolute joints as URDF (one file per
factorization: FILE, or FILE-1, FILE-2, ... for several); joint angle 0 is t = infinity, joint i
stands at 2 atan2(|h_i|, t - h0_i) for H_i = h0_i + h_i + e d_i.

Exit codes: 0 success; 2 unusable input (unreadable file, malformed JSON - the message names the
JSON location such as /coefficients/2/5 -, a bad --order, or not a motion polynomial: off the Study
quadric, whose norm polynomial's dual part is printed, or a non-invertible leading coefficient;
coefficients whose sizes put the monic polynomial, its norm polynomial or its roots beyond double
precision; a --limit asking for more than 350000 factors H_i in all); 1 a failure while running
(a factorization whose factors overflow; standard output cannot be written, e.g. a full disk:
"dqanim: cannot write to standard output: REASON"); 3 a motion polynomial that is not
generic and cannot be factored (the message says why, e.g. the real factor of its primal part).
Errors go to stderr; stdout then stays empty.
Zero leading coefficients are dropped. P and c P (c a real number) give the same output. When the
roots are much smaller than 1 (below 2^-8) or the norm polynomial would leave the range of double,
the analysis runs in u = t / parameter_scale (a power of two, 1 otherwise): norm_polynomial and
quadratic_factors are then in u, monic and the factors always in t.)";

/// "[2, 0.5, 0]": the numbers exactly (shortest round trip).
std::string joinNumbers(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out.append(i ? ", " : "").append(formatShortest(v[i]));
  return out + "]";
}

struct FactorOptions {
  std::string file = "-";
  std::vector<int> order;
  std::size_t limit = 0;
  std::string format = "json";
  bool exact = false;
  std::string urdf;
};

/// "0,1,2".
std::string orderText(const std::vector<int>& order) {
  std::string s;
  for (int i : order) s += (s.empty() ? "" : ",") + std::to_string(i);
  return s;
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

/// Writes one URDF file per factorization (urdfPathFor()); exact factors when there are some.
/// Returns the exit code; messages go to `err`.
int writeUrdfFiles(const std::string& file, const FactorReport& report, std::ostream& err) {
  std::vector<UrdfChain> chains;
  for (std::size_t k = 0; k < report.factorizations.size(); ++k) {
    UrdfChain chain{
        report.factorizations[k].factors, "dqanim_factorization_" + std::to_string(k + 1),
        "The open revolute chain of factorization " + std::to_string(k + 1) + " (order " +
            orderText(report.factorizations[k].order) + ") of a motion polynomial."};
    if (report.exact != nullptr && report.exact->analysis.split) {
      chain.factors.clear();
      for (const auto& h : report.exact->factorizations[k].factors) {
        chain.factors.push_back(toDouble(h));
      }
    }
    chains.push_back(std::move(chain));
  }
  const auto written = writeChainUrdfs(file, chains, DualQuaterniond());
  if (!written) {
    err << "dqanim factor: --urdf: " << written.error().message << "\n";
    return kExitFailure;
  }
  err << "dqanim factor: wrote " << countText(written->size(), "URDF file") << ": "
      << pathList(*written) << "\n";
  return kExitSuccess;
}

/// Numbers beyond double cannot be written (JSON has no ∞): a factorization whose factors or
/// expanded product overflowed (backward error +∞) is a numeric failure, not a result. Returns the
/// exit code.
int checkFinite(const FactorReport& report, const std::string& name, std::ostream& err) {
  for (const Factorization<double>& f : report.factorizations) {
    const bool finite = std::isfinite(f.backward_error) &&
                        std::all_of(f.factors.begin(), f.factors.end(),
                                    [](const auto& h) { return h.coefficients().allFinite(); });
    if (!finite) {
      err << "dqanim factor: " << name << ": the factorization for order " << orderText(f.order)
          << " failed numerically: its factors or their product exceed the range of double (the "
             "polynomial is too badly conditioned for double precision)\n";
      return kExitFailure;
    }
  }
  return kExitSuccess;
}

int runFactor(const FactorOptions& options, std::ostream& out, std::ostream& err) {
  const std::string name = options.file == "-" ? "<stdin>" : options.file;
  if (!options.urdf.empty() && options.file != "-" && sameFile(options.urdf, options.file)) {
    err << "dqanim factor: --urdf: " << options.urdf << " is the input file\n";
    return kExitBadInput;
  }
  const Result<std::string> text =
      options.file == "-"
          ? readDescriptorBounded(STDIN_FILENO, kMaxFactorInputBytes, name, "a JSON file")
          : readFileBounded(options.file, kMaxFactorInputBytes, "a JSON file");
  if (!text) {
    err << "dqanim factor: " << text.error().message << "\n";
    return kExitBadInput;
  }
  Result<FactorInput> input = parseFactorInput(*text, options.file, commandPolicy());
  if (!input) {
    err << "dqanim factor: " << input.error().message << "\n";
    return kExitBadInput;
  }
  const MotionPolynomialAnalysis<double> analysis = analyzeMotionPolynomial(input->polynomial);
  switch (analysis.status) {
    case MotionPolynomialStatus::kNotMotionPolynomial:
      err << "dqanim factor: " << name << ": not a motion polynomial: " << analysis.reason << ".\n";
      if (analysis.parameterExponent() == 0) {
        err << "dual part of the norm polynomial (ascending): "
            << joinNumbers(analysis.input_norm.dual.coefficients()) << "\n";
      } else {
        // The residual was judged in u, where the coefficients are balanced.
        const NormalizedMotionPolynomial<double>& n = analysis.normalized;
        err << "dual part of the norm polynomial of P(2^" << n.parameter_exponent << " u) / 2^"
            << n.coefficient_exponent + n.polynomial.degree() * n.parameter_exponent
            << " (ascending in u): " << joinNumbers(analysis.normalized_norm.dual.coefficients())
            << "\n";
      }
      return kExitBadInput;
    case MotionPolynomialStatus::kNotGeneric:
      err << "dqanim factor: " << name << ": the motion polynomial is not generic and cannot be "
          << "factored: " << analysis.reason << ".\n";
      return kExitNotGeneric;
    case MotionPolynomialStatus::kOutOfRange:
      err << "dqanim factor: " << name
          << ": cannot be factored in double precision: " << analysis.reason << ".\n";
      return kExitBadInput;
    case MotionPolynomialStatus::kFactorizable:
      break;
  }
  FactorReport report;
  report.analysis = &analysis;
  report.ordering_count = analysis.orderingCount();
  const std::size_t limit = options.limit > 0 ? options.limit : kDefaultLimit;
  const std::size_t per_factorization = static_cast<std::size_t>(std::max(1, analysis.degree()));
  const std::uint64_t max_factors = commandPolicy().get(policy::Limit::kFactorsComputed);
  if (options.order.empty() &&
      std::min(limit, report.ordering_count) > max_factors / per_factorization) {
    const std::uint64_t most = max_factors / per_factorization;
    err << "dqanim factor: --limit: " << limit << " factorizations of this degree-"
        << analysis.degree() << " polynomial (it has " << report.ordering_count
        << ") exceed what one run computes: at most " << max_factors
        << " factors H_i in all (factors_computed), i.e. " << most
        << " factorizations; ask for fewer (--limit " << most
        << " or less) or for one (--order), or "
        << policy::raiseHint(policy::Limit::kFactorsComputed) << "\n";
    return kExitBadInput;
  }
  if (!options.order.empty()) {
    Result<Factorization<double>> f = factorizeInOrder(analysis, options.order);
    if (!f) {
      err << "dqanim factor: --order: " << f.error().message << "\n";
      return kExitBadInput;
    }
    report.factorizations.push_back(std::move(f).value());
  } else {
    report.factorizations = factorizeAll(analysis, limit);
  }
  if (const int code = checkFinite(report, name, err); code != kExitSuccess) return code;
  std::optional<ExactFactorReport> exact;
  if (options.exact) {
    exact = computeExact(*input, analysis, report.factorizations);
    report.exact = &*exact;
    if (!exact->analysis.split) err << "dqanim factor: " << name << ": " << exact->fallback << "\n";
  }
  if (!options.urdf.empty()) {
    if (const int code = writeUrdfFiles(options.urdf, report, err); code != kExitSuccess) {
      return code;
    }
  }
  const std::string output =
      options.format == "text" ? formatFactorText(report) : formatFactorJson(report);
  out << output;
  out.flush();
  // A failed write to standard output is reported once, by cli::run() (standard_streams.hpp).
  return out ? kExitSuccess : kExitFailure;
}

}  // namespace

void addFactorCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<FactorOptions>();
  CLI::App* cmd = app.add_subcommand(
      "factor",
      "Factor a motion polynomial into linear rotation factors: every one of its n! "
      "factorizations P = (t - H1)...(t - Hn) (thesis Theorem 6.23), with accuracy measures.");
  cmd->add_option("file", options->file, "Input JSON file, or - for stdin (the default)");
  CLI::Option* order =
      cmd->add_option("--order", options->order,
                      "Only the factorization for this order: comma-separated 0-based indices "
                      "into quadratic_factors, the first one divided off first (giving Hn)")
          ->delimiter(',');
  cmd->add_option("--limit", options->limit, "At most N factorizations (the first N orders)")
      ->check(CLI::Validator(
          [](std::string& value) {
            return value.find_first_not_of("0123456789") == std::string::npos &&
                           value.find_first_not_of('0') != std::string::npos
                       ? std::string()
                       : "expected a whole number of at least 1, got " + value;
          },
          "N >= 1"))
      ->excludes(order);
  cmd->add_option("--format", options->format, "json (default) or text")
      ->check(CLI::IsMember({"json", "text"}));
  cmd->add_flag("--exact", options->exact,
                "Also factor in exact rational arithmetic (GMP) when the norm polynomial splits "
                "into quadratics over Q; otherwise say so and keep the floating-point result");
  cmd->add_option("--urdf", options->urdf,
                  "Write the open revolute chain of each factorization as URDF: FILE for one "
                  "factorization, FILE-1, FILE-2, ... (before the extension) for several");
  cmd->footer(kHelpFooter);
  cmd->callback([options, &exit_code]() { exit_code = runFactor(*options, std::cout, std::cerr); });
}

}  // namespace dqanim::cli
