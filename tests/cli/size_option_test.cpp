#include "cli/size_option.hpp"

#include <gtest/gtest.h>

namespace dqanim::cli {
namespace {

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
}  // namespace dqanim::cli
