#pragma once
// Scenes shared by the GL tests and the render probe.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "dqanim/renderer/draw_list.hpp"
#include "dqanim/renderer/renderer.hpp"

namespace dqanim::test {

/// The helix of Example 2.7 with α = 2, β = 0.5, T = 2π: rotation about z by t, translation
/// (α cos t − α, α sin t, β t).
inline glm::mat4 helixPose(float t) {
  const float a = 2.0f, b = 0.5f;
  return glm::rotate(
      glm::translate(glm::mat4(1.0f), glm::vec3(a * std::cos(t) - a, a * std::sin(t), b * t)), t,
      glm::vec3(0.0f, 0.0f, 1.0f));
}

/// Every feature at once: a strobe of outlined cubes, ghosts, a trail, triads, a screw axis, a grid.
inline renderer::DrawList everythingFrame(renderer::MeshHandle cube) {
  renderer::DrawList f;
  f.camera.position = {10.0f, -12.0f, 9.0f};
  f.camera.target = {-2.0f, 0.0f, 1.5f};
  renderer::Grid grid;
  grid.origin = {-2.0f, 0.0f, -1.0f};
  f.grids.push_back(grid);
  renderer::Polyline trail;
  for (int i = 0; i <= 60; ++i) {
    trail.points.emplace_back(helixPose(6.2831853f * static_cast<float>(i) / 60.0f)[3]);
  }
  f.polylines.push_back(trail);
  for (int k = 0; k < 5; ++k) {
    renderer::MeshInstance m;
    m.mesh = cube;
    m.world_from_body = helixPose(6.2831853f * static_cast<float>(k) / 4.0f) *
                        glm::scale(glm::mat4(1.0f), glm::vec3(0.6f));
    m.opacity = k % 2 == 0 ? 1.0f : 0.4f;
    f.meshes.push_back(m);
    renderer::AxisTriad triad;
    triad.world_from_frame = m.world_from_body;
    triad.length = 1.0f;
    f.triads.push_back(triad);
  }
  renderer::AxisLine axis;
  axis.point = {-2.0f, 0.0f, 0.0f};
  f.axis_lines.push_back(axis);
  return f;
}

}  // namespace dqanim::test
