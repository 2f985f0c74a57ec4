#include <cmath>

#include "parser.hpp"

namespace dqanim::scene::parsing {

DualQuaterniond Parser::parsePose(const Fields& fields) {
  const DualQuaterniond pose = parsePoseForm(fields);
  const Vec3 t = pose.translation();
  if (!t.allFinite() || t.cwiseAbs().maxCoeff() > kMaxPoseCoordinate) {
    const std::string what = t.allFinite() ? describe(t) + " is out of range"
                                           : std::string("is beyond the range of a double");
    fail(fields.node().pointer, "the translation " + what + ": coordinates must lie within ±" +
                                    formatShortest(kMaxPoseCoordinate));
  }
  return pose;
}

DualQuaterniond Parser::parsePoseForm(const Fields& fields) {
  const bool has_parts = fields.has("translation") || fields.has("rotation");
  const bool has_dual_quaternion = fields.has("dual_quaternion");
  const bool has_matrix4 = fields.has("matrix4");
  if (int{has_parts} + int{has_dual_quaternion} + int{has_matrix4} > 1) {
    fail(fields.node().pointer,
         "give the pose as 'translation'/'rotation', as 'dual_quaternion' or as 'matrix4', not "
         "more than one");
  }
  if (has_dual_quaternion) return parseDualQuaternion(fields.require("dual_quaternion"));
  if (has_matrix4) {
    const Node node = fields.require("matrix4");
    const Eigen::Matrix4d m = matrix<4>(node, "a 4×4 row-major matrix [R t; 0 0 0 1]");
    const Eigen::RowVector4d last = m.row(3);
    if ((last - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > kUnitTolerance) {
      fail(node.pointer + "/3", "expected the last row [0, 0, 0, 1] of a rigid transform, got " +
                                    describe(json::array({last[0], last[1], last[2], last[3]})));
    }
    checkRotationBlock(node, m.topLeftCorner<3, 3>());
    return fromGraphicsMatrix(m);
  }
  Vec3 translation = Vec3::Zero();
  Quaterniond rotation;
  if (const auto n = fields.get("translation")) translation = vector3(*n);
  if (const auto n = fields.get("rotation")) rotation = parseRotation(*n);
  return DualQuaterniond::fromRotationTranslation(rotation, translation);
}

Quaterniond Parser::parseRotation(const Node& node) {
  requireObject(node,
                "a rotation {\"axis\": [x, y, z], \"angle_deg\": a}, {\"axis\": [x, y, z], "
                "\"angle_rad\": a}, {\"quaternion\": [w, x, y, z]} or {\"matrix\": [[…], […], "
                "[…]]}");
  const Fields fields(*this, node, SceneObject::kRotation);
  const bool has_axis_angle =
      fields.has("axis") || fields.has("angle_deg") || fields.has("angle_rad");
  const bool has_quaternion = fields.has("quaternion");
  const bool has_matrix = fields.has("matrix");
  const int forms = int{has_axis_angle} + int{has_quaternion} + int{has_matrix};
  if (forms != 1) {
    fail(node.pointer, std::string(forms == 0 ? "missing rotation: " : "") +
                           "give one of 'axis' with 'angle_deg' or 'angle_rad', 'quaternion' or "
                           "'matrix'");
  }
  if (has_quaternion) {
    const Node n = fields.require("quaternion");
    const Eigen::Vector4d c = numbers<4>(n, "an array of 4 numbers [w, x, y, z]");
    const double norm = c.stableNorm();
    if (norm == 0) fail(n.pointer, "the quaternion is zero, not a rotation");
    if (std::abs(norm - 1) > kUnitTolerance) {
      warn(n.pointer,
           "the quaternion has norm " + formatShortest(norm) + ", not 1; it was normalized");
    }
    return Quaterniond::fromCoefficients(c / norm);
  }
  if (has_matrix) {
    const Node n = fields.require("matrix");
    const Eigen::Matrix3d m = matrix<3>(n, "a 3×3 row-major rotation matrix");
    checkRotationBlock(n, m);
    return Quaterniond::fromRotationMatrix(m);
  }
  const Vec3 axis = nonZeroVector(fields.require("axis"), "rotation axis");
  if (fields.has("angle_deg") && fields.has("angle_rad")) {
    fail(node.pointer, "give 'angle_deg' or 'angle_rad', not both");
  }
  if (!fields.has("angle_deg") && !fields.has("angle_rad")) {
    fail(node.pointer, "missing required key 'angle_deg' (or 'angle_rad')");
  }
  const double angle = fields.has("angle_deg")
                           ? number(fields.require("angle_deg")) * (std::numbers::pi / 180)
                           : number(fields.require("angle_rad"));
  // Unit axis first: fromAxisAngle's own |axis| would underflow for tiny axes such as 1e-200.
  return Quaterniond::fromAxisAngle(axis / axis.stableNorm(), angle);
}

DualQuaterniond Parser::parseDualQuaternion(const Node& node) {
  const DualQuaternionCoefficients c =
      numbers<8>(node, "an array of 8 numbers [w, x, y, z, dw, dx, dy, dz]");
  const double primal_norm = c.head<4>().stableNorm();
  if (primal_norm == 0) fail(node.pointer, "the primal part is zero: not a rigid transform");
  // |Q1| beyond the range of double (a multiple near 1e308) would divide Q1 down to zero.
  if (!std::isfinite(primal_norm)) {
    fail(node.pointer, "the primal part is too large to normalize (|Q1| overflows double)");
  }
  const DualQuaterniond given = DualQuaterniond::fromCoefficients(c);
  const DualQuaterniond unit = (given / primal_norm).normalized();
  if (!unit.coefficients().allFinite()) {
    fail(node.pointer, "the dual quaternion cannot be normalized (its dual part is too large)");
  }
  // A Study-number input (pose_multiples_) is judged after dividing by |Q1|.
  const DualQuaterniond judged = pose_multiples_ ? given / primal_norm : given;
  if (!judged.isUnitRelative(kUnitTolerance)) {
    const DualNumber<double> n = judged.squaredNorm();
    warn(node.pointer, "the dual quaternion is not unit (|Q1|² = " + formatShortest(n.real) +
                           ", Study residual 2⟨Q1, Q2⟩ = " + formatShortest(n.dual) +
                           "); it was normalized");
  }
  return unit;
}

}  // namespace dqanim::scene::parsing
