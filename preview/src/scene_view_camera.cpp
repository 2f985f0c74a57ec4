// A scene view's camera (see scene_view.hpp and docs/scene-format.md, "Camera motion"): the
// points of the whole motion that the framing takes in, the static framing of them
// (scene_framing.cpp), and a moving camera framed once for the whole time range and placed at
// each frame's time.
#include <algorithm>
#include <map>
#include <optional>
#include <vector>

#include "dqanim/kinematics/motions.hpp"
#include "dqanim/preview/camera_fit.hpp"
#include "dqanim/preview/pose_conversion.hpp"
#include "dqanim/preview/scene_view.hpp"
#include "scene_view_support.hpp"

namespace dqanim::preview {
namespace {

bool orthographic(const scene::CameraSettings& settings) {
  return settings.projection == scene::Projection::kOrthographic;
}

/// Whether body i is `root` or hangs from it through its parents.
bool isDescendant(const scene::Scene& scene, std::size_t i, std::size_t root) {
  for (std::optional<std::size_t> j = i; j; j = scene.bodies[*j].parent_index) {
    if (*j == root) return true;
  }
  return false;
}

}  // namespace

std::vector<glm::vec3> SceneView::framedPoints(const std::vector<double>& bound_times) const {
  // The points the motion reaches (tighter than the corners of their bounds).
  std::vector<glm::vec3> reached;
  for (const double t : detail::framingTimes(bound_times)) {
    const std::vector<DualQuaterniond> poses = motion_.worldPoses(t);
    for (std::size_t i = 0;
         i < scene_.bodies.size() && reached.size() < detail::kMaxFramedBodyPoints; ++i) {
      if (mesh_bounds_[i].empty()) continue;
      for (const glm::vec3& c : mesh_corners_[i]) {
        reached.push_back(toVec3(poses[i].transformPoint(toEigen(c))));
      }
    }
  }
  if (scene_.ground_shadow) {
    // The contact shadows: the bodies' points straight down on the ground plane.
    const float ground_z = detail::groundLevel(bounds_);
    const std::size_t body_points = reached.size();
    for (std::size_t k = 0; k < body_points; ++k) {
      reached.push_back({reached[k].x, reached[k].y, ground_z});
    }
  }
  for (const Trail& trail : trails_) {
    reached.insert(reached.end(), trail.points.begin(), trail.points.end());
  }
  const std::vector<glm::vec3> overlays = overlayPoints(bound_times);
  reached.insert(reached.end(), overlays.begin(), overlays.end());
  if (reached.empty()) reached = detail::cornerPoints(bounds_);
  return reached;
}

renderer::Camera SceneView::cameraAt(double t, const std::vector<DualQuaterniond>& poses) const {
  if (!scene_.camera.moves()) return camera_;
  return placedCamera(lens_, scene::placeCamera(scene_.camera, rig_, motion_, t, poses));
}

void SceneView::frameCamera(const std::vector<glm::vec3>& reached, double aspect) {
  const scene::CameraSettings& settings = scene_.camera;
  frameStrobeCamera(reached, aspect);
  if (settings.follow_index) {
    frameFollowingCamera(aspect);
  } else {
    // The framing of a camera that does not move; a moving one starts from it, in the rig frame.
    camera_ = strobe_camera_;
    if (!settings.moves()) return;
    camera_ = framePoints(settings, bounds_, reached, aspect);
    if (orthographic(settings) && !settings.ortho_height_given) {
      fitOrthoHeight(camera_, reached, aspect);
    }
    lens_ = camera_;
    rig_ = {toEigen(camera_.position), toEigen(camera_.target), settings.up};
    fitMovingCamera(aspect);
  }
  const double start = scene_.time.start;
  camera_ = cameraAt(start, motion_.worldPoses(start));
}

void SceneView::frameStrobeCamera(const std::vector<glm::vec3>& reached, double aspect) {
  // As if the camera did not move: rig coordinates (with follow or motion) are not world ones.
  scene::CameraSettings fixed = scene_.camera;
  const bool rig_coordinates = fixed.follow_index || fixed.motion;
  fixed.position_given = fixed.position_given && !rig_coordinates;
  fixed.target_given = fixed.target_given && !rig_coordinates;
  strobe_camera_ = framePoints(fixed, bounds_, reached, aspect);
  if (orthographic(fixed) && !fixed.ortho_height_given) {
    fitOrthoHeight(strobe_camera_, reached, aspect);
  }
}

void SceneView::frameFollowingCamera(double aspect) {
  const scene::CameraSettings& settings = scene_.camera;
  std::vector<glm::vec3> points = followedPoints();
  renderer::Bounds bounds;
  for (const glm::vec3& p : points) bounds.add(p);
  if (points.empty()) {  // nothing to frame: a unit cube around the body's origin
    bounds = detail::unitCube();
    points = detail::cornerPoints(bounds);
  }
  // Framed once in the rig frame, which moves with the body: no zoom over time.
  lens_ = framePoints(settings, bounds, points, aspect);
  if (orthographic(settings) && !settings.ortho_height_given) {
    fitOrthoHeight(lens_, points, aspect);
  }
  rig_ = {toEigen(lens_.position), toEigen(lens_.target), settings.up};
}

std::vector<glm::vec3> SceneView::followedPoints() const {
  const std::size_t followed = *scene_.camera.follow_index;
  std::vector<std::size_t> bodies;
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
    // The followed body's chain: its ancestors (the arm it is the end of) and its descendants
    // (what it carries). Following a link frames the robot around it, not that link alone.
    const bool on_chain = isDescendant(scene_, i, followed) || isDescendant(scene_, followed, i);
    if (!mesh_bounds_[i].empty() && on_chain) bodies.push_back(i);
  }
  std::vector<glm::vec3> points;
  for (const double t : cameraFitTimes()) {
    const std::vector<DualQuaterniond> poses = motion_.worldPoses(t);
    // rig_T_world = world_T_rig⁻¹, the conjugate Q* of a unit dual quaternion.
    const DualQuaterniond rig_T_world =
        scene::cameraRigPose(scene_.camera, motion_, t, poses).conjugated();
    for (const std::size_t i : bodies) {
      const DualQuaterniond rig_T_body = rig_T_world * poses[i];
      for (const glm::vec3& c : mesh_corners_[i]) {
        points.push_back(toVec3(rig_T_body.transformPoint(toEigen(c))));
      }
    }
  }
  return points;
}

void SceneView::fitMovingCamera(double aspect) {
  const scene::CameraSettings& settings = scene_.camera;
  const bool ortho = orthographic(settings);
  if (ortho ? settings.ortho_height_given : settings.position_given) return;
  // Perspective: the eye slides along the static framing's line of sight, target + s·offset,
  // with the smallest s that fits every fit time. Orthographic: the largest height any needs.
  const Eigen::Vector3d target = rig_.target;
  const Eigen::Vector3d offset = rig_.position - rig_.target;
  std::map<std::uint32_t, std::size_t> body_of_mesh;  // bodies sharing a mesh share its bounds
  for (std::size_t i = 0; i < handles_.size(); ++i) body_of_mesh.emplace(handles_[i].id, i);
  double scale = 0.0;
  double height = 0.0;
  for (const double t : cameraFitTimes()) {
    const std::vector<DualQuaterniond> poses = motion_.worldPoses(t);
    const std::vector<glm::vec3> points = drawnPoints(frameAt(t, poses), body_of_mesh);
    if (ortho) {
      height = std::max(height, fittedOrthoHeight(cameraAt(t, poses), points, aspect));
      continue;
    }
    scale = std::max(scale, smallestFittingScale([&](double s) {
                       scene::CameraPlacement rig = rig_;
                       rig.position = target + s * offset;
                       const scene::CameraPlacement placed =
                           scene::placeCamera(settings, rig, motion_, t, poses);
                       return inView(placedCamera(lens_, placed), points, aspect);
                     }));
  }
  if (ortho && height > 0.0) lens_.ortho_height = static_cast<float>(height);
  if (!ortho) rig_.position = target + scale * offset;
}

std::vector<double> SceneView::cameraFitTimes() const {
  const scene::TimeRange& time = scene_.time;
  if (!(time.end > time.start)) return {time.start};
  if (scene_.output.frames > kBoundsSamples) {
    return sampleTimes(time.start, time.end, kBoundsSamples);
  }
  std::vector<double> times;
  for (int i = 0; i < scene_.output.frames; ++i) times.push_back(scene::frameTime(scene_, i));
  return times;
}

std::vector<glm::vec3> SceneView::drawnPoints(
    const renderer::DrawList& f, const std::map<std::uint32_t, std::size_t>& body_of_mesh) const {
  std::vector<glm::vec3> points;
  for (const renderer::MeshInstance& m : f.meshes) {
    for (const glm::vec3& c : mesh_bounds_[body_of_mesh.at(m.mesh.id)].corners()) {
      points.push_back(glm::vec3(m.world_from_body * glm::vec4(c, 1.0f)));
    }
  }
  for (const renderer::AxisTriad& triad : f.triads) {
    points.push_back(glm::vec3(triad.world_from_frame[3]));
    for (int k = 0; k < 3; ++k) {
      glm::vec4 tip(0.0f, 0.0f, 0.0f, 1.0f);
      tip[k] = triad.length;
      points.push_back(glm::vec3(triad.world_from_frame * tip));
    }
  }
  appendLinePoints(f, points);
  return points;
}

}  // namespace dqanim::preview
