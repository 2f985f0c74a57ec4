// Tests of common/suggest.hpp: the edit distance and the closest plausible candidate.
#include "dqanim/common/suggest.hpp"

#include <gtest/gtest.h>

#include <string>

namespace dqanim {
namespace {

TEST(EditDistance, CountsEditsAndAdjacentSwaps) {
  EXPECT_EQ(editDistance("", ""), 0u);
  EXPECT_EQ(editDistance("color", "color"), 0u);
  EXPECT_EQ(editDistance("colr", "color"), 1u);    // insertion
  EXPECT_EQ(editDistance("colour", "color"), 1u);  // deletion
  EXPECT_EQ(editDistance("colir", "color"), 1u);   // substitution
  EXPECT_EQ(editDistance("cloor", "color"), 1u);   // adjacent swap
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("abc", ""), 3u);
  EXPECT_EQ(editDistance("Color", "color"), 1u);  // case-sensitive
}

TEST(EditDistance, IsSymmetric) {
  const char* words[] = {"", "a", "ab", "ba", "output", "outptu", "background", "backgound"};
  for (const char* a : words) {
    for (const char* b : words) EXPECT_EQ(editDistance(a, b), editDistance(b, a)) << a << " " << b;
  }
}

TEST(EditDistance, LongInputsAreBounded) {
  const std::string a(100000, 'a'), b(100000, 'b');
  EXPECT_EQ(editDistance(a, b), 256u);  // only the first 256 bytes are compared
}

TEST(ClosestMatch, SuggestsPlausibleTyposOnly) {
  const std::vector<std::string> keys = {"name",  "mesh",   "color",  "opacity", "axes",
                                         "trail", "ghosts", "parent", "motion"};
  EXPECT_EQ(closestMatch("colr", keys), "color");
  EXPECT_EQ(closestMatch("Color", keys), "color");
  EXPECT_EQ(closestMatch("MOTION", keys), "motion");
  EXPECT_EQ(closestMatch("ghost", keys), "ghosts");
  EXPECT_EQ(closestMatch("opactiy", keys), "opacity");
  EXPECT_EQ(closestMatch("xyz", keys), std::nullopt);
  EXPECT_EQ(closestMatch("zoom", keys), std::nullopt);
  EXPECT_EQ(closestMatch("", keys), std::nullopt);
  EXPECT_EQ(closestMatch("colr", {}), std::nullopt);
  // Ties go to the earlier candidate.
  EXPECT_EQ(closestMatch("ab", {"aa", "bb"}), "aa");
}

}  // namespace
}  // namespace dqanim
