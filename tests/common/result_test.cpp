// Tests of common/result.hpp: a Result holds a value or an Error (with its message and kind), a
// move-only value moves out, and reading the side it does not hold stops with the accessor's name.
#include "dqanim/common/result.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>

namespace dqanim {
namespace {

Result<int> half(int x) {
  if (x % 2 != 0) return Error{"half(): " + std::to_string(x) + " is odd", ErrorKind::kBadInput};
  return x / 2;
}

TEST(Result, HoldsAValue) {
  Result<int> r = half(8);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(static_cast<bool>(r));
  EXPECT_EQ(r.value(), 4);
  EXPECT_EQ(*r, 4);
  *r = 5;  // the value is the Result's own, not a copy
  EXPECT_EQ(r.value(), 5);
}

TEST(Result, HoldsAnErrorWithItsMessageAndKind) {
  const Result<int> r = half(7);
  ASSERT_FALSE(r.ok());
  EXPECT_FALSE(static_cast<bool>(r));
  EXPECT_EQ(r.error().message, "half(): 7 is odd");
  EXPECT_EQ(r.error().kind, ErrorKind::kBadInput);
}

TEST(Result, AnErrorIsAFailureUnlessItSaysOtherwise) {
  const Result<std::string> r = Error{"cannot write"};
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kFailure);
  EXPECT_EQ(r.error().message, "cannot write");
}

TEST(Result, MembersThroughTheArrow) {
  const Result<std::string> r = std::string("scene.json");
  EXPECT_EQ(r->size(), 10u);
  EXPECT_EQ(*r, "scene.json");
}

TEST(Result, AMoveOnlyValueMovesOut) {
  Result<std::unique_ptr<int>> r = std::make_unique<int>(42);
  ASSERT_TRUE(r.ok());
  std::unique_ptr<int> p = std::move(r).value();
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(*p, 42);
}

TEST(Result, AStringValueIsNotTakenForAnError) {
  // Error and std::string are different types: a text value stays a value.
  const Result<std::string> r = std::string("is a directory");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value(), "is a directory");
}

TEST(ResultVoid, SuccessByDefault) {
  const Result<void> r;
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(static_cast<bool>(r));
}

TEST(ResultVoid, HoldsAnError) {
  const Result<void> r = Error{"no GL context", ErrorKind::kFailure};
  ASSERT_FALSE(r.ok());
  EXPECT_FALSE(static_cast<bool>(r));
  EXPECT_EQ(r.error().message, "no GL context");
  EXPECT_EQ(r.error().kind, ErrorKind::kFailure);
}

#ifndef DQANIM_NO_ASSERT
TEST(ResultDeathTest, TheValueOfAnErrorStopsWithTheAccessorsName) {
  const Result<int> r = half(3);
  EXPECT_DEATH(static_cast<void>(r.value()),
               "^dqanim::Result::value\\(\\): the result holds an error\n");
  EXPECT_DEATH(static_cast<void>(*r), "^dqanim::Result::value\\(\\): the result holds an error\n");
  Result<int> moved = half(3);
  EXPECT_DEATH(static_cast<void>(std::move(moved).value()),
               "^dqanim::Result::value\\(\\): the result holds an error\n");
}

TEST(ResultDeathTest, TheErrorOfAValueStopsWithTheAccessorsName) {
  const Result<int> r = half(4);
  EXPECT_DEATH(static_cast<void>(r.error()),
               "^dqanim::Result::error\\(\\): the result holds a value\n");
  const Result<void> ok;
  EXPECT_DEATH(static_cast<void>(ok.error()),
               "^dqanim::Result::error\\(\\): the result holds a value\n");
}
#endif

}  // namespace
}  // namespace dqanim
