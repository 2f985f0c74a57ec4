// What a scene view draws besides the bodies' meshes (see scene_view.hpp): frame arrows, contact
// shadows, ghosts, trails, screw axes, the ground grid and the world axes, in the look of
// overlay_style.hpp; and the points of those overlays that the framing takes in. The linkages are
// in scene_view_linkage.cpp.
#include <algorithm>
#include <glm/geometric.hpp>
#include <set>
#include <variant>

#include "dqanim/preview/pose_conversion.hpp"
#include "dqanim/preview/scene_view.hpp"
#include "ground_shadow.hpp"
#include "overlay_style.hpp"
#include "scene_view_support.hpp"

namespace dqanim::preview {
namespace {

using detail::colour;

/// The body's material on a mesh instance (the renderer's defaults where the scene gives none).
void applyMaterial(const scene::BodySpec& body, renderer::MeshInstance& m) {
  if (body.specular) m.specular = static_cast<float>(*body.specular);
  if (body.shininess) m.shininess = static_cast<float>(*body.shininess);
  m.outline = body.outline;
  if (body.outline_color) m.outline_colour = colour(*body.outline_color);
}

}  // namespace

void SceneView::addBody(renderer::DrawList& frame, std::size_t i, const DualQuaterniond& pose,
                        float opacity) const {
  const scene::BodySpec& body = scene_.bodies[i];
  renderer::MeshInstance m;
  m.mesh = handles_[i];
  m.world_from_body = toGlm(pose);
  m.colour = colour(body.color);
  m.opacity = opacity;
  applyMaterial(body, m);
  // A robot link without visuals has no mesh; its axes, trail and label are still drawn.
  const bool drawn = opacity > 0.0f && m.mesh.valid();
  if (drawn) frame.meshes.push_back(m);
  if (scene_.ground_shadow && drawn) {
    frame.meshes.push_back(groundShadow(m, grid_.origin.z, OverlayStyle::kShadowDropShare * extent_,
                                        colour(scene_.output.background)));
  }
  if (body.axes) {
    renderer::AxisTriad triad;
    triad.world_from_frame = m.world_from_body;
    triad.length = axis_lengths_[i];
    triad.opacity = std::min(1.0f, OverlayStyle::kAxesOpacityBoost + opacity);
    frame.triads.push_back(triad);
  }
}

std::vector<std::vector<DualQuaterniond>> SceneView::ghostPoses(double t) const {
  const std::size_t n = scene_.bodies.size();
  std::vector<std::vector<DualQuaterniond>> out(n);
  const double start = scene_.time.start;
  if (!(t > start)) return out;
  std::set<int> counts;
  for (const scene::BodySpec& body : scene_.bodies) {
    if (body.ghosts > 0) counts.insert(body.ghosts);
  }
  // One worldPoses() per ghost time (bodies with the same ghost count share them), rather than
  // worldMotion(i).poseAt() per body and ghost, which walks body i's whole parent chain.
  for (const int count : counts) {
    for (int k = 0; k < count; ++k) {
      const std::vector<DualQuaterniond> poses =
          motion_.worldPoses(start + (t - start) * k / count);
      for (std::size_t i = 0; i < n; ++i) {
        if (scene_.bodies[i].ghosts == count) out[i].push_back(poses[i]);
      }
    }
  }
  return out;
}

void SceneView::addGhosts(renderer::DrawList& frame, std::size_t i,
                          const std::vector<DualQuaterniond>& ghost_poses) const {
  const scene::BodySpec& body = scene_.bodies[i];
  const float opacity = static_cast<float>(body.opacity);
  // Ghost k at start + k (t − start)/N, k = 0 … N − 1: the older, the fainter.
  for (std::size_t k = 0; k < ghost_poses.size(); ++k) {
    const float rising = OverlayStyle::kGhostOpacityRange * static_cast<float>(k + 1);
    const float fade = OverlayStyle::kGhostOpacityBase + rising / static_cast<float>(body.ghosts);
    renderer::MeshInstance g;
    g.mesh = handles_[i];
    g.world_from_body = toGlm(ghost_poses[k]);
    g.colour = colour(body.color);
    g.opacity = opacity * fade;
    applyMaterial(body, g);
    g.outline = false;  // ghosts are faint copies, without edges
    if (g.opacity > 0.0f && g.mesh.valid()) frame.meshes.push_back(g);
  }
}

void SceneView::addTrail(renderer::DrawList& frame, std::size_t i, double t,
                         const glm::vec3& here) const {
  const Trail& trail = trails_[i];
  if (trail.points.empty()) return;
  const glm::vec3 trail_colour = OverlayStyle::kTrailShade * colour(scene_.bodies[i].color);
  // The samples up to t are travelled; `here` joins both parts exactly at the body.
  const auto split = static_cast<std::ptrdiff_t>(
      std::upper_bound(trail.times.begin(), trail.times.end(), t) - trail.times.begin());
  renderer::Polyline past;
  past.points.assign(trail.points.begin(), trail.points.begin() + split);
  past.points.push_back(here);
  past.colour = trail_colour;
  past.width_px = OverlayStyle::kTrailPastWidthPx;
  if (past.points.size() >= 2) frame.polylines.push_back(std::move(past));
  renderer::Polyline future;
  future.points.push_back(here);
  future.points.insert(future.points.end(), trail.points.begin() + split, trail.points.end());
  future.colour = trail_colour;
  future.opacity = OverlayStyle::kTrailFutureOpacity;
  future.width_px = OverlayStyle::kTrailFutureWidthPx;
  if (future.points.size() >= 2) frame.polylines.push_back(std::move(future));
}

void SceneView::addWholeTrail(renderer::DrawList& frame, std::size_t i) const {
  if (trails_[i].points.size() < 2) return;
  renderer::Polyline trail;
  trail.points = trails_[i].points;
  trail.colour = OverlayStyle::kTrailShade * colour(scene_.bodies[i].color);
  trail.width_px = OverlayStyle::kTrailPastWidthPx;
  frame.polylines.push_back(std::move(trail));
}

void SceneView::addCurrentScrewAxis(renderer::DrawList& frame, std::size_t i, double t,
                                    const glm::vec3& here) const {
  if (!scene_.bodies[i].screw_axis) return;
  const KeyframeTrack* track = motion_.keyframeTrack(i);
  if (track != nullptr && track->segmentCount() > 0) {
    addScrewAxis(frame, i, track->segmentAt(t), t, here);
  }
}

void SceneView::addScrewAxesOfAllSegments(renderer::DrawList& frame, std::size_t i) const {
  const KeyframeTrack* track = motion_.keyframeTrack(i);
  if (!scene_.bodies[i].screw_axis || track == nullptr) return;
  for (std::size_t s = 0; s < track->segmentCount(); ++s) {
    // Drawn near the body at the segment's middle time.
    const double mid = 0.5 * (track->keys()[s].time + track->keys()[s + 1].time);
    addScrewAxis(frame, i, s, mid, toVec3(motion_.worldMotion(i).poseAt(mid).translation()));
  }
}

void SceneView::addScrewAxis(renderer::DrawList& frame, std::size_t i, std::size_t segment,
                             double t, const glm::vec3& near_point) const {
  const Screw<double> screw = motion_.keyframeTrack(i)->segmentScrew(segment);
  // The axis lives in the parent frame; move it to the world.
  const DualQuaterniond world_T_parent = detail::worldTMotionFrame(motion_, i, t);
  const Eigen::Vector3d direction = world_T_parent.transformVector(screw.direction);
  Eigen::Vector3d point = world_T_parent.transformPoint(screw.pointOnAxis());
  if (screw.angle == 0.0) point = toEigen(near_point);  // pure translation: through the body
  // The point of the axis nearest the body, so the drawn piece is centred on it.
  const Eigen::Vector3d p = toEigen(near_point);
  point += direction * direction.dot(p - point);
  renderer::AxisLine line;
  line.point = toVec3(point);
  line.direction = toVec3(direction);
  line.half_length = OverlayStyle::kScrewAxisHalfLengthShare * extent_;
  line.radius = OverlayStyle::kScrewAxisRadiusShare * extent_;
  line.colour = OverlayStyle::kScrewAxisColour;
  frame.axis_lines.push_back(line);
}

float SceneView::worldAxisLength() const {
  if (scene_.axes_length) return static_cast<float>(*scene_.axes_length);
  return detail::niceStep(OverlayStyle::kWorldAxesShare * extent_);
}

void SceneView::layGroundGrid() {
  // Under the whole motion, on multiples of a round spacing: in z = 0, or lower when the motion
  // reaches below it. Its size takes in the frames' arrows (they are in bounds_).
  const glm::vec3 covered = bounds_.max - bounds_.min;
  const float reach = OverlayStyle::kGridReachShare * std::max({covered.x, covered.y, 1e-6f});
  grid_.spacing = detail::niceStep(reach / OverlayStyle::kGridStepsPerReach);
  const glm::vec3 centre = bounds_.centre();
  grid_.origin = {grid_.spacing * std::round(centre.x / grid_.spacing),
                  grid_.spacing * std::round(centre.y / grid_.spacing),
                  detail::groundLevel(bounds_)};
  grid_.half_count =
      static_cast<int>(std::ceil(reach / grid_.spacing)) + OverlayStyle::kGridExtraLines;
}

void SceneView::addGroundAndWorldAxes(renderer::DrawList& frame) const {
  if (scene_.ground) frame.grids.push_back(grid_);
  if (scene_.world_axes) {
    renderer::AxisTriad world;
    world.length = worldAxisLength();
    frame.triads.push_back(world);
  }
}

std::vector<glm::vec3> SceneView::overlayPoints(const std::vector<double>& times) const {
  renderer::DrawList f;
  if (scene_.world_axes) {
    const float length = worldAxisLength();
    f.polylines.push_back({{glm::vec3(0.0f), glm::vec3(length, 0.0f, 0.0f),
                            glm::vec3(0.0f, length, 0.0f), glm::vec3(0.0f, 0.0f, length)}});
  }
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) addScrewAxesOfAllSegments(f, i);
  const bool any_linkage =
      std::any_of(scene_.bodies.begin(), scene_.bodies.end(), [](const scene::BodySpec& body) {
        return std::get_if<scene::MotionPolynomialSpec>(&body.motion) != nullptr;
      });
  if (any_linkage) {
    for (const double t : detail::framingTimes(times)) {
      const std::vector<DualQuaterniond> poses = motion_.worldPoses(t);
      for (std::size_t i = 0; i < scene_.bodies.size(); ++i) addLinkage(f, i, t, poses);
    }
  }
  std::vector<glm::vec3> points;
  appendLinePoints(f, points);
  return points;
}

void SceneView::appendLinePoints(const renderer::DrawList& f, std::vector<glm::vec3>& points) {
  for (const renderer::Polyline& line : f.polylines) {
    points.insert(points.end(), line.points.begin(), line.points.end());
  }
  for (const renderer::AxisLine& line : f.axis_lines) {
    const glm::vec3 d = line.half_length * glm::normalize(line.direction);
    points.push_back(line.point - d);
    points.push_back(line.point + d);
  }
}

}  // namespace dqanim::preview
