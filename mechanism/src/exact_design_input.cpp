// The exact form of a design document (see exact_design_input.hpp).
#include "exact_design_input.hpp"

#include <utility>

#include "dqanim/mechanism/exact_number.hpp"

namespace dqanim::mechanism {
namespace {

using nlohmann::ordered_json;

/// Thrown inside this file only, caught by readExactDesignInput(): the reason a value is inexact.
struct Inexact {
  std::string reason;
};

mpq_class exactValue(const ordered_json& v, const std::string& pointer) {
  std::optional<mpq_class> x = exactJsonValue(v);
  if (!x) throw Inexact{pointer + ": not a rational number"};
  return *x;
}

template <std::size_t N>
std::array<mpq_class, N> exactValues(const ordered_json& v, const std::string& pointer) {
  std::array<mpq_class, N> out;
  for (std::size_t i = 0; i < N; ++i)
    out[i] = exactValue(v.at(i), pointer + "/" + std::to_string(i));
  return out;
}

/// The upper-left 3×3 block of a row-major "matrix" (3×3) or "matrix4" (4×4).
RationalMatrix3 exactMatrix3(const ordered_json& rows, const std::string& pointer) {
  RationalMatrix3 m;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      m[r][c] =
          exactValue(rows.at(r).at(c), pointer + "/" + std::to_string(r) + "/" + std::to_string(c));
    }
  }
  return m;
}

RationalQuaternion rotationOfMatrix(const RationalMatrix3& m, const std::string& pointer) {
  std::optional<RationalQuaternion> q = exactRotationFromMatrix(m);
  if (!q) {
    throw Inexact{pointer +
                  ": the rotation matrix is a rotation only approximately (RᵀR = I and det R = 1 "
                  "do not hold exactly in fractions)"};
  }
  return *q;
}

/// The rational rotation of an axis-angle rotation: multiples of 90° about an axis of rational
/// length.
RationalQuaternion rotationOfAxisAngle(const ordered_json& r, const std::string& pointer) {
  const RationalVector3 axis = exactValues<3>(r.at("axis"), pointer + "/axis");
  if (r.contains("angle_rad")) {
    if (exactValue(r.at("angle_rad"), pointer + "/angle_rad") != 0) {
      throw Inexact{pointer +
                    "/angle_rad: a turn in radians has no rational quaternion (unless it is 0): "
                    "give \"angle_deg\" as a multiple of 90, a \"quaternion\" or a "
                    "\"dual_quaternion\""};
    }
    return RationalQuaternion(mpq_class(1), mpq_class(0), mpq_class(0), mpq_class(0));
  }
  const mpq_class degrees = exactValue(r.at("angle_deg"), pointer + "/angle_deg");
  const mpq_class quarters = degrees / 90;
  std::optional<RationalQuaternion> q;
  if (quarters.get_den() == 1) q = exactQuarterTurns(axis, quarters.get_num().get_si());
  if (!q) {
    throw Inexact{pointer + ": a turn of " + degrees.get_str() +
                  "° has no rational quaternion (multiples of 90° do, about an axis of rational "
                  "length such as [0, 0, 1] or [3, 4, 0]): give a \"quaternion\" or a "
                  "\"dual_quaternion\" with rational numbers"};
  }
  return *q;
}

RationalQuaternion exactRotation(const ordered_json& r, const std::string& pointer) {
  if (r.contains("quaternion")) {
    const std::array<mpq_class, 4> c = exactValues<4>(r.at("quaternion"), pointer + "/quaternion");
    return RationalQuaternion(c[0], c[1], c[2], c[3]);
  }
  if (r.contains("matrix"))
    return rotationOfMatrix(exactMatrix3(r.at("matrix"), pointer + "/matrix"), pointer + "/matrix");
  return rotationOfAxisAngle(r, pointer);
}

RationalDualQuaternion exactPoseOf(const ordered_json& pose, const std::string& pointer) {
  if (pose.contains("dual_quaternion")) {
    const std::array<mpq_class, 8> c =
        exactValues<8>(pose.at("dual_quaternion"), pointer + "/dual_quaternion");
    return RationalDualQuaternion(RationalQuaternion(c[0], c[1], c[2], c[3]),
                                  RationalQuaternion(c[4], c[5], c[6], c[7]));
  }
  if (pose.contains("matrix4")) {
    const ordered_json& rows = pose.at("matrix4");
    const std::string p = pointer + "/matrix4";
    RationalVector3 t;
    for (std::size_t r = 0; r < 3; ++r)
      t[r] = exactValue(rows.at(r).at(3), p + "/" + std::to_string(r) + "/3");
    return exactPose(rotationOfMatrix(exactMatrix3(rows, p), p), t);
  }
  RationalVector3 t{mpq_class(0), mpq_class(0), mpq_class(0)};
  if (pose.contains("translation"))
    t = exactValues<3>(pose.at("translation"), pointer + "/translation");
  const RationalQuaternion r =
      pose.contains("rotation")
          ? exactRotation(pose.at("rotation"), pointer + "/rotation")
          : RationalQuaternion(mpq_class(1), mpq_class(0), mpq_class(0), mpq_class(0));
  return exactPose(r, t);
}

ExactDesignInput exactInput(const ordered_json& document) {
  ExactDesignInput input;
  const ordered_json& poses = document.at("poses");
  for (std::size_t k = 0; k < poses.size(); ++k) {
    input.poses.push_back(exactPoseOf(poses.at(k), "/poses/" + std::to_string(k)));
  }
  if (document.contains("parameters")) {
    const ordered_json& t = document.at("parameters");
    for (std::size_t k = 0; k < t.size(); ++k) {
      input.parameters.push_back(
          t.at(k).is_null()
              ? RationalParameter::infinity()
              : RationalParameter::finite(exactValue(t.at(k), "/parameters/" + std::to_string(k))));
    }
  }
  if (document.contains("free_parameter")) {
    input.free_parameter = exactValue(document.at("free_parameter"), "/free_parameter");
  }
  return input;
}

}  // namespace

ExactDesignRead readExactDesignInput(const ordered_json& document) {
  try {
    return {exactInput(document), {}};
  } catch (const Inexact& inexact) {
    return {std::nullopt, inexact.reason};
  } catch (const ordered_json::exception& e) {
    // Not reached for a document parseDesignInput() accepted; a message rather than a crash.
    return {std::nullopt, std::string("the document's structure: ") + e.what()};
  }
}

}  // namespace dqanim::mechanism
