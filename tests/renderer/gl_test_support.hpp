#pragma once
// What the GL tests share: a renderer of a test size, skipping the test where no GL context can
// be made.
#include <gtest/gtest.h>

#include "dqanim/renderer/frame.hpp"
#include "dqanim/renderer/renderer.hpp"

namespace dqanim::testing {

/// The GL tests' usual image side.
inline constexpr int kGlTestSize = 64;

inline Result<Renderer> makeRenderer(int samples, GlBackend backend = GlBackend::kAuto,
                                     int w = kGlTestSize, int h = kGlTestSize,
                                     Antialiasing aa = Antialiasing::kSupersample) {
  return Renderer::create(w, h, samples, backend, aa);
}

/// A square mesh instance `plane` filling the view face-on (camera on +z looking at the origin),
/// lit by ambient light alone (weight 1, no lights, no specular, no outline): a covered pixel is
/// the colour itself.
inline Frame ambientLitSquare(MeshHandle plane, glm::vec3 colour = glm::vec3(1.0f)) {
  Frame f;
  f.lights.clear();
  f.ambient = {1.0f, 1.0f, 1.0f};
  f.camera.position = {0.0f, 0.0f, 10.0f};
  f.camera.target = {0.0f, 0.0f, 0.0f};
  f.camera.up = {0.0f, 1.0f, 0.0f};
  MeshInstance m;
  m.mesh = plane;
  m.colour = colour;
  m.specular = 0.0f;
  m.outline = false;
  f.meshes.push_back(m);
  return f;
}

}  // namespace dqanim::testing

/// `Renderer& var` made by testing::makeRenderer(args…), or the test is skipped with the reason.
#define DQANIM_RENDERER_OR_SKIP(var, ...)                                            \
  auto var##_result = ::dqanim::testing::makeRenderer(__VA_ARGS__);                  \
  if (!var##_result) GTEST_SKIP() << "no GL here: " << var##_result.error().message; \
  ::dqanim::Renderer& var = *var##_result
