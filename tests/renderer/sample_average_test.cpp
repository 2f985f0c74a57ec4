// Supersample averaging: the SSSE3 path gives the portable code's bytes for every width (4 at a
// time plus the rest), both channel counts and every factor; the rounding is to nearest.
#include "sample_average.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace dqanim::renderer {
namespace {

TEST(SampleAverage, EveryPathGivesThePortableBytes) {
  std::mt19937 rng(20261213);
  for (int factor = 1; factor <= 4; ++factor) {
    for (int channels : {3, 4}) {
      for (int width : {1, 2, 3, 4, 5, 7, 8, 9, 31, 64, 641}) {
        const std::size_t stride = static_cast<std::size_t>(factor) * width * 4;
        std::vector<std::uint8_t> in(stride * factor);
        for (auto& v : in) v = static_cast<std::uint8_t>(rng());
        std::vector<std::uint8_t> fast(static_cast<std::size_t>(width) * channels + 16, 7);
        std::vector<std::uint8_t> reference = fast;
        averageRow(in.data(), stride, factor, width, fast.data(), channels);
        averageRowPortable(in.data(), stride, factor, width, reference.data(), channels);
        EXPECT_EQ(fast, reference) << "factor " << factor << ", " << channels << " channels, width "
                                   << width << " (including the bytes after the row)";
      }
    }
  }
}

TEST(SampleAverage, RoundsToNearest) {
  // One 2 × 2 block per channel with sums 0+0+0+1 (0.25 → 0), 0+0+1+1 (0.5 → 1), 1+1+1+0
  // (0.75 → 1), 255·4 (→ 255).
  const std::uint8_t top[8] = {0, 0, 1, 255, 0, 1, 1, 255};
  const std::uint8_t bottom[8] = {0, 1, 1, 255, 1, 0, 0, 255};
  std::vector<std::uint8_t> in(16);
  std::copy(top, top + 8, in.begin());
  std::copy(bottom, bottom + 8, in.begin() + 8);
  std::uint8_t out[4] = {};
  averageRow(in.data(), 8, 2, 1, out, 4);
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[1], 1);
  EXPECT_EQ(out[2], 1);
  EXPECT_EQ(out[3], 255);
}

}  // namespace
}  // namespace dqanim::renderer
