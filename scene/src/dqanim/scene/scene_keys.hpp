#pragma once
/// \file
/// The keys each kind of JSON object in a scene file may have: one table (scene/src/
/// scene_keys.cpp), read by the parser, which refuses any other key with a did-you-mean, and
/// compared with the properties of docs/scene.schema.json by tests/scene/scene_keys_test.cpp, so
/// that the parser and the schema that editors use accept the same keys.
///
/// Adding a key to an object is one line in its key list in scene_keys.cpp plus one property in
/// the schema object of the row's name (`$defs/<name>`, the schema's root for "scene"), and its
/// row in docs/scene-format.md. A new kind of object is a SceneObject enumerator, a key list and a
/// row in scene_keys.cpp, and a closed `$defs` entry of the row's name.

#include <string>
#include <string_view>
#include <vector>

namespace dqanim::scene {

/// The kinds of JSON object in a scene file whose keys are checked; an object whose keys depend on
/// a choice (a motion's "type", a mesh's "primitive") is one kind per choice.
enum class SceneObject {
  kScene,     ///< the top level
  kOutput,    ///< "output"
  kTime,      ///< "time"
  kCamera,    ///< "camera"
  kLabel,     ///< "label"
  kLight,     ///< an element of "lights"
  kBody,      ///< an element of "bodies"
  kPose,      ///< a pose on its own: a body's "mesh_offset"
  kRotation,  ///< a pose's "rotation"
  kMeshFile,  ///< a mesh {"file": …}
  kMeshCube,  ///< a mesh {"primitive": "cube"}, and so on for each primitive
  kMeshBox,
  kMeshSphere,
  kMeshCylinder,
  kMeshCone,
  kMeshArrow,
  kMeshPlane,
  kMotionHelix,  ///< a motion {"type": "helix"}, and so on for each type
  kMotionStatic,
  kMotionKeyframes,
  kKey,                 ///< an element of a keyframes motion's "keys"
  kMotionPolynomial,    ///< a motion {"type": "motion_polynomial"}
  kMotionTrajectory,    ///< a motion {"type": "trajectory"}
  kMotionThroughPoses,  ///< a motion {"type": "through_poses"}
  kDesignInput,         ///< the top level of a `dqanim design` input (not part of a scene)
  kDrive,               ///< a polynomial motion's "drive"
  kMotionGltf,          ///< a motion {"type": "gltf"}
  kRobot,               ///< an element of "robots"
  kJointKeys,           ///< a robot joint's {"keys": …}
  kJointKey,            ///< an element of its "keys"
  kJointTrajectory,     ///< a robot's "joint_trajectory"
  kRobotLink,           ///< an entry of a robot's "links"
};

/// One kind of object and the keys it may have.
struct SceneKeySet {
  SceneObject object;
  /// The object's name in docs/scene.schema.json: "scene" is the schema's root, every other name
  /// the `$defs` entry of that name.
  std::string_view name;
  /// Every key the object may have, in the order messages list them ("expected one of: …").
  std::vector<std::string> keys;
};

/// Every kind of object with its keys, one row per SceneObject in the enumerators' order.
const std::vector<SceneKeySet>& sceneKeySets();

/// The keys `object` may have (its row of sceneKeySets()).
const std::vector<std::string>& sceneKeys(SceneObject object);

}  // namespace dqanim::scene
