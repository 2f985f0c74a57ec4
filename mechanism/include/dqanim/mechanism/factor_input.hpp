#pragma once
/// \file
/// The input of a factorization (`dqanim factor FILE`, dqanim::mechanism::factorMotionPolynomial()):
/// a JSON document of coefficients or linear factors, numbers as JSON numbers or exact strings
/// like "-3/7", read into floating-point and exact rational values.
///
/// Document: {"coefficients": [[w, x, y, z, dw, dx, dy, dz], …]} (ascending, c0 first) or
/// {"factors": [[8 numbers], …]} (meaning (t − H_1)⋯(t − H_n)), an optional "parameters" list
/// (numbers, "p/q" strings, null for ∞) at which the output gives the joint angles, and an
/// optional "comment" string. `dqanim design`'s JSON output is accepted as it stands: its
/// "polynomial" (or, when exact, "exact"/"polynomial") are the coefficients and its "parameters"
/// the poses' parameters; the other keys design writes are ignored.

#include <cstdint>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/exact/exact_factorization.hpp"
#include "dqanim/kinematics/polynomial/dual_quaternion_polynomial.hpp"
#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::mechanism {

/// Highest degree accepted (65 coefficients or 64 factors). The analysis finds the roots of a
/// norm polynomial of twice the degree through a dense eigenvalue problem (cubic cost): degree 64
/// takes milliseconds, while an unbounded count lets a small file run arbitrarily long.
/// The resource policy's default `polynomial_degree`; parseFactorInput() takes the policy's value.
inline constexpr std::size_t kMaxFactorDegree =
    policy::defaultLimit(policy::Limit::kPolynomialDegree);
/// Largest input a reader should accept, in bytes (65 coefficients take a few kilobytes even with
/// exact fractions); `dqanim factor` reads at most this much.
inline constexpr std::uintmax_t kMaxFactorInputBytes = std::uintmax_t{1} << 20;

/// A parsed factorization input.
struct FactorInput {
  /// The name of the input in messages ("<stdin>" for "-"), as parseFactorInput() was given it.
  std::string name;
  /// The polynomial to factor (for a "factors" input: their product, expanded).
  DualQuaternionPolynomiald polynomial;
  /// The given linear factors H_1…H_n when the input was {"factors": …}; empty otherwise.
  std::vector<DualQuaterniond> factors;
  /// The coefficients (for a "coefficients" input) or the factors (for "factors") in exact
  /// rational arithmetic, each number as written: integers and "p/q" exactly, decimals ("0.25",
  /// "1e-3") as the decimal fraction they spell, JSON numbers with a fraction part or exponent by
  /// their shortest round-trip decimal (0.1 is 1/10). Their product is left to exactPolynomial(),
  /// so that a run without the exact computation does not pay for it.
  std::vector<RationalDualQuaternion> exact_entries;
  /// "parameters": where the output gives each factorization's joint angles (t = ∞ as b = 0);
  /// `dqanim design`'s output carries its poses' parameters here.
  std::vector<ProjectiveParameter> parameters;

  /// The polynomial in exact rational arithmetic (for a "factors" input: their exact product).
  RationalDualQuaternionPolynomial exactPolynomial() const {
    return factors.empty() ? RationalDualQuaternionPolynomial(exact_entries)
                           : RationalDualQuaternionPolynomial::fromLinearFactors(exact_entries);
  }
};

/// Parses the whole input document. `source` names it in messages ("-" is shown as "<stdin>").
/// The text is read by scene::parseJsonDocument(), like a scene file: comments allowed, a
/// duplicate key refused, syntax errors as "NAME:LINE:COL: syntax error: …"; other errors read
/// "NAME: POINTER: …" ("NAME: /coefficients/2/5: expected a number or a string like \"-3/7\",
/// got a boolean"). Accepted keys: "coefficients" or "factors" (exactly one), "comment". Unknown
/// keys are refused, with scene::closestMatch()'s suggestion when one is close; more than
/// `polynomial_degree` + 1 coefficients (`polynomial_degree` factors) of `policy` are refused as
/// too many. A "factors" input whose expanded product leaves the range of double is refused too.
Result<FactorInput> parseFactorInput(const std::string& text, const std::string& source,
                                     const policy::Policy& policy = {});

}  // namespace dqanim::mechanism
