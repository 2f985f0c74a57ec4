#pragma once
/// \file
/// A factorization job (`dqanim factor`): every factorization P = (t − H_1)⋯(t − H_n) of a motion
/// polynomial into linear rotation factors (thesis Theorem 6.23), optionally also in exact
/// rational arithmetic, as a report value; its JSON output with stable keys, its text output in
/// the thesis's notation with small fractions recognised, and the URDF of its open chains.
///
///   Result<FactorInput> input = parseFactorInput(text, "p.json");        // factor_input.hpp
///   FactorOutcome outcome = factorMotionPolynomial(*input, {.exact = true});
///   std::string json = formatFactorJson(*outcome.report);

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/common/input_file.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/exact/exact_factorization.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "dqanim/mechanism/factor_input.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::mechanism {

/// The number of factorizations computed when FactorOptions::limit is 0: all n! up to n = 7, the
/// first 7! = 5040 beyond.
inline constexpr std::size_t kDefaultFactorizationLimit = 5040;

/// What factorMotionPolynomial() computes (each member has a default, so that designated
/// initializers may name only some: `{.exact = true}`).
struct FactorOptions {
  /// Only the factorization for this order (0-based indices into the quadratic factors, the first
  /// one divided off first, giving H_n); empty: the first `limit` orders.
  std::vector<int> order{};
  /// At most this many factorizations (the first orders); 0 is kDefaultFactorizationLimit.
  std::size_t limit = 0;
  /// Also factor in exact rational arithmetic (FactorReport::exact).
  bool exact = false;
};

/// The exact part of a report (FactorOptions::exact).
struct ExactFactorReport {
  ExactMotionPolynomialAnalysis analysis;
  /// One per factorization of the report, in the same order (empty unless analysis.split).
  std::vector<ExactFactorization> factorizations;
  /// When the exact computation was given up: "REASON: falling back to floating point".
  std::string fallback;
};

/// The result of a factorization job.
struct FactorReport {
  MotionPolynomialAnalysis<double> analysis;
  std::vector<Factorization<double>> factorizations;
  /// How many orderings exist in all (factorizations may hold fewer, per limit / order).
  std::size_t ordering_count = 0;
  /// The exact results when asked for (FactorOptions::exact).
  std::optional<ExactFactorReport> exact;
  /// The input's "parameters": each factorization's joint angles are given at them.
  std::vector<ProjectiveParameter> parameters;
};

/// What factorMotionPolynomial() gives: the report, or the error that stopped the job.
struct FactorOutcome {
  /// The report, or an error naming the input: ErrorKind::kBadInput for the input's fault,
  /// ErrorKind::kFailure for a factorization whose factors or product overflow double.
  Result<FactorReport> report;
  /// Whether the error is that the polynomial is a motion polynomial that is not generic: it has
  /// no factorization into rotations, or infinitely many (`dqanim factor` exits 3 for it).
  bool not_generic = false;
};

/// Runs the job: analyzeMotionPolynomial(), then factorizeInOrder() for options.order or
/// factorizeAll() for the first options.limit orders, then, with options.exact, analyzeExactly()
/// and one exact factorization per floating one (the same orders); an exact computation that is
/// given up is no error (ExactFactorReport::fallback says why).
///
/// Errors name input.name: "NAME: not a motion polynomial: REASON." and, on a second line, the
/// dual part of the norm polynomial; "NAME: the motion polynomial is not generic and cannot be
/// factored: REASON." (FactorOutcome::not_generic); "NAME: cannot be factored in double
/// precision: REASON."; an order that is no order of the quadratic factors, "--order: …", and more
/// factorizations than the policy's `factors_computed` allows (counting n factors H_i per
/// factorization), "--limit: …" (the options are named as `dqanim factor` spells them); and
/// "NAME: the factorization for order … failed numerically: …" (ErrorKind::kFailure).
FactorOutcome factorMotionPolynomial(const FactorInput& input, const FactorOptions& options = {},
                                     const policy::Policy& policy = {});

/// The JSON output: keys degree, monic, norm_polynomial, quadratic_factors, generic,
/// factorizations (each order, factors, backward_error, plus conditioning, quadratic_of_factor,
/// rotation_residual, warnings), and the extra keys study_residual, multiplicities, separation,
/// distance_to_real_axis, primal_factor_measure, ordering_count, parameter_scale, warnings.
/// Deterministic (same input, same bytes), arrays of numbers on one line, two-space indented,
/// ending in a newline. With report.exact, the key "exact" as well: {"split": true, "monic",
/// "norm_polynomial", "quadratic_factors", "factorizations": [{"order", "factors"}]} with every
/// number a string "p/q" (or "p" for integers), or {"split": false, "message": "… falling back to
/// floating point"}.
std::string formatFactorJson(const FactorReport& report);

/// The text output (thesis notation with fractions recognised), ending in a newline. With a split
/// report.exact, the polynomial, its norm polynomial, the quadratic factors and the factors in
/// exact fractions instead; with one that fell back, its message first and then the floating
/// text.
std::string formatFactorText(const FactorReport& report);

/// Writes the open revolute chain of each factorization as URDF (writeChainUrdfs(),
/// urdf_writer.hpp: `file` for one factorization, FILE-1, FILE-2, … for several), robots named
/// dqanim_factorization_K; the exact factors (rounded) when report.exact split. The paths
/// written, or the first write error.
/// Every path is first checked against `inputs` (writeChainUrdfs()).
Result<std::vector<std::filesystem::path>> writeFactorUrdfs(
    const std::filesystem::path& file, const FactorReport& report,
    const std::vector<InputFile>& inputs = {});

}  // namespace dqanim::mechanism
