// Design inputs: a `dqanim design` document and a "through_poses" motion (design_input.hpp).
#include "parser.hpp"

namespace dqanim::scene::parsing {

DesignInput Parser::parseDesignPoses(const Node& poses, const std::optional<Node>& parameters,
                                     const std::optional<Node>& free_parameter) {
  const std::string expected =
      "an array of 3 or 4 poses (objects with \"translation\"/\"rotation\", "
      "\"dual_quaternion\" or \"matrix4\")";
  if (!poses->is_array()) failGot(poses, expected);
  if (poses->size() < 3 || poses->size() > kMaxDesignPoses) {
    fail(poses.pointer, "expected 3 poses (a quadratic motion through them) or 4 (a cubic), got " +
                            std::to_string(poses->size()));
  }
  DesignInput input;
  // A failure throws out of the whole parse, so the flags need no resetting on that path.
  pose_multiples_ = true;
  number_strings_ = true;
  for (std::size_t i = 0; i < poses->size(); ++i) {
    const Node pose = poses.element(i);
    requireObject(pose, "a pose object");
    input.poses.push_back(parsePose(Fields(*this, pose, SceneObject::kPose)));
  }
  pose_multiples_ = false;
  if (free_parameter) {
    if (poses->size() != 4) fail(free_parameter->pointer, "only a cubic (4 poses) has one");
    input.cubic.free_parameter = number(*free_parameter);
  }
  if (parameters) input.parameters = parseDesignParameters(*parameters, poses->size());
  number_strings_ = false;
  return input;
}

std::vector<ProjectiveParameter> Parser::parseDesignParameters(const Node& t, std::size_t poses) {
  // Four poses: t3 may be left out (it follows from the others).
  const bool size_ok = t->is_array() && (t->size() == poses || (poses == 4 && t->size() == 3));
  if (!size_ok) {
    failGot(t, "an array of " + std::to_string(poses) +
                   " parameters, one per pose (a number, or null for t = ∞)" +
                   (poses == 4 ? " or of the first 3" : ""));
  }
  std::vector<ProjectiveParameter> parameters;
  for (std::size_t i = 0; i < t->size(); ++i) {
    const Node v = t.element(i);
    if (v->is_null()) {
      parameters.push_back(ProjectiveParameter::infinity());
    } else {
      if (!v->is_number() && !v->is_string()) failGot(v, "a number, or null for t = ∞");
      parameters.push_back(ProjectiveParameter::finite(number(v)));
    }
  }
  return parameters;
}

DesignInput Parser::parseDesignDocument(const json& root) {
  const Node node{&root, ""};
  requireObject(node, "an object {\"poses\": [...], \"parameters\": [...]}");
  const Fields fields(*this, node, SceneObject::kDesignInput);
  if (const auto n = fields.get("comment"); n && !(*n)->is_string()) failGot(*n, "a string");
  DesignInput input = parseDesignPoses(fields.require("poses"), fields.get("parameters"),
                                       fields.get("free_parameter"));
  input.warnings = std::move(warnings_);
  return input;
}

MotionPolynomialSpec Parser::parseThroughPoses(const Fields& fields) {
  const DesignInput input = parseDesignPoses(fields.require("poses"), fields.get("parameters"),
                                             fields.get("free_parameter"));
  const Result<PoseInterpolation> design =
      interpolatePoses(input.poses, input.parameters, {}, input.cubic);
  if (!design) {
    fail(fields.node().pointer, "no motion through the poses: " + design.error().message);
  }
  MotionPolynomialSpec spec;
  spec.form = MotionPolynomialSpec::Form::kCoefficients;
  for (const DualQuaterniond& c : design->polynomial.coefficients()) {
    spec.values.push_back(c.coefficients());
  }
  parsePolynomialOptions(fields, static_cast<std::size_t>(design->polynomial.degree()), spec);
  // The two chains of the design's loop: the body's ("order", by default the loop's first) and
  // the other one.
  const auto [first, second] = design->loop_factorizations;
  if (!spec.order) spec.order = static_cast<int>(first);
  spec.closed_loop = spec.linkage;
  spec.loop_order = static_cast<int>(*spec.order == static_cast<int>(second) ? first : second);
  return spec;
}

}  // namespace dqanim::scene::parsing

namespace dqanim::scene {

Result<DesignInput> parseDesignInput(std::string_view text, std::string_view display_name,
                                     const policy::Policy& policy) {
  const std::string name = sanitizeForMessage(display_name);
  try {
    Result<parsing::json> document = parseJsonDocument(text, name);
    if (!document) return document.error();
    parsing::Parser parser(name, ".", policy);
    return parser.parseDesignDocument(*document);
  } catch (const parsing::ParseFailure& failure) {
    return Error{failure.message};
  } catch (const std::bad_alloc&) {
    return Error{name + ": out of memory while reading the poses"};
  } catch (const std::exception& e) {
    return Error{name + ": cannot read the poses: " + sanitizeForMessage(e.what())};
  }
}

}  // namespace dqanim::scene
