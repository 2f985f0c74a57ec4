// `dqanim factor`: every factorization of a motion polynomial into linear rotation factors
// (thesis §6.2; docs/motion-polynomials.md).
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/mechanism/factor_report.hpp"

namespace dqanim::cli {
namespace {

/// `factor` exits 3 when the polynomial is a motion polynomial but not generic and not factorable.
constexpr int kExitNotGeneric = 3;

constexpr const char* kFactorHelpFooter = R"(Input (a JSON file, or - / nothing for stdin), one of
  {"coefficients": [[w,x,y,z,dw,dx,dy,dz], ...]}   ascending powers, c0 first: P = sum c_i t^i
  {"factors": [[w,x,y,z,dw,dx,dy,dz], ...]}        P = (t - H1)(t - H2)...(t - Hn), expanded first
and optionally "parameters": [t, ..., null] (null is infinity: each factorization then has
"joint_angles", one row [theta1, ..., thetan] in radians per parameter, 0 at t = infinity) and
"comment": "...". Numbers are JSON numbers or strings: "-3/7", "2", "0.25", "1e-3".
`dqanim design`'s JSON output is an input as it stands (its "polynomial" and "parameters";
with --exact its exact curve): dqanim design poses.json | dqanim factor --format text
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

struct FactorOptions {
  std::string file = "-";
  std::string format = "json";
  std::string urdf;
  mechanism::FactorOptions job;
};

int runFactor(const FactorOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.urdf.empty() && options.file != "-" && sameFile(options.urdf, options.file)) {
    err << "dqanim factor: --urdf: " << options.urdf << " is the input file\n";
    return kExitBadInput;
  }
  const Result<std::string> text =
      options.file == "-"
          ? readDescriptorBounded(STDIN_FILENO, mechanism::kMaxFactorInputBytes, "<stdin>",
                                  "a JSON file")
          : readFileBounded(options.file, mechanism::kMaxFactorInputBytes, "a JSON file");
  if (!text) {
    err << "dqanim factor: " << text.error().message << "\n";
    return kExitBadInput;
  }
  const Result<mechanism::FactorInput> input =
      mechanism::parseFactorInput(*text, options.file, commandPolicy());
  if (!input) {
    err << "dqanim factor: " << input.error().message << "\n";
    return kExitBadInput;
  }
  const mechanism::FactorOutcome outcome =
      mechanism::factorMotionPolynomial(*input, options.job, commandPolicy());
  const Result<mechanism::FactorReport>& report = outcome.report;
  if (!report) {
    err << "dqanim factor: " << report.error().message << "\n";
    if (outcome.not_generic) return kExitNotGeneric;
    return report.error().kind == ErrorKind::kBadInput ? kExitBadInput : kExitFailure;
  }
  if (report->exact && !report->exact->analysis.split) {
    err << "dqanim factor: " << input->name << ": " << report->exact->fallback << "\n";
  }
  if (!options.urdf.empty()) {
    // Every numbered file too: chain.urdf writes chain-1.urdf, which may be the input.
    std::vector<InputFile> inputs;
    if (options.file != "-") inputs.push_back({options.file, "the input file"});
    const auto written = mechanism::writeFactorUrdfs(options.urdf, *report, inputs);
    if (!written) {
      const bool refused = written.error().kind == ErrorKind::kBadInput;
      err << "dqanim factor: " << (refused ? "" : "--urdf: ") << written.error().message << "\n";
      return refused ? kExitBadInput : kExitFailure;
    }
    err << "dqanim factor: wrote " << countText(written->size(), "URDF file") << ": "
        << pathList(*written) << "\n";
  }
  out << (options.format == "text" ? mechanism::formatFactorText(*report)
                                   : mechanism::formatFactorJson(*report));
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
      cmd->add_option("--order", options->job.order,
                      "Only the factorization for this order: comma-separated 0-based indices "
                      "into quadratic_factors, the first one divided off first (giving Hn)")
          ->delimiter(',');
  cmd->add_option("--limit", options->job.limit, "At most N factorizations (the first N orders)")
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
  cmd->add_flag("--exact", options->job.exact,
                "Also factor in exact rational arithmetic (GMP) when the norm polynomial splits "
                "into quadratics over Q; otherwise say so and keep the floating-point result");
  cmd->add_option("--urdf", options->urdf,
                  "Write the open revolute chain of each factorization as URDF: FILE for one "
                  "factorization, FILE-1, FILE-2, ... (before the extension) for several");
  cmd->footer(kFactorHelpFooter);
  cmd->callback([options, &exit_code]() { exit_code = runFactor(*options, std::cout, std::cerr); });
}

}  // namespace dqanim::cli
