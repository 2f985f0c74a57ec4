#pragma once
/// \file
/// What the parts of SceneView share (scene_view.hpp): scene_view.cpp (construction, frames, the
/// strobe), scene_view_bounds.cpp (the motion's bounds, trails and frame arrows),
/// scene_view_camera.cpp and scene_framing.cpp (camera framing), scene_view_overlays.cpp and
/// scene_view_linkage.cpp (what is drawn besides the meshes). Internal to the preview layer.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

#include "dqanim/kinematics/motions.hpp"
#include "dqanim/renderer/draw_list.hpp"
#include "dqanim/renderer/mesh.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_motion.hpp"

namespace dqanim::preview::detail {

/// How many of the bounds' sample times (kBoundsSamples) the framing poses the meshes and the
/// linkages at: every (times / kFramingTimes)-th. The framing needs the shape of the motion, not
/// every sample, and each linkage posed adds a chain of lines to fit.
inline constexpr std::size_t kFramingTimes = 48;

/// The framing's mesh points stop growing past this many (checked before each body, so a body's
/// corners are taken whole): a bound on the framing's memory and time for a scene of many bodies.
/// The bodies past it are left out of the framing (not out of the motion's bounds).
inline constexpr std::size_t kMaxFramedBodyPoints = 200000;

/// An sRGB colour of the scene as the renderer's.
inline glm::vec3 colour(const scene::Rgb& c) {
  return {static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())};
}

/// The largest of 1, 2 and 5 times a power of ten that is at most x (x > 0): a round length for
/// grid spacings and axes.
inline float niceStep(float x) {
  const float p = std::pow(10.0f, std::floor(std::log10(x)));
  const float m = x / p;
  return m >= 5.0f ? 5.0f * p : (m >= 2.0f ? 2.0f * p : p);
}

/// Bounds::corners() as a list that callers may extend with more points.
inline std::vector<glm::vec3> cornerPoints(const renderer::Bounds& b) {
  const std::array<glm::vec3, 8> c = b.corners();
  return {c.begin(), c.end()};
}

/// The stand-in where there is nothing to bound or frame: the cube [−1, 1]³.
inline renderer::Bounds unitCube() { return renderer::Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)}; }

/// The height of the ground plane (the grid's and the shadows'): z = 0, or the lowest point of
/// the motion when it reaches below.
inline float groundLevel(const renderer::Bounds& motion_bounds) {
  return std::min(0.0f, motion_bounds.min.z);
}

/// `samples` evenly spaced times over the scene's time range (sampleTimes()), or its start alone
/// when the range is a single instant. Precondition: samples ≥ 2.
inline std::vector<double> timesOver(const scene::TimeRange& time, int samples) {
  if (!(time.end > time.start)) return {time.start};
  return sampleTimes(time.start, time.end, samples);
}

/// The times of `bound_times` that the framing poses meshes and linkages at (kFramingTimes).
inline std::vector<double> framingTimes(const std::vector<double>& bound_times) {
  const std::size_t stride = std::max<std::size_t>(1, bound_times.size() / kFramingTimes);
  std::vector<double> times;
  for (std::size_t k = 0; k < bound_times.size(); k += stride) times.push_back(bound_times[k]);
  return times;
}

/// world_T_motion(t) of body i, the frame its own motion, screw axes and joint axes live in: the
/// parent's world pose at t times the body's fixed origin (SceneMotion::worldTMotionFrame()).
inline DualQuaterniond worldTMotionFrame(const scene::SceneMotion& motion, std::size_t i,
                                         double t) {
  return motion.worldTMotionFrame(i, t);
}

}  // namespace dqanim::preview::detail
