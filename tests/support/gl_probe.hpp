#pragma once
// Whether a GL test may skip: only when no GL context can be made at all, probed once per test
// program. Every other failure of a renderer fails its test.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "dqanim/renderer/renderer.hpp"

namespace dqanim::test {

/// Why no GL context can be made here (Renderer::create()'s message), or nothing when one can.
inline const std::optional<std::string>& noGlReason() {
  static const std::optional<std::string> reason = []() -> std::optional<std::string> {
    auto probe = renderer::Renderer::create(8, 8, 1);
    if (probe) return std::nullopt;
    return probe.error().message;
  }();
  return reason;
}

}  // namespace dqanim::test

/// Skips the test, naming the reason, where no GL context can be made.
#define DQANIM_SKIP_WITHOUT_GL()    \
  if (::dqanim::test::noGlReason()) \
  GTEST_SKIP() << "no GL context can be made: " << *::dqanim::test::noGlReason()
