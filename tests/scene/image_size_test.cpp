#include "dqanim/scene/image_size.hpp"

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

}  // namespace
}  // namespace dqanim::scene
