#pragma once
/// \file
/// The outputs of `dqanim design`: the JSON document (polynomial, parameters, factorizations,
/// linkage) and the text for people. The factorizations are written by factor_io's functions, so
/// they read exactly as `dqanim factor` prints them.

#include <string>
#include <vector>

#include "dqanim/kinematics/exact/exact_design.hpp"
#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"

namespace dqanim::cli {

/// The JSON output, keys in this order: polynomial (ascending coefficients C_0, C_1, C_2, each
/// [w, x, y, z, dw, dx, dy, dz]: the input format of `dqanim factor`), parameters (t of each pose,
/// null for ∞), factorizations (as `dqanim factor` prints them: of the monic C_n⁻¹ C), linkage
/// (kind "bennett" or "6R", configuration, joint_axes as Plücker lines, denavit_hartenberg), and
/// the extra keys free_parameter (a cubic's μ, null for three poses) and warnings. Deterministic,
/// ending in a newline. With `exact` (--exact), the key "exact" as well: {"split": true,
/// "polynomial", "parameters", "free_parameter", "monic", "norm_polynomial",
/// "quadratic_factors", "factorizations"} with every number a string "p/q" (parameters null for
/// ∞), or {"split": false, "message": "… falling back to floating point"}.
std::string formatDesignJson(const PoseInterpolation& design,
                             const std::vector<std::string>& warnings,
                             const ExactPoseInterpolation* exact = nullptr);

/// The text output: the curve, its factorizations and the linkage's table, ending in a newline.
/// With `exact`, the curve, the parameters and the factors in fractions follow (or the line
/// "exact: … falling back to floating point" comes first).
std::string formatDesignText(const PoseInterpolation& design,
                             const std::vector<std::string>& warnings,
                             const ExactPoseInterpolation* exact = nullptr);

/// "REASON: falling back to floating point", the message of an exact design that failed.
std::string exactFallbackMessage(const ExactPoseInterpolation& exact);

}  // namespace dqanim::cli
