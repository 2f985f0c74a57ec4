#pragma once
/// \file
/// Batched loops of the math bindings: run without the GIL and, for large batches, on two
/// threads (each element is independent, so the result is the same bytes however it is split).

#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstddef>
#include <thread>

namespace dqanim::python {

/// Fewer elements than this run on the calling thread with the GIL held: releasing it and
/// starting a thread cost more than such a loop.
inline constexpr std::size_t kReleaseGilFrom = 256;
inline constexpr std::size_t kSplitFrom = 16384;

/// Calls body(begin, end) over [0, count): directly for a small count, else without the GIL and,
/// from kSplitFrom on, in two halves on two threads (one of them the caller's).
template <class Body>
void forEachChunk(std::size_t count, const Body& body) {
  if (count < kReleaseGilFrom) {
    body(std::size_t{0}, count);
    return;
  }
  pybind11::gil_scoped_release release;
  static const bool two_cores = std::thread::hardware_concurrency() >= 2;  // read once: a file
  if (count < kSplitFrom || !two_cores) {
    body(std::size_t{0}, count);
    return;
  }
  const std::size_t half = count / 2;
  std::thread second([&] { body(half, count); });
  body(std::size_t{0}, half);
  second.join();
}

}  // namespace dqanim::python
