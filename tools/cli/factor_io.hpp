#pragma once
/// \file
/// Input and output of `dqanim factor`: the JSON input (coefficients or linear factors, numbers as
/// JSON numbers or exact strings like "-3/7"), the JSON output with stable keys, and the text
/// output in the thesis's notation with small fractions recognised.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/exact/exact_factorization.hpp"
#include "dqanim/kinematics/polynomial/dual_quaternion_polynomial.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::cli {

/// Highest degree accepted (65 coefficients or 64 factors). The analysis finds the roots of a
/// norm polynomial of twice the degree through a dense eigenvalue problem (cubic cost): degree 64
/// takes milliseconds, while an unbounded count lets a small file run arbitrarily long.
/// The resource policy's default `polynomial_degree`; parseFactorInput() takes the policy's value.
inline constexpr std::size_t kMaxFactorDegree =
    policy::defaultLimit(policy::Limit::kPolynomialDegree);
/// Largest input read, in bytes (65 coefficients take a few kilobytes even with exact fractions).
inline constexpr std::uintmax_t kMaxFactorInputBytes = std::uintmax_t{1} << 20;

/// A parsed `dqanim factor` input.
struct FactorInput {
  /// The polynomial to factor (for a "factors" input: their product, expanded).
  DualQuaternionPolynomiald polynomial;
  /// The given linear factors H_1…H_n when the input was {"factors": …}; empty otherwise.
  std::vector<DualQuaterniond> factors;
  /// The coefficients (for a "coefficients" input) or the factors (for "factors") in exact
  /// rational arithmetic, each number as written: integers and "p/q" exactly, decimals ("0.25",
  /// "1e-3") as the decimal fraction they spell, JSON numbers with a fraction part or exponent by
  /// their shortest round-trip decimal (0.1 is 1/10). Their product is left to exactPolynomial(),
  /// so that a run without --exact does not pay for it.
  std::vector<RationalDualQuaternion> exact_entries;

  /// The polynomial in exact rational arithmetic (for a "factors" input: their exact product).
  RationalDualQuaternionPolynomial exactPolynomial() const {
    return factors.empty() ? RationalDualQuaternionPolynomial(exact_entries)
                           : RationalDualQuaternionPolynomial::fromLinearFactors(exact_entries);
  }
};

/// Parses one number of the input at JSON pointer `pointer`: a JSON number, or a string holding an
/// integer ("5"), a fraction of integers ("-3/7", converted by one correctly rounded division) or
/// a decimal ("0.25", "1e-3"). Errors name the pointer and what was found.
Result<double> parseNumber(const std::string& text, const std::string& pointer);

/// The exact rational a number string spells that parseNumber() accepted: "p/q" and integers
/// exactly, decimals with an optional exponent as a decimal fraction; anything else (and
/// exponents beyond ±1000) as the exact value of the double parseNumber() gives, `value`.
mpq_class exactNumber(const std::string& text, double value);

/// The exact rational of a JSON number: integers exactly, others by their shortest round-trip
/// decimal (0.1 is 1/10, as a user typed it). Precondition: finite.
mpq_class exactJsonNumber(const nlohmann::ordered_json& x);

/// The exact rational of a JSON number or of a number string ("-3/7", "0.25"); std::nullopt for
/// anything else (a non-finite number, another type, a string that is no number).
std::optional<mpq_class> exactJsonValue(const nlohmann::ordered_json& x);

/// Parses the whole input document. `source` names it in messages ("-" is shown as "<stdin>").
/// The text is read by scene::parseJsonDocument(), like a scene file: comments allowed, a
/// duplicate key refused, syntax errors as "NAME:LINE:COL: syntax error: …". Accepted keys:
/// "coefficients" (ascending, c0 first, each [w, x, y, z, dw, dx, dy, dz]) or "factors" (each
/// [8 numbers], meaning (t − H_1)⋯(t − H_n)), and an optional "comment" string. Unknown keys are
/// refused, with scene::closestMatch()'s suggestion when one is close; more than
/// kMaxFactorDegree + 1 coefficients (kMaxFactorDegree factors) are refused as too many.
/// The degree limit is the policy's `polynomial_degree`.
Result<FactorInput> parseFactorInput(const std::string& text, const std::string& source,
                                     const policy::Policy& policy = {});

/// The best fraction p/q with 1 ≤ q ≤ max_denominator (continued-fraction convergents and their
/// semiconvergents), if |x − p/q| ≤ tolerance·max(1, |x|).
std::optional<std::pair<std::int64_t, std::int64_t>> recognizeFraction(double x,
                                                                       std::int64_t max_denominator,
                                                                       double tolerance);

/// x as a small fraction ("-3/7", "2") when recognizeFraction(x, 1000, 1e-9) finds one, otherwise
/// with 12 significant digits (formatSignificant()). The number format of the text output, whose
/// polynomials and dual quaternions formatPolynomial() / formatDualQuaternion() lay out.
std::string formatExactOrDecimal(double x);

/// The exact part of the output (`dqanim factor --exact`).
struct ExactFactorReport {
  ExactMotionPolynomialAnalysis analysis;
  /// One per factorization of the report, in the same order (empty unless analysis.split).
  std::vector<ExactFactorization> factorizations;
  /// When the exact computation was given up: "REASON: falling back to floating point".
  std::string fallback;
};

/// What the output reports besides the analysis.
struct FactorReport {
  const MotionPolynomialAnalysis<double>* analysis = nullptr;
  std::vector<Factorization<double>> factorizations;
  /// How many orderings exist in all (factorizations may hold fewer, per --limit / --order).
  std::size_t ordering_count = 0;
  /// The exact results when asked for (--exact), else null.
  const ExactFactorReport* exact = nullptr;
};

/// The JSON output: keys degree, monic, norm_polynomial, quadratic_factors, generic,
/// factorizations (each order, factors, backward_error, plus conditioning, quadratic_of_factor,
/// rotation_residual, warnings), and the extra keys study_residual, multiplicities, separation,
/// distance_to_real_axis, primal_factor_measure, ordering_count, warnings. Deterministic (same input, same bytes),
/// two-space indented, ending in a newline. With report.exact, the key "exact" as well: {"split":
/// true, "monic", "norm_polynomial", "quadratic_factors", "factorizations": [{"order",
/// "factors"}]} with every number a string "p/q" (or "p" for integers), or {"split": false,
/// "message": "… falling back to floating point"}.
std::string formatFactorJson(const FactorReport& report);

/// The text output (thesis notation with fractions recognised), ending in a newline. With a split
/// report.exact, the polynomial, its norm polynomial, the quadratic factors and the factors in
/// exact fractions instead; with one that fell back, its message first and then the floating
/// text.
std::string formatFactorText(const FactorReport& report);

// The pieces of the outputs, shared with `dqanim design` (design_io.hpp).

/// [w, x, y, z, dw, dx, dy, dz] with no "-0".
nlohmann::ordered_json dualQuaternionJson(const DualQuaterniond& q);
/// One element of the JSON output's "factorizations": order, factors, backward_error,
/// quadratic_of_factor, conditioning, rotation_residual, warnings.
nlohmann::ordered_json factorizationJson(const Factorization<double>& f);
/// JSON text with arrays of scalars on one line and two-space indentation, ending in a newline.
std::string formatJsonCompact(const nlohmann::ordered_json& j);
/// One factorization in the text output ("factorization K of N (order …): P = (t - H1)…" and a
/// line per factor), beginning with an empty line; `index` is 0-based.
std::string formatFactorizationText(const Factorization<double>& f, std::size_t index,
                                    std::size_t count);
/// A dual quaternion in the thesis's notation with small fractions recognised.
std::string formatDualQuaternionText(const DualQuaterniond& q);
/// "p/q" in lowest terms, "p" for an integer (GMP's canonical form).
std::string rationalText(const mpq_class& x);
/// [w, x, y, z, dw, dx, dy, dz] as strings "p/q" (or "p" for integers), in lowest terms.
nlohmann::ordered_json exactDualQuaternionJson(const RationalDualQuaternion& q);
/// The "exact" object of formatFactorJson(): {"split": true, "monic", "norm_polynomial",
/// "quadratic_factors", "factorizations"} or {"split": false, "message"}.
nlohmann::ordered_json exactFactorJson(const ExactFactorReport& e);

}  // namespace dqanim::cli
