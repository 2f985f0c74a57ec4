// Tests of common/sanitizers.hpp: kSanitizerShadowMemory is true exactly in the builds that
// instrument with AddressSanitizer (the `sanitize` preset, DQANIM_SANITIZE, and the fuzzers,
// DQANIM_BUILD_FUZZERS); tests/common/CMakeLists.txt passes which build this is.
#include "dqanim/common/sanitizers.hpp"

#include <gtest/gtest.h>

namespace dqanim {
namespace {

TEST(SanitizerShadowMemory, IsSetExactlyInTheInstrumentedBuilds) {
  constexpr bool kAsanBuild = DQANIM_TEST_ASAN_BUILD != 0;
  EXPECT_EQ(kSanitizerShadowMemory, kAsanBuild)
      << "DQANIM_SANITIZE / DQANIM_BUILD_FUZZERS: " << (kAsanBuild ? "on" : "off");
}

}  // namespace
}  // namespace dqanim
