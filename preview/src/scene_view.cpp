// A scene's renderer frames (see scene_view.hpp).
#include "dqanim/preview/scene_view.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <set>

#include "dqanim/common/assert.hpp"
#include "dqanim/kinematics/motions.hpp"
#include "dqanim/preview/pose_conversion.hpp"
#include "ground_shadow.hpp"

namespace dqanim::preview {
namespace {

glm::vec3 colour(const scene::Rgb& c) {
  return {static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())};
}

/// The renderer's projection for the scene's: the one place the two enums meet (the scene may
/// not include the renderer, so it keeps its own).
renderer::Camera::Projection rendererProjection(scene::Projection projection) {
  switch (projection) {
    case scene::Projection::kPerspective:
      return renderer::Camera::Projection::kPerspective;
    case scene::Projection::kOrthographic:
      return renderer::Camera::Projection::kOrthographic;
  }
  return renderer::Camera::Projection::kPerspective;
}

/// The largest of 1, 2 and 5 times a power of ten that is at most x (x > 0).
float niceStep(float x) {
  const float p = std::pow(10.0f, std::floor(std::log10(x)));
  const float m = x / p;
  return m >= 5.0f ? 5.0f * p : (m >= 2.0f ? 2.0f * p : p);
}

/// Bounds::corners() as a list that callers may extend with more points.
std::vector<glm::vec3> cornerPoints(const renderer::Bounds& b) {
  const std::array<glm::vec3, 8> c = b.corners();
  return {c.begin(), c.end()};
}

/// The sample times of a trail: kTrailSamples over [start, end] (one when start = end).
std::vector<double> trailTimes(const scene::TimeRange& time) {
  if (!(time.end > time.start)) return {time.start};
  return sampleTimes(time.start, time.end, kTrailSamples);
}

/// The body's material on a mesh instance (the renderer's defaults where the scene gives none).
void applyMaterial(const scene::BodySpec& body, renderer::MeshInstance& m) {
  if (body.specular) m.specular = static_cast<float>(*body.specular);
  if (body.shininess) m.shininess = static_cast<float>(*body.shininess);
  m.outline = body.outline;
  if (body.outline_color) m.outline_colour = colour(*body.outline_color);
}

/// How far a mesh reaches from its body's origin along the body's axes: the largest |coordinate|
/// of its bounds (0 for an empty mesh).
float meshReach(const renderer::Bounds& b) {
  if (b.empty()) return 0.0f;
  return std::max({-b.min.x, -b.min.y, -b.min.z, b.max.x, b.max.y, b.max.z, 0.0f});
}

/// The height of the ground plane (the grid's and the shadows'): z = 0, or the lowest point of
/// the motion when it reaches below.
float groundLevel(const renderer::Bounds& motion_bounds) {
  return std::min(0.0f, motion_bounds.min.z);
}

}  // namespace

renderer::Camera frameBounds(const scene::CameraSettings& settings, const renderer::Bounds& bounds,
                             double aspect) {
  const renderer::Bounds b =
      bounds.empty() ? renderer::Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)} : bounds;
  return framePoints(settings, b, cornerPoints(b), aspect);
}

renderer::Camera framePoints(const scene::CameraSettings& settings, const renderer::Bounds& bounds,
                             const std::vector<glm::vec3>& points, double aspect) {
  renderer::Camera camera;
  camera.projection = rendererProjection(settings.projection);
  camera.fov_deg = static_cast<float>(settings.fov_deg);
  camera.ortho_height = static_cast<float>(settings.ortho_height);
  camera.up = toVec3(settings.up);
  const renderer::Bounds b =
      bounds.empty() ? renderer::Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)} : bounds;
  const glm::dvec3 target =
      settings.target_given ? glm::dvec3(toVec3(settings.target)) : glm::dvec3(b.centre());
  camera.target = glm::vec3(target);
  if (settings.position_given) {
    camera.position = toVec3(settings.position);
    return camera;
  }
  // View direction from the default camera offset; the camera sits at target + d·back.
  glm::dvec3 back = glm::normalize(glm::dvec3(10.0, -12.0, 8.0));
  glm::dvec3 up = glm::normalize(glm::dvec3(camera.up));
  if (glm::length(glm::cross(back, up)) < 1e-6) back = glm::normalize(glm::dvec3(1.0, -1.2, 0.0));
  const glm::dvec3 right = glm::normalize(glm::cross(-back, up));
  const glm::dvec3 true_up = glm::cross(right, -back);
  const double tan_v = std::tan(0.5 * settings.fov_deg * M_PI / 180.0);
  const double tan_h = tan_v * aspect;
  const double margin = 1.0 / (1.0 - 2.0 * 0.06);
  // Corner c relative to the target is seen at depth d − c·back; it fits when
  // |c·right| ≤ tan_h (d − c·back) and |c·up| ≤ tan_v (d − c·back). Then the target moves
  // sideways so that the points' image is centred, and the distance is fitted again.
  glm::dvec3 centre = target;
  double distance = 0.0;
  for (int pass = 0; pass < 4; ++pass) {
    distance = 0.0;
    double radius = 0.0;
    for (const glm::vec3& point : points) {
      const glm::dvec3 c = glm::dvec3(point) - centre;
      radius = std::max(radius, glm::length(c));
      const double along = glm::dot(c, back);
      distance = std::max(distance, along + margin * std::abs(glm::dot(c, right)) / tan_h);
      distance = std::max(distance, along + margin * std::abs(glm::dot(c, true_up)) / tan_v);
    }
    distance = std::max({distance, 1.05 * radius, 1e-6});  // never inside the points
    if (settings.target_given) break;
    // The image extent of the points from this distance, as tangents of the view angles.
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const glm::vec3& point : points) {
      const glm::dvec3 c = glm::dvec3(point) - centre;
      const double depth = std::max(distance - glm::dot(c, back), 1e-9);
      x0 = std::min(x0, glm::dot(c, right) / depth);
      x1 = std::max(x1, glm::dot(c, right) / depth);
      y0 = std::min(y0, glm::dot(c, true_up) / depth);
      y1 = std::max(y1, glm::dot(c, true_up) / depth);
    }
    centre += distance * (0.5 * (x0 + x1) * right + 0.5 * (y0 + y1) * true_up);
  }
  const glm::dvec3 target_used = centre;
  camera.target = glm::vec3(target_used);
  camera.position = glm::vec3(target_used + distance * back);
  return camera;
}

void fitOrthoHeight(renderer::Camera& camera, const std::vector<glm::vec3>& points, double aspect) {
  const glm::dvec3 target(camera.target);
  const glm::dvec3 back = glm::normalize(glm::dvec3(camera.position) - target);
  glm::dvec3 up = glm::normalize(glm::dvec3(camera.up));
  if (glm::length(glm::cross(back, up)) < 1e-9) return;  // the renderer replaces such an up
  const glm::dvec3 right = glm::normalize(glm::cross(-back, up));
  const glm::dvec3 true_up = glm::cross(right, -back);
  double half = 0.0;  // half the height the points need around the target
  for (const glm::vec3& point : points) {
    const glm::dvec3 c = glm::dvec3(point) - target;
    half = std::max({half, std::abs(glm::dot(c, true_up)), std::abs(glm::dot(c, right)) / aspect});
  }
  // The same 6% margin on each side as the perspective framing.
  const double margin = 1.0 / (1.0 - 2.0 * 0.06);
  if (half > 0.0) camera.ortho_height = static_cast<float>(2.0 * half * margin);
}

SceneView::SceneView(const scene::Scene& scene, const scene::SceneMotion& motion,
                     std::vector<renderer::MeshHandle> mesh_handles,
                     std::vector<renderer::Bounds> mesh_bounds, double aspect)
    : scene_(scene),
      motion_(motion),
      handles_(std::move(mesh_handles)),
      mesh_bounds_(std::move(mesh_bounds)) {
  const std::size_t n = scene.bodies.size();
  DQANIM_ASSERT(handles_.size() == n && mesh_bounds_.size() == n && motion.bodyCount() == n,
                "dqanim::scene::SceneView::SceneView(): one mesh and one motion per body");
  DQANIM_ASSERT(aspect > 0, "dqanim::scene::SceneView::SceneView(): the aspect must be > 0");

  // Bounds of the whole motion: every mesh's corners at sampled times, and the trails.
  const std::vector<double> bound_times =
      scene.time.end > scene.time.start
          ? sampleTimes(scene.time.start, scene.time.end, kBoundsSamples)
          : std::vector<double>{scene.time.start};
  // The points of each body that must stay in view: its mesh's bounding-box corners and, with
  // `axes`, the tips of its frame's arrows (added by fitAxes(), which sizes them to the scene).
  mesh_corners_.resize(n);
  for (std::size_t i = 0; i < n; ++i) mesh_corners_[i] = cornerPoints(mesh_bounds_[i]);
  for (double t : bound_times) {
    const std::vector<DualQuaterniond> poses = motion.worldPoses(t);
    for (std::size_t i = 0; i < n; ++i) {
      if (mesh_bounds_[i].empty()) continue;
      for (const glm::vec3& c : mesh_corners_[i]) {
        bounds_.add(toVec3(poses[i].transformPoint(toEigen(c))));
      }
    }
  }
  trails_.resize(n);
  const std::vector<double> times = trailTimes(scene.time);
  const bool any_trail = std::any_of(scene.bodies.begin(), scene.bodies.end(),
                                     [](const scene::BodySpec& b) { return b.trail; });
  // Time outside, bodies inside: worldPoses() composes every parent chain once per time, where
  // worldMotion(i).poseAt() walks body i's whole chain (quadratic for a long chain).
  for (std::size_t k = 0; any_trail && k < times.size(); ++k) {
    const std::vector<DualQuaterniond> poses = motion.worldPoses(times[k]);
    for (std::size_t i = 0; i < n; ++i) {
      if (!scene.bodies[i].trail) continue;
      if (k == 0) trails_[i].times = times;
      trails_[i].points.push_back(toVec3(poses[i].translation()));
    }
  }
  // Added to the bounds body by body, in the order they had when each trail was built alone.
  for (const Trail& trail : trails_) {
    for (const glm::vec3& p : trail.points) bounds_.add(p);
  }
  if (bounds_.empty()) bounds_ = renderer::Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)};
  const glm::vec3 size = bounds_.max - bounds_.min;
  extent_ = std::max({size.x, size.y, size.z, 1e-6f});

  fitAxes(bound_times, mesh_corners_);

  // Frame the points the motion reaches (tighter than the corners of their bounds).
  std::vector<glm::vec3> reached;
  for (std::size_t k = 0; k < bound_times.size();
       k += std::max<std::size_t>(1, bound_times.size() / 48)) {
    const std::vector<DualQuaterniond> poses = motion.worldPoses(bound_times[k]);
    for (std::size_t i = 0; i < n && reached.size() < 200000; ++i) {
      if (mesh_bounds_[i].empty()) continue;
      for (const glm::vec3& c : mesh_corners_[i]) {
        reached.push_back(toVec3(poses[i].transformPoint(toEigen(c))));
      }
    }
  }
  if (scene.ground_shadow) {
    // The contact shadows: the bodies' points straight down on the ground plane.
    const float ground_z = groundLevel(bounds_);
    const std::size_t body_points = reached.size();
    for (std::size_t k = 0; k < body_points; ++k) {
      reached.push_back({reached[k].x, reached[k].y, ground_z});
    }
  }
  for (const Trail& trail : trails_)
    reached.insert(reached.end(), trail.points.begin(), trail.points.end());
  const std::vector<glm::vec3> overlays = overlayPoints(bound_times);
  reached.insert(reached.end(), overlays.begin(), overlays.end());
  if (reached.empty()) reached = cornerPoints(bounds_);
  frameCamera(reached, aspect);

  // Ground grid under the whole motion, on multiples of a round spacing: in z = 0, or lower when
  // the motion reaches below it. Its size takes in the frames' arrows.
  const glm::vec3 covered = bounds_.max - bounds_.min;
  const float reach = 0.6f * std::max({covered.x, covered.y, 1e-6f});
  grid_.spacing = niceStep(reach / 5.0f);
  const glm::vec3 centre = bounds_.centre();
  grid_.origin = {grid_.spacing * std::round(centre.x / grid_.spacing),
                  grid_.spacing * std::round(centre.y / grid_.spacing), groundLevel(bounds_)};
  grid_.half_count = static_cast<int>(std::ceil(reach / grid_.spacing)) + 1;
}

float SceneView::axisLength(std::size_t i) const {
  const scene::BodySpec& body = scene_.bodies[i];
  if (body.axes_length) return static_cast<float>(*body.axes_length);
  if (scene_.axes_length) return static_cast<float>(*scene_.axes_length);
  return std::max(kAxesShareOfExtent * extent_, kAxesOverMeshReach * meshReach(mesh_bounds_[i]));
}

float SceneView::worldAxisLength() const {
  if (scene_.axes_length) return static_cast<float>(*scene_.axes_length);
  return niceStep(0.25f * extent_);
}

void SceneView::fitAxes(const std::vector<double>& times,
                        std::vector<std::vector<glm::vec3>>& mesh_corners) {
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
      mesh_corners[i].push_back(tip);
    }
  }
  for (std::size_t k = 0; !with_axes.empty() && k < times.size(); ++k) {
    const std::vector<DualQuaterniond> poses = motion_.worldPoses(times[k]);
    for (const std::size_t i : with_axes) {
      for (std::size_t c = mesh_corners[i].size() - 3; c < mesh_corners[i].size(); ++c) {
        bounds_.add(toVec3(poses[i].transformPoint(toEigen(mesh_corners[i][c]))));
      }
    }
  }
}

std::vector<glm::vec3> SceneView::overlayPoints(const std::vector<double>& times) const {
  renderer::Frame f;
  if (scene_.world_axes) {
    const float length = worldAxisLength();
    f.polylines.push_back({{glm::vec3(0.0f), glm::vec3(length, 0.0f, 0.0f),
                            glm::vec3(0.0f, length, 0.0f), glm::vec3(0.0f, 0.0f, length)}});
  }
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
    const KeyframeTrack* track = motion_.keyframeTrack(i);
    if (!scene_.bodies[i].screw_axis || track == nullptr) continue;
    for (std::size_t s = 0; s < track->segmentCount(); ++s) {
      const double mid = 0.5 * (track->keys()[s].time + track->keys()[s + 1].time);
      addScrewAxis(f, i, s, mid, toVec3(motion_.worldMotion(i).poseAt(mid).translation()));
    }
  }
  const bool any_linkage =
      std::any_of(scene_.bodies.begin(), scene_.bodies.end(), [this](const scene::BodySpec& body) {
        return std::get_if<scene::MotionPolynomialSpec>(&body.motion) != nullptr;
      });
  for (std::size_t k = 0; any_linkage && k < times.size();
       k += std::max<std::size_t>(1, times.size() / 48)) {
    const std::vector<DualQuaterniond> poses = motion_.worldPoses(times[k]);
    for (std::size_t i = 0; i < scene_.bodies.size(); ++i) addLinkage(f, i, times[k], poses);
  }
  std::vector<glm::vec3> points;
  appendLinePoints(f, points);
  return points;
}

void SceneView::appendLinePoints(const renderer::Frame& f, std::vector<glm::vec3>& points) {
  for (const renderer::Polyline& line : f.polylines) {
    points.insert(points.end(), line.points.begin(), line.points.end());
  }
  for (const renderer::AxisLine& line : f.axis_lines) {
    const glm::vec3 d = line.half_length * glm::normalize(line.direction);
    points.push_back(line.point - d);
    points.push_back(line.point + d);
  }
}

renderer::Frame SceneView::baseFrame(const renderer::Camera& camera) const {
  renderer::Frame f;
  f.camera = camera;
  f.lights.clear();
  if (scene_.lights.empty() && scene_.default_lights) f.lights = renderer::defaultLights();
  for (const scene::Light& light : scene_.lights) {
    renderer::DirectionalLight l;
    l.direction = toVec3(light.direction);
    l.intensity = static_cast<float>(light.intensity);
    l.colour = colour(light.color);
    l.camera_space = light.camera_space;
    f.lights.push_back(l);
  }
  const float ambient = static_cast<float>(scene_.ambient);
  f.ambient = {ambient, ambient, ambient};
  f.background = glm::vec4(colour(scene_.output.background), 1.0f);
  if (scene_.ground) f.grids.push_back(grid_);
  if (scene_.world_axes) {
    renderer::AxisTriad world;
    world.length = worldAxisLength();
    f.triads.push_back(world);
  }
  return f;
}

void SceneView::addBody(renderer::Frame& frame, std::size_t i, const DualQuaterniond& pose,
                        float opacity) const {
  const scene::BodySpec& body = scene_.bodies[i];
  renderer::MeshInstance m;
  m.mesh = handles_[i];
  m.world_from_body = toGlm(pose);
  m.colour = colour(body.color);
  m.opacity = opacity;
  applyMaterial(body, m);
  if (opacity > 0.0f) frame.meshes.push_back(m);
  if (scene_.ground_shadow && opacity > 0.0f) {
    frame.meshes.push_back(
        groundShadow(m, grid_.origin.z, 2e-3f * extent_, colour(scene_.output.background)));
  }
  if (body.axes) {
    renderer::AxisTriad triad;
    triad.world_from_frame = m.world_from_body;
    triad.length = axis_lengths_[i];
    triad.opacity = std::min(1.0f, 0.25f + opacity);
    frame.triads.push_back(triad);
  }
}

void SceneView::addScrewAxis(renderer::Frame& frame, std::size_t i, std::size_t segment, double t,
                             const glm::vec3& near_point) const {
  const KeyframeTrack* track = motion_.keyframeTrack(i);
  const Screw<double> screw = track->segmentScrew(segment);
  // The axis lives in the parent frame; move it to the world.
  const long parent = motion_.parentIndex(i);
  const DualQuaterniond world_T_parent =
      parent < 0 ? DualQuaterniond()
                 : motion_.worldMotion(static_cast<std::size_t>(parent)).poseAt(t);
  const Eigen::Vector3d direction = world_T_parent.transformVector(screw.direction);
  Eigen::Vector3d point = world_T_parent.transformPoint(screw.pointOnAxis());
  if (screw.angle == 0.0) point = toEigen(near_point);  // pure translation: through the body
  // The point of the axis nearest the body, so the drawn piece is centred on it.
  const Eigen::Vector3d p = toEigen(near_point);
  point += direction * direction.dot(p - point);
  renderer::AxisLine line;
  line.point = toVec3(point);
  line.direction = toVec3(direction);
  line.half_length = 0.3f * extent_;
  line.radius = 0.006f * extent_;
  line.colour = {0.55f, 0.25f, 0.75f};
  frame.axis_lines.push_back(line);
}

void SceneView::addLinkage(renderer::Frame& frame, std::size_t i, double t,
                           const std::vector<DualQuaterniond>& poses) const {
  const scene::PolynomialMotion* polynomial = motion_.polynomialMotion(i);
  if (polynomial == nullptr || !polynomial->linkage()) return;
  if (polynomial->chainCount() > 1) {
    addClosedLoop(frame, i, t, poses);
    return;
  }
  const long parent = motion_.parentIndex(i);
  const DualQuaterniond world_T_parent =
      parent < 0 ? DualQuaterniond() : poses[static_cast<std::size_t>(parent)];
  std::vector<Line<double>> axes = polynomial->jointAxes(t);
  for (Line<double>& axis : axes) axis = axis.transformed(world_T_parent);
  const std::size_t n = axes.size();
  const glm::vec3 link_colour = 0.45f * colour(scene_.bodies[i].color);
  // Feet of the common normals: on axis k towards axis k − 1 and towards axis k + 1.
  auto foot = [&](std::size_t k, std::size_t other) {
    const Line<double>& a = axes[k];
    return Eigen::Vector3d(a.point() + a.direction * a.footParameter(axes[other]));
  };
  const Eigen::Vector3d body = poses[i].translation();
  std::vector<Eigen::Vector3d> path;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d in = k > 0 ? foot(k, k - 1) : (n > 1 ? foot(0, 1) : axes[0].point());
    Eigen::Vector3d out;
    if (k + 1 < n) {
      out = foot(k, k + 1);
    } else {
      // The last joint to the end effector: the foot of the perpendicular from the body origin.
      const Line<double>& a = axes[k];
      out = a.point() + a.direction * a.direction.dot(body - a.point());
    }
    path.push_back(in);
    path.push_back(out);
    // Each joint's axis, centred between its feet.
    renderer::AxisLine line;
    line.point = toVec3(0.5 * (in + out));
    line.direction = toVec3(axes[k].direction);
    line.half_length = 0.14f * extent_;
    line.radius = 0.005f * extent_;
    line.colour = {0.2f, 0.22f, 0.3f};
    frame.axis_lines.push_back(line);
  }
  path.push_back(body);
  renderer::Polyline links;
  for (const Eigen::Vector3d& p : path) links.points.push_back(toVec3(p));
  links.colour = link_colour;
  links.width_px = 5.0f;
  frame.polylines.push_back(std::move(links));
}

namespace {

/// A link drawn as a solid rod from `from` to `to` (nothing when they coincide: meeting axes).
void addRod(renderer::Frame& frame, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
            float radius, const glm::vec3& colour) {
  const Eigen::Vector3d d = to - from;
  if (!(d.norm() > 1e-9)) return;
  renderer::AxisLine rod;
  rod.point = toVec3(0.5 * (from + to));
  rod.direction = toVec3(d);
  rod.half_length = static_cast<float>(0.5 * d.norm());
  rod.radius = radius;
  rod.colour = colour;
  frame.axis_lines.push_back(rod);
}

}  // namespace

void SceneView::addClosedLoop(renderer::Frame& frame, std::size_t i, double t,
                              const std::vector<DualQuaterniond>& poses) const {
  const scene::PolynomialMotion& polynomial = *motion_.polynomialMotion(i);
  const long parent = motion_.parentIndex(i);
  const DualQuaterniond world_T_parent =
      parent < 0 ? DualQuaterniond() : poses[static_cast<std::size_t>(parent)];
  // The loop: chain 0's axes from the fixed link to the end effector, then every other chain's
  // back from the end effector to the fixed link (two chains for a Bennett linkage).
  std::vector<Line<double>> loop;
  for (std::size_t c = 0; c < polynomial.chainCount(); ++c) {
    std::vector<Line<double>> axes = polynomial.jointAxes(t, c);
    for (Line<double>& axis : axes) axis = axis.transformed(world_T_parent);
    if (c > 0) std::reverse(axes.begin(), axes.end());
    loop.insert(loop.end(), axes.begin(), axes.end());
  }
  const std::size_t n = loop.size();
  const auto foot = [&](std::size_t k, std::size_t other) {
    const Line<double>& a = loop[k % n];
    return Eigen::Vector3d(a.point() + a.direction * a.footParameter(loop[other % n]));
  };
  const glm::vec3 link_colour = 0.6f * colour(scene_.bodies[i].color);
  const std::size_t chain0 = polynomial.factors().size();
  for (std::size_t k = 0; k < n; ++k) {
    // Link k joins axis k and axis k + 1 along their common normal; the one after chain 0's last
    // axis is the coupler (the end effector's body), the last one the fixed link.
    const bool fixed = k + 1 == n;
    const bool coupler = k + 1 == chain0;
    const glm::vec3 c = fixed     ? glm::vec3(0.62f, 0.63f, 0.66f)
                        : coupler ? colour(scene_.bodies[i].color)
                                  : link_colour;
    addRod(frame, foot(k, k + 1), foot(k + 1, k), 0.012f * extent_, c);
    // The joint: a pin along axis k + 1 spanning the feet of its two links.
    const Eigen::Vector3d in = foot(k + 1, k), out = foot(k + 1, k + 2);
    const Eigen::Vector3d d = loop[(k + 1) % n].direction;
    const double half = 0.5 * (out - in).norm() + 0.04 * extent_;
    addRod(frame, 0.5 * (in + out) - half * d, 0.5 * (in + out) + half * d, 0.006f * extent_,
           {0.2f, 0.22f, 0.3f});
  }
  // The end effector is rigid with the coupler but its origin need not lie on the coupler's rod:
  // a thinner rod from the nearest point of that rod to the origin shows that they move as one.
  const Eigen::Vector3d from = foot(chain0 - 1, chain0), to = foot(chain0, chain0 - 1);
  const Eigen::Vector3d body = poses[i].translation();
  const Eigen::Vector3d along = to - from;
  const double s = along.squaredNorm() > 0.0
                       ? std::clamp(along.dot(body - from) / along.squaredNorm(), 0.0, 1.0)
                       : 0.0;
  addRod(frame, from + s * along, body, 0.008f * extent_, colour(scene_.bodies[i].color));
}

renderer::Frame SceneView::frameAt(double t) const { return frameAt(t, motion_.worldPoses(t)); }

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

renderer::Frame SceneView::frameAt(double t, const std::vector<DualQuaterniond>& poses) const {
  renderer::Frame f = baseFrame(cameraAt(t, poses));
  const double start = scene_.time.start;
  const std::vector<std::vector<DualQuaterniond>> ghost_poses = ghostPoses(t);
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
    const scene::BodySpec& body = scene_.bodies[i];
    const float opacity = static_cast<float>(body.opacity);
    // Ghosts: start + k (t − start)/N, k = 0 … N − 1, older ones fainter.
    if (body.ghosts > 0 && t > start) {
      for (int k = 0; k < body.ghosts; ++k) {
        const float fade =
            0.12f + 0.3f * static_cast<float>(k + 1) / static_cast<float>(body.ghosts);
        renderer::MeshInstance g;
        g.mesh = handles_[i];
        g.world_from_body = toGlm(ghost_poses[i][static_cast<std::size_t>(k)]);
        g.colour = colour(body.color);
        g.opacity = opacity * fade;
        applyMaterial(body, g);
        g.outline = false;  // ghosts are faint copies, without edges
        if (g.opacity > 0.0f) f.meshes.push_back(g);
      }
    }
    addBody(f, i, poses[i], opacity);
    addLinkage(f, i, t, poses);
    const glm::vec3 here = toVec3(poses[i].translation());
    if (!trails_[i].points.empty()) {
      const Trail& trail = trails_[i];
      const auto split = static_cast<std::size_t>(
          std::upper_bound(trail.times.begin(), trail.times.end(), t) - trail.times.begin());
      renderer::Polyline past;
      past.points.assign(trail.points.begin(),
                         trail.points.begin() + static_cast<std::ptrdiff_t>(split));
      past.points.push_back(here);
      past.colour = 0.55f * colour(body.color);
      past.width_px = 2.5f;
      if (past.points.size() >= 2) f.polylines.push_back(std::move(past));
      renderer::Polyline future;
      future.points.push_back(here);
      future.points.insert(future.points.end(),
                           trail.points.begin() + static_cast<std::ptrdiff_t>(split),
                           trail.points.end());
      future.colour = 0.55f * colour(body.color);
      future.opacity = 0.25f;
      future.width_px = 1.5f;
      if (future.points.size() >= 2) f.polylines.push_back(std::move(future));
    }
    if (body.screw_axis) {
      const KeyframeTrack* track = motion_.keyframeTrack(i);
      if (track != nullptr && track->segmentCount() > 0) {
        addScrewAxis(f, i, track->segmentAt(t), t, here);
      }
    }
  }
  return f;
}

renderer::Frame SceneView::strobe(int count) const {
  DQANIM_ASSERT(count >= 1, "dqanim::scene::SceneView::strobe(): the count must be >= 1");
  renderer::Frame f = baseFrame(strobe_camera_);
  const scene::TimeRange& time = scene_.time;
  const std::vector<double> times = count == 1 || !(time.end > time.start)
                                        ? std::vector<double>{time.start}
                                        : sampleTimes(time.start, time.end, count);
  // Every body at every strobe time, except where it has not moved since the previous one (a
  // static body is drawn once: copies of a translucent body at one pose would add up to an opaque
  // one). Each linkage only once, at the first time: a linkage at every pose is a thicket of rods,
  // and the bodies it carries show the motion.
  std::vector<std::optional<glm::mat4>> previous(scene_.bodies.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::vector<DualQuaterniond> poses = motion_.worldPoses(times[k]);
    for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
      const glm::mat4 world_from_body = toGlm(poses[i]);
      if (previous[i] != world_from_body) {
        addBody(f, i, poses[i], static_cast<float>(scene_.bodies[i].opacity));
      }
      previous[i] = world_from_body;
      if (k == 0) addLinkage(f, i, times[k], poses);
    }
  }
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
    const scene::BodySpec& body = scene_.bodies[i];
    if (!trails_[i].points.empty() && trails_[i].points.size() >= 2) {
      renderer::Polyline trail;
      trail.points = trails_[i].points;
      trail.colour = 0.55f * colour(body.color);
      trail.width_px = 2.5f;
      f.polylines.push_back(std::move(trail));
    }
    const KeyframeTrack* track = motion_.keyframeTrack(i);
    if (body.screw_axis && track != nullptr) {
      for (std::size_t s = 0; s < track->segmentCount(); ++s) {
        const double mid = 0.5 * (track->keys()[s].time + track->keys()[s + 1].time);
        addScrewAxis(f, i, s, mid, toVec3(motion_.worldMotion(i).poseAt(mid).translation()));
      }
    }
  }
  return f;
}

}  // namespace dqanim::preview
