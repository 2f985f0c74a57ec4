// The camera keys that move it (follow, follow_rotation, look_at, motion): parsed and checked
// (scene_parser.hpp), and the camera placed at a scene time (camera_motion.hpp).
#include "dqanim/scene/camera_motion.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dqanim/kinematics/motions.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace dqanim::scene {
namespace {

using Vec3 = Eigen::Vector3d;

// Two bodies: "cube" on a helix, "arm" hanging from it, and the camera object `camera`.
std::string withCamera(const std::string& camera) {
  return R"({"time": {"start": 0, "end": 3}, "camera": )" + camera + R"(,
    "bodies": [
      {"name": "cube", "mesh": {"primitive": "cube"},
       "motion": {"type": "helix", "alpha": 2, "beta": 0.5, "T": 3}},
      {"name": "arm", "parent": "cube", "mesh": {"primitive": "box"},
       "motion": {"type": "static", "translation": [0, 0, 2]}}]})";
}

Scene parsed(const std::string& camera) {
  auto loaded = parseScene(withCamera(camera), "a.json", ".");
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
  return loaded.ok() ? loaded->scene : Scene{};
}

std::string errorOf(const std::string& camera) {
  auto loaded = parseScene(withCamera(camera), "a.json", ".");
  EXPECT_FALSE(loaded.ok()) << camera << " was accepted";
  return loaded.ok() ? "" : loaded.error().message;
}

TEST(CameraMotionParsing, ACameraWithoutTheKeysDoesNotMove) {
  const Scene scene = parsed(R"({"position": [1, 2, 3]})");
  EXPECT_FALSE(scene.camera.moves());
  EXPECT_FALSE(scene.camera.follow_index);
  EXPECT_FALSE(scene.camera.look_at_index);
  EXPECT_FALSE(scene.camera.motion);
}

TEST(CameraMotionParsing, EachKeyIsRead) {
  const Scene follow = parsed(R"({"follow": "arm", "follow_rotation": true})");
  EXPECT_EQ(follow.camera.follow, "arm");
  EXPECT_EQ(follow.camera.follow_index, 1u);
  EXPECT_TRUE(follow.camera.follow_rotation);
  EXPECT_TRUE(follow.camera.moves());

  const Scene look = parsed(R"({"look_at": "cube", "position": [0, 0, 0]})");
  EXPECT_EQ(look.camera.look_at_index, 0u);
  EXPECT_TRUE(look.camera.moves());

  const Scene moving = parsed(R"({"look_at": "arm", "motion": {"type": "keyframes", "keys": [
      {"time": 0, "translation": [0, 0, 0]}, {"time": 3, "translation": [1, 0, 0]}]}})");
  ASSERT_TRUE(moving.camera.motion);
  EXPECT_EQ(std::get<KeyframesSpec>(*moving.camera.motion).keys.size(), 2u);
  EXPECT_EQ(moving.camera.look_at_index, 1u);
}

TEST(CameraMotionParsing, InvalidValuesNameTheirPointer) {
  EXPECT_EQ(errorOf(R"({"follow": 3})"),
            "a.json: /camera/follow: expected a non-empty string, got 3");
  EXPECT_EQ(errorOf(R"({"look_at": ""})"),
            "a.json: /camera/look_at: expected a non-empty string, got \"\"");
  EXPECT_EQ(errorOf(R"({"follow": "cube", "follow_rotation": "yes"})"),
            "a.json: /camera/follow_rotation: expected true or false, got \"yes\"");
  EXPECT_EQ(errorOf(R"({"motion": {"type": "helx"}})"),
            "a.json: /camera/motion/type: expected one of \"helix\", \"static\", \"keyframes\", "
            "\"motion_polynomial\", \"trajectory\", \"through_poses\" or \"gltf\", got \"helx\" — "
            "did you mean \"helix\"?");
  EXPECT_EQ(errorOf(R"({"motion": {"type": "helix", "T": 0}})"),
            "a.json: /camera/motion/T: expected a positive number, got 0");
  EXPECT_EQ(errorOf(R"({"motion": {"type": "motion_polynomial", "linkage": true,
                                   "factors": [[0, 1, 0, 0, 0, 0, 0, 0]]}})"),
            "a.json: /camera/motion/linkage: the camera's motion draws no linkage");
}

TEST(CameraMotionParsing, UnknownBodiesAreRefusedWithASuggestion) {
  EXPECT_EQ(errorOf(R"({"follow": "cub"})"),
            "a.json: /camera/follow: no body is named 'cub' — did you mean 'cube'?");
  EXPECT_EQ(errorOf(R"({"look_at": "zzzzzz"})"),
            "a.json: /camera/look_at: no body is named 'zzzzzz'");
}

TEST(CameraMotionParsing, ContradictoryCombinationsAreRefused) {
  EXPECT_EQ(errorOf(R"({"follow": "cube", "motion": {"type": "helix"}})"),
            "a.json: /camera: give 'follow' or 'motion', not both (a followed camera rides with "
            "the body's motion)");
  EXPECT_EQ(errorOf(R"({"follow": "cube", "look_at": "arm"})"),
            "a.json: /camera: give 'follow' or 'look_at', not both (a followed camera looks at its "
            "'target' in the body's frame, whose origin is [0, 0, 0])");
  EXPECT_EQ(errorOf(R"({"look_at": "cube", "target": [1, 2, 3]})"),
            "a.json: /camera/target: give 'target' or 'look_at', not both (the camera looks at "
            "the body's origin)");
  EXPECT_EQ(errorOf(R"({"follow_rotation": true})"),
            "a.json: /camera/follow_rotation: 'follow_rotation' applies only with 'follow'");
}

// The rig is checked like a fixed camera (it moves rigidly); a target that moves is not.
TEST(CameraMotionParsing, OnlyARigidRigIsCheckedWhenRead) {
  EXPECT_EQ(errorOf(R"({"follow": "cube", "position": [1, 1, 1], "target": [1, 1, 1]})"),
            "a.json: /camera/target: the target equals the camera position [1, 1, 1]");
  EXPECT_EQ(parsed(R"({"look_at": "cube", "position": [0, 0, 0]})").camera.position, Vec3::Zero());
  EXPECT_EQ(
      parsed(R"({"look_at": "cube", "position": [0, 0, 9], "up": [0, 0, 1]})").camera.position.z(),
      9);
}

struct Built {
  Scene scene;
  SceneMotion motion;
};

Built built(const std::string& camera) {
  Scene scene = parsed(camera);
  auto motion = SceneMotion::build(scene);
  EXPECT_TRUE(motion.ok()) << (motion.ok() ? "" : motion.error().message);
  return {scene, std::move(*motion)};
}

void expectNear(const Vec3& actual, const Vec3& expected, const std::string& what) {
  EXPECT_LE((actual - expected).norm(), 1e-12)
      << what << ": " << actual.transpose() << " vs " << expected.transpose();
}

const CameraPlacement kRig{Vec3(3, -4, 2), Vec3(0.5, 0, 0), Vec3(0, 0, 1)};

TEST(PlaceCamera, AFollowingCameraKeepsItsOffsetFromTheBodysOrigin) {
  const Built b = built(R"({"follow": "arm"})");
  for (const double t : {0.0, 0.7, 2.9}) {
    const std::vector<DualQuaterniond> poses = b.motion.worldPoses(t);
    const Vec3 origin = poses[1].translation();
    const CameraPlacement placed = placeCamera(b.scene.camera, kRig, b.motion, t, poses);
    expectNear(placed.position, origin + kRig.position, "position");
    expectNear(placed.target, origin + kRig.target, "target");
    expectNear(placed.up, kRig.up, "up");
  }
}

TEST(PlaceCamera, FollowRotationCarriesTheRigInTheBodysFrame) {
  const Built b = built(R"({"follow": "arm", "follow_rotation": true})");
  for (const double t : {0.0, 0.7, 2.9}) {
    const std::vector<DualQuaterniond> poses = b.motion.worldPoses(t);
    const CameraPlacement placed = placeCamera(b.scene.camera, kRig, b.motion, t, poses);
    expectNear(placed.position, poses[1].transformPoint(kRig.position), "position");
    expectNear(placed.target, poses[1].transformPoint(kRig.target), "target");
    expectNear(placed.up, poses[1].transformVector(kRig.up), "up");
  }
  // The helix turns the body: at t = 0.7 the up vector stays (rotation about z) but the offset
  // turns with it, so the position differs from a translation-only follow.
  const std::vector<DualQuaterniond> poses = b.motion.worldPoses(0.7);
  EXPECT_GT((placeCamera(b.scene.camera, kRig, b.motion, 0.7, poses).position -
             (poses[1].translation() + kRig.position))
                .norm(),
            0.1);
}

TEST(PlaceCamera, ACameraMotionCarriesTheRigByItsPointMap) {
  const Built b = built(R"({"motion": {"type": "keyframes", "keys": [
      {"time": 0, "translation": [0, 0, 0]},
      {"time": 3, "translation": [1, 2, 3], "rotation": {"axis": [1, 0, 0], "angle_deg": 60}}]}})");
  ASSERT_NE(b.motion.cameraMotion(), nullptr);
  for (const double t : {0.0, 1.1, 3.0}) {
    const DualQuaterniond q = b.motion.cameraMotion()->poseAt(t);
    const CameraPlacement placed =
        placeCamera(b.scene.camera, kRig, b.motion, t, b.motion.worldPoses(t));
    // 1 + εv ↦ Q (1 + εv) Q̄, written out with the type II conjugate.
    const DualQuaterniond point(Quaterniond(), Quaterniond(0, kRig.position));
    const Vec3 mapped = (q * point * q.fullyConjugated()).dual().vec();
    expectNear(placed.position, q.transformPoint(kRig.position), "position");
    expectNear(placed.target, q.transformPoint(kRig.target), "target");
    expectNear(placed.up, q.transformVector(kRig.up), "up");
    EXPECT_LE((placed.position - mapped).norm(), 1e-9) << t;
  }
}

TEST(PlaceCamera, LookAtReplacesTheTargetByTheBodysOrigin) {
  const Built b = built(R"({"look_at": "arm", "position": [0, -9, 3],
      "motion": {"type": "helix", "alpha": 0, "beta": 0, "T": 3}})");
  for (const double t : {0.0, 1.3}) {
    const std::vector<DualQuaterniond> poses = b.motion.worldPoses(t);
    const CameraPlacement placed = placeCamera(b.scene.camera, kRig, b.motion, t, poses);
    expectNear(placed.target, poses[1].translation(), "target");
    expectNear(placed.position, b.motion.cameraMotion()->poseAt(t).transformPoint(kRig.position),
               "position");
  }
}

TEST(PlaceCamera, AFixedCameraStaysWhereItIs) {
  const Built b = built(R"({"position": [3, -4, 2]})");
  const CameraPlacement placed =
      placeCamera(b.scene.camera, kRig, b.motion, 1.0, b.motion.worldPoses(1.0));
  EXPECT_EQ(placed.position, kRig.position);
  EXPECT_EQ(placed.target, kRig.target);
  EXPECT_EQ(placed.up, kRig.up);
  EXPECT_EQ(cameraRigPose(b.scene.camera, b.motion, 1.0, b.motion.worldPoses(1.0)).coefficients(),
            DualQuaterniond().coefficients());
}

TEST(CameraMotionBuild, AMotionThatCannotBeBuiltNamesTheCamera) {
  const Scene scene = parsed(R"({"motion": {"type": "motion_polynomial",
      "coefficients": [[0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0]]}})");
  const auto motion = SceneMotion::build(scene);
  ASSERT_FALSE(motion.ok());
  EXPECT_EQ(motion.error().message.rfind("/camera/motion: ", 0), 0u) << motion.error().message;
}

}  // namespace
}  // namespace dqanim::scene
