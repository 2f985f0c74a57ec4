// Numbers and sizes as text (common/number_format.hpp).
#include "dqanim/common/number_format.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace dqanim::test {
namespace {

TEST(FormatShortest, IntegersWithoutAFractionAndOthersRoundTrip) {
  EXPECT_EQ(formatShortest(2.0), "2");
  EXPECT_EQ(formatShortest(-0.5), "-0.5");
  EXPECT_EQ(formatShortest(std::numeric_limits<double>::infinity()), "infinity");
  EXPECT_EQ(formatShortest(std::numeric_limits<double>::quiet_NaN()), "NaN");
}

TEST(CountText, SingularForOneAndPluralOtherwise) {
  EXPECT_EQ(countText(1, "frame"), "1 frame");
  EXPECT_EQ(countText(0, "frame"), "0 frames");
  EXPECT_EQ(countText(120, "frame"), "120 frames");
  EXPECT_EQ(countText(1, "body", "bodies"), "1 body");
  EXPECT_EQ(countText(2, "body", "bodies"), "2 bodies");
}

TEST(FormatByteSize, WholeUnitsFirstThenOneDecimalThenBytes) {
  EXPECT_EQ(formatByteSize(std::uint64_t{4} << 30), "4 GiB");
  EXPECT_EQ(formatByteSize(std::uint64_t{64} << 20), "64 MiB");
  EXPECT_EQ(formatByteSize(std::uint64_t{16} << 10), "16 KiB");
  EXPECT_EQ(formatByteSize((std::uint64_t{37} << 30) / 10), "3.7 GiB");
  EXPECT_EQ(formatByteSize((std::uint64_t{3} << 20) / 2 + 1), "1.5 MiB");
  EXPECT_EQ(formatByteSize(1000), "1000 bytes");
  EXPECT_EQ(formatByteSize(0), "0 bytes");
}

TEST(FormatImageSize, WidthTimesHeightWithTheMultiplicationSign) {
  EXPECT_EQ(formatImageSize(640, 480), "640×480");
  EXPECT_EQ(formatImageSize(1, 0), "1×0");
  EXPECT_EQ(formatImageSize(160, 120, "x"), "160x120");
}

}  // namespace
}  // namespace dqanim::test
