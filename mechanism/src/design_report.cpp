// A design job, its reports and its URDF (see design_report.hpp).
#include "dqanim/mechanism/design_report.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "dqanim/common/number_format.hpp"
#include "dqanim/kinematics/polynomial/polynomial_format.hpp"
#include "dqanim/mechanism/exact_number.hpp"
#include "dqanim/mechanism/urdf_writer.hpp"
#include "dqanim/scene/json_document.hpp"
#include "exact_design_input.hpp"
#include "report_format.hpp"

namespace dqanim::mechanism {
namespace {

using nlohmann::ordered_json;

ordered_json vector3(const Eigen::Vector3d& v) {
  return ordered_json::array({clean(v.x()), clean(v.y()), clean(v.z())});
}

/// A joint of the loop: its factor's name and the index of its factorization.
struct JointName {
  std::string factor;
  std::size_t factorization;
};

/// "H3" for ('H', 2). Appended piece by piece: `"H" + std::to_string(i)` trips a false
/// -Wrestrict of GCC 12.
std::string factorName(char letter, std::size_t i) {
  std::string name(1, letter);
  name += std::to_string(i + 1);
  return name;
}

/// The joints in loop order: H1…Hn of the first loop factorization, then Kn…K1 of the second.
std::vector<JointName> loopJoints(const PoseInterpolation& design) {
  const std::size_t n = design.factorizations[design.loop_factorizations[0]].factors.size();
  std::vector<JointName> joints;
  for (std::size_t i = 0; i < n; ++i) {
    joints.push_back({factorName('H', i), design.loop_factorizations[0]});
  }
  for (std::size_t i = n; i-- > 0;) {
    joints.push_back({factorName('K', i), design.loop_factorizations[1]});
  }
  return joints;
}

const char* linkageKind(const PoseInterpolation& design) {
  return design.polynomial.degree() == 2 ? "bennett" : "6R";
}

/// 6 significant digits; rounding noise below 1e-12 (offsets of a Bennett loop) as 0.
std::string tidy(double x) { return formatSignificant(std::abs(x) < 1e-12 ? 0.0 : x, 6); }

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

/// t = a/b in lowest terms ("∞" for b = 0).
std::string exactParameterText(const RationalParameter& t) {
  return t.isInfinite() ? std::string("∞") : rationalText(mpq_class(t.a / t.b));
}

/// The JSON of a parameter: its fraction as a string, null for ∞.
ordered_json exactParameterJson(const RationalParameter& t) {
  return t.isInfinite() ? ordered_json() : ordered_json(exactParameterText(t));
}

/// The "exact" object of the JSON output (see formatDesignJson()).
ordered_json exactDesignJson(const ExactPoseInterpolation& e) {
  ordered_json out;
  out["split"] = e.exact;
  if (!e.exact) out["message"] = exactFallbackMessage(e);
  if (!e.curve_exact) return out;
  ordered_json polynomial = ordered_json::array();
  for (const auto& c : e.polynomial.coefficients())
    polynomial.push_back(exactDualQuaternionJson(c));
  out["polynomial"] = polynomial;
  ordered_json parameters = ordered_json::array();
  for (const RationalParameter& t : e.parameters) parameters.push_back(exactParameterJson(t));
  out["parameters"] = parameters;
  out["free_parameter"] =
      e.free_parameter ? ordered_json(rationalText(*e.free_parameter)) : ordered_json();
  if (!e.exact) {
    ordered_json norm = ordered_json::array();
    for (const mpq_class& x : e.analysis.norm) norm.push_back(rationalText(x));
    if (!norm.empty()) out["norm_polynomial"] = norm;
    return out;
  }
  const ordered_json factoring = exactFactorJson({e.analysis, e.factorizations, {}});
  for (const auto& [key, value] : factoring.items()) {
    if (key != "split") out[key] = value;
  }
  return out;
}

/// The exact part of the text output: the curve, and its factorizations when they are exact.
std::string exactDesignText(const ExactPoseInterpolation& e) {
  std::ostringstream s;
  s << (e.exact ? "\nexact (rational arithmetic):\nparameters:"
                : "\nexact curve (rational arithmetic; its factors are irrational):\nparameters:");
  for (std::size_t k = 0; k < e.parameters.size(); ++k) {
    s << (k ? "," : "") << " t" << k << " = " << exactParameterText(e.parameters[k]);
  }
  s << "\nC(t) =";
  const auto& c = e.polynomial.coefficients();
  for (std::size_t i = c.size(); i-- > 0;) {
    s << " (" << formatDualQuaternion(c[i], rationalText) << ")";
    if (i > 1) s << " t^" << i << " +";
    if (i == 1) s << " t +";
  }
  s << "   (coprime integers)\n";
  if (e.free_parameter) s << "free parameter: " << rationalText(*e.free_parameter) << "\n";
  if (!e.analysis.norm.empty()) {
    s << "norm polynomial of the monic curve: " << formatPolynomial(e.analysis.norm, rationalText)
      << "\n";
  }
  for (std::size_t k = 0; k < e.factorizations.size(); ++k) {
    const ExactFactorization& f = e.factorizations[k];
    s << "factorization " << k + 1 << ", exact:";
    for (std::size_t i = 0; i < f.factors.size(); ++i) {
      s << (i ? "," : "") << " H" << i + 1 << " = "
        << formatDualQuaternion(f.factors[i], rationalText);
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace

std::string exactFallbackMessage(const ExactPoseInterpolation& exact) {
  return exact.reason + ": falling back to floating point";
}

std::string formatDesignJson(const DesignReport& report) {
  const PoseInterpolation& design = report.design;
  ordered_json out;
  ordered_json polynomial = ordered_json::array();
  for (const DualQuaterniond& c : design.polynomial.coefficients()) {
    polynomial.push_back(dualQuaternionJson(c));
  }
  out["polynomial"] = polynomial;
  ordered_json parameters = ordered_json::array();
  for (const ProjectiveParameter& t : design.parameters) parameters.push_back(parameterJson(t));
  out["parameters"] = parameters;
  ordered_json factorizations = ordered_json::array();
  for (const auto& f : design.factorizations) {
    factorizations.push_back(factorizationJson(f, design.parameters));
  }
  out["factorizations"] = factorizations;
  const ClosedLoopParameters& loop = design.linkage;
  const std::vector<JointName> joints = loopJoints(design);
  ordered_json linkage;
  linkage["kind"] = linkageKind(design);
  linkage["configuration"] = parameterJson(design.parameters.front());
  ordered_json axes = ordered_json::array();
  for (std::size_t i = 0; i < loop.axes.size(); ++i) {
    ordered_json axis;
    axis["factor"] = joints[i].factor;
    axis["factorization"] = joints[i].factorization;
    axis["direction"] = vector3(loop.axes[i].direction);
    axis["moment"] = vector3(loop.axes[i].moment);
    axes.push_back(axis);
  }
  linkage["joint_axes"] = axes;
  ordered_json dh = ordered_json::array();
  for (std::size_t i = 0; i < loop.axes.size(); ++i) {
    ordered_json row;
    row["d"] = clean(loop.offsets[i]);
    row["theta"] = clean(loop.joint_angles[i]);
    row["a"] = clean(loop.link_lengths[i]);
    row["alpha"] = clean(loop.twists[i]);
    dh.push_back(row);
  }
  linkage["denavit_hartenberg"] = dh;
  out["linkage"] = linkage;
  // Extra keys; the ones above are the fixed interface.
  out["free_parameter"] = std::isnan(design.free_parameter)
                              ? ordered_json()
                              : ordered_json(clean(design.free_parameter));
  out["warnings"] = report.warnings;
  if (report.exact) out["exact"] = exactDesignJson(*report.exact);
  return formatJsonCompact(out);
}

std::string formatDesignText(const DesignReport& report) {
  const PoseInterpolation& design = report.design;
  const std::optional<ExactPoseInterpolation>& exact = report.exact;
  std::ostringstream s;
  if (exact && !exact->exact) s << "exact: " << exactFallbackMessage(*exact) << "\n";
  s << "parameters:";
  for (std::size_t k = 0; k < design.parameters.size(); ++k) {
    s << (k ? "," : "") << " t" << k << " = " << parameterText(design.parameters[k]);
  }
  s << "\nC(t) =";
  const auto& c = design.polynomial.coefficients();
  for (std::size_t i = c.size(); i-- > 0;) {
    s << " (" << formatDualQuaternionText(c[i]) << ")";
    if (i > 1) s << " t^" << i << " +";
    if (i == 1) s << " t +";
  }
  const int n = design.polynomial.degree();
  s << "\n  = C" << n << " " << linearFactorsText(static_cast<std::size_t>(n)) << " in "
    << design.factorizations.size() << " ways, C" << n << " = ("
    << formatDualQuaternionText(design.polynomial.leading()) << ")\n";
  if (!std::isnan(design.free_parameter)) {
    s << "free parameter: " << formatSignificant(design.free_parameter, 12) << "\n";
  }
  for (const std::string& w : report.warnings) s << "warning: " << w << "\n";
  for (std::size_t k = 0; k < design.factorizations.size(); ++k) {
    s << formatFactorizationText(design.factorizations[k], k,
                                 std::to_string(design.factorizations.size()), design.parameters);
  }
  const ClosedLoopParameters& loop = design.linkage;
  const std::vector<JointName> joints = loopJoints(design);
  s << "\n"
    << (n == 2 ? "Bennett" : "6R") << " linkage of factorizations "
    << design.loop_factorizations[0] + 1 << " and " << design.loop_factorizations[1] + 1
    << ", joints in loop order, at t = " << parameterText(design.parameters[0]) << " (pose 0):\n";
  for (std::size_t i = 0; i < loop.axes.size(); ++i) {
    const Line<double>& l = loop.axes[i];
    s << "  joint " << i << " (" << joints[i].factor << "): direction (" << tidy(l.direction.x())
      << ", " << tidy(l.direction.y()) << ", " << tidy(l.direction.z()) << "), point ("
      << tidy(l.point().x()) << ", " << tidy(l.point().y()) << ", " << tidy(l.point().z()) << ")\n";
  }
  s << "  Denavit-Hartenberg (joint i: d, theta; link i to joint i+1: a, alpha; angles in "
       "degrees):\n";
  for (std::size_t i = 0; i < loop.axes.size(); ++i) {
    s << "  " << i << ": d = " << tidy(loop.offsets[i])
      << ", theta = " << tidy(degrees(loop.joint_angles[i]))
      << ", a = " << tidy(loop.link_lengths[i]) << ", alpha = " << tidy(degrees(loop.twists[i]))
      << "\n";
  }
  if (exact && exact->curve_exact) s << exactDesignText(*exact);
  return s.str();
}

Result<DesignInput> parseDesignInput(std::string_view text, std::string_view source,
                                     const policy::Policy& policy) {
  DesignInput input;
  input.name = source == "-" ? std::string("<stdin>") : std::string(source);
  Result<scene::DesignInput> floating = scene::parseDesignInput(text, input.name, policy);
  if (!floating) return floating.error();
  input.floating = std::move(floating).value();
  // Parsed by scene::parseDesignInput() already, so this succeeds.
  const Result<nlohmann::ordered_json> document = scene::parseJsonDocument(text, input.name);
  if (!document) {
    input.inexact_reason = document.error().message;
    return input;
  }
  ExactDesignRead read = readExactDesignInput(*document);
  input.exact = std::move(read.input);
  input.inexact_reason = std::move(read.reason);
  return input;
}

namespace {

/// The exact design of the input, `design` redone with the exact input's μ when the input leaves
/// a cubic's free parameter to the default (see designMotion()).
ExactPoseInterpolation exactDesign(const DesignInput& input, PoseInterpolation& design) {
  ExactPoseInterpolation failed;
  if (!input.exact) {
    failed.reason = input.inexact_reason;
    return failed;
  }
  ExactDesignInput exact = *input.exact;
  const scene::DesignInput& floating = input.floating;
  if (exact.poses.size() == 4 && !exact.free_parameter) {
    // μ^P for the exact poses is κ μ^U (exact_design.hpp); the floating design gets μ^P / κ.
    const double kappa = freeParameterScale(exact, design);
    const mpq_class mu = simpleFreeParameter(design.free_parameter, kappa);
    CubicDesignOptions cubic = floating.cubic;
    cubic.free_parameter = mu.get_d() / kappa;
    Result<PoseInterpolation> redone =
        interpolatePoses(floating.poses, floating.parameters, {}, cubic);
    if (!redone) {
      failed.reason = "the cubic with the free parameter " + mu.get_str() +
                      " (the fraction nearest the default): " + redone.error().message;
      return failed;
    }
    design = std::move(redone).value();
    exact.pose_free_parameter = mu;
  }
  return designExactly(exact, design);
}

}  // namespace

Result<DesignReport> designMotion(const DesignInput& input, const DesignOptions& options) {
  const scene::DesignInput& floating = input.floating;
  Result<PoseInterpolation> design =
      interpolatePoses(floating.poses, floating.parameters, {}, floating.cubic);
  if (!design) {
    return Error{input.name + ": no motion through the poses: " + design.error().message,
                 ErrorKind::kBadInput};
  }
  DesignReport report{std::move(design).value(), floating.warnings, std::nullopt};
  if (options.exact) report.exact = exactDesign(input, report.design);
  return report;
}

Result<std::vector<std::filesystem::path>> writeDesignUrdfs(const std::filesystem::path& file,
                                                            const DesignReport& report,
                                                            const std::vector<InputFile>& inputs) {
  const PoseInterpolation& design = report.design;
  std::vector<UrdfChain> chains;
  for (std::size_t k = 0; k < design.factorizations.size(); ++k) {
    chains.push_back({design.factorizations[k].factors,
                      "dqanim_design_factorization_" + std::to_string(k + 1),
                      "The open revolute chain of factorization " + std::to_string(k + 1) +
                          " of the motion polynomial that dqanim design found through the poses."});
  }
  return writeChainUrdfs(file, chains, design.polynomial.leading().normalized(), inputs);
}

}  // namespace dqanim::mechanism
