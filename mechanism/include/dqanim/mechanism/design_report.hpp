#pragma once
/// \file
/// A design job (`dqanim design`): the motion polynomial through three or four poses (the
/// quadratic of Brunnthaler–Schröcker–Husty, the cubic of Hegedüs–Schicho–Schröcker), its
/// factorizations and its Bennett or 6R linkage, exactly where it can be; its JSON output
/// (polynomial, parameters, factorizations, linkage), its text for people and the URDF of its open
/// chains. The factorizations are written as factor_report.hpp's outputs write them.
///
///   Result<DesignInput> input = parseDesignInput(text, "poses.json");
///   Result<DesignReport> report = designMotion(*input, {.exact = true});
///   std::string json = formatDesignJson(*report);

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/common/input_file.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/exact/exact_design.hpp"
#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"
#include "dqanim/policy/policy.hpp"
#include "dqanim/scene/design_input.hpp"

namespace dqanim::mechanism {

/// Largest input a reader should accept, in bytes (three poses take a few hundred bytes);
/// `dqanim design` reads at most this much.
inline constexpr std::uintmax_t kMaxDesignInputBytes = std::uintmax_t{1} << 20;

/// A parsed design input: its poses in floating point and, when every number and rotation is
/// rational, exactly.
struct DesignInput {
  /// The name of the input in messages ("<stdin>" for "-").
  std::string name;
  /// The unit poses, parameters, free parameter and warnings (scene::parseDesignInput()).
  scene::DesignInput floating;
  /// The poses as Study numbers in ℚ, the parameters and the free parameter, each number as
  /// written ("p/q", integers and decimals exactly: 0.1 is 1/10); std::nullopt when one is not
  /// rational (which pose forms are is in exact_design.hpp).
  std::optional<ExactDesignInput> exact;
  /// Why `exact` is empty ("/poses/1/rotation: a turn of 30° has no rational quaternion …").
  std::string inexact_reason;
};

/// Parses a design document (scene/design_input.hpp: {"poses": [...], "parameters": [...],
/// "free_parameter": μ, "comment": "…"}); `source` names it in messages ("-" is shown as
/// "<stdin>"). Errors read "NAME: /poses/1/rotation: …", syntax errors "NAME:LINE:COL: syntax
/// error: …"; an input that is not rational is no error (DesignInput::exact).
Result<DesignInput> parseDesignInput(std::string_view text, std::string_view source,
                                     const policy::Policy& policy = {});

/// What designMotion() computes.
struct DesignOptions {
  /// Also design in exact rational arithmetic (DesignReport::exact).
  bool exact = false;
};

/// The result of a design job.
struct DesignReport {
  PoseInterpolation design;
  /// The input's warnings (e.g. a dual quaternion slightly off the Study quadric, projected).
  std::vector<std::string> warnings;
  /// The exact design when asked for (DesignOptions::exact); its `exact` flag says whether it
  /// succeeded, exactFallbackMessage() why not.
  std::optional<ExactPoseInterpolation> exact;
};

/// Runs the job: interpolatePoses() through the floating poses and, with options.exact,
/// designExactly() for the exact ones. A four-pose input without "free_parameter" then gets the
/// simplest fraction within the default's accuracy (simpleFreeParameter()) as μ of its exact
/// poses, and the floating design is redone with the same μ, so that both describe the same
/// curve. An input that is not rational, or an exact design that fails, is no error
/// (report.exact says why). Errors: "NAME: no motion through the poses: REASON"
/// (ErrorKind::kBadInput).
Result<DesignReport> designMotion(const DesignInput& input, const DesignOptions& options = {});

/// The JSON output, keys in this order: polynomial (ascending coefficients C_0, C_1, C_2, each
/// [w, x, y, z, dw, dx, dy, dz]: the input format of `dqanim factor`), parameters (t of each pose,
/// null for ∞), factorizations (as formatFactorJson() prints them: of the monic C_n⁻¹ C), linkage
/// (kind "bennett" or "6R", configuration, joint_axes as Plücker lines, denavit_hartenberg), and
/// the extra keys free_parameter (a cubic's μ, null for three poses) and warnings. Deterministic,
/// ending in a newline. With report.exact, the key "exact" as well: {"split": true,
/// "polynomial", "parameters", "free_parameter", "monic", "norm_polynomial",
/// "quadratic_factors", "factorizations"} with every number a string "p/q" (parameters null for
/// ∞), or {"split": false, "message": "… falling back to floating point"}.
std::string formatDesignJson(const DesignReport& report);

/// The text output: the curve, its factorizations and the linkage's table, ending in a newline.
/// With report.exact, the curve, the parameters and the factors in fractions follow (or the line
/// "exact: … falling back to floating point" comes first).
std::string formatDesignText(const DesignReport& report);

/// "REASON: falling back to floating point", the message of an exact design that failed.
std::string exactFallbackMessage(const ExactPoseInterpolation& exact);

/// Writes the open chain of every factorization as URDF (writeChainUrdfs(), urdf_writer.hpp),
/// robots named dqanim_design_factorization_K, based at the leading coefficient C_n so that each
/// end effector follows C(t) = C_n (t − H_1)⋯(t − H_n) itself, through the given poses. The paths
/// written, or the first write error.
/// Every path is first checked against `inputs` (writeChainUrdfs()).
Result<std::vector<std::filesystem::path>> writeDesignUrdfs(
    const std::filesystem::path& file, const DesignReport& report,
    const std::vector<InputFile>& inputs = {});

}  // namespace dqanim::mechanism
