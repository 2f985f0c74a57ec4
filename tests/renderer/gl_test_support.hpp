#pragma once
// What the GL tests share: a renderer of a test size, skipping the test where no GL context can
// be made.
#include <gtest/gtest.h>

#include "renderer/renderer.hpp"

namespace dqanim::testing {

/// The GL tests' usual image side.
inline constexpr int kGlTestSize = 64;

inline Result<Renderer> makeRenderer(int samples, GlBackend backend = GlBackend::kAuto,
                                     int w = kGlTestSize, int h = kGlTestSize,
                                     Antialiasing aa = Antialiasing::kSupersample) {
  return Renderer::create(w, h, samples, backend, aa);
}

}  // namespace dqanim::testing

/// `Renderer& var` made by testing::makeRenderer(args…), or the test is skipped with the reason.
#define DQANIM_RENDERER_OR_SKIP(var, ...)                                                 \
  auto var##_result = ::dqanim::testing::makeRenderer(__VA_ARGS__);                       \
  if (!var##_result) GTEST_SKIP() << "no GL here: " << var##_result.error().message;      \
  ::dqanim::Renderer& var = *var##_result
