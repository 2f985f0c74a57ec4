#pragma once
/// \file
/// Result<T>: a value or an error message, for every recoverable failure in dqanim (files, scenes,
/// images, GL, shaders). Libraries return these and never print; the CLI turns them into messages
/// and exit codes. (std::expected is C++23; this is the small part of it we need.)
///
/// Example:
///
///     Result<double> ratio(double a, double b) {
///       if (b == 0) return Error{"ratio(): b is zero", ErrorKind::kBadInput};
///       return a / b;
///     }
///     auto r = ratio(1, 4);
///     if (!r) std::fputs(r.error().message.c_str(), stderr);
///     else use(*r);

#include <string>
#include <utility>
#include <variant>

#include "dqanim/common/assert.hpp"

namespace dqanim {

/// Whose fault a failure is, for a caller that answers the two differently (the CLI picks its exit
/// code by it: 2 for bad input, 1 for a failure while running).
enum class ErrorKind {
  kFailure,   ///< something failed while running: no GL context, a write error, …
  kBadInput,  ///< the input cannot be used: a bad option or value, an unreadable input file
};

/// A failure that the caller can report: a complete sentence naming what and where, e.g.
/// "scenes/a.json: /bodies/0/color: expected an array of 3 numbers, got a string".
struct Error {
  std::string message;
  /// Set where a caller needs it (e.g. the GL set-up of preview/scene_gl.hpp); most errors are
  /// failures of the kind their function documents.
  ErrorKind kind = ErrorKind::kFailure;
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(Error error) : state_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  /// The value. Precondition: ok().
  T& value() & {
    DQANIM_ASSERT(ok(), "dqanim::Result::value(): the result holds an error");
    return std::get<T>(state_);
  }
  const T& value() const& {
    DQANIM_ASSERT(ok(), "dqanim::Result::value(): the result holds an error");
    return std::get<T>(state_);
  }
  T&& value() && {
    DQANIM_ASSERT(ok(), "dqanim::Result::value(): the result holds an error");
    return std::get<T>(std::move(state_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  /// The error. Precondition: !ok().
  const Error& error() const {
    DQANIM_ASSERT(!ok(), "dqanim::Result::error(): the result holds a value");
    return std::get<Error>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

/// Result<void>: success or an error.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const {
    DQANIM_ASSERT(!ok_, "dqanim::Result::error(): the result holds a value");
    return error_;
  }

 private:
  Error error_;
  bool ok_ = true;
};

}  // namespace dqanim
