#pragma once
/// \file
/// Where a moving camera is at a scene time (docs/scene-format.md, "Camera motion"). No GL.
///
/// The file's camera position, target and up are coordinates of the camera *rig*; the rig's pose
/// world_T_rig(t) is
/// - the identity for a camera that neither follows a body nor has a motion;
/// - with `follow`: the translation to the followed body's origin o(t) (the rig keeps the world's
///   axes), or with `follow_rotation` the body's whole world pose world_T_body(t);
/// - with `motion`: the pose of that motion at t.
/// The point map 1 + εv ↦ Q (1 + εv) Q̄ = 1 + ε (R v R* + T) carries the position and the target
/// to the world, the rotation R alone the up vector. With `look_at` the target is instead the
/// looked-at body's origin at t, wherever the rig is.

#include <Eigen/Core>
#include <vector>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_motion.hpp"

namespace dqanim::scene {

/// A look-at camera's placement: eye position, the point looked at and the up direction, in
/// world or rig coordinates (the caller says which).
struct CameraPlacement {
  Eigen::Vector3d position = Eigen::Vector3d(10, -12, 8);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d(0, 0, 1);
};

/// world_T_rig(t) of `camera` (see the file comment). `poses` are the bodies' world poses at t
/// (SceneMotion::worldPoses(t)); `motion` is SceneMotion::build() of the camera's scene.
DualQuaterniond cameraRigPose(const CameraSettings& camera, const SceneMotion& motion, double t,
                              const std::vector<DualQuaterniond>& poses);

/// The camera at t in world coordinates: `rig` (rig coordinates) carried by
/// cameraRigPose(camera, motion, t, poses) — position and target by the point map, up by the
/// rotation — and the target replaced by the origin of the looked-at body when `camera` has
/// `look_at`. For a camera that does not move (CameraSettings::moves() false) this is `rig`.
CameraPlacement placeCamera(const CameraSettings& camera, const CameraPlacement& rig,
                            const SceneMotion& motion, double t,
                            const std::vector<DualQuaterniond>& poses);

}  // namespace dqanim::scene
