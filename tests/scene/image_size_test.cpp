#include "dqanim/scene/image_size.hpp"

#include <gtest/gtest.h>

namespace dqanim::scene {
namespace {

TEST(CheckImageSize, AcceptsTheRange) {
  EXPECT_TRUE(checkImageSize(1, 1).ok());
  EXPECT_TRUE(checkImageSize(640, 480).ok());
  EXPECT_TRUE(checkImageSize(16384, 16384).ok());  // the side limit only; pixels: below
  EXPECT_TRUE(checkImageSize(1, 16384).ok());
}

TEST(CheckImageSize, ErrorMessages) {
  EXPECT_EQ(checkImageSize(0, 480).error().message, "width 0 is not in [1, 16384]");
  EXPECT_EQ(checkImageSize(-5, 480).error().message, "width -5 is not in [1, 16384]");
  EXPECT_EQ(checkImageSize(640, 16385).error().message, "height 16385 is not in [1, 16384]");
  // Values far outside int range are compared, not overflowed.
  EXPECT_EQ(checkImageSize(INT64_MAX, 1).error().message,
            "width 9223372036854775807 is not in [1, 16384]");
}

TEST(CheckImagePixels, TheLimitCountsSamplesAndIsExact) {
  const policy::Policy defaults;
  EXPECT_EQ(defaults.get(policy::Limit::kImagePixels), std::uint64_t{1} << 28);
  // 8192 × 8192 and 16384 × 4096 at 4 samples are exactly 2^28 pixels to draw: accepted, as
  // before the policy (a frame of 256 MiB at 4 samples).
  EXPECT_TRUE(checkImagePixels(8192, 8192, 4, defaults).ok());
  EXPECT_TRUE(checkImagePixels(16384, 4096, 4, defaults).ok());
  EXPECT_TRUE(checkImagePixels(16384, 16384, 1, defaults).ok());
  const Result<void> over = checkImagePixels(8192, 8193, 4, defaults);
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.error().kind, ErrorKind::kBadInput);
  EXPECT_EQ(over.error().message,
            "8192×8193 at 4 samples is 268468224 pixels to draw, above the limit of 268435456 "
            "(image_pixels); raise it with DQANIM_POLICY or DQANIM_LIMIT_IMAGE_PIXELS "
            "(docs/robustness.md, \"Resource policy\")");
  EXPECT_EQ(checkImagePixels(16384, 16384, 4, defaults)
                .error()
                .message.rfind("16384×16384 at 4 samples is 1073741824 pixels to draw", 0),
            0u);
}

TEST(CheckImagePixels, APolicyRaisesOrLowersIt) {
  policy::Policy raised;
  raised.set(policy::Limit::kImagePixels, std::uint64_t{1} << 30);
  EXPECT_TRUE(checkImagePixels(16384, 16384, 4, raised).ok());
  policy::Policy lowered;
  lowered.set(policy::Limit::kImagePixels, 640 * 480);
  EXPECT_TRUE(checkImagePixels(640, 480, 1, lowered).ok());
  EXPECT_FALSE(checkImagePixels(640, 480, 4, lowered).ok());
  EXPECT_FALSE(checkImagePixels(641, 480, 1, lowered).ok());
}

TEST(ParseImageSize, ParsesWxH) {
  const Result<ImageSize> size = parseImageSize("1920x1080");
  ASSERT_TRUE(size.ok());
  EXPECT_EQ(size->width, 1920);
  EXPECT_EQ(size->height, 1080);
  ASSERT_TRUE(parseImageSize("64X32").ok());
  EXPECT_EQ(parseImageSize("64X32")->height, 32);
}

TEST(ParseImageSize, ErrorMessages) {
  for (const char* text : {"", "640", "x480", "640x", "640 x 480", "-640x480", "640x480x2",
                           "6.4x480", "99999999999999999999x1"}) {
    const Result<ImageSize> size = parseImageSize(text);
    ASSERT_FALSE(size.ok()) << text;
    EXPECT_EQ(size.error().message,
              "--size '" + std::string(text) + "': expected WxH, e.g. 640x480");
  }
  EXPECT_EQ(parseImageSize("0x480").error().message,
            "--size '0x480': width 0 is not in [1, 16384]");
  // The sides alone: the pixels to draw (with the samples) are the resource policy's, checked by
  // applyOutputOptions() (tests/bad_inputs/policy/render_size_option_16384x16384).
  EXPECT_TRUE(parseImageSize("16384x16384").ok());
  EXPECT_EQ(parseImageSize("16385x1").error().message,
            "--size '16385x1': width 16385 is not in [1, 16384]");
}

}  // namespace
}  // namespace dqanim::scene
