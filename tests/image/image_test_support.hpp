#pragma once
/// \file
/// Helpers for the image tests: a PNG writer that is independent of libspng (zlib + hand-made
/// chunks, so that tests can produce every colour type and craft broken files) and seeded test
/// images; the scratch directory and file helpers of support/scratch_dir.hpp come with it.

#include <zlib.h>

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "dqanim/image/image.hpp"
#include "support/scratch_dir.hpp"

namespace dqanim::test {

/// Builds PNG files chunk by chunk (PNG specification §5), with correct CRCs unless asked
/// otherwise.
class PngBuilder {
 public:
  PngBuilder() { bytes_ = {137, 80, 78, 71, 13, 10, 26, 10}; }

  PngBuilder& chunk(const std::string& type, const std::vector<std::uint8_t>& data) {
    appendU32(static_cast<std::uint32_t>(data.size()));
    const std::size_t type_at = bytes_.size();
    bytes_.insert(bytes_.end(), type.begin(), type.end());
    bytes_.insert(bytes_.end(), data.begin(), data.end());
    const auto crc = static_cast<std::uint32_t>(
        ::crc32(0, bytes_.data() + type_at, static_cast<uInt>(4 + data.size())));
    appendU32(crc);
    return *this;
  }

  PngBuilder& ihdr(std::uint32_t width, std::uint32_t height, int bit_depth, int color_type,
                   int interlace = 0) {
    std::vector<std::uint8_t> data;
    putU32(data, width);
    putU32(data, height);
    data.push_back(static_cast<std::uint8_t>(bit_depth));
    data.push_back(static_cast<std::uint8_t>(color_type));
    data.push_back(0);  // compression
    data.push_back(0);  // filter method
    data.push_back(static_cast<std::uint8_t>(interlace));
    return chunk("IHDR", data);
  }

  /// One IDAT with the zlib-compressed `raw` scanlines (each starting with its filter byte).
  PngBuilder& idat(const std::vector<std::uint8_t>& raw) {
    uLongf size = ::compressBound(static_cast<uLong>(raw.size()));
    std::vector<std::uint8_t> z(size);
    ::compress2(z.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 6);
    z.resize(size);
    return chunk("IDAT", z);
  }

  PngBuilder& iend() { return chunk("IEND", {}); }

  std::vector<std::uint8_t> bytes() const { return bytes_; }

  static void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    out.push_back(static_cast<std::uint8_t>(v >> 24));
    out.push_back(static_cast<std::uint8_t>(v >> 16));
    out.push_back(static_cast<std::uint8_t>(v >> 8));
    out.push_back(static_cast<std::uint8_t>(v));
  }

 private:
  void appendU32(std::uint32_t v) { putU32(bytes_, v); }
  std::vector<std::uint8_t> bytes_;
};

/// Packs one row of samples at `bit_depth` bits (1, 2, 4: most significant bits first; 8; 16:
/// big-endian) and prepends filter byte 0 (None).
inline std::vector<std::uint8_t> packRow(const std::vector<std::uint16_t>& samples, int bit_depth) {
  std::vector<std::uint8_t> row{0};
  if (bit_depth == 16) {
    for (std::uint16_t s : samples) {
      row.push_back(static_cast<std::uint8_t>(s >> 8));
      row.push_back(static_cast<std::uint8_t>(s & 0xff));
    }
  } else if (bit_depth == 8) {
    for (std::uint16_t s : samples) row.push_back(static_cast<std::uint8_t>(s));
  } else {
    int used = 8;
    for (std::uint16_t s : samples) {
      if (used == 8) row.push_back(0), used = 0;
      used += bit_depth;
      row.back() = static_cast<std::uint8_t>(row.back() | (s << (8 - used)));
    }
  }
  return row;
}

/// A PNG of `width` × rows.size() pixels, non-interlaced, from rows of samples (all channels of a
/// pixel in a row, interleaved), with `extra` chunks (e.g. PLTE, tRNS) before the IDAT.
inline std::vector<std::uint8_t> makePng(
    std::uint32_t width, const std::vector<std::vector<std::uint16_t>>& rows, int bit_depth,
    int color_type,
    const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& extra = {}) {
  PngBuilder png;
  png.ihdr(width, static_cast<std::uint32_t>(rows.size()), bit_depth, color_type);
  for (const auto& [type, data] : extra) png.chunk(type, data);
  std::vector<std::uint8_t> raw;
  for (const auto& row : rows) {
    const auto packed = packRow(row, bit_depth);
    raw.insert(raw.end(), packed.begin(), packed.end());
  }
  return png.idat(raw).iend().bytes();
}

/// Random pixels (seeded).
inline image::Image randomImage(int width, int height, int channels, std::uint32_t seed) {
  image::Image image(width, height, channels);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  for (auto& v : image.pixels) v = static_cast<std::uint8_t>(byte(rng));
  return image;
}

/// An image filled with one colour (channels taken from `rgba` in order).
inline image::Image solidImage(int width, int height, int channels,
                               std::array<std::uint8_t, 4> rgba) {
  image::Image image(width, height, channels);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < channels; ++c) image.pixel(x, y)[c] = rgba[static_cast<std::size_t>(c)];
    }
  }
  return image;
}

}  // namespace dqanim::test
