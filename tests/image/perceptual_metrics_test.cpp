// Tests of dqanim/image/perceptual_metrics.hpp: the YIQ distance against values computed by hand
// from pixelmatch 7.2's formulas, its checkerboard for translucent pixels, the YIQ count on
// crafted pairs (threshold, anti-aliasing), and the mean SSIM (identical images, known cases).
// pixelmatch_crosscheck_test.cpp compares the count with pixelmatch itself.
#include "dqanim/image/perceptual_metrics.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "dqanim/image/image_compare.hpp"
#include "image/image_test_support.hpp"

namespace dqanim::image {
namespace {

using Rgba = std::array<std::uint8_t, 4>;

double delta(const Rgba& a, const Rgba& b, std::size_t index = 0) {
  return yiqColorDelta(a.data(), b.data(), index);
}

// The expected values are pixelmatch's formulas evaluated in double precision in its order
// (y = 0.29889531 dr + …, delta = 0.5053 y² + 0.299 i² + 0.1957 q²); the tolerance allows only
// the last bits.
constexpr double kRelative = 1e-14;

TEST(YiqColorDelta, BlackAgainstWhiteAndTheSign) {
  // dr = dg = db = −255: y = −255 · 1.00000001, i = q = 0 (up to rounding).
  EXPECT_NEAR(delta({0, 0, 0, 255}, {255, 255, 255, 255}), 32857.13315714265, 32857.13 * kRelative);
  // The first pixel brighter: negative.
  EXPECT_NEAR(delta({255, 255, 255, 255}, {0, 0, 0, 255}), -32857.13315714265,
              32857.13 * kRelative);
  EXPECT_NEAR(delta({255, 0, 0, 255}, {0, 0, 0, 255}), -10410.2468520858, 10410.25 * kRelative);
  EXPECT_EQ(delta({12, 34, 56, 78}, {12, 34, 56, 78}), 0.0);
}

TEST(YiqColorDelta, TheLargestDistanceIsPixelmatchsNormaliser) {
  // Over the corners of the RGB cube the largest distance is red against cyan, 35214.75: the
  // 35215 that pixelmatch divides by.
  double largest = 0;
  for (int a = 0; a < 8; ++a) {
    for (int b = 0; b < 8; ++b) {
      const auto corner = [](int i) -> Rgba {
        return {std::uint8_t(i & 1 ? 255 : 0), std::uint8_t(i & 2 ? 255 : 0),
                std::uint8_t(i & 4 ? 255 : 0), 255};
      };
      largest = std::max(largest, std::abs(delta(corner(a), corner(b))));
    }
  }
  EXPECT_NEAR(largest, 35214.74895545784, 35215 * kRelative);
  EXPECT_LT(largest, kYiqMaxDelta);
}

TEST(YiqColorDelta, TranslucentPixelsAreBlendedOverPixelmatchsCheckerboard) {
  // Transparent black against opaque black at pixel 0: background (48, 48, 48), so the
  // difference is that of grey 48 against black (the first brighter: negative).
  EXPECT_NEAR(delta({0, 0, 0, 0}, {0, 0, 0, 255}, 0), -1164.2112232842244, 1164.2 * kRelative);
  // At pixel 1 (byte offset 4) the background is (48, 48, 207): ⌊4/φ⌋ = 2, ⌊4/φ²⌋ = 1.
  EXPECT_NEAR(delta({0, 0, 0, 0}, {0, 0, 0, 255}, 1), -3476.389758473968, 3476.4 * kRelative);
  // Half-transparent against opaque of the same colour at pixel 5 (background (48, 48, 207)).
  EXPECT_NEAR(delta({10, 20, 30, 128}, {10, 20, 30, 255}, 5), -534.1625266998589,
              534.2 * kRelative);
  // Fully transparent pixels of different colours are equal once blended.
  EXPECT_EQ(delta({255, 0, 0, 0}, {0, 0, 255, 0}, 7), 0.0);
}

TEST(YiqMaxSquaredDelta, IsTheThresholdSquaredTimes35215) {
  EXPECT_EQ(yiqMaxSquaredDelta(0.1), 35215.0 * 0.1 * 0.1);
  EXPECT_EQ(yiqMaxSquaredDelta(0.0), 0.0);
  EXPECT_EQ(yiqMaxSquaredDelta(1.0), 35215.0);
}

Image grey(int width, int height, std::uint8_t value) {
  return test::solidImage(width, height, 3, {value, value, value, 255});
}

TEST(CountYiqDifferences, CountsPixelsAboveTheThresholdOnly) {
  const Image expected = grey(10, 8, 100);
  Image actual = expected;
  actual.pixel(1, 1)[0] = 200;  // far above 0.1
  actual.pixel(5, 3)[2] = 0;    // blue 100 → 0: delta ≈ 565, above 0.1's 352.15
  actual.pixel(7, 6)[1] = 104;  // green +4: delta ≈ 4.0, below 0.1, above 0.005's 0.88
  EXPECT_EQ(countYiqDifferences(expected, actual, 0.1, false).differing, 2u);
  EXPECT_EQ(countYiqDifferences(expected, actual, 0.005, false).differing, 3u);
  EXPECT_EQ(countYiqDifferences(expected, actual, 0.0, false).differing, 3u);
  EXPECT_EQ(countYiqDifferences(expected, actual, 1.0, false).differing, 0u);
  EXPECT_EQ(countYiqDifferences(expected, expected, 0.0, false).differing, 0u);
}

TEST(CountYiqDifferences, TheBoundIsStrict) {
  // Fully transparent pixels of different colours differ in their bytes but have distance 0:
  // at threshold 0 the bound is 0, and 0 > 0 is false, so they do not count (as in pixelmatch).
  Image expected(4, 3, 4), actual(4, 3, 4);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      expected.pixel(x, y)[0] = 255;  // transparent red
      actual.pixel(x, y)[2] = 255;    // transparent blue
    }
  }
  EXPECT_EQ(countYiqDifferences(expected, actual, 0.0, false).differing, 0u);
  actual.pixel(2, 1)[3] = 1;  // barely visible: distance > 0
  EXPECT_EQ(countYiqDifferences(expected, actual, 0.0, false).differing, 1u);
}

/// A vertical edge between two flat areas at x = edge (fractional), anti-aliased by coverage.
Image edge(int width, int height, double edge_x) {
  Image image(width, height, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double covered = std::clamp(edge_x - x, 0.0, 1.0);  // share of the pixel left of it
      const auto v = static_cast<std::uint8_t>(std::lround(30 + covered * (220 - 30)));
      std::uint8_t* p = image.pixel(x, y);
      p[0] = p[1] = p[2] = v;
    }
  }
  return image;
}

TEST(CountYiqDifferences, AMovedAntiAliasedEdgeIsSkippedOnlyWithIgnoreAa) {
  const Image expected = edge(12, 8, 5.3), actual = edge(12, 8, 5.7);
  const YiqCount counted = countYiqDifferences(expected, actual, 0.1, false);
  EXPECT_EQ(counted.differing, 8u);  // the edge column, every row
  EXPECT_EQ(counted.aa_skipped, 0u);
  const YiqCount skipped = countYiqDifferences(expected, actual, 0.1, true);
  EXPECT_EQ(skipped.differing, 0u);
  EXPECT_EQ(skipped.aa_skipped, 8u);
}

TEST(CountYiqDifferences, IgnoreAaStillCountsABlobInAFlatArea) {
  const Image expected = grey(12, 8, 60);
  Image actual = expected;
  for (int y = 2; y < 5; ++y) {
    for (int x = 3; x < 6; ++x) actual.pixel(x, y)[1] = 250;
  }
  EXPECT_EQ(countYiqDifferences(expected, actual, 0.1, true).differing, 9u);
}

TEST(CountYiqDifferences, CompareImagesUnderTheYiqMetricReportsTheCount) {
  const Image expected = grey(10, 8, 100);
  Image actual = expected;
  actual.pixel(1, 1)[0] = 200;
  CompareOptions options;
  options.metric = Metric::kYiq;
  const ImageComparison c = compareImages(expected, actual, options, DiffImageRequest::kMake);
  EXPECT_EQ(c.measures.pixels_over_threshold, 1u);
  EXPECT_EQ(c.measures.max_delta, 100);  // the raw channel delta beside it
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_EQ(c.failures[0],
            "1 pixel (1.25%) has YIQ difference > threshold 0.1, more than max-pixels 0");
  ASSERT_TRUE(c.diff_image);
  EXPECT_EQ(c.diff_image->pixel(1, 1)[1], 0);  // red
  options.max_pixels = PixelCountBound{1, false};
  EXPECT_TRUE(compareImages(expected, actual, options).passed());
  options.max_pixels.reset();
  options.yiq_threshold = 0.9;
  EXPECT_TRUE(compareImages(expected, actual, options).passed());
}

TEST(MeanSsim, IdenticalImagesAreOne) {
  const Image image = test::randomImage(37, 23, 4, 20261217);
  EXPECT_EQ(meanSsim(image, image), 1.0);
  EXPECT_EQ(meanSsim(Image(0, 0, 3), Image(0, 0, 3)), 1.0);
}

TEST(MeanSsim, FlatImagesOfDifferentLuma) {
  // σ = 0 everywhere: SSIM = (2 μx μy + C1) / (μx² + μy² + C1) with C1 = (0.01 · 255)².
  EXPECT_NEAR(meanSsim(grey(20, 12, 100), grey(20, 12, 110)), 0.9954764440915066, 1e-15);
}

TEST(MeanSsim, ACheckerboardAgainstItsInverse) {
  // One 8×8 window: μ = 127.5 for both, σ² = 64 · 127.5² / 63, σxy = −σ²:
  // SSIM = (C2 − 2σ²) / (C2 + 2σ²) with C2 = (0.03 · 255)².
  Image a(8, 8, 1), b(8, 8, 1);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      a.pixel(x, y)[0] = (x + y) % 2 ? 255 : 0;
      b.pixel(x, y)[0] = (x + y) % 2 ? 0 : 255;
    }
  }
  EXPECT_NEAR(meanSsim(a, b), -0.9964625179759614, 1e-15);
}

TEST(MeanSsim, IsSymmetricAndFallsWithNoise) {
  const Image a = test::randomImage(40, 30, 3, 7);
  Image slight = a, strong = a;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const int sign = (i * 2654435761u) % 2 ? 1 : -1;
    slight.pixels[i] = static_cast<std::uint8_t>(std::clamp(a.pixels[i] + 2 * sign, 0, 255));
    strong.pixels[i] = static_cast<std::uint8_t>(std::clamp(a.pixels[i] + 40 * sign, 0, 255));
  }
  EXPECT_DOUBLE_EQ(meanSsim(a, slight), meanSsim(slight, a));
  EXPECT_GT(meanSsim(a, slight), meanSsim(a, strong));
  EXPECT_LT(meanSsim(a, slight), 1.0);
}

TEST(MeanSsim, CompareImagesChecksTheBound) {
  CompareOptions options;
  options.metric = Metric::kSsim;
  options.min_ssim = 0.996;
  const ImageComparison c = compareImages(grey(20, 12, 100), grey(20, 12, 110), options);
  ASSERT_TRUE(c.measures.ssim);
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_EQ(c.failures[0], "mean SSIM 0.995476 is below min-ssim 0.996");
  options.min_ssim = 0.995;
  EXPECT_TRUE(compareImages(grey(20, 12, 100), grey(20, 12, 110), options).passed());
}

TEST(FormatSsim, SixDecimalsSoThatNearlyOneIsNotOne) {
  EXPECT_EQ(formatSsim(0.9999994), "0.999999");
  EXPECT_EQ(formatSsim(1.0), "1.000000");
  EXPECT_EQ(formatSsim(0.5), "0.500000");
  EXPECT_EQ(formatSsim(-0.25), "-0.250000");
}

}  // namespace
}  // namespace dqanim::image
