#pragma once
/// \file
/// An 8-bit image in memory: rows top to bottom, pixels left to right, channels interleaved
/// (1 = grey, 3 = RGB, 4 = RGBA). The type every image function in dqanim exchanges (the renderer's
/// read-back, the PNG reader and writer, the image comparison).
///
/// Example:
///
///     image::Image rgb(640, 480, 3);  // black
///     std::uint8_t* p = rgb.pixel(10, 20);
///     p[0] = 255;  // red channel of the pixel at x = 10, y = 20 (rows from the top)

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dqanim::image {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 3;
  std::vector<std::uint8_t> pixels;  ///< width * height * channels bytes, top row first

  Image() = default;
  Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(byteCount(w, h, c)) {}

  static std::size_t byteCount(int w, int h, int c) {
    return static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(c);
  }
  std::uint8_t* pixel(int x, int y) {
    return pixels.data() + (static_cast<std::size_t>(y) * width + x) * channels;
  }
  const std::uint8_t* pixel(int x, int y) const {
    return pixels.data() + (static_cast<std::size_t>(y) * width + x) * channels;
  }
  bool operator==(const Image&) const = default;
};

}  // namespace dqanim::image
