#pragma once
/// \file
/// The input of motion design (`dqanim design POSES.json`, the scene motion "through_poses"):
/// poses in any of the scene's pose forms and optional parameter values.
///
/// Document: {"poses": [POSE, POSE, POSE(, POSE)], "parameters": [t0, t1, …], "free_parameter": μ,
/// "comment": "…"}; each POSE
/// is an object of the pose forms of docs/scene-format.md ("translation"/"rotation",
/// "dual_quaternion", "matrix4"), where a "dual_quaternion" may be any non-zero multiple of a
/// unit one (8 Study numbers); "parameters" is optional, a number per pose or null for t = ∞ (for
/// four poses also the first three only); "free_parameter" (four poses only) is μ.
///
/// Example:
///
///     auto input = scene::parseDesignInput(text, "poses.json");  // the text of a POSES.json
///     if (!input) return input.error();  // "poses.json: /poses/1: …"

#include <string>
#include <string_view>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::scene {

/// The most poses a design takes (three for a quadratic motion, four for a cubic).
inline constexpr std::size_t kMaxDesignPoses = 4;

/// A parsed design input.
struct DesignInput {
  std::vector<DualQuaterniond> poses;  ///< unit dual quaternions
  /// One per pose (or the first three of four) when the input gives "parameters"; empty for the
  /// defaults.
  std::vector<ProjectiveParameter> parameters;
  /// "free_parameter" of a cubic (NaN: the default).
  CubicDesignOptions cubic;
  /// E.g. a dual quaternion off the Study quadric within the tolerance, which was projected.
  std::vector<std::string> warnings;
};

/// Parses a design document; errors read "NAME: /poses/1/rotation: …" like the scene's, syntax
/// errors "NAME:LINE:COL: syntax error: …". Never throws.
Result<DesignInput> parseDesignInput(std::string_view text, std::string_view display_name,
                                     const policy::Policy& policy = {});

}  // namespace dqanim::scene
