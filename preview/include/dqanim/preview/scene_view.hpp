#pragma once
/// \file
/// A scene seen by the renderer: the renderer DrawList of a scene at time t, and the strobe still.
/// No GL here (the meshes are uploaded by scene_meshes.hpp; this only refers to their handles), so
/// frames can be built and inspected without a context.
///
/// What a frame shows (docs/scene-format.md, "How scenes are drawn"):
/// - every body's mesh at its world pose (SceneMotion::worldPoses(), the poses `dqanim poses`
///   prints), in its colour and opacity;
/// - `axes`: the body's moving frame e′₁, e′₂, e′₃ as red, green, blue arrows as long as the
///   mesh's largest side;
/// - `trail`: the path of the body's origin — the part already travelled (scene start up to the
///   current time) solid, the rest of the path faint;
/// - `ghosts: N`: N translucent copies at the times start + k·(t − start)/N, k = 0 … N − 1
///   (evenly spaced over the time already elapsed; none at the first frame), older ones fainter;
/// - `screw_axis` (ScLerp keyframes): the fixed screw axis of the segment the current time lies in,
///   drawn through the point of the axis nearest the body;
/// - `linkage` (motion polynomials): the open revolute chain of the factorization — each joint
///   axis as a dark line, each link as a thick polyline along the common normals between
///   consecutive axes (and along each axis between its two feet), the last link to the body;
/// - `ground`: a grid under the whole motion, in the plane z = 0 or, when the motion reaches below
///   it, in the plane of its lowest point; `world_axes`: the world frame.
/// Camera: the scene's; a position or target the file does not give is chosen so that the whole
/// motion (every body over the whole time range) fills the view (frameBounds()). A moving camera
/// (`follow`, `look_at`, a camera `motion`) is framed once for the whole time range and placed
/// at each frame's time (cameraAt(), docs/scene-format.md, "Camera motion").

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "dqanim/renderer/draw_list.hpp"
#include "dqanim/renderer/mesh.hpp"
#include "dqanim/scene/camera_motion.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_motion.hpp"

namespace dqanim::preview {

/// How many points sample a whole trail (plus the exact current point).
inline constexpr int kTrailSamples = 600;
/// How many times per body sample the motion for its bounds.
inline constexpr int kBoundsSamples = 240;
/// The default length of a body's frame arrows as a share of the motion's size (the largest side
/// of the bounds of every mesh over the time span and of the trails)...
inline constexpr float kAxesShareOfExtent = 0.1f;
/// ... and at least this many times its mesh's half size (the largest half side of its box), so
/// that arrows from the centre of a centred mesh come out of it by as much again...
inline constexpr float kAxesOverMeshHalfSize = 2.0f;
/// ... and this many times the farthest the mesh reaches from the body's origin along an axis, so
/// that the arrows of a link whose mesh is moved along it (`mesh_offset`, the origin at its joint)
/// come out of its far end by a fifth of its length instead of running on for twice it.
inline constexpr float kAxesOverMeshReach = 1.2f;

/// Sets an orthographic camera's ortho_height so that `points` fit around its target with the
/// framing's 6% margin (its position and target stay).
void fitOrthoHeight(renderer::Camera& camera, const std::vector<glm::vec3>& points, double aspect);

class SceneView {
 public:
  /// A view of `scene` moving by `motion`, body i drawn with mesh_handles[i] whose body-frame
  /// bounds are mesh_bounds[i]; images are `aspect` = width / height. Keeps references to scene
  /// and motion: they must outlive the view. Precondition: one handle and one bounds per body,
  /// aspect > 0.
  SceneView(const scene::Scene& scene, const scene::SceneMotion& motion,
            std::vector<renderer::MeshHandle> mesh_handles,
            std::vector<renderer::Bounds> mesh_bounds, double aspect);

  /// The frame at scene time t (see the file comment).
  renderer::DrawList frameAt(double t) const;
  /// The frame with the world poses `poses` (as SceneMotion::worldPoses(t) gives them) at time t.
  renderer::DrawList frameAt(double t, const std::vector<DualQuaterniond>& poses) const;

  /// The camera of the frame at scene time t, the bodies' world poses at t being `poses`: camera()
  /// for a camera that does not move, else the framed rig placed at t (scene::placeCamera()).
  renderer::Camera cameraAt(double t, const std::vector<DualQuaterniond>& poses) const;

  /// One still, seen by strobeCamera(), with `count` evenly spaced poses of every body over the
  /// scene's time range (sampleTimes(start, end, count); the start alone for count = 1), whole
  /// trails, the moving frames at each pose where `axes` is on, the screw axis of every ScLerp
  /// segment where `screw_axis` is on, and each `linkage` once, at the first pose (the start: for
  /// a `"full"` parameter the home configuration t = ∞). A body whose world pose is the same as at
  /// the previous strobe pose is not drawn again (a static body appears once, so translucent
  /// copies do not add up). Ghosts are not drawn. Precondition: count ≥ 1.
  renderer::DrawList strobe(int count) const;

  /// The world bounds of every body's mesh over the whole time range (and of its trail).
  const renderer::Bounds& motionBounds() const { return bounds_; }
  /// The camera of the first frame (time start): the one every frame uses when the camera does
  /// not move.
  const renderer::Camera& camera() const { return camera_; }
  /// The strobe's camera: camera() when the camera does not move; else the framing of the whole
  /// motion as if it did not (a `position` or `target` in rig coordinates, with `follow` or
  /// `motion`, is left to the framing), with the camera's projection, field of view and up.
  const renderer::Camera& strobeCamera() const { return strobe_camera_; }

 private:
  struct Trail {
    std::vector<double> times;
    std::vector<glm::vec3> points;  // world
  };

  // --- Motion bounds (scene_view_bounds.cpp) ---
  /// Sets mesh_corners_ (the meshes' corners), trails_, bounds_ (every mesh at `times` and the
  /// trails) and extent_.
  void boundMotion(const std::vector<double>& times);
  /// Sets trails_: kTrailSamples points over the time range for each body with `trail`.
  void sampleTrails();
  /// The length of body i's frame arrows: its own `axes_length`, else the scene's, else the
  /// largest of kAxesShareOfExtent of the motion's size, kAxesOverMeshHalfSize times its mesh's
  /// half size and kAxesOverMeshReach times the farthest the mesh reaches from the body's origin
  /// along its axes (so that the tips come out of the mesh, centred or moved along a link).
  float axisLength(std::size_t i) const;
  /// Sizes every body's frame arrows (axis_lengths_), adds their tips to its points that must
  /// stay in view (mesh_corners_) and, posed at `times`, to the motion's bounds.
  void fitAxes(const std::vector<double>& times);

  // --- Camera framing (scene_view_camera.cpp) ---
  /// Every point of the whole motion that the static framing takes in: the bodies' points at the
  /// framing times (detail::framingTimes() of `bound_times`), their contact shadows, the trails
  /// and overlayPoints(); the bounds' corners when there is none.
  std::vector<glm::vec3> framedPoints(const std::vector<double>& bound_times) const;
  /// Sets camera_ (and for a moving camera lens_ and rig_) from the scene's camera, `reached`
  /// being the points of the whole motion that the static framing takes in.
  void frameCamera(const std::vector<glm::vec3>& reached, double aspect);
  /// Sets strobe_camera_ (see strobeCamera()).
  void frameStrobeCamera(const std::vector<glm::vec3>& reached, double aspect);
  /// A following camera: framed in the rig frame on the followed body and its descendants.
  void frameFollowingCamera(double aspect);
  /// A camera on a motion or looking at a body: the distance (perspective) or the height
  /// (orthographic) that keeps everything drawn in view at every fit time, when not given.
  void fitMovingCamera(double aspect);
  /// The times a moving camera is fitted at: every frame's for at most kBoundsSamples frames,
  /// else kBoundsSamples evenly spaced ones.
  std::vector<double> cameraFitTimes() const;
  /// Every point the frame `f` draws (mesh bounds' corners, arrow tips, line points), the ground
  /// grid excepted; body_of_mesh maps each mesh handle's id to a body drawn with it.
  std::vector<glm::vec3> drawnPoints(
      const renderer::DrawList& f, const std::map<std::uint32_t, std::size_t>& body_of_mesh) const;
  /// The followed body's and its descendants' corners and arrow tips at the fit times, in the
  /// rig frame.
  std::vector<glm::vec3> followedPoints() const;

  // --- Frames (scene_view.cpp) ---
  /// A frame with `camera`, the scene's lights, ambient and background, the ground grid and the
  /// world axes, and nothing else.
  renderer::DrawList baseFrame(const renderer::Camera& camera) const;

  // --- Overlays (scene_view_overlays.cpp, in the look of overlay_style.hpp) ---
  /// Body i's mesh at `pose` with `opacity` (none at 0), its contact shadow and its frame arrows.
  void addBody(renderer::DrawList& frame, std::size_t i, const DualQuaterniond& pose,
               float opacity) const;
  /// The world poses of every body's ghosts in the frame at `t` (ghostPoses(t)[i][k] at
  /// start + k (t − start) / ghosts), empty for bodies without ghosts and for t ≤ start.
  std::vector<std::vector<DualQuaterniond>> ghostPoses(double t) const;
  /// Body i's ghosts at `ghost_poses` (ghostPoses()[i]), older ones fainter.
  void addGhosts(renderer::DrawList& frame, std::size_t i,
                 const std::vector<DualQuaterniond>& ghost_poses) const;
  /// Body i's trail at time t (if it has one): solid up to `here`, its origin at t, faint after.
  void addTrail(renderer::DrawList& frame, std::size_t i, double t, const glm::vec3& here) const;
  /// Body i's whole trail, solid (the strobe's).
  void addWholeTrail(renderer::DrawList& frame, std::size_t i) const;
  /// With `screw_axis`: the screw axis of body i's ScLerp segment holding t, near `here`.
  void addCurrentScrewAxis(renderer::DrawList& frame, std::size_t i, double t,
                           const glm::vec3& here) const;
  /// With `screw_axis`: the screw axis of every ScLerp segment of body i, each near the body at
  /// the segment's middle time.
  void addScrewAxesOfAllSegments(renderer::DrawList& frame, std::size_t i) const;
  /// The screw axis of body i's ScLerp segment `segment`, moved to the world at time t and drawn
  /// through the point of the axis nearest `near_point`.
  void addScrewAxis(renderer::DrawList& frame, std::size_t i, std::size_t segment, double t,
                    const glm::vec3& near_point) const;
  /// The world axes' length: the scene's `axes_length`, else a round quarter of the motion's size.
  float worldAxisLength() const;
  /// Sets grid_: under the whole motion (bounds_), on round multiples.
  void layGroundGrid();
  /// The ground grid (`ground`) and the world axes (`world_axes`).
  void addGroundAndWorldAxes(renderer::DrawList& frame) const;
  /// The points the overlays reach that the framing must take in (the world axes, every screw
  /// axis, the linkages at the framing times of `times`), drawn with the sizes of the frames.
  std::vector<glm::vec3> overlayPoints(const std::vector<double>& times) const;
  /// Appends the points of `f`'s polylines and both ends of its axis lines.
  static void appendLinePoints(const renderer::DrawList& f, std::vector<glm::vec3>& points);

  // --- Linkages (scene_view_linkage.cpp) ---
  /// Body i's linkage at `t` (a `linkage` motion polynomial), the bodies' world poses at `t`
  /// being `poses`: an open chain or, with several factorizations, a closed loop.
  void addLinkage(renderer::DrawList& frame, std::size_t i, double t,
                  const std::vector<DualQuaterniond>& poses) const;
  /// An open chain with joint axes `axes` (world) to the body's origin `body`: each joint axis
  /// a dark line, the links one thick polyline along the common normals.
  void addOpenChain(renderer::DrawList& frame, std::size_t i, const std::vector<Line<double>>& axes,
                    const Eigen::Vector3d& body) const;
  /// A closed loop with joint axes `loop` (world; chain 0's first `chain0`, then the other
  /// chains' in reverse): each link a rod along the common normal of its two joint axes, each
  /// joint a pin along its axis, and a rod from the coupler to the body's origin `body`.
  void addClosedLoop(renderer::DrawList& frame, std::size_t i,
                     const std::vector<Line<double>>& loop, std::size_t chain0,
                     const Eigen::Vector3d& body) const;

  const scene::Scene& scene_;
  const scene::SceneMotion& motion_;
  std::vector<renderer::MeshHandle> handles_;
  std::vector<renderer::Bounds> mesh_bounds_;
  /// Body frame: each body's mesh corners and, with `axes`, the tips of its arrows.
  std::vector<std::vector<glm::vec3>> mesh_corners_;
  std::vector<float> axis_lengths_;
  std::vector<Trail> trails_;  // empty for bodies without a trail
  renderer::Bounds bounds_;
  float extent_ = 1.0f;  // largest side of bounds_
  renderer::Camera camera_;
  renderer::Camera strobe_camera_;
  // A moving camera: its projection and sizes, and its position, target and up in the rig frame.
  renderer::Camera lens_;
  scene::CameraPlacement rig_;
  renderer::Grid grid_;
};

/// A camera that shows `bounds` whole: looking at `target` (the bounds' centre when
/// target_given is false) from `position` (when position_given is false: from the direction of
/// the scene's default camera offset (10, −12, 8), at the distance where every corner of the
/// bounds fits the field of view with a 6% margin on each side; without a given target, the
/// target is then moved sideways until the corners' image is centred). Orthographic cameras keep
/// their height. `aspect` = width / height.
renderer::Camera frameBounds(const scene::CameraSettings& settings, const renderer::Bounds& bounds,
                             double aspect);

/// As frameBounds(), fitting `points` (world) instead of the corners of `bounds` (which still
/// gives the target when the settings have none). Precondition: points is not empty.
renderer::Camera framePoints(const scene::CameraSettings& settings, const renderer::Bounds& bounds,
                             const std::vector<glm::vec3>& points, double aspect);

}  // namespace dqanim::preview
