// Tests of common/content_hash.hpp: FNV-1a 64 over the bytes and then their length, written as
// "fnv1a64:" and 16 lowercase hex digits.
#include "dqanim/common/content_hash.hpp"

#include <gtest/gtest.h>

#include <string>

namespace dqanim {
namespace {

std::string hashOf(std::initializer_list<std::string_view> parts) {
  ContentHash hash;
  for (std::string_view part : parts) hash.add(part);
  return hash.text();
}

TEST(ContentHash, NothingAddedIsTheOffsetBasis) {
  EXPECT_EQ(ContentHash().text(), "fnv1a64:cbf29ce484222325");
}

TEST(ContentHash, KnownValues) {
  // FNV-1a 64 (prime 0x100000001b3) over the bytes, then over the 8 bytes of the length,
  // least significant first; computed independently of this implementation.
  EXPECT_EQ(hashOf({""}), "fnv1a64:a8c7f832281a39c5");
  EXPECT_EQ(hashOf({"abc"}), "fnv1a64:e5f49fafdcdf1048");
  EXPECT_EQ(hashOf({"ab", "c"}), "fnv1a64:5091916f8ceeb7b0");
}

TEST(ContentHash, TheLengthsSeparateTheParts) {
  EXPECT_NE(hashOf({"ab", "c"}), hashOf({"a", "bc"}));
  EXPECT_NE(hashOf({"abc"}), hashOf({"ab", "c"}));
  EXPECT_NE(hashOf({""}), ContentHash().text());  // an empty part still counts
}

TEST(ContentHash, TheSameBytesGiveTheSameTextAndAnyChangeAnother) {
  const std::string mesh(10000, 'm');
  std::string changed = mesh;
  changed[5000] = 'n';
  EXPECT_EQ(hashOf({mesh, "scene"}), hashOf({mesh, "scene"}));
  EXPECT_NE(hashOf({mesh, "scene"}), hashOf({changed, "scene"}));
  EXPECT_NE(hashOf({std::string_view("\0", 1)}), hashOf({std::string_view("\x01", 1)}));
}

TEST(ContentHash, TextIsSixteenLowercaseHexDigits) {
  const std::string text = hashOf({"any bytes"});
  ASSERT_EQ(text.size(), 8u + 16u);
  EXPECT_EQ(text.substr(0, 8), "fnv1a64:");
  EXPECT_EQ(text.find_first_not_of("0123456789abcdef", 8), std::string::npos) << text;
}

}  // namespace
}  // namespace dqanim
