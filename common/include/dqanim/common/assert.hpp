#pragma once
/// \file
/// Precondition checks for the math code.
///
/// A violated precondition is a programming error, not a recoverable failure: the message (which
/// starts with the qualified function name, e.g. "dqanim::Quaternion::inverted(): ...") goes to
/// stderr and the process aborts. Tests pin the messages word for word with death tests.
/// Define DQANIM_NO_ASSERT to compile the checks out; they are cheap and on by default, in
/// release builds too, because a silent NaN pose is worse than a stop.
///
/// Example:
///
///     DQANIM_ASSERT(n > 0.0, "dqanim::Quaternion::normalized(): the quaternion is zero");

#include <cstdio>
#include <cstdlib>

namespace dqanim::detail {
[[noreturn]] inline void assertionFailed(const char* message) {
  std::fputs(message, stderr);
  std::fputc('\n', stderr);
  std::abort();
}
}  // namespace dqanim::detail

#ifdef DQANIM_NO_ASSERT
#define DQANIM_ASSERT(condition, message) static_cast<void>(0)
#else
/// Aborts with `message` when `condition` is false.
#define DQANIM_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0) : ::dqanim::detail::assertionFailed(message))
#endif
