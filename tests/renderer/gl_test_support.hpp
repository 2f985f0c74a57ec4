#pragma once
// What the GL tests share: a renderer of a test size, skipping the test only where no GL context
// can be made at all (support/gl_probe.hpp); any other failure to make one fails the test.
#include <gtest/gtest.h>

#include "dqanim/renderer/draw_list.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "support/gl_probe.hpp"

namespace dqanim::test {

/// The GL tests' usual image side.
inline constexpr int kGlTestSize = 64;

inline Result<renderer::Renderer> makeRenderer(
    int samples, renderer::GlBackend backend = renderer::GlBackend::kAuto, int w = kGlTestSize,
    int h = kGlTestSize, renderer::Antialiasing aa = renderer::Antialiasing::kSupersample) {
  return renderer::Renderer::create(w, h, samples, backend, aa);
}

/// A square mesh instance `plane` filling the view face-on (camera on +z looking at the origin),
/// lit by ambient light alone (weight 1, no lights, no specular, no outline): a covered pixel is
/// the colour itself.
inline renderer::DrawList ambientLitSquare(renderer::MeshHandle plane,
                                           glm::vec3 colour = glm::vec3(1.0f)) {
  renderer::DrawList f;
  f.lights.clear();
  f.ambient = {1.0f, 1.0f, 1.0f};
  f.camera.position = {0.0f, 0.0f, 10.0f};
  f.camera.target = {0.0f, 0.0f, 0.0f};
  f.camera.up = {0.0f, 1.0f, 0.0f};
  renderer::MeshInstance m;
  m.mesh = plane;
  m.colour = colour;
  m.specular = 0.0f;
  m.outline = false;
  f.meshes.push_back(m);
  return f;
}

}  // namespace dqanim::test

/// `Renderer& var` made by test::makeRenderer(args…); the test is skipped where no GL context can
/// be made at all, and fails with the renderer's message where one can but this one cannot.
#define DQANIM_RENDERER_OR_SKIP(var, ...)                         \
  DQANIM_SKIP_WITHOUT_GL();                                       \
  auto var##_result = ::dqanim::test::makeRenderer(__VA_ARGS__);  \
  ASSERT_TRUE(var##_result.ok()) << var##_result.error().message; \
  ::dqanim::renderer::Renderer& var = *var##_result
