// A scene view's motion bounds (see scene_view.hpp): the box every mesh fills over the time range
// with the trails and the frame arrows, the motion's extent that sizes the overlays, the trails
// themselves and the arrows' lengths.
#include <algorithm>

#include "dqanim/preview/pose_conversion.hpp"
#include "dqanim/preview/scene_view.hpp"
#include "scene_view_support.hpp"

namespace dqanim::preview {
namespace {

/// How far a mesh reaches from its body's origin along the body's axes: the largest |coordinate|
/// of its bounds (0 for an empty mesh).
float meshReach(const renderer::Bounds& b) {
  if (b.empty()) return 0.0f;
  return std::max({-b.min.x, -b.min.y, -b.min.z, b.max.x, b.max.y, b.max.z, 0.0f});
}

/// The largest half side of the box.
float meshHalfSize(const renderer::Bounds& b) {
  if (b.empty()) return 0.0f;
  const glm::vec3 half = 0.5f * (b.max - b.min);
  return std::max({half.x, half.y, half.z});
}

}  // namespace

void SceneView::boundMotion(const std::vector<double>& times) {
  const std::size_t n = scene_.bodies.size();
  // The points of each body that must stay in view: its mesh's bounding-box corners and, with
  // `axes`, the tips of its frame's arrows (added by fitAxes(), which sizes them to the scene).
  mesh_corners_.resize(n);
  for (std::size_t i = 0; i < n; ++i) mesh_corners_[i] = detail::cornerPoints(mesh_bounds_[i]);
  for (const double t : times) {
    const std::vector<DualQuaterniond> poses = motion_.worldPoses(t);
    for (std::size_t i = 0; i < n; ++i) {
      if (mesh_bounds_[i].empty()) continue;
      for (const glm::vec3& c : mesh_corners_[i]) {
        bounds_.add(toVec3(poses[i].transformPoint(toEigen(c))));
      }
    }
  }
  sampleTrails();
  // Added to the bounds body by body, in the order they had when each trail was built alone.
  for (const Trail& trail : trails_) {
    for (const glm::vec3& p : trail.points) bounds_.add(p);
  }
  if (bounds_.empty()) bounds_ = detail::unitCube();
  const glm::vec3 size = bounds_.max - bounds_.min;
  extent_ = std::max({size.x, size.y, size.z, 1e-6f});  // never 0: overlays are sized by it
}

void SceneView::sampleTrails() {
  const std::size_t n = scene_.bodies.size();
  trails_.resize(n);
  const bool any_trail = std::any_of(scene_.bodies.begin(), scene_.bodies.end(),
                                     [](const scene::BodySpec& b) { return b.trail; });
  if (!any_trail) return;
  const std::vector<double> times = detail::timesOver(scene_.time, kTrailSamples);
  // Time outside, bodies inside: worldPoses() composes every parent chain once per time, where
  // worldMotion(i).poseAt() walks body i's whole chain (quadratic for a long chain).
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::vector<DualQuaterniond> poses = motion_.worldPoses(times[k]);
    for (std::size_t i = 0; i < n; ++i) {
      if (!scene_.bodies[i].trail) continue;
      if (k == 0) trails_[i].times = times;
      trails_[i].points.push_back(toVec3(poses[i].translation()));
    }
  }
}

float SceneView::axisLength(std::size_t i) const {
  const scene::BodySpec& body = scene_.bodies[i];
  if (body.axes_length) return static_cast<float>(*body.axes_length);
  if (scene_.axes_length) return static_cast<float>(*scene_.axes_length);
  const renderer::Bounds& mesh = mesh_bounds_[i];
  return std::max({kAxesShareOfExtent * extent_, kAxesOverMeshHalfSize * meshHalfSize(mesh),
                   kAxesOverMeshReach * meshReach(mesh)});
}

void SceneView::fitAxes(const std::vector<double>& times) {
  const std::size_t n = scene_.bodies.size();
  axis_lengths_.assign(n, 0.0f);
  std::vector<std::size_t> with_axes;
  for (std::size_t i = 0; i < n; ++i) {
    if (!scene_.bodies[i].axes) continue;
    axis_lengths_[i] = axisLength(i);
    with_axes.push_back(i);
    for (int k = 0; k < 3; ++k) {
      glm::vec3 tip(0.0f);
      tip[k] = axis_lengths_[i];
      mesh_corners_[i].push_back(tip);
    }
  }
  // The tips (the last three of each body's points) at every time grow the motion's bounds, but
  // not its extent: the arrows were sized to it.
  for (std::size_t k = 0; !with_axes.empty() && k < times.size(); ++k) {
    const std::vector<DualQuaterniond> poses = motion_.worldPoses(times[k]);
    for (const std::size_t i : with_axes) {
      const std::vector<glm::vec3>& points = mesh_corners_[i];
      for (std::size_t c = points.size() - 3; c < points.size(); ++c) {
        bounds_.add(toVec3(poses[i].transformPoint(toEigen(points[c]))));
      }
    }
  }
}

}  // namespace dqanim::preview
