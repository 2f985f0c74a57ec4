#pragma once
/// \file
/// The pieces of the automatic framing of a moving camera (docs/scene-format.md, "Camera
/// motion"): a placed camera, whether points lie in its view with the framing's margin, and the
/// search for the smallest distance that keeps them there. No GL.

#include <functional>
#include <vector>

#include "dqanim/renderer/draw_list.hpp"
#include "dqanim/scene/camera_motion.hpp"

namespace dqanim::preview {

/// The margin of every automatic framing: 6% of the picture on each side, so that the points
/// fill at most 1 − 2·0.06 of its width and height.
inline constexpr double kFramingMargin = 0.06;

/// `lens` (projection, field of view, orthographic height) at `placed` (world coordinates).
renderer::Camera placedCamera(const renderer::Camera& lens, const scene::CameraPlacement& placed);

/// Whether every point is inside the view of `camera` with kFramingMargin on each side, for
/// images of `aspect` = width / height: for a perspective camera each point in front of the eye
/// with |x| ≤ (1 − 2·margin) tan(fov_h/2)·depth and |y| ≤ (1 − 2·margin) tan(fov/2)·depth in
/// camera coordinates, for an orthographic one |x| ≤ (1 − 2·margin)·aspect·h/2 and
/// |y| ≤ (1 − 2·margin)·h/2. The view's basis is the renderer's (an up vector along the view
/// is replaced as renderer::lookAt() does).
bool inView(const renderer::Camera& camera, const std::vector<glm::vec3>& points, double aspect);

/// The smallest height an orthographic `camera` needs for `points` to fit around its target
/// with kFramingMargin (fitOrthoHeight()'s); `camera`'s own height when no point is off its
/// target.
double fittedOrthoHeight(const renderer::Camera& camera, const std::vector<glm::vec3>& points,
                         double aspect);

/// The smallest scale s in [2⁻²⁰, 2²⁰] with fits(s), found by doubling or halving from 1 and
/// then bisecting log s 16 times (to a factor 1 + 1.1e-5), supposing fits is monotone (false
/// below some s, true above). 2²⁰ when nothing up to it fits, 2⁻²⁰ when everything does.
double smallestFittingScale(const std::function<bool(double)>& fits);

}  // namespace dqanim::preview
