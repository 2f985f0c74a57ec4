#pragma once
// What the soak checks of a long-running renderer, shared by the suite's short soak
// (tests/preview/scene_renderer_test.cpp) and the 10^5-frame benchmark
// (tests/benchmarks/scene_renderer_soak.cpp).
#include <cstddef>
#include <fstream>
#include <string>

#include "dqanim/image/image.hpp"

namespace dqanim::test {

/// This process's resident memory in KiB (VmRSS of /proc/self/status), -1 when unknown.
inline long residentKiB() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

/// Whether every pixel of `image` has the colour of its first pixel (a blank frame).
inline bool isBlank(const image::Image& image) {
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    if (image.pixels[i] != image.pixels[i % image.channels]) return false;
  }
  return true;
}

}  // namespace dqanim::test
