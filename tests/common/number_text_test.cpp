// Tests of common/number_text.hpp: integers with an optional sign and nothing else; fractions,
// integers and decimals as the nearest double, whitespace ignored; the two refusals word for
// word.
#include "dqanim/common/number_text.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace dqanim {
namespace {

TEST(ParseIntegerText, AnIntegerWithAnOptionalSign) {
  EXPECT_EQ(parseIntegerText("12"), 12);
  EXPECT_EQ(parseIntegerText("-3"), -3);
  EXPECT_EQ(parseIntegerText("+7"), 7);
  EXPECT_EQ(parseIntegerText("0"), 0);
  EXPECT_EQ(parseIntegerText("9223372036854775807"), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(parseIntegerText("-9223372036854775808"), std::numeric_limits<std::int64_t>::min());
}

TEST(ParseIntegerText, NothingElse) {
  for (const char* text : {"", "+", "-", "1.5", "1e3", " 12", "12 ", "0x10", "1/2", "twelve",
                           "9223372036854775808", "-9223372036854775809"}) {
    EXPECT_EQ(parseIntegerText(text), std::nullopt) << '"' << text << '"';
  }
}

TEST(ParseNumberText, AFractionIsOneCorrectlyRoundedDivision) {
  const Result<double> x = parseNumberText("-3/7");
  ASSERT_TRUE(x.ok()) << x.error().message;
  EXPECT_EQ(*x, -3.0 / 7.0);
  const Result<double> third = parseNumberText(" 1 / 3 ");  // whitespace ignored
  ASSERT_TRUE(third.ok()) << third.error().message;
  EXPECT_EQ(*third, 1.0 / 3.0);
  const Result<double> big = parseNumberText("9007199254740993/1");  // 2⁵³ + 1: rounds to even
  ASSERT_TRUE(big.ok()) << big.error().message;
  EXPECT_EQ(*big, 9007199254740992.0);
}

TEST(ParseNumberText, IntegersAndDecimals) {
  struct Case {
    const char* text;
    double value;
  };
  for (const Case c : {Case{"2", 2.0}, Case{"-5", -5.0}, Case{"+0.25", 0.25}, Case{"1e-3", 1e-3},
                       Case{"-1.5E2", -150.0}, Case{" 0.1 ", 0.1}}) {
    const Result<double> x = parseNumberText(c.text);
    ASSERT_TRUE(x.ok()) << c.text << ": " << x.error().message;
    EXPECT_EQ(*x, c.value) << c.text;
  }
}

TEST(ParseNumberText, WhatIsNoNumberIsNamed) {
  for (const char* text :
       {"abc", "", "1/2/3", "1/0.5", "0.5/2", "1e999", "nan", "inf", "--1", "/2"}) {
    const Result<double> x = parseNumberText(text);
    ASSERT_FALSE(x.ok()) << '"' << text << "\" read as " << *x;
    EXPECT_EQ(x.error().message, std::string("\"") + text +
                                     "\" is not a number (expected e.g. 2, \"-3/7\", \"0.25\" or "
                                     "\"1e-3\")");
  }
}

TEST(ParseNumberText, ADivisionByZeroIsNamed) {
  const Result<double> x = parseNumberText("3/0");
  ASSERT_FALSE(x.ok());
  EXPECT_EQ(x.error().message, "\"3/0\" divides by zero");
}

}  // namespace
}  // namespace dqanim
