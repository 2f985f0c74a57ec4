// The framing of points by a camera that does not move (frameBounds(), framePoints(),
// fitOrthoHeight() of scene_view.hpp): from the default direction, at the distance where every
// point fits the field of view with the margin, the image centred on the points.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "dqanim/preview/camera_fit.hpp"
#include "dqanim/preview/pose_conversion.hpp"
#include "dqanim/preview/scene_view.hpp"
#include "scene_view_support.hpp"

namespace dqanim::preview {
namespace {

/// The direction the default camera looks from (scene_view.hpp, frameBounds()): from the front
/// right and above, so that the picture shows three sides of a box.
constexpr glm::dvec3 kDefaultViewFrom{10.0, -12.0, 8.0};
/// The direction instead when `up` is along kDefaultViewFrom (a view along up has no image "up"):
/// the default's part in the plane z = 0.
constexpr glm::dvec3 kLevelViewFrom{1.0, -1.2, 0.0};
/// |back × up| below this: `up` is taken as along the view.
constexpr double kUpAlongView = 1e-6;
/// How often the framing fits the distance and then re-centres the points' image: centring moves
/// the points in the view, which changes the distance they need, so the two are alternated.
constexpr int kCentringPasses = 4;
/// The eye stays at least this many times the points' radius (around the centre) from the
/// centre, so that it is never among the points, even where the field of view alone would allow.
constexpr double kClearanceOverRadius = 1.05;

/// The share of the picture's half-size the points may fill: 1 / (1 − 2·kFramingMargin).
double framingMarginFactor() { return 1.0 / (1.0 - 2.0 * kFramingMargin); }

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

/// The camera's axes: `back` from the target towards the eye, `right` and `up` spanning the
/// image.
struct ViewBasis {
  glm::dvec3 back;
  glm::dvec3 right;
  glm::dvec3 up;
};

/// The basis of the default view direction with the camera's up vector.
ViewBasis defaultViewBasis(const glm::vec3& camera_up) {
  ViewBasis basis;
  basis.back = glm::normalize(kDefaultViewFrom);
  const glm::dvec3 up = glm::normalize(glm::dvec3(camera_up));
  if (glm::length(glm::cross(basis.back, up)) < kUpAlongView) {
    basis.back = glm::normalize(kLevelViewFrom);
  }
  basis.right = glm::normalize(glm::cross(-basis.back, up));
  basis.up = glm::cross(basis.right, -basis.back);
  return basis;
}

/// The smallest distance from `centre` along basis.back at which every point fits the field of
/// view with the margin (tan_h, tan_v: tangents of half the horizontal and vertical angles).
/// Point c relative to the centre is seen at depth d − c·back; it fits when
/// |c·right| ≤ tan_h (d − c·back) and |c·up| ≤ tan_v (d − c·back).
double fittingDistance(const std::vector<glm::vec3>& points, const glm::dvec3& centre,
                       const ViewBasis& basis, double tan_h, double tan_v) {
  const double margin = framingMarginFactor();
  double distance = 0.0;
  double radius = 0.0;
  for (const glm::vec3& point : points) {
    const glm::dvec3 c = glm::dvec3(point) - centre;
    radius = std::max(radius, glm::length(c));
    const double along = glm::dot(c, basis.back);
    distance = std::max(distance, along + margin * std::abs(glm::dot(c, basis.right)) / tan_h);
    distance = std::max(distance, along + margin * std::abs(glm::dot(c, basis.up)) / tan_v);
  }
  return std::max({distance, kClearanceOverRadius * radius, 1e-6});  // never inside the points
}

/// How far `centre` must move sideways for the points' image from `distance` to be centred: the
/// middle of their extent as tangents of the view angles, times the distance.
glm::dvec3 imageCentring(const std::vector<glm::vec3>& points, const glm::dvec3& centre,
                         const ViewBasis& basis, double distance) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const glm::vec3& point : points) {
    const glm::dvec3 c = glm::dvec3(point) - centre;
    const double depth = std::max(distance - glm::dot(c, basis.back), 1e-9);
    x0 = std::min(x0, glm::dot(c, basis.right) / depth);
    x1 = std::max(x1, glm::dot(c, basis.right) / depth);
    y0 = std::min(y0, glm::dot(c, basis.up) / depth);
    y1 = std::max(y1, glm::dot(c, basis.up) / depth);
  }
  return distance * (0.5 * (x0 + x1) * basis.right + 0.5 * (y0 + y1) * basis.up);
}

}  // namespace

renderer::Camera frameBounds(const scene::CameraSettings& settings, const renderer::Bounds& bounds,
                             double aspect) {
  const renderer::Bounds b = bounds.empty() ? detail::unitCube() : bounds;
  return framePoints(settings, b, detail::cornerPoints(b), aspect);
}

renderer::Camera framePoints(const scene::CameraSettings& settings, const renderer::Bounds& bounds,
                             const std::vector<glm::vec3>& points, double aspect) {
  renderer::Camera camera;
  camera.projection = rendererProjection(settings.projection);
  camera.fov_deg = static_cast<float>(settings.fov_deg);
  camera.ortho_height = static_cast<float>(settings.ortho_height);
  camera.up = toVec3(settings.up);
  const renderer::Bounds b = bounds.empty() ? detail::unitCube() : bounds;
  const glm::dvec3 target =
      settings.target_given ? glm::dvec3(toVec3(settings.target)) : glm::dvec3(b.centre());
  camera.target = glm::vec3(target);
  if (settings.position_given) {
    camera.position = toVec3(settings.position);
    return camera;
  }
  // The camera sits at target + distance·back. Without a given target, the target then moves
  // sideways so that the points' image is centred, and the distance is fitted again.
  const ViewBasis basis = defaultViewBasis(camera.up);
  const double tan_v = std::tan(0.5 * settings.fov_deg * M_PI / 180.0);
  const double tan_h = tan_v * aspect;
  glm::dvec3 centre = target;
  double distance = 0.0;
  for (int pass = 0; pass < kCentringPasses; ++pass) {
    distance = fittingDistance(points, centre, basis, tan_h, tan_v);
    if (settings.target_given) break;
    centre += imageCentring(points, centre, basis, distance);
  }
  camera.target = glm::vec3(centre);
  camera.position = glm::vec3(centre + distance * basis.back);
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
  // The same margin on each side as the perspective framing.
  if (half > 0.0) camera.ortho_height = static_cast<float>(2.0 * half * framingMarginFactor());
}

}  // namespace dqanim::preview
