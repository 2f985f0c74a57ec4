#pragma once
// The pieces of the factorization and design reports (factor_report.cpp, design_report.cpp):
// numbers, dual quaternions and factorizations as JSON and as text, so that a design's
// factorizations read exactly as a factorization job prints them. Private to the mechanism
// library.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dqanim/kinematics/exact/exact_factorization.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"
#include "dqanim/mechanism/factor_report.hpp"

namespace dqanim::mechanism {

/// x without the sign of a zero: no "-0" in the outputs. (NaN and ±∞ need nothing: nlohmann
/// writes them as null.)
inline double clean(double x) { return x == 0.0 ? 0.0 : x; }

/// A measure as JSON: null when it is not finite (JSON has no ∞; an overflowing factorization's
/// measures are +∞).
nlohmann::ordered_json finiteOrNull(double x);

/// [w, x, y, z, dw, dx, dy, dz] with no "-0".
nlohmann::ordered_json dualQuaternionJson(const DualQuaterniond& q);
/// [w, x, y, z, dw, dx, dy, dz] as strings "p/q" (or "p" for integers), in lowest terms.
nlohmann::ordered_json exactDualQuaternionJson(const RationalDualQuaternion& q);
/// A parameter t as JSON: its value, null for t = ∞.
nlohmann::ordered_json parameterJson(const ProjectiveParameter& t);
/// A parameter t as text: small fractions recognised, "∞".
std::string parameterText(const ProjectiveParameter& t);

/// The joint angles of the factorization's revolute chain at each parameter: row k holds θ_i =
/// jointAngleOfParameter(H_i, t_k) ∈ [0, 2π) for i = 1 … n (radians; 0 at t = ∞, the home
/// configuration), the angle link i has turned relative to link i − 1 about joint i's axis.
std::vector<std::vector<double>> jointAnglesAt(const Factorization<double>& f,
                                               const std::vector<ProjectiveParameter>& parameters);

/// One element of the JSON output's "factorizations": order, factors, backward_error,
/// quadratic_of_factor, conditioning, rotation_residual, warnings; with `parameters`
/// "joint_angles" too: one row of jointAnglesAt() per parameter, in radians.
nlohmann::ordered_json factorizationJson(const Factorization<double>& f,
                                         const std::vector<ProjectiveParameter>& parameters = {});
/// The "exact" object of formatFactorJson(): {"split": true, "monic", "norm_polynomial",
/// "quadratic_factors", "factorizations"} or {"split": false, "message"}.
nlohmann::ordered_json exactFactorJson(const ExactFactorReport& e);
/// JSON text with arrays of scalars on one line and two-space indentation, ending in a newline.
std::string formatJsonCompact(const nlohmann::ordered_json& j);

/// "0,1,2": an order of quadratic factors.
std::string orderText(const std::vector<int>& order);

/// "(t - H1)(t - H2)(t - H3)" for 3: the product of n linear factors, every one written out.
std::string linearFactorsText(std::size_t n);

/// The best fraction p/q with 1 ≤ q ≤ max_denominator (continued-fraction convergents and their
/// semiconvergents), if |x − p/q| ≤ tolerance·max(1, |x|).
std::optional<std::pair<std::int64_t, std::int64_t>> recognizeFraction(double x,
                                                                       std::int64_t max_denominator,
                                                                       double tolerance);
/// x as a small fraction ("-3/7", "2") when recognizeFraction(x, 1000, 1e-9) finds one, otherwise
/// with 12 significant digits (formatSignificant()). The number format of the text outputs.
std::string formatExactOrDecimal(double x);
/// A dual quaternion in the thesis's notation with small fractions recognised.
std::string formatDualQuaternionText(const DualQuaterniond& q);
/// One factorization in the text output ("factorization K of N (order …): P = (t - H1)…" and a
/// line per factor, and with `parameters` a line of joint angles in degrees per parameter),
/// beginning with an empty line; `index` is 0-based, `count` N as text.
std::string formatFactorizationText(const Factorization<double>& f, std::size_t index,
                                    const std::string& count,
                                    const std::vector<ProjectiveParameter>& parameters = {});

}  // namespace dqanim::mechanism
