#include "scene/image_size.hpp"

#include <gtest/gtest.h>

namespace dqanim::scene {
namespace {

TEST(CheckImageSize, AcceptsTheRangeAndTheByteLimitExactly) {
  EXPECT_TRUE(checkImageSize(1, 1).ok());
  EXPECT_TRUE(checkImageSize(640, 480).ok());
  EXPECT_TRUE(checkImageSize(8192, 8192).ok());  // exactly kMaxImageBytes
  EXPECT_EQ(8192 * 8192 * 4, kMaxImageBytes);
  EXPECT_TRUE(checkImageSize(16384, 4096).ok());
  EXPECT_TRUE(checkImageSize(1, 16384).ok());
}

TEST(CheckImageSize, ErrorMessages) {
  EXPECT_EQ(checkImageSize(0, 480).error().message, "width 0 is not in [1, 16384]");
  EXPECT_EQ(checkImageSize(-5, 480).error().message, "width -5 is not in [1, 16384]");
  EXPECT_EQ(checkImageSize(640, 16385).error().message, "height 16385 is not in [1, 16384]");
  EXPECT_EQ(checkImageSize(8192, 8193).error().message,
            "8192×8193 pixels need 268468224 bytes a frame (4 bytes a pixel), more than the "
            "limit of 268435456");
  // Values far outside int range are compared, not overflowed.
  EXPECT_EQ(checkImageSize(INT64_MAX, 1).error().message,
            "width 9223372036854775807 is not in [1, 16384]");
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
  EXPECT_EQ(parseImageSize("16384x16384").error().message,
            "--size '16384x16384': 16384×16384 pixels need 1073741824 bytes a frame (4 bytes a "
            "pixel), more than the limit of 268435456");
}

}  // namespace
}  // namespace dqanim::scene
