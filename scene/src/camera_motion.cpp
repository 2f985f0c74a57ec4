// Where a moving camera is at a scene time (see camera_motion.hpp).
#include "dqanim/scene/camera_motion.hpp"

namespace dqanim::scene {

DualQuaterniond cameraRigPose(const CameraSettings& camera, const SceneMotion& motion, double t,
                              const std::vector<DualQuaterniond>& poses) {
  if (camera.follow_index) {
    const DualQuaterniond& world_T_body = poses[*camera.follow_index];
    if (camera.follow_rotation) return world_T_body;
    // The body's origin with the world's axes: Q = 1 + (ε/2) T.
    return DualQuaterniond::fromRotationTranslation(Quaterniond(), world_T_body.translation());
  }
  if (const Motion* rig = motion.cameraMotion()) return rig->poseAt(t);
  return DualQuaterniond();
}

CameraPlacement placeCamera(const CameraSettings& camera, const CameraPlacement& rig,
                            const SceneMotion& motion, double t,
                            const std::vector<DualQuaterniond>& poses) {
  CameraPlacement world = rig;
  if (camera.follow_index || motion.cameraMotion() != nullptr) {
    const DualQuaterniond world_T_rig = cameraRigPose(camera, motion, t, poses);
    // Points: 1 + εv ↦ Q (1 + εv) Q̄ = 1 + ε (R v R* + T); directions: v ↦ R v R*.
    world.position = world_T_rig.transformPoint(rig.position);
    world.target = world_T_rig.transformPoint(rig.target);
    world.up = world_T_rig.transformVector(rig.up);
  }
  if (camera.look_at_index) world.target = poses[*camera.look_at_index].translation();
  return world;
}

}  // namespace dqanim::scene
