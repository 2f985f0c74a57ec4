#include "parser.hpp"

namespace dqanim::scene::parsing {

// ---------------------------------------------------------------------------------------------
// Motions, poses and rotations.

const std::vector<std::string> kMotionTypes = {
    "helix", "static", "keyframes", "motion_polynomial", "trajectory", "through_poses", "gltf"};

MotionSpec Parser::parseMotion(const Node& node) {
  requireObject(node, "a motion object with a \"type\"");
  if (!node->contains("type")) {
    fail(node.pointer, "missing required key 'type' (one of " + joinQuoted(kMotionTypes) + ")");
  }
  switch (choice(node.child("type"), kMotionTypes)) {
    case 0: {
      const Fields fields(*this, node, SceneObject::kMotionHelix);
      HelixSpec helix;
      if (const auto n = fields.get("alpha")) helix.alpha = number(*n);
      if (const auto n = fields.get("beta")) helix.beta = number(*n);
      if (const auto n = fields.get("T")) helix.period = positive(*n);
      return helix;
    }
    case 1: {
      const Fields fields(*this, node, SceneObject::kMotionStatic);
      return StaticSpec{parsePose(fields)};
    }
    case 2: {
      const Fields fields(*this, node, SceneObject::kMotionKeyframes);
      return parseKeyframes(fields);
    }
    case 3: {
      const Fields fields(*this, node, SceneObject::kMotionPolynomial);
      return parseMotionPolynomial(fields);
    }
    case 4: {
      const Fields fields(*this, node, SceneObject::kMotionTrajectory);
      return parseTrajectory(fields);
    }
    case 5: {
      const Fields fields(*this, node, SceneObject::kMotionThroughPoses);
      return parseThroughPoses(fields);
    }
    default: {
      const Fields fields(*this, node, SceneObject::kMotionGltf);
      return parseGltfMotion(fields);
    }
  }
}

KeyframeInterpolation Parser::interpolationName(const Node& node) const {
  // The choices in the order of KeyframeInterpolation's enumerators.
  return static_cast<KeyframeInterpolation>(
      choice(node, {"sclerp", "slerp", "nlerp", "spline", "bspline"}));
}

KeyframeTrackOptions Parser::parseKeyframeOptions(const Fields& fields) const {
  KeyframeTrackOptions options;
  if (const auto n = fields.get("interpolation")) options.interpolation = interpolationName(*n);
  const bool separate = options.interpolation == KeyframeInterpolation::kSlerp ||
                        options.interpolation == KeyframeInterpolation::kNLerp;
  if (const auto n = fields.get("translation")) {
    if (!separate) {
      fail(n->pointer, options.interpolation == KeyframeInterpolation::kScLerp
                           ? "'translation' applies only to \"slerp\" and \"nlerp\" "
                             "interpolation (ScLerp moves along the screw)"
                           : "'translation' applies only to \"slerp\" and \"nlerp\" "
                             "interpolation (\"spline\" and \"bspline\" move the whole pose "
                             "in the screw logarithm)");
    }
    // The choices in the order of TranslationInterpolation's enumerators.
    options.translation = static_cast<TranslationInterpolation>(choice(*n, {"linear", "lagrange"}));
  }
  if (const auto n = fields.get("shortest_path")) {
    options.shortest_path = boolean(*n);
    const bool smooth = options.interpolation == KeyframeInterpolation::kSpline ||
                        options.interpolation == KeyframeInterpolation::kBSpline;
    if (smooth && !options.shortest_path) {
      fail(n->pointer,
           "\"spline\" and \"bspline\" always take the shortest path between consecutive "
           "keys (they interpolate poses, and the screw logarithm is singular at a relative "
           "rotation of 2π): leave 'shortest_path' out or set it to true");
    }
  }
  return options;
}

KeyframesSpec Parser::parseKeyframes(const Fields& fields) {
  KeyframesSpec spec;
  spec.options = parseKeyframeOptions(fields);
  const Node keys = fields.require("keys");
  if (!keys->is_array()) failGot(keys, "an array of keys");
  if (keys->empty()) failGot(keys, "at least one key");
  if (keys->size() > kMaxKeys) {
    fail(keys.pointer, "expected at most " + std::to_string(kMaxKeys) + " keys, got " +
                           std::to_string(keys->size()));
  }
  for (std::size_t i = 0; i < keys->size(); ++i) {
    const Fields key(*this, keys.element(i), SceneObject::kKey);
    Keyframe keyframe;
    const Node time = key.require("time");
    keyframe.time = number(time);
    if (i > 0 && !(keyframe.time > spec.keys.back().time)) {
      failGot(time, "a time greater than " + formatShortest(spec.keys.back().time) +
                        " (the previous key's: key times increase strictly)");
    }
    keyframe.pose = parsePose(key);
    spec.keys.push_back(keyframe);
  }
  checkSplineKeys(fields.node().pointer, spec.options, spec.keys.size());
  return spec;
}

MotionPolynomialSpec Parser::parseMotionPolynomial(const Fields& fields) const {
  MotionPolynomialSpec spec;
  const bool has_coefficients = fields.has("coefficients");
  const bool has_factors = fields.has("factors");
  const Node& node = fields.node();
  if (has_coefficients && has_factors) {
    fail(node.pointer, "give 'coefficients' or 'factors', not both");
  }
  if (!has_coefficients && !has_factors) {
    fail(node.pointer, "missing required key 'coefficients' (or 'factors')");
  }
  spec.form = has_coefficients ? MotionPolynomialSpec::Form::kCoefficients
                               : MotionPolynomialSpec::Form::kFactors;
  const Node values = fields.require(has_coefficients ? "coefficients" : "factors");
  const std::size_t minimum = has_coefficients ? 2 : 1;
  const std::string what = has_coefficients ? "coefficients" : "factors";
  if (!values->is_array()) failGot(values, "an array of " + what);
  if (values->size() < minimum) {
    failGot(values, has_coefficients ? "at least 2 coefficients (a polynomial of degree ≥ 1)"
                                     : "at least 1 factor");
  }
  // Degree n: n + 1 coefficients or n factors.
  const std::uint64_t most =
      policy_.get(policy::Limit::kPolynomialDegree) + (has_coefficients ? 1 : 0);
  if (values->size() > most) {
    fail(values.pointer,
         policy::limitExceeded(policy::Limit::kPolynomialDegree,
                               values->size() - (has_coefficients ? 1 : 0),
                               policy_.get(policy::Limit::kPolynomialDegree),
                               "the degree of " + std::to_string(values->size()) + " " + what));
  }
  for (std::size_t i = 0; i < values->size(); ++i) {
    spec.values.push_back(
        numbers<8>(values.element(i), "an array of 8 numbers [w, x, y, z, dw, dx, dy, dz]"));
  }
  parsePolynomialOptions(fields, has_coefficients ? spec.values.size() - 1 : spec.values.size(),
                         spec);
  return spec;
}

void Parser::parsePolynomialOptions(const Fields& fields, std::size_t degree,
                                    MotionPolynomialSpec& spec) const {
  if (const auto n = fields.get("parameter")) {
    const std::string expected = "\"full\" or an array [t0, t1] of 2 numbers";
    if ((*n)->is_string()) {
      if ((*n)->get_ref<const std::string&>() != "full") failGot(*n, expected);
      spec.full = true;
    } else {
      const Eigen::Vector2d range = numbers<2>(*n, expected);
      spec.full = false;
      spec.parameter_start = range[0];
      spec.parameter_end = range[1];
    }
  }
  if (const auto n = fields.get("order")) {
    // n! factorization orders; beyond 12! the bound is the int range.
    long long orders = 1;
    for (std::size_t k = 2; k <= degree && orders <= std::numeric_limits<int>::max(); ++k) {
      orders *= static_cast<long long>(k);
    }
    const long long hi = std::min<long long>(orders - 1, std::numeric_limits<int>::max());
    if (hi < std::numeric_limits<int>::max()) {
      const double v = (*n)->is_number() ? (*n)->get<double>() : -1;
      if (!(v >= 0 && v <= static_cast<double>(hi)) || v != std::floor(v)) {
        failGot(*n, "an integer in [0, " + std::to_string(hi) +
                        "] (a motion polynomial of degree " + std::to_string(degree) + " has " +
                        std::to_string(degree) + "! = " + std::to_string(orders) +
                        " factorization orders)");
      }
    }
    spec.order = integer(*n, 0, hi);
  }
  if (const auto n = fields.get("linkage")) spec.linkage = boolean(*n);
  if (const auto n = fields.get("drive")) {
    requireObject(*n, "an object {\"joint\": k, \"speed_deg_per_s\": s}");
    const Fields drive(*this, *n, SceneObject::kDrive);
    DriveSpec d;
    d.joint = integer(drive.require("joint"), 0, static_cast<long long>(degree) - 1);
    d.speed_deg_per_s = number(drive.require("speed_deg_per_s"));
    spec.drive = d;
  }
}

}  // namespace dqanim::scene::parsing
