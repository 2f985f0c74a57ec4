// How many renderers a pool makes for the memory there is (render_pool.hpp), with injected
// memory figures: no GL.
#include <gtest/gtest.h>

#include "dqanim/renderer/render_pool.hpp"

namespace dqanim::renderer {
namespace {

constexpr std::uint64_t kGiB = std::uint64_t{1} << 30;

TEST(RendererMemoryBytes, CountsFramebufferReadbackAndFrames) {
  // 640 × 480 at 4 samples: 307200 pixels × (12·4 + 8 + 8) bytes + the base.
  EXPECT_EQ(rendererMemoryBytes(640, 480, 4), 307200u * 64 + kRendererBaseBytes);
  EXPECT_EQ(rendererMemoryBytes(640, 480, 1), 307200u * 20 + kRendererBaseBytes);
  // 16384 × 4096 at 4 samples: 4 GiB of images.
  EXPECT_EQ(rendererMemoryBytes(16384, 4096, 4), 4 * kGiB + kRendererBaseBytes);
  EXPECT_EQ(rendererMemoryBytes(0, 480, 4), kRendererBaseBytes);
  EXPECT_EQ(rendererMemoryBytes(1 << 30, 1 << 30, 1 << 30), UINT64_MAX);  // saturates
}

TEST(RenderersThatFit, TheLowerOfAvailableMemoryAndAddressSpaceDecides) {
  const std::uint64_t one = rendererMemoryBytes(16384, 4096, 4);  // 4.25 GiB
  MemoryFigures figures;
  figures.available_bytes = 22 * kGiB;
  EXPECT_EQ(renderersThatFit(2, one, figures), 2);
  EXPECT_EQ(renderersThatFit(4, one, figures), 4);  // 4 × 4.25 = 17 GiB
  figures.address_space_left_bytes = 8 * kGiB;      // ulimit -v 8 GiB
  EXPECT_EQ(renderersThatFit(2, one, figures), 1);  // -j 2 degrades to one renderer
  figures.address_space_left_bytes = 2 * one;       // exactly two
  EXPECT_EQ(renderersThatFit(4, one, figures), 2);
  figures.address_space_left_bytes = 2 * one - 1;  // just under
  EXPECT_EQ(renderersThatFit(4, one, figures), 1);
}

TEST(RenderersThatFit, OneRendererAlwaysRunsAndNeverMoreThanWanted) {
  MemoryFigures none;
  none.available_bytes = 0;
  EXPECT_EQ(renderersThatFit(4, kGiB, none), 1);
  const MemoryFigures unbounded;  // unknown figures: no bound
  EXPECT_EQ(unbounded.usable(), UINT64_MAX);
  EXPECT_EQ(renderersThatFit(3, kGiB, unbounded), 3);
  EXPECT_EQ(renderersThatFit(1, 1, unbounded), 1);
  EXPECT_EQ(renderersThatFit(2, 0, unbounded), 2);  // a zero estimate is no division by zero
}

TEST(CurrentMemoryFigures, ReadsThisMachine) {
  const MemoryFigures figures = currentMemoryFigures();
  EXPECT_GT(figures.available_bytes, 0u);
  EXPECT_LE(figures.usable(), figures.available_bytes);
}

}  // namespace
}  // namespace dqanim::renderer
