// Tests of dqanim/image/png.hpp: round trips, every PNG colour type decoded, broken files
// refused with messages, absurd headers refused before allocating.
#include "dqanim/image/png.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "image/allocation_tracker.hpp"
#include "image/image_test_support.hpp"

namespace dqanim::image {
namespace {

using test::makePng;
using test::PngBuilder;
using ::testing::HasSubstr;

Image decodeOk(const std::vector<std::uint8_t>& bytes) {
  auto decoded = decodePng(bytes, "test.png");
  EXPECT_TRUE(decoded.ok()) << (decoded.ok() ? "" : decoded.error().message);
  return decoded.ok() ? *decoded : Image{};
}

std::string decodeError(const std::vector<std::uint8_t>& bytes,
                        const std::string& name = "bad.png") {
  auto decoded = decodePng(bytes, name);
  EXPECT_FALSE(decoded.ok()) << "decoding unexpectedly succeeded";
  return decoded.ok() ? std::string() : decoded.error().message;
}

// ---- round trips ---------------------------------------------------------------------------

TEST(PngRoundTrip, EveryChannelCountAndSizeSurvivesEncodeDecode) {
  const std::uint32_t seed = 20240601;
  std::printf("seed %u\n", seed);
  for (int channels : {1, 3, 4}) {
    for (auto [w, h] : {std::pair{1, 1}, {7, 3}, {64, 1}, {1, 64}, {160, 120}}) {
      const Image image = test::randomImage(w, h, channels, seed + static_cast<std::uint32_t>(w));
      auto encoded = encodePng(image);
      ASSERT_TRUE(encoded.ok()) << encoded.error().message;
      const Image decoded = decodeOk(*encoded);
      EXPECT_EQ(decoded, image) << w << "×" << h << "×" << channels;
    }
  }
}

TEST(PngRoundTrip, EveryFilterStrategyAndLevelIsLossless) {
  const Image image = test::randomImage(33, 17, 3, 7);
  for (PngFilter filter : {PngFilter::kNone, PngFilter::kSub, PngFilter::kUp, PngFilter::kAverage,
                           PngFilter::kPaeth, PngFilter::kAdaptive}) {
    for (PngZlibStrategy strategy :
         {PngZlibStrategy::kDefault, PngZlibStrategy::kFiltered, PngZlibStrategy::kRle}) {
      for (int level : {0, 1, 3, 9}) {
        auto encoded = encodePng(image, {PngCompressor::kZlib, level, filter, strategy});
        ASSERT_TRUE(encoded.ok()) << encoded.error().message;
        EXPECT_EQ(decodeOk(*encoded), image)
            << "filter " << static_cast<int>(filter) << " strategy " << static_cast<int>(strategy)
            << " level " << level;
      }
    }
  }
}

TEST(PngEncode, IsDeterministic) {
  const Image image = test::randomImage(50, 40, 4, 99);
  auto first = encodePng(image);
  auto second = encodePng(image);
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_EQ(*first, *second);
}

TEST(PngEncode, WritesTheColourTypeOfTheChannelCount) {
  // IHDR colour type is byte 25 of the file (8 signature + 4 length + 4 type + 8 size + 1 depth).
  for (auto [channels, color_type] : {std::pair{1, 0}, {3, 2}, {4, 6}}) {
    auto encoded = encodePng(test::randomImage(4, 4, channels, 1));
    ASSERT_TRUE(encoded.ok());
    EXPECT_EQ((*encoded)[24], 8) << "bit depth";
    EXPECT_EQ((*encoded)[25], color_type) << channels << " channels";
  }
}

TEST(PngEncode, RefusesInconsistentImages) {
  Image two_channels(4, 4, 2);
  EXPECT_THAT(encodePng(two_channels).error().message, HasSubstr("2 channels"));
  Image empty;
  EXPECT_THAT(encodePng(empty).error().message, HasSubstr("0×0"));
  Image short_buffer(4, 4, 3);
  short_buffer.pixels.pop_back();
  EXPECT_THAT(encodePng(short_buffer).error().message, HasSubstr("47 bytes instead of 48"));
  EXPECT_THAT(encodePng(Image(2, 2, 3), {.compression_level = 10}).error().message,
              HasSubstr("compression level 10"));
}

TEST(PngFile, WriteThenReadGivesTheSameImage) {
  test::ScratchDir dir;
  const Image image = test::randomImage(20, 10, 3, 5);
  ASSERT_TRUE(writePng(dir / "a.png", image).ok());
  auto read = readPng(dir / "a.png");
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(*read, image);
  EXPECT_EQ(test::directoryEntries(dir.path()), std::vector<std::string>{"a.png"});
}

TEST(PngFile, ReadRefusesMissingFilesAndDirectoriesNamingThem) {
  test::ScratchDir dir;
  const auto missing = readPng(dir / "nope.png");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.error().message, HasSubstr("nope.png: cannot open: No such file"));
  const auto directory = readPng(dir.path());
  ASSERT_FALSE(directory.ok());
  EXPECT_THAT(directory.error().message, HasSubstr("is a directory"));
}

TEST(PngFile, WriteToAMissingDirectoryFailsWithoutLeavingAFile) {
  test::ScratchDir dir;
  const auto written = writePng(dir / "missing" / "a.png", Image(2, 2, 3));
  ASSERT_FALSE(written.ok());
  EXPECT_THAT(written.error().message, HasSubstr("a.png"));
  EXPECT_THAT(written.error().message, HasSubstr("No such file or directory"));
  EXPECT_TRUE(test::directoryEntries(dir.path()).empty());
}

// ---- every colour type ---------------------------------------------------------------------

TEST(PngDecode, GreyLowBitDepthsAreScaledToTheFullRange) {
  // 1 bit: 0, 1 → 0, 255; 2 bit: 0..3 → 0, 85, 170, 255; 4 bit: 0, 5, 15 → 0, 85, 255.
  Image g1 = decodeOk(makePng(4, {{0, 1, 1, 0}, {1, 0, 0, 1}}, 1, 0));
  EXPECT_EQ(g1.channels, 1);
  EXPECT_EQ(g1.pixels, (std::vector<std::uint8_t>{0, 255, 255, 0, 255, 0, 0, 255}));
  Image g2 = decodeOk(makePng(4, {{0, 1, 2, 3}}, 2, 0));
  EXPECT_EQ(g2.pixels, (std::vector<std::uint8_t>{0, 85, 170, 255}));
  Image g4 = decodeOk(makePng(3, {{0, 5, 15}}, 4, 0));
  EXPECT_EQ(g4.pixels, (std::vector<std::uint8_t>{0, 85, 255}));
}

TEST(PngDecode, Grey8And16BitGiveOneChannel) {
  Image g8 = decodeOk(makePng(3, {{0, 128, 255}, {1, 2, 3}}, 8, 0));
  EXPECT_EQ(g8.width, 3);
  EXPECT_EQ(g8.height, 2);
  EXPECT_EQ(g8.channels, 1);
  EXPECT_EQ(g8.pixels, (std::vector<std::uint8_t>{0, 128, 255, 1, 2, 3}));
  // 16-bit samples b·257 map to b whether the decoder shifts or rounds.
  Image g16 = decodeOk(makePng(3, {{0, 200 * 257, 65535}}, 16, 0));
  EXPECT_EQ(g16.channels, 1);
  EXPECT_EQ(g16.pixels, (std::vector<std::uint8_t>{0, 200, 255}));
}

TEST(PngDecode, GreyWithTransparentColourBecomesRgba) {
  // tRNS for grey: one 16-bit sample value that is fully transparent.
  Image g = decodeOk(makePng(3, {{7, 8, 7}}, 8, 0, {{"tRNS", {0, 7}}}));
  EXPECT_EQ(g.channels, 4);
  EXPECT_EQ(g.pixels, (std::vector<std::uint8_t>{7, 7, 7, 0, 8, 8, 8, 255, 7, 7, 7, 0}));
}

TEST(PngDecode, GreyAlphaBecomesRgba) {
  Image ga8 = decodeOk(makePng(2, {{10, 20, 30, 40}}, 8, 4));
  EXPECT_EQ(ga8.channels, 4);
  EXPECT_EQ(ga8.pixels, (std::vector<std::uint8_t>{10, 10, 10, 20, 30, 30, 30, 40}));
  Image ga16 = decodeOk(makePng(1, {{10 * 257, 250 * 257}}, 16, 4));
  EXPECT_EQ(ga16.pixels, (std::vector<std::uint8_t>{10, 10, 10, 250}));
}

TEST(PngDecode, Rgb8And16BitGiveThreeChannels) {
  Image rgb8 = decodeOk(makePng(2, {{1, 2, 3, 4, 5, 6}}, 8, 2));
  EXPECT_EQ(rgb8.channels, 3);
  EXPECT_EQ(rgb8.pixels, (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6}));
  Image rgb16 = decodeOk(makePng(1, {{1 * 257, 128 * 257, 255 * 257}}, 16, 2));
  EXPECT_EQ(rgb16.channels, 3);
  EXPECT_EQ(rgb16.pixels, (std::vector<std::uint8_t>{1, 128, 255}));
}

TEST(PngDecode, RgbWithTransparentColourBecomesRgba) {
  Image rgb = decodeOk(makePng(2, {{1, 2, 3, 4, 5, 6}}, 8, 2, {{"tRNS", {0, 4, 0, 5, 0, 6}}}));
  EXPECT_EQ(rgb.channels, 4);
  EXPECT_EQ(rgb.pixels, (std::vector<std::uint8_t>{1, 2, 3, 255, 4, 5, 6, 0}));
}

TEST(PngDecode, RgbaBothDepths) {
  Image rgba8 = decodeOk(makePng(1, {{1, 2, 3, 4}}, 8, 6));
  EXPECT_EQ(rgba8.channels, 4);
  EXPECT_EQ(rgba8.pixels, (std::vector<std::uint8_t>{1, 2, 3, 4}));
  Image rgba16 = decodeOk(makePng(1, {{9 * 257, 8 * 257, 7 * 257, 6 * 257}}, 16, 6));
  EXPECT_EQ(rgba16.pixels, (std::vector<std::uint8_t>{9, 8, 7, 6}));
}

TEST(PngDecode, PaletteAtEveryDepthGivesRgbAndRgbaWithTrns) {
  const std::vector<std::uint8_t> four = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120};
  for (int depth : {1, 2, 4, 8}) {
    // A 1-bit palette may hold at most 2 entries (PNG §11.2.3).
    const std::uint16_t last = depth == 1 ? 1 : 3;
    const std::vector<std::uint8_t> plte(four.begin(), four.begin() + 3 * (last + 1));
    Image rgb = decodeOk(makePng(2, {{0, last}}, depth, 3, {{"PLTE", plte}}));
    EXPECT_EQ(rgb.channels, 3) << depth;
    const std::uint8_t r = plte[3u * last];
    EXPECT_EQ(rgb.pixels,
              (std::vector<std::uint8_t>{10, 20, 30, r, static_cast<std::uint8_t>(r + 10),
                                         static_cast<std::uint8_t>(r + 20)}))
        << depth;
    Image rgba = decodeOk(makePng(2, {{0, last}}, depth, 3, {{"PLTE", plte}, {"tRNS", {0}}}));
    EXPECT_EQ(rgba.channels, 4) << depth;
    EXPECT_EQ(rgba.pixels[3], 0) << "index 0 is transparent";
    EXPECT_EQ(rgba.pixels[7], 255) << "entries beyond tRNS are opaque";
  }
}

TEST(PngDecode, InterlacedImagesAreDeinterlaced) {
  // Adam7 (PNG §8.2): the seven passes, each a reduced image with its own scanlines.
  const int w = 9, h = 10;
  const Image image = test::randomImage(w, h, 3, 77);
  const int x_start[7] = {0, 4, 0, 2, 0, 1, 0}, y_start[7] = {0, 0, 4, 0, 2, 0, 1};
  const int x_step[7] = {8, 8, 4, 4, 2, 2, 1}, y_step[7] = {8, 8, 8, 4, 4, 2, 2};
  std::vector<std::uint8_t> raw;
  for (int pass = 0; pass < 7; ++pass) {
    if (x_start[pass] >= w || y_start[pass] >= h) continue;
    for (int y = y_start[pass]; y < h; y += y_step[pass]) {
      raw.push_back(0);
      for (int x = x_start[pass]; x < w; x += x_step[pass]) {
        raw.insert(raw.end(), image.pixel(x, y), image.pixel(x, y) + 3);
      }
    }
  }
  PngBuilder png;
  png.ihdr(w, h, 8, 2, 1).idat(raw).iend();
  EXPECT_EQ(decodeOk(png.bytes()), image);
}

// ---- broken input --------------------------------------------------------------------------

TEST(PngDecode, EmptyInputIsRefused) {
  EXPECT_EQ(decodeError({}), "bad.png: the file is empty (0 bytes), not a PNG");
}

TEST(PngDecode, NonPngIsRefusedAsNotAPng) {
  const std::string text = "hello, this is text";
  EXPECT_THAT(decodeError({text.begin(), text.end()}),
              HasSubstr("bad.png: not a PNG file (it does not start with the PNG signature)"));
  EXPECT_THAT(decodeError({0xff, 0xd8, 0xff, 0xe0}), HasSubstr("not a PNG file"));  // JPEG
}

TEST(PngDecode, EveryTruncationIsRefusedNamingTheFile) {
  auto encoded = encodePng(test::randomImage(12, 9, 3, 3));
  ASSERT_TRUE(encoded.ok());
  const std::vector<std::uint8_t>& full = *encoded;
  for (std::size_t length = 1; length < full.size(); ++length) {
    const std::vector<std::uint8_t> cut(full.begin(), full.begin() + static_cast<long>(length));
    auto decoded = decodePng(cut, "cut.png");
    ASSERT_FALSE(decoded.ok()) << "a file cut to " << length << " of " << full.size()
                               << " bytes was accepted";
    EXPECT_THAT(decoded.error().message, HasSubstr("cut.png: ")) << length;
  }
}

TEST(PngDecode, CutBeforeIendSaysTruncated) {
  auto encoded = encodePng(test::randomImage(12, 9, 3, 3));
  ASSERT_TRUE(encoded.ok());
  std::vector<std::uint8_t> cut = *encoded;
  cut.resize(cut.size() - 12);  // drop the IEND chunk: all pixel data is still there
  EXPECT_THAT(decodeError(cut, "cut.png"), HasSubstr("cut.png: the file is truncated"));
}

TEST(PngDecode, CorruptChunkCrcIsRefused) {
  auto encoded = encodePng(test::randomImage(12, 9, 3, 3));
  ASSERT_TRUE(encoded.ok());
  std::vector<std::uint8_t> bad = *encoded;
  bad[8 + 8 + 13] ^= 0x01;  // the first byte of IHDR's CRC
  EXPECT_THAT(decodeError(bad), HasSubstr("bad.png: corrupt PNG: a chunk's CRC checksum"));
}

TEST(PngDecode, DamagedImageDataIsRefused) {
  // A flipped byte inside IDAT: zlib notices before the chunk's CRC is reached.
  auto encoded = encodePng(test::randomImage(12, 9, 3, 3));
  ASSERT_TRUE(encoded.ok());
  std::vector<std::uint8_t> bad = *encoded;
  bad[8 + 25 + 8 + 2] ^= 0x55;
  EXPECT_THAT(decodeError(bad), HasSubstr("bad.png: corrupt PNG"));
}

TEST(PngDecode, CorruptZlibDataWithValidCrcIsRefused) {
  PngBuilder png;
  png.ihdr(4, 4, 8, 2).chunk("IDAT", {0x78, 0x9c, 0xde, 0xad, 0xbe, 0xef, 1, 2, 3}).iend();
  EXPECT_THAT(decodeError(png.bytes()), HasSubstr("bad.png: "));
}

TEST(PngDecode, MissingImageDataIsRefused) {
  PngBuilder png;
  png.ihdr(4, 4, 8, 2).iend();
  EXPECT_THAT(decodeError(png.bytes()), HasSubstr("bad.png: "));
}

TEST(PngDecode, InvalidHeaderFieldsAreRefused) {
  for (auto [depth, color] : {std::pair{3, 2}, {8, 5}, {16, 3}, {1, 2}}) {
    PngBuilder png;
    png.ihdr(4, 4, depth, color).idat(std::vector<std::uint8_t>(4 * 13)).iend();
    EXPECT_THAT(decodeError(png.bytes()), HasSubstr("bad.png: corrupt or unsupported PNG"))
        << "depth " << depth << " colour type " << color;
  }
  PngBuilder zero;
  zero.ihdr(0, 4, 8, 2).iend();
  EXPECT_THAT(decodeError(zero.bytes()), HasSubstr("bad.png: "));
}

/// Decodes under allocation tracking and returns the largest single operator-new allocation.
std::size_t largestAllocationWhileDecoding(const std::vector<std::uint8_t>& bytes,
                                           std::string& message) {
  test::startTrackingAllocations();
  auto decoded = decodePng(bytes, "huge.png");
  const std::size_t largest = test::stopTrackingAllocations();
  message = decoded.ok() ? "decoded" : decoded.error().message;
  return largest;
}

TEST(PngDecode, ThePolicyPixelLimitIsExactAndSettable) {
  const Image image = test::randomImage(40, 25, 3, 11);  // 1000 pixels
  auto encoded = encodePng(image);
  ASSERT_TRUE(encoded.ok());
  policy::Policy at;
  at.set(policy::Limit::kPngPixels, 1000);
  EXPECT_TRUE(decodePng(*encoded, "a.png", at).ok());
  const auto info = inspectPng(*encoded, "a.png", at);
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->width, 40);
  EXPECT_EQ(info->channels, 3);
  EXPECT_EQ(info->imageBytes(), 3000u);
  policy::Policy under;
  under.set(policy::Limit::kPngPixels, 999);
  const auto refused = decodePng(*encoded, "a.png", under);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind, ErrorKind::kBadInput);
  EXPECT_EQ(refused.error().message,
            "a.png: 40×25 is 1000 pixels, above the limit of 999 (png_pixels); raise it with "
            "DQANIM_POLICY or DQANIM_LIMIT_PNG_PIXELS (docs/robustness.md, \"Resource policy\")");
  EXPECT_FALSE(inspectPng(*encoded, "a.png", under).ok());
}

TEST(PngDecode, AbsurdDimensionsAreRefusedBeforeAllocating) {
  constexpr std::size_t kSmall = 1 << 20;  // 1 MiB: far below any of these images' pixel buffers
  std::string message;
  {
    PngBuilder png;  // wider than 32768
    png.ihdr(40000, 10, 8, 2).idat(std::vector<std::uint8_t>(100)).iend();
    EXPECT_LT(largestAllocationWhileDecoding(png.bytes(), message), kSmall);
    EXPECT_THAT(message, HasSubstr("huge.png: the image is too large (40000×10)"));
  }
  {
    PngBuilder png;  // taller than 32768
    png.ihdr(10, 1u << 31, 8, 2).idat(std::vector<std::uint8_t>(100)).iend();
    EXPECT_LT(largestAllocationWhileDecoding(png.bytes(), message), kSmall);
    EXPECT_THAT(message, HasSubstr("huge.png: "));
  }
  {
    PngBuilder png;  // 30000 × 30000 = 9·10^8 pixels > 2^28
    png.ihdr(30000, 30000, 8, 6).idat(std::vector<std::uint8_t>(100)).iend();
    EXPECT_LT(largestAllocationWhileDecoding(png.bytes(), message), kSmall);
    EXPECT_THAT(message, HasSubstr("900000000 pixels, above the limit of 268435456 (png_pixels)"));
  }
  {
    PngBuilder png;  // 16384² = 2^28 pixels: allowed by size, but a 100-byte file cannot hold it
    png.ihdr(16384, 16384, 8, 6).idat(std::vector<std::uint8_t>(100)).iend();
    EXPECT_LT(largestAllocationWhileDecoding(png.bytes(), message), kSmall);
    EXPECT_THAT(message, HasSubstr("its header promises 16384×16384 pixels, which cannot be"));
  }
}

/// Recomputes the CRC of every complete chunk, so that mutations get past the CRC check.
void repairCrcs(std::vector<std::uint8_t>& bytes) {
  std::size_t at = 8;
  while (at + 12 <= bytes.size()) {
    const std::uint32_t length = (std::uint32_t{bytes[at]} << 24) |
                                 (std::uint32_t{bytes[at + 1]} << 16) |
                                 (std::uint32_t{bytes[at + 2]} << 8) | bytes[at + 3];
    if (length > bytes.size() - at - 12) return;
    const auto crc = static_cast<std::uint32_t>(
        ::crc32(0, bytes.data() + at + 4, static_cast<uInt>(4 + length)));
    std::vector<std::uint8_t> crc_bytes;
    PngBuilder::putU32(crc_bytes, crc);
    std::copy(crc_bytes.begin(), crc_bytes.end(),
              bytes.begin() + static_cast<long>(at + 8 + length));
    at += 12 + length;
  }
}

TEST(PngDecode, RandomlyMutatedFilesNeverCrash) {
  // A poor man's fuzzer until the libFuzzer harness exists: flip bytes of a valid file (and
  // sometimes repair the CRCs so that the damage reaches zlib and the filters).
  const std::uint32_t seed = 424242;
  std::printf("seed %u\n", seed);
  std::mt19937 rng(seed);
  auto encoded = encodePng(test::randomImage(16, 8, 4, 11));
  ASSERT_TRUE(encoded.ok());
  int accepted = 0;
  for (int round = 0; round < 3000; ++round) {
    std::vector<std::uint8_t> bytes = *encoded;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < flips; ++i) bytes[rng() % bytes.size()] = static_cast<std::uint8_t>(rng());
    if (rng() % 4 == 0) bytes.resize(rng() % bytes.size());
    if (rng() % 2 == 0) repairCrcs(bytes);
    auto decoded = decodePng(bytes, "fuzz.png");
    if (decoded.ok()) {
      ++accepted;
      EXPECT_EQ(decoded->pixels.size(),
                Image::byteCount(decoded->width, decoded->height, decoded->channels));
    } else {
      EXPECT_THAT(decoded.error().message, HasSubstr("fuzz.png: "));
    }
  }
  std::printf("%d of 3000 mutated files decoded\n", accepted);
}

}  // namespace
}  // namespace dqanim::image
