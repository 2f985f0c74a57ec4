// The pieces of a moving camera's framing (see camera_fit.hpp).
#include "dqanim/preview/camera_fit.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "dqanim/preview/pose_conversion.hpp"

namespace dqanim::preview {
namespace {

/// The camera's right, up and forward directions, as renderer::lookAt() builds them (world).
struct ViewBasis {
  glm::dvec3 right, up, forward;
};

ViewBasis viewBasis(const renderer::Camera& camera) {
  glm::dvec3 forward = glm::dvec3(camera.target) - glm::dvec3(camera.position);
  if (glm::length(forward) <= 0.0) forward = glm::dvec3(0.0, 1.0, 0.0);
  forward = glm::normalize(forward);
  glm::dvec3 up(camera.up);
  if (glm::length(glm::cross(forward, up)) < 1e-6 * glm::length(up) || glm::length(up) == 0.0) {
    // Up along the view: the renderer's replacement.
    up = std::abs(forward.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  }
  const glm::dvec3 right = glm::normalize(glm::cross(forward, up));
  return {right, glm::cross(right, forward), forward};
}

}  // namespace

renderer::Camera placedCamera(const renderer::Camera& lens, const scene::CameraPlacement& placed) {
  renderer::Camera camera = lens;
  camera.position = toVec3(placed.position);
  camera.target = toVec3(placed.target);
  camera.up = toVec3(placed.up);
  return camera;
}

bool inView(const renderer::Camera& camera, const std::vector<glm::vec3>& points, double aspect) {
  const ViewBasis basis = viewBasis(camera);
  const double fill = 1.0 - 2.0 * kFramingMargin;
  const glm::dvec3 eye(camera.position);
  if (camera.projection == renderer::Camera::Projection::kOrthographic) {
    const double half = 0.5 * fill * camera.ortho_height;
    const glm::dvec3 target(camera.target);
    return std::all_of(points.begin(), points.end(), [&](const glm::vec3& p) {
      const glm::dvec3 c = glm::dvec3(p) - target;
      return std::abs(glm::dot(c, basis.right)) <= half * aspect &&
             std::abs(glm::dot(c, basis.up)) <= half;
    });
  }
  const double tan_v = fill * std::tan(0.5 * glm::radians(static_cast<double>(camera.fov_deg)));
  const double tan_h = tan_v * aspect;
  return std::all_of(points.begin(), points.end(), [&](const glm::vec3& p) {
    const glm::dvec3 c = glm::dvec3(p) - eye;
    const double depth = glm::dot(c, basis.forward);
    return depth > 0.0 && std::abs(glm::dot(c, basis.right)) <= tan_h * depth &&
           std::abs(glm::dot(c, basis.up)) <= tan_v * depth;
  });
}

double fittedOrthoHeight(const renderer::Camera& camera, const std::vector<glm::vec3>& points,
                         double aspect) {
  const ViewBasis basis = viewBasis(camera);
  const glm::dvec3 target(camera.target);
  double half = 0.0;  // half the height the points need around the target
  for (const glm::vec3& p : points) {
    const glm::dvec3 c = glm::dvec3(p) - target;
    half = std::max(
        {half, std::abs(glm::dot(c, basis.up)), std::abs(glm::dot(c, basis.right)) / aspect});
  }
  return half > 0.0 ? 2.0 * half / (1.0 - 2.0 * kFramingMargin) : camera.ortho_height;
}

double smallestFittingScale(const std::function<bool(double)>& fits) {
  constexpr double kLimit = 1048576.0;  // 2²⁰
  // Bracket: fits(hi) and not fits(lo), with hi = 2 lo.
  double lo = 1.0;
  double hi = 1.0;
  if (fits(1.0)) {
    for (lo = 0.5; fits(lo); lo *= 0.5) {
      if (lo <= 1.0 / kLimit) return lo;
      hi = lo;
    }
  } else {
    for (hi = 2.0; !fits(hi); hi *= 2.0) {
      if (hi >= kLimit) return hi;
      lo = hi;
    }
  }
  for (int k = 0; k < 16; ++k) {
    const double mid = std::sqrt(lo * hi);
    (fits(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace dqanim::preview
