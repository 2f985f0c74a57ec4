// Tests of common/assert.hpp: DQANIM_ASSERT evaluates its condition once, leaves the message alone
// when the condition holds, and otherwise writes exactly the message and a newline to stderr and
// aborts.
#include "dqanim/common/assert.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace dqanim {
namespace {

/// The precondition check of a function as the math code writes one.
int checkedSquareRootOfPerfectSquare(int x) {
  DQANIM_ASSERT(x >= 0, "dqanim::checkedSquareRootOfPerfectSquare(): x must not be negative");
  int r = 0;
  while ((r + 1) * (r + 1) <= x) ++r;
  return r;
}

TEST(Assert, AHoldingConditionIsEvaluatedOnceAndTheMessageNever) {
  int conditions = 0, messages = 0;
  const auto condition = [&] { return ++conditions > 0; };
  const auto message = [&] {
    ++messages;
    return "never";
  };
  DQANIM_ASSERT(condition(), message());
  EXPECT_EQ(conditions, 1);
  EXPECT_EQ(messages, 0);
  EXPECT_EQ(checkedSquareRootOfPerfectSquare(49), 7);
}

TEST(Assert, IsAnExpression) {
  // Usable where an expression is, e.g. before a comma (as in a constructor's initializers).
  const int x = (DQANIM_ASSERT(true, "unused"), 3);
  EXPECT_EQ(x, 3);
}

#ifndef DQANIM_NO_ASSERT
TEST(AssertDeathTest, AFailedConditionWritesTheMessageStartingWithTheFunctionAndAborts) {
  // Exactly the message and a newline: nothing before the qualified function name.
  EXPECT_EXIT(checkedSquareRootOfPerfectSquare(-1), ::testing::KilledBySignal(SIGABRT),
              "^dqanim::checkedSquareRootOfPerfectSquare\\(\\): x must not be negative\n$");
}

TEST(AssertDeathTest, TheConditionIsEvaluatedOnceWhenItFails) {
  EXPECT_EXIT(
      {
        int conditions = 0;
        const auto condition = [&] { return ++conditions > 1; };  // true from the second call
        DQANIM_ASSERT(condition(), "dqanim::test(): failed once");
      },
      ::testing::KilledBySignal(SIGABRT), "^dqanim::test\\(\\): failed once\n$");
}
#endif

}  // namespace
}  // namespace dqanim
