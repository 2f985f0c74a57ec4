#pragma once
/// \file
/// dqanim's errors as Python exceptions: dqanim.Error (a ValueError) for what the caller gave,
/// dqanim.NotGenericError (an Error) for a motion polynomial with no finite set of
/// factorizations, dqanim.RenderError (a RuntimeError) for what failed while running (no GL
/// context, a full disk). The message is the command line's, word for word.

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "dqanim/common/result.hpp"

namespace dqanim::python {

/// Thrown for ErrorKind::kBadInput; becomes dqanim.Error.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// Thrown for ErrorKind::kFailure; becomes dqanim.RenderError.
struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// A motion polynomial that is not generic (`dqanim factor` exits 3); becomes
/// dqanim.NotGenericError.
struct NotGeneric : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Registers the three exception types in `module`.
void bindErrors(pybind11::module_& module);

/// Throws the exception of `error`'s kind.
[[noreturn]] void raise(const Error& error);

/// The value of `result`, or its error raised as its kind says.
template <class T>
T unwrap(Result<T> result) {
  if (!result) raise(result.error());
  return std::move(*result);
}
inline void unwrap(const Result<void>& result) {
  if (!result) raise(result.error());
}
/// The value of `result` of a function that reads what the caller gave (a parser, a file reader:
/// the command line exits 2 for each of its errors), or its error raised as dqanim.Error whatever
/// its kind (most parsers leave the kind at its default).
template <class T>
T unwrapInput(Result<T> result) {
  if (!result) throw BadInput(result.error().message);
  return std::move(*result);
}
inline void unwrapInput(const Result<void>& result) {
  if (!result) throw BadInput(result.error().message);
}

}  // namespace dqanim::python
