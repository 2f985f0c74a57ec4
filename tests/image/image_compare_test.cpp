// Tests of dqanim/image/image_compare.hpp (issue part 3): identical images, one pixel off,
// noise below and above the bounds, a sub-pixel edge shift with and without ignore_aa, different
// sizes, truncated PNGs, directories with missing and extra frames.
#include "dqanim/image/image_compare.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "dqanim/image/png.hpp"
#include "image/image_test_support.hpp"

namespace dqanim::image {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

constexpr std::array<std::uint8_t, 4> kBackground = {30, 30, 40, 255};
constexpr std::array<std::uint8_t, 4> kForeground = {200, 60, 40, 255};

/// Adds `amount` to one channel of one pixel (saturating).
void nudge(Image& image, int x, int y, int channel, int amount) {
  std::uint8_t& v = image.pixel(x, y)[channel];
  v = static_cast<std::uint8_t>(std::clamp(int{v} + amount, 0, 255));
}

/// A shape over kBackground, anti-aliased by 8×8 supersampling: `inside(x, y)` in pixel units
/// (pixel (i, j) covers [i, i+1) × [j, j+1)).
template <class Inside>
Image renderShape(int width, int height, Inside inside) {
  Image image(width, height, 3);
  constexpr int kSamples = 8;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      int covered = 0;
      for (int sy = 0; sy < kSamples; ++sy) {
        for (int sx = 0; sx < kSamples; ++sx) {
          if (inside(x + (sx + 0.5) / kSamples, y + (sy + 0.5) / kSamples)) ++covered;
        }
      }
      const double a = covered / double(kSamples * kSamples);
      for (int c = 0; c < 3; ++c) {
        image.pixel(x, y)[c] = static_cast<std::uint8_t>(
            std::lround(kBackground[static_cast<std::size_t>(c)] * (1 - a) +
                        kForeground[static_cast<std::size_t>(c)] * a));
      }
    }
  }
  return image;
}

Image disc(double cx, double cy, double r) {
  return renderShape(64, 48, [=](double x, double y) {
    return (x - cx) * (x - cx) + (y - cy) * (y - cy) < r * r;
  });
}

/// A slanted straight edge: foreground left of x = x0 + 0.35 y.
Image slantedEdge(double x0) {
  return renderShape(64, 48, [=](double x, double y) { return x < x0 + 0.35 * y; });
}

// ---- identical -----------------------------------------------------------------------------

TEST(ComparisonMemory, CountsDecodedWidenedAndDiffImages) {
  const PngInfo rgba{16384, 16384, 4}, grey{32768, 8192, 1}, small{64, 48, 3};
  // Two 16384² RGBA images: 1 GiB each decoded, 1 GiB each widened.
  EXPECT_EQ(comparisonBytes(rgba, rgba, DiffImageRequest::kNone), std::uint64_t{4} << 30);
  // 32768 × 8192 grey: 0.25 GiB each, 1 GiB each widened, 0.75 GiB of diff image.
  EXPECT_EQ(comparisonBytes(grey, grey, DiffImageRequest::kMake), 3489660928u);
  // Sizes that differ are not widened.
  EXPECT_EQ(comparisonBytes(small, grey, DiffImageRequest::kMake), 64u * 48 * 3 + 32768u * 8192);
}

TEST(ComparisonMemory, TheLimitIsExactAndNamesBothFiles) {
  PngFile a{"a.png", {}, {64, 48, 3}}, b{"b.png", {}, {64, 48, 4}};
  const std::uint64_t need = comparisonBytes(a.info, b.info, DiffImageRequest::kMake);
  EXPECT_EQ(need, 64u * 48 * (3 + 4 + 8 + 3));
  policy::Policy p;
  p.set(policy::Limit::kDiffBytes, need);
  EXPECT_TRUE(checkComparisonMemory(a, b, DiffImageRequest::kMake, p).ok());
  p.set(policy::Limit::kDiffBytes, need - 1);
  const Result<void> refused = checkComparisonMemory(a, b, DiffImageRequest::kMake, p);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind, ErrorKind::kBadInput);
  EXPECT_EQ(refused.error().message,
            "a.png vs b.png: comparing 64×48 RGB with 64×48 RGBA is 55296 bytes to compare, above "
            "the limit of 55295 (diff_bytes); raise it with DQANIM_POLICY or "
            "DQANIM_LIMIT_DIFF_BYTES (docs/robustness.md, \"Resource policy\")");
}

TEST(CompareImages, IdenticalImagesPassExactlyWithZeroMeasures) {
  const Image image = test::randomImage(40, 30, 3, 1);
  const ImageComparison c = compareImages(image, image);
  EXPECT_TRUE(c.passed());
  EXPECT_THAT(c.failures, IsEmpty());
  EXPECT_FALSE(c.size_mismatch);
  EXPECT_EQ(c.measures.pixel_count, 1200u);
  EXPECT_EQ(c.measures.max_delta, 0);
  EXPECT_EQ(c.measures.max_delta_x, -1);
  EXPECT_EQ(c.measures.mean_delta, 0.0);
  EXPECT_EQ(c.measures.pixels_over_threshold, 0u);
  EXPECT_TRUE(std::isinf(c.measures.psnr));
}

TEST(CompareImages, ChannelCountsAreComparedAsRgba) {
  // Grey g = RGB (g, g, g) = RGBA (g, g, g, 255).
  const Image grey = test::solidImage(5, 4, 1, {90, 0, 0, 0});
  const Image rgb = test::solidImage(5, 4, 3, {90, 90, 90, 0});
  const Image rgba = test::solidImage(5, 4, 4, {90, 90, 90, 255});
  EXPECT_TRUE(compareImages(grey, rgb).passed());
  EXPECT_TRUE(compareImages(rgb, rgba).passed());
  const Image translucent = test::solidImage(5, 4, 4, {90, 90, 90, 200});
  const ImageComparison c = compareImages(rgb, translucent);
  EXPECT_FALSE(c.passed());
  EXPECT_EQ(c.measures.max_delta, 55) << "alpha 255 vs 200";
}

TEST(CompareImages, EmptyImagesOfEqualSizePass) {
  EXPECT_TRUE(compareImages(Image(0, 0, 3), Image(0, 0, 4)).passed());
}

// ---- one pixel off -------------------------------------------------------------------------

TEST(CompareImages, OnePixelOffByOneFailsExactComparisonAndSaysWhere) {
  const Image expected = test::solidImage(10, 8, 3, kBackground);
  Image actual = expected;
  nudge(actual, 3, 2, 1, +1);
  const ImageComparison c = compareImages(expected, actual);
  EXPECT_FALSE(c.passed());
  EXPECT_EQ(c.measures.max_delta, 1);
  EXPECT_EQ(c.measures.max_delta_x, 3);
  EXPECT_EQ(c.measures.max_delta_y, 2);
  EXPECT_DOUBLE_EQ(c.measures.mean_delta, 1.0 / 80);
  EXPECT_EQ(c.measures.pixels_over_threshold, 1u);
  EXPECT_DOUBLE_EQ(c.measures.percent_over_threshold, 100.0 / 80);
  // PSNR = 10 log10(255² / MSE), MSE = 1² / (80 pixels · 3 channels).
  EXPECT_NEAR(c.measures.psnr, 10 * std::log10(255.0 * 255.0 * 240.0), 1e-9);
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_EQ(c.failures[0],
            "the images differ (exact comparison, no tolerance given): max delta 1 (first at "
            "x=3, y=2), 1 pixel (1.25%) differs");
}

TEST(CompareImages, OnePixelOffPassesWithAMatchingBound) {
  const Image expected = test::solidImage(10, 8, 3, kBackground);
  Image actual = expected;
  nudge(actual, 9, 7, 2, -6);
  EXPECT_TRUE(compareImages(expected, actual, {.max_delta = 6}).passed());
  EXPECT_TRUE(compareImages(expected, actual, {.max_pixels = PixelCountBound{1, false}}).passed());
  EXPECT_TRUE(compareImages(expected, actual, {.threshold = 6}).passed());
  const ImageComparison c = compareImages(expected, actual, {.max_delta = 5});
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_EQ(c.failures[0], "max delta 6 (first at x=9, y=7) exceeds max-delta 5");
  const ImageComparison t = compareImages(expected, actual, {.threshold = 5});
  ASSERT_EQ(t.failures.size(), 1u);
  EXPECT_EQ(t.failures[0], "1 pixel (1.25%) has delta > threshold 5, more than max-pixels 0");
}

TEST(CompareImages, DeltaIsTheLargestChannelDifference) {
  const Image expected = test::solidImage(2, 1, 4, {100, 100, 100, 100});
  Image actual = expected;
  nudge(actual, 0, 0, 0, 3);
  nudge(actual, 0, 0, 1, -7);
  nudge(actual, 0, 0, 3, 5);
  const ImageComparison c = compareImages(expected, actual);
  EXPECT_EQ(c.measures.max_delta, 7);
  EXPECT_DOUBLE_EQ(c.measures.mean_delta, 3.5);
  // With alpha, MSE runs over 4 channels: (9 + 49 + 25) / (2 · 4).
  EXPECT_NEAR(c.measures.psnr, 10 * std::log10(255.0 * 255.0 / (83.0 / 8.0)), 1e-9);
}

// ---- noise below and above the bounds -------------------------------------------------------

/// `expected` plus seeded uniform noise in [−amplitude, amplitude] on every channel.
Image withNoise(const Image& expected, int amplitude, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(-amplitude, amplitude);
  Image noisy = expected;
  for (auto& v : noisy.pixels)
    v = static_cast<std::uint8_t>(std::clamp(int{v} + noise(rng), 0, 255));
  return noisy;
}

TEST(CompareImages, NoiseBelowTheMaxDeltaBoundPassesAndAboveFails) {
  const std::uint32_t seed = 31337;
  std::printf("seed %u\n", seed);
  const Image expected = slantedEdge(20.0);  // values well inside 0–255: no clamping
  const Image quiet = withNoise(expected, 3, seed);
  const ImageComparison below = compareImages(expected, quiet, {.max_delta = 3});
  EXPECT_TRUE(below.passed()) << ::testing::PrintToString(below.failures);
  EXPECT_EQ(below.measures.max_delta, 3) << "the noise reaches its amplitude somewhere";
  const Image loud = withNoise(expected, 4, seed);
  const ImageComparison above = compareImages(expected, loud, {.max_delta = 3});
  EXPECT_FALSE(above.passed());
  EXPECT_EQ(above.measures.max_delta, 4);
  EXPECT_THAT(above.failures.at(0), HasSubstr("max delta 4"));
  EXPECT_THAT(above.failures.at(0), HasSubstr("exceeds max-delta 3"));
}

TEST(CompareImages, NoiseAgainstTheMeanDeltaBound) {
  const Image expected = slantedEdge(20.0);
  const Image noisy = withNoise(expected, 4, 5);
  const ImageComparison c = compareImages(expected, noisy);
  const double mean = c.measures.mean_delta;
  EXPECT_GT(mean, 1.0);
  EXPECT_TRUE(compareImages(expected, noisy, {.mean_delta = mean + 0.01}).passed());
  const ImageComparison fail = compareImages(expected, noisy, {.mean_delta = mean - 0.01});
  ASSERT_EQ(fail.failures.size(), 1u);
  EXPECT_THAT(fail.failures[0], HasSubstr("exceeds mean-delta"));
}

TEST(CompareImages, SparseOutliersAgainstThresholdAndPixelCount) {
  // Low noise everywhere (delta ≤ 2) plus 30 pixels off by 60, out of 64×48 = 3072 (0.977%).
  const std::uint32_t seed = 8;
  std::printf("seed %u\n", seed);
  const Image expected = slantedEdge(20.0);
  Image actual = withNoise(expected, 2, seed);
  std::mt19937 rng(seed);
  std::vector<int> chosen;
  while (chosen.size() < 30) {
    const int index = static_cast<int>(rng() % 3072);
    if (std::find(chosen.begin(), chosen.end(), index) != chosen.end()) continue;
    chosen.push_back(index);
    actual.pixel(index % 64, index / 64)[0] =
        static_cast<std::uint8_t>(expected.pixel(index % 64, index / 64)[0] ^ 0x40);
  }
  const CompareOptions base{.threshold = 2};
  const ImageComparison m = compareImages(expected, actual, base);
  EXPECT_EQ(m.measures.pixels_over_threshold, 30u);
  EXPECT_NEAR(m.measures.percent_over_threshold, 100.0 * 30 / 3072, 1e-12);

  auto with = [&](PixelCountBound bound) {
    CompareOptions o = base;
    o.max_pixels = bound;
    return compareImages(expected, actual, o);
  };
  EXPECT_TRUE(with({30, false}).passed());
  EXPECT_TRUE(with({1.0, true}).passed());
  const ImageComparison count_fail = with({29, false});
  ASSERT_EQ(count_fail.failures.size(), 1u);
  EXPECT_EQ(count_fail.failures[0],
            "30 pixels (0.976562%) have delta > threshold 2, more than max-pixels 29");
  const ImageComparison percent_fail = with({0.5, true});
  ASSERT_EQ(percent_fail.failures.size(), 1u);
  EXPECT_THAT(percent_fail.failures[0], HasSubstr("more than max-pixels 0.5%"));
  // Both bounds at once: each exceeded bound is its own sentence.
  CompareOptions both = base;
  both.max_pixels = PixelCountBound{29, false};
  both.max_delta = 10;
  EXPECT_EQ(compareImages(expected, actual, both).failures.size(), 2u);
}

// ---- anti-aliased edge shifted by a sub-pixel amount ----------------------------------------

TEST(CompareImages, SubPixelEdgeShiftFailsUnlessAntiAliasingIsIgnored) {
  for (double shift : {0.25, 0.5}) {
    const Image expected = slantedEdge(20.0);
    const Image actual = slantedEdge(20.0 + shift);
    const ImageComparison strict = compareImages(expected, actual);
    EXPECT_FALSE(strict.passed()) << shift;
    EXPECT_GT(strict.measures.differing_pixels, 40u) << "one edge pixel per row at least";
    EXPECT_GT(strict.measures.max_delta, 20) << shift;

    const ImageComparison aa = compareImages(expected, actual, {.ignore_aa = true});
    EXPECT_TRUE(aa.passed()) << shift << ": " << ::testing::PrintToString(aa.failures);
    EXPECT_EQ(aa.measures.aa_pixels_skipped, strict.measures.differing_pixels) << shift;
    EXPECT_EQ(aa.measures.max_delta, 0);
    EXPECT_TRUE(std::isfinite(aa.measures.psnr)) << "PSNR stays a raw measure";
  }
}

TEST(CompareImages, SubPixelShiftOfACurvedEdgeIsIgnoredToo) {
  const Image expected = disc(30.0, 24.0, 14.0);
  const Image actual = disc(30.3, 24.2, 14.0);
  const ImageComparison strict = compareImages(expected, actual);
  ASSERT_FALSE(strict.passed());
  const ImageComparison aa = compareImages(expected, actual, {.ignore_aa = true});
  EXPECT_TRUE(aa.passed()) << ::testing::PrintToString(aa.failures) << " with "
                           << aa.measures.aa_pixels_skipped << " of "
                           << strict.measures.differing_pixels << " differing pixels skipped";
}

TEST(CompareImages, IgnoreAaStillCatchesARealChange) {
  const Image expected = slantedEdge(20.0);
  Image actual = slantedEdge(20.3);
  // A 3×3 blob in the flat background: not an edge that moved.
  for (int y = 20; y < 23; ++y) {
    for (int x = 50; x < 53; ++x) std::copy_n(kForeground.data(), 3, actual.pixel(x, y));
  }
  const ImageComparison c = compareImages(expected, actual, {.ignore_aa = true});
  EXPECT_FALSE(c.passed());
  EXPECT_EQ(c.measures.pixels_over_threshold, 9u);
  EXPECT_GT(c.measures.aa_pixels_skipped, 0u);
}

TEST(IsAntialiased, FlatAreaIsNotEdgeBetweenFlatAreasIs) {
  const Image a = slantedEdge(20.0);
  const Image b = slantedEdge(20.4);
  EXPECT_FALSE(isAntialiased(a, 5, 10, b)) << "inside the foreground";
  EXPECT_FALSE(isAntialiased(a, 60, 10, b)) << "inside the background";
  // Row 10: the edge is at x = 23.5 in a: pixel 23 is half covered.
  EXPECT_TRUE(isAntialiased(a, 23, 10, b));
}

TEST(IsAntialiased, IsolatedPixelIsNotAntialiasing) {
  Image a = test::solidImage(9, 9, 3, kBackground);
  std::copy_n(kForeground.data(), 3, a.pixel(4, 4));
  EXPECT_FALSE(isAntialiased(a, 4, 4, test::solidImage(9, 9, 3, kBackground)))
      << "a dot has no brighter and darker neighbours";
}

// ---- sizes ---------------------------------------------------------------------------------

TEST(CompareImages, DifferentSizesFailStatingBoth) {
  const ImageComparison c =
      compareImages(Image(4, 3, 3), Image(5, 3, 3), {.max_delta = 255}, DiffImageRequest::kMake);
  EXPECT_TRUE(c.size_mismatch);
  EXPECT_FALSE(c.passed());
  EXPECT_THAT(c.failures, ElementsAre("size differs: expected 4×3, actual 5×3"));
  EXPECT_FALSE(c.diff_image.has_value());
}

// ---- diff image ----------------------------------------------------------------------------

TEST(CompareImages, DiffImageMarksDifferencesRedOverFadedExpected) {
  const Image expected = slantedEdge(20.0);
  Image actual = slantedEdge(20.3);
  std::copy_n(kForeground.data(), 3, actual.pixel(55, 40));
  const ImageComparison c =
      compareImages(expected, actual, {.ignore_aa = true}, DiffImageRequest::kMake);
  ASSERT_TRUE(c.diff_image.has_value());
  const Image& diff = *c.diff_image;
  EXPECT_EQ(diff.width, 64);
  EXPECT_EQ(diff.height, 48);
  EXPECT_EQ(diff.channels, 3);
  const std::uint8_t* red = diff.pixel(55, 40);
  EXPECT_EQ((std::vector<int>{red[0], red[1], red[2]}), (std::vector<int>{255, 0, 0}));
  const std::uint8_t* yellow = diff.pixel(23, 10);
  EXPECT_EQ((std::vector<int>{yellow[0], yellow[1], yellow[2]}), (std::vector<int>{255, 255, 0}));
  // Unchanged background: grey, faded towards white (v = 255 − 0.3 (255 − Y)).
  const std::uint8_t* faded = diff.pixel(60, 5);
  const double y = 30 * 0.29889531 + 30 * 0.58662247 + 40 * 0.11448223;
  EXPECT_EQ(faded[0], std::lround(255 - 0.3 * (255 - y)));
  EXPECT_EQ(faded[0], faded[1]);
  EXPECT_EQ(faded[1], faded[2]);
}

// ---- PixelCountBound -----------------------------------------------------------------------

TEST(PixelCountBound, ParsesCountsAndPercentages) {
  auto count = PixelCountBound::parse("12");
  ASSERT_TRUE(count.ok());
  EXPECT_EQ(count->value, 12);
  EXPECT_FALSE(count->percent);
  auto percent = PixelCountBound::parse("0.5%");
  ASSERT_TRUE(percent.ok());
  EXPECT_EQ(percent->value, 0.5);
  EXPECT_TRUE(percent->percent);
  EXPECT_EQ(percent->toString(), "0.5%");
  for (const char* bad : {"", "%", "abc", "-1", "1.5", "101%", "5 %", "1e400"}) {
    EXPECT_FALSE(PixelCountBound::parse(bad).ok()) << bad;
  }
  EXPECT_THAT(PixelCountBound::parse("1.5").error().message, HasSubstr("whole number"));
}

// ---- directories ---------------------------------------------------------------------------

class CompareDirectoriesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directory(dir_ / "golden");
    std::filesystem::create_directory(dir_ / "out");
  }
  void put(const std::string& where, const std::string& name, const Image& image) {
    ASSERT_TRUE(writePng(dir_ / where / name, image).ok());
  }
  test::ScratchDir dir_;
};

TEST_F(CompareDirectoriesTest, MatchingFramesPass) {
  for (const char* name : {"f0.png", "f1.png"}) {
    put("golden", name, slantedEdge(20));
    put("out", name, slantedEdge(20));
  }
  test::writeBytes(dir_ / "out" / "notes.txt", {1, 2});  // not a PNG: ignored
  auto result = compareDirectories(dir_ / "golden", dir_ / "out");
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->passed());
  ASSERT_EQ(result->frames.size(), 2u);
  EXPECT_EQ(result->frames[0].name, "f0.png");
  EXPECT_EQ(result->frames[1].name, "f1.png");
}

TEST_F(CompareDirectoriesTest, MissingAndExtraFramesAreFailuresNamingThem) {
  put("golden", "f0.png", slantedEdge(20));
  put("golden", "f1.png", slantedEdge(20));
  put("out", "f0.png", slantedEdge(20));
  put("out", "f2.png", slantedEdge(20));
  auto result = compareDirectories(dir_ / "golden", dir_ / "out");
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_FALSE(result->passed());
  EXPECT_THAT(result->missing, ElementsAre("f1.png"));
  EXPECT_THAT(result->extra, ElementsAre("f2.png"));
  EXPECT_EQ(result->failedFrames(), 0u);
  ASSERT_EQ(result->frames.size(), 1u);
}

TEST_F(CompareDirectoriesTest, DiffImagesAreWrittenForFailingFramesOnly) {
  put("golden", "a.png", slantedEdge(20));
  put("golden", "b.png", slantedEdge(20));
  put("out", "a.png", slantedEdge(20));
  put("out", "b.png", slantedEdge(20.5));
  auto result = compareDirectories(dir_ / "golden", dir_ / "out", {}, dir_ / "diffs");
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result->failedFrames(), 1u);
  EXPECT_EQ(test::directoryEntries(dir_ / "diffs"), std::vector<std::string>{"b.png"});
  EXPECT_EQ(result->frames[1].diff_path, dir_ / "diffs" / "b.png");
  auto diff = readPng(dir_ / "diffs" / "b.png");
  ASSERT_TRUE(diff.ok());
  EXPECT_EQ(diff->width, 64);
}

TEST_F(CompareDirectoriesTest, TruncatedFrameIsUnusableInputNamingTheFile) {
  put("golden", "a.png", slantedEdge(20));
  auto bytes = test::readBytes(dir_ / "golden" / "a.png");
  bytes.resize(bytes.size() / 2);
  test::writeBytes(dir_ / "out" / "a.png", bytes);
  auto result = compareDirectories(dir_ / "golden", dir_ / "out");
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.error().message, HasSubstr((dir_ / "out" / "a.png").string() + ": "));
}

TEST_F(CompareDirectoriesTest, EmptyOrMissingExpectedDirectoryIsUnusableInput) {
  auto empty = compareDirectories(dir_ / "golden", dir_ / "out");
  ASSERT_FALSE(empty.ok());
  EXPECT_THAT(empty.error().message, HasSubstr("contains no PNG files"));
  auto missing = compareDirectories(dir_ / "nope", dir_ / "out");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.error().message, HasSubstr("nope: no such directory"));
}

TEST_F(CompareDirectoriesTest, HiddenFilesAreIgnored) {
  put("golden", "a.png", slantedEdge(20));
  put("out", "a.png", slantedEdge(20));
  test::writeBytes(dir_ / "out" / ".a.png.123.0.tmp", {1});
  test::writeBytes(dir_ / "out" / ".hidden.png", {1});
  auto names = listPngFiles(dir_ / "out");
  ASSERT_TRUE(names.ok());
  EXPECT_THAT(*names, ElementsAre("a.png"));
}

}  // namespace
}  // namespace dqanim::image
