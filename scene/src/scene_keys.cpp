// The keys of every JSON object a scene file may contain: the one list of each, used by the parser
// (scene_parser.cpp and parse_*.cpp read each object through Fields(…, SceneObject::k…), which
// refuses any other key with a did-you-mean and lists these in this order) and checked against
// docs/scene.schema.json by tests/scene/scene_keys_test.cpp.
//
// To add a key: add one line to its object's list below, read the key in the parser, add one
// property with a "description" to the schema object of the row's name (`$defs/<name>`; the
// schema's root for "scene") and give it a row in docs/scene-format.md. Until the table and the
// schema agree the test fails, naming the key and the side it is missing from.
#include "dqanim/scene/scene_keys.hpp"

#include <initializer_list>
#include <span>

#include "dqanim/common/assert.hpp"

namespace dqanim::scene {

namespace {

using Keys = std::span<const std::string_view>;

// One key per line, so that adding a key adds one line (clang-format would pack them).
// clang-format off
// The top level ("scene").
constexpr std::string_view kSceneKeys[] = {
    "$schema",
    "output",
    "time",
    "camera",
    "lights",
    "ambient",
    "ground",
    "ground_shadow",
    "world_axes",
    "axes_length",
    "label",
    "bodies",
    "robots",
};
constexpr std::string_view kOutputKeys[] = {
    "width",
    "height",
    "frames",
    "fps",
    "samples",
    "background",
};
constexpr std::string_view kTimeKeys[] = {
    "start",
    "end",
};
constexpr std::string_view kCameraKeys[] = {
    "position",
    "target",
    "up",
    "fov_deg",
    "projection",
    "ortho_height",
    "follow",
    "follow_rotation",
    "look_at",
    "motion",
};
constexpr std::string_view kLabelKeys[] = {
    "text",
    "time",
    "frame",
    "corner",
    "size_px",
    "color",
};
// An element of "lights".
constexpr std::string_view kLightKeys[] = {
    "direction",
    "intensity",
    "color",
    "space",
};
// An element of "bodies".
constexpr std::string_view kBodyKeys[] = {
    "name",
    "mesh",
    "mesh_offset",
    "color",
    "opacity",
    "specular",
    "shininess",
    "outline",
    "outline_color",
    "axes",
    "axes_length",
    "trail",
    "ghosts",
    "screw_axis",
    "parent",
    "origin",
    "motion",
};
// A pose in any of its forms: a "mesh_offset", and with "type" a static motion, with "time" a key.
constexpr std::string_view kPoseKeys[] = {
    "translation",
    "rotation",
    "dual_quaternion",
    "matrix4",
};
constexpr std::string_view kRotationKeys[] = {
    "axis",
    "angle_deg",
    "angle_rad",
    "quaternion",
    "matrix",
};
constexpr std::string_view kMeshFileKeys[] = {
    "file",
    "scale",
    "up",
    "node",
};
// Each primitive takes "primitive" and its own fields only.
constexpr std::string_view kCubeKeys[] = {
    "primitive",
    "size",
};
constexpr std::string_view kBoxKeys[] = {
    "primitive",
    "size",
};
constexpr std::string_view kSphereKeys[] = {
    "primitive",
    "radius",
};
constexpr std::string_view kCylinderKeys[] = {
    "primitive",
    "radius",
    "height",
};
constexpr std::string_view kConeKeys[] = {
    "primitive",
    "radius",
    "height",
};
constexpr std::string_view kArrowKeys[] = {
    "primitive",
    "length",
    "radius",
};
constexpr std::string_view kPlaneKeys[] = {
    "primitive",
    "size",
};
// Each motion takes "type" and the keys of its type.
constexpr std::string_view kHelixKeys[] = {
    "type",
    "alpha",
    "beta",
    "T",
};
constexpr std::string_view kStaticKeys[] = {  // and kPoseKeys
    "type",
};
constexpr std::string_view kKeyframesKeys[] = {
    "type",
    "interpolation",
    "translation",
    "shortest_path",
    "keys",
};
constexpr std::string_view kKeyKeys[] = {  // and kPoseKeys
    "time",
};
constexpr std::string_view kMotionPolynomialKeys[] = {
    "type",
    "coefficients",
    "factors",
    "parameter",
    "order",
    "linkage",
    "drive",
};
constexpr std::string_view kThroughPosesKeys[] = {
    "type",
    "poses",
    "parameters",
    "free_parameter",
    "parameter",
    "order",
    "linkage",
    "drive",
};
constexpr std::string_view kDriveKeys[] = {
    "joint",
    "speed_deg_per_s",
};
constexpr std::string_view kDesignInputKeys[] = {
    "poses",
    "parameters",
    "free_parameter",
    "comment",
};
constexpr std::string_view kTrajectoryKeys[] = {
    "type",
    "file",
    "format",
    "time_origin",
    "time_scale",
    "interpolation",
    "translation",
    "shortest_path",
};
constexpr std::string_view kGltfKeys[] = {
    "type",
    "file",
    "animation",
    "node",
    "up",
    "resample",
};
// An element of "robots".
constexpr std::string_view kRobotKeys[] = {
    "name",
    "urdf",
    "package_paths",
    "base",
    "joints",
    "joint_trajectory",
    "links",
};
constexpr std::string_view kJointKeysKeys[] = {
    "keys",
    "interpolation",
};
constexpr std::string_view kJointKeyKeys[] = {
    "time",
    "value",
};
constexpr std::string_view kJointTrajectoryKeys[] = {
    "file",
    "interpolation",
};
// An entry of a robot's "links": the overlays of that link's body.
constexpr std::string_view kRobotLinkKeys[] = {
    "axes",
    "axes_length",
    "trail",
    "ghosts",
    "opacity",
};
// clang-format on

std::vector<std::string> keys(std::initializer_list<Keys> lists) {
  std::vector<std::string> out;
  for (const Keys list : lists) out.insert(out.end(), list.begin(), list.end());
  return out;
}

std::vector<SceneKeySet> makeKeySets() {
  using O = SceneObject;
  return {
      {O::kScene, "scene", keys({kSceneKeys})},
      {O::kOutput, "output", keys({kOutputKeys})},
      {O::kTime, "time", keys({kTimeKeys})},
      {O::kCamera, "camera", keys({kCameraKeys})},
      {O::kLabel, "label", keys({kLabelKeys})},
      {O::kLight, "light", keys({kLightKeys})},
      {O::kBody, "body", keys({kBodyKeys})},
      {O::kPose, "pose", keys({kPoseKeys})},
      {O::kRotation, "rotation", keys({kRotationKeys})},
      {O::kMeshFile, "mesh_file", keys({kMeshFileKeys})},
      {O::kMeshCube, "mesh_cube", keys({kCubeKeys})},
      {O::kMeshBox, "mesh_box", keys({kBoxKeys})},
      {O::kMeshSphere, "mesh_sphere", keys({kSphereKeys})},
      {O::kMeshCylinder, "mesh_cylinder", keys({kCylinderKeys})},
      {O::kMeshCone, "mesh_cone", keys({kConeKeys})},
      {O::kMeshArrow, "mesh_arrow", keys({kArrowKeys})},
      {O::kMeshPlane, "mesh_plane", keys({kPlaneKeys})},
      {O::kMotionHelix, "motion_helix", keys({kHelixKeys})},
      {O::kMotionStatic, "motion_static", keys({kStaticKeys, kPoseKeys})},
      {O::kMotionKeyframes, "motion_keyframes", keys({kKeyframesKeys})},
      {O::kKey, "key", keys({kKeyKeys, kPoseKeys})},
      {O::kMotionPolynomial, "motion_polynomial", keys({kMotionPolynomialKeys})},
      {O::kMotionTrajectory, "motion_trajectory", keys({kTrajectoryKeys})},
      {O::kMotionThroughPoses, "motion_through_poses", keys({kThroughPosesKeys})},
      {O::kDesignInput, "design_input", keys({kDesignInputKeys})},
      {O::kDrive, "drive", keys({kDriveKeys})},
      {O::kMotionGltf, "motion_gltf", keys({kGltfKeys})},
      {O::kRobot, "robot", keys({kRobotKeys})},
      {O::kJointKeys, "joint_keys", keys({kJointKeysKeys})},
      {O::kJointKey, "joint_key", keys({kJointKeyKeys})},
      {O::kJointTrajectory, "joint_trajectory", keys({kJointTrajectoryKeys})},
      {O::kRobotLink, "robot_link", keys({kRobotLinkKeys})},
  };
}

}  // namespace

const std::vector<SceneKeySet>& sceneKeySets() {
  static const std::vector<SceneKeySet> sets = makeKeySets();
  return sets;
}

const std::vector<std::string>& sceneKeys(SceneObject object) {
  const std::vector<SceneKeySet>& sets = sceneKeySets();
  const auto index = static_cast<std::size_t>(object);
  DQANIM_ASSERT(index < sets.size() && sets[index].object == object,
                "dqanim::scene::sceneKeys(): the table has no row for this object in its place");
  return sets[index].keys;
}

}  // namespace dqanim::scene
