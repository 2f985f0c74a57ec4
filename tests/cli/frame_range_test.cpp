#include "cli/frame_range.hpp"

#include <gtest/gtest.h>

namespace dqanim::cli {
namespace {

FrameRange parsed(std::string_view text, int frame_count) {
  const Result<FrameRange> range = parseFrameRange(text, frame_count);
  EXPECT_TRUE(range.ok()) << text << ": " << (range.ok() ? "" : range.error().message);
  return range.ok() ? *range : FrameRange{-1, -1};
}

std::string errorOf(std::string_view text, int frame_count) {
  const Result<FrameRange> range = parseFrameRange(text, frame_count);
  EXPECT_FALSE(range.ok()) << text << " was accepted";
  return range.ok() ? "" : range.error().message;
}

TEST(ParseFrameRange, BothEndsIncluded) {
  const FrameRange range = parsed("3:7", 120);
  EXPECT_EQ(range.first, 3);
  EXPECT_EQ(range.last, 7);
  EXPECT_EQ(range.count(), 5);
}

TEST(ParseFrameRange, OpenEndsAndSingleFrames) {
  EXPECT_EQ(parsed("100:", 120).first, 100);
  EXPECT_EQ(parsed("100:", 120).last, 119);
  EXPECT_EQ(parsed(":4", 120).first, 0);
  EXPECT_EQ(parsed(":4", 120).last, 4);
  EXPECT_EQ(parsed(":", 120).count(), 120);
  EXPECT_EQ(parsed("42", 120).first, 42);
  EXPECT_EQ(parsed("42", 120).last, 42);
  EXPECT_EQ(parsed("0", 1).count(), 1);
  EXPECT_EQ(parsed("119:119", 120).count(), 1);
}

TEST(ParseFrameRange, ErrorMessages) {
  EXPECT_EQ(errorOf("5:200", 120),
            "--frames '5:200': frame 200 does not exist (the scene has frames 0 to 119)");
  EXPECT_EQ(errorOf("120", 120),
            "--frames '120': frame 120 does not exist (the scene has frames 0 to 119)");
  EXPECT_EQ(errorOf("7:3", 120), "--frames '7:3': the first frame 7 comes after the last 3");
  const std::string form = "expected A:B, A:, :B, : or N (frame numbers from 0)";
  EXPECT_EQ(errorOf("", 120), "--frames '': " + form);
  for (const char* text :
       {"-1", "1:-2", "a:b", " 1:2", "1:2 ", "1::2", "+3", "1.5", "99999999999999999999"}) {
    EXPECT_EQ(errorOf(text, 120), "--frames '" + std::string(text) + "': " + form);
  }
  // Large but parseable numbers are refused as missing frames, not wrapped around.
  EXPECT_EQ(errorOf("4294967296", 120),
            "--frames '4294967296': frame 4294967296 does not exist (the scene has frames 0 to "
            "119)");
}

}  // namespace
}  // namespace dqanim::cli
