// exactNumber() (dqanim/mechanism/exact_number.hpp): the rational a number of the factorization
// and design inputs spells.
#include "dqanim/mechanism/exact_number.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dqanim/common/number_text.hpp"

namespace {

mpq_class exact(const std::string& text) {
  const dqanim::Result<double> value = dqanim::parseNumberText(text);
  EXPECT_TRUE(value) << text;
  return dqanim::mechanism::exactNumber(text, value ? *value : 0.0);
}

TEST(ExactNumber, DecimalsAreTheDecimalFractionsTheySpell) {
  EXPECT_EQ(exact("0.25"), mpq_class(1, 4));
  // A leading zero is decimal, not octal.
  EXPECT_EQ(exact("025"), mpq_class(25));
  EXPECT_EQ(exact("0.1"), mpq_class(1, 10));
  EXPECT_EQ(exact("-1.5e-3"), mpq_class(-3, 2000));
  EXPECT_EQ(exact("+2E2"), mpq_class(200));
  EXPECT_EQ(exact(".5"), mpq_class(1, 2));
}

TEST(ExactNumber, FractionsAndIntegersAreExact) {
  EXPECT_EQ(exact("-3/7"), mpq_class(-3, 7));
  EXPECT_EQ(exact("6/4"), mpq_class(3, 2));
  EXPECT_EQ(exact(" 12 "), mpq_class(12));
  EXPECT_EQ(exact("9007199254740993"), mpq_class("9007199254740993", 10));
}

TEST(ExactNumber, HugeExponentsFallBackToTheDoublesValue) {
  // An exponent beyond ±1000 is not expanded into a power of ten: the double's value is taken.
  EXPECT_EQ(exact("0e5000"), mpq_class(0));
}

}  // namespace
