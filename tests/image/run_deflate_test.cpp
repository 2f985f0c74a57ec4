// The run compressor (dqanim/image/run_deflate.hpp) through PNG encoding: lossless on random,
// flat and mixed images of every channel count, with and without row matches (strides beyond
// deflate's 32 KiB window), decoded by libspng/zlib; compact on flat images; deterministic.
#include "dqanim/image/run_deflate.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include "dqanim/image/png.hpp"
#include "image/image_test_support.hpp"

namespace dqanim::image {
namespace {

const PngEncodeOptions kRuns{.compressor = PngCompressor::kRuns};

Image decoded(const std::vector<std::uint8_t>& png) {
  auto image = decodePng(png, "runs.png");
  EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().message);
  return image.ok() ? *image : Image{};
}

/// Flat background with a few rectangles, a gradient band and noise: runs, row repeats and
/// literals next to each other.
Image mixedImage(int w, int h, int channels, std::uint32_t seed) {
  Image image = test::randomImage(w, h, channels, seed);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      const bool noise = x % 97 < 5 && y % 13 < 4;
      for (int c = 0; c < channels && !noise; ++c) {
        p[c] = (x / 40 + y / 30) % 3 == 0 ? static_cast<std::uint8_t>(40 * c + 30)
               : y % 50 < 10              ? static_cast<std::uint8_t>(x + c)
                                          : 255;
      }
    }
  }
  return image;
}

TEST(RunDeflate, PngsAreLosslessForEveryChannelCountAndSize) {
  for (int channels : {1, 3, 4}) {
    for (auto [w, h] : {std::pair{1, 1}, {2, 1}, {7, 3}, {64, 1}, {1, 64}, {160, 120}, {641, 37}}) {
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(channels));
      for (const Image& image :
           {test::randomImage(w, h, channels, 11u + w), mixedImage(w, h, channels, 5)}) {
        auto png = encodePng(image, kRuns);
        ASSERT_TRUE(png.ok()) << png.error().message;
        EXPECT_EQ(decoded(*png), image);
      }
    }
  }
}

TEST(RunDeflate, RowsWiderThanTheWindowUsePixelRepeatsOnly) {
  // 11,000 RGB pixels: the stride (33,001 bytes) exceeds deflate's 32 KiB window, so the row
  // above is out of reach; the stream must still be valid and lossless.
  const Image image = mixedImage(11000, 6, 3, 9);
  auto png = encodePng(image, kRuns);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(decoded(*png), image);
}

TEST(RunDeflate, FlatImagesCompressToUnderOnePercent) {
  Image white(640, 480, 3);
  std::fill(white.pixels.begin(), white.pixels.end(), 255);
  auto png = encodePng(white, kRuns);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(decoded(*png), white);
  EXPECT_LT(png->size(), white.pixels.size() / 100);
}

TEST(RunDeflate, TheZlibStreamInflatesWithZlibAndIsDeterministic) {
  const Image image = mixedImage(200, 90, 3, 3);
  const std::size_t stride = 200 * 3 + 1;
  std::vector<std::uint8_t> scanlines(stride * 90);
  for (int y = 0; y < 90; ++y) {
    scanlines[y * stride] = 0;
    std::copy_n(image.pixel(0, y), 200 * 3,
                scanlines.begin() + static_cast<std::ptrdiff_t>(y * stride + 1));
  }
  const std::vector<std::uint8_t> stream = runDeflate(scanlines, 3, stride);
  EXPECT_EQ(runDeflate(scanlines, 3, stride), stream);
  std::vector<std::uint8_t> back(scanlines.size() + 16);
  uLongf length = back.size();
  ASSERT_EQ(uncompress(back.data(), &length, stream.data(), stream.size()), Z_OK)
      << "zlib refuses the stream (bad Huffman code, distance or Adler-32)";
  back.resize(length);
  EXPECT_EQ(back, scanlines);
}

}  // namespace
}  // namespace dqanim::image
