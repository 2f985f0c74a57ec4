#pragma once
/// \file
/// Records the largest single operator-new allocation while tracking is on, to prove that the
/// PNG decoder refuses absurd headers before allocating a pixel buffer. The replacement global
/// operator new/delete live in allocation_tracker.cpp (their own translation unit, so that they
/// are never inlined next to the library's allocations). libspng allocates with malloc, which
/// this does not see; its row buffers are bounded by the width limit.

#include <cstddef>

namespace dqanim::test {

void startTrackingAllocations();
/// Stops tracking and returns the largest allocation since startTrackingAllocations().
std::size_t stopTrackingAllocations();

}  // namespace dqanim::test
