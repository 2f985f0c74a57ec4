// The keys of every JSON object a scene file may contain: the one list of each, used by the parser
// (scene_parser.cpp reads each object through Fields(…, sceneKeys(SceneObject::k…)), which refuses
// any other key) and checked against docs/scene.schema.json by tests/scene/scene_keys_test.cpp.
//
// To add a key: add it to its object's row below (one line), read it in scene_parser.cpp, add one
// property with a "description" to the schema object of the row's name (`$defs/<name>`; the
// schema's root for "scene") and document it in docs/scene-format.md. The test fails, naming the
// key and the side it is missing from, until the table and the schema agree.
#include "dqanim/scene/scene_keys.hpp"

#include "dqanim/common/assert.hpp"

namespace dqanim::scene {

namespace {

// The keys of a pose in any of its forms, shared by "mesh_offset", a static motion and a key.
std::vector<std::string> withPoseKeys(std::vector<std::string> keys) {
  for (const char* key : {"translation", "rotation", "dual_quaternion", "matrix4"}) {
    keys.emplace_back(key);
  }
  return keys;
}

std::vector<SceneKeySet> makeKeySets() {
  using O = SceneObject;
  return {
      {O::kScene,
       "scene",
       {"$schema", "output", "time", "camera", "lights", "ambient", "ground", "world_axes",
        "bodies"}},
      {O::kOutput, "output", {"width", "height", "frames", "fps", "samples", "background"}},
      {O::kTime, "time", {"start", "end"}},
      {O::kCamera, "camera", {"position", "target", "up", "fov_deg", "projection", "ortho_height"}},
      {O::kLight, "light", {"direction", "intensity", "color", "space"}},
      {O::kBody,
       "body",
       {"name", "mesh", "mesh_offset", "color", "opacity", "specular", "shininess", "outline",
        "outline_color", "axes", "trail", "ghosts", "screw_axis", "parent", "motion"}},
      {O::kPose, "pose", withPoseKeys({})},
      {O::kRotation, "rotation", {"axis", "angle_deg", "angle_rad", "quaternion", "matrix"}},
      {O::kMeshFile, "mesh_file", {"file", "scale", "up"}},
      {O::kMeshCube, "mesh_cube", {"primitive", "size"}},
      {O::kMeshBox, "mesh_box", {"primitive", "size"}},
      {O::kMeshSphere, "mesh_sphere", {"primitive", "radius"}},
      {O::kMeshCylinder, "mesh_cylinder", {"primitive", "radius", "height"}},
      {O::kMeshCone, "mesh_cone", {"primitive", "radius", "height"}},
      {O::kMeshArrow, "mesh_arrow", {"primitive", "length", "radius"}},
      {O::kMeshPlane, "mesh_plane", {"primitive", "size"}},
      {O::kMotionHelix, "motion_helix", {"type", "alpha", "beta", "T"}},
      {O::kMotionStatic, "motion_static", withPoseKeys({"type"})},
      {O::kMotionKeyframes,
       "motion_keyframes",
       {"type", "interpolation", "translation", "shortest_path", "keys"}},
      {O::kKey, "key", withPoseKeys({"time"})},
      {O::kMotionPolynomial,
       "motion_polynomial",
       {"type", "coefficients", "factors", "parameter", "order", "linkage"}},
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
