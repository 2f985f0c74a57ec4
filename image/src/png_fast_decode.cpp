#include "png_fast_decode.hpp"

#include <libdeflate.h>

#include <cstring>
#include <memory>

namespace dqanim::image::detail {
namespace {

std::uint32_t bigEndian32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

bool isType(const std::uint8_t* type, const char* name) { return std::memcmp(type, name, 4) == 0; }

/// The payloads of the IDAT chunks, in order; nullopt unless the chunks after the signature are
/// IHDR, one or more consecutive IDAT and IEND (empty), each with a correct CRC-32 and a length
/// below 2^31, all inside the file. Bytes after IEND are not read (as libspng does not).
std::optional<std::vector<std::span<const std::uint8_t>>> idatPayloads(
    std::span<const std::uint8_t> bytes) {
  std::vector<std::span<const std::uint8_t>> payloads;
  std::size_t at = 8;  // after the signature (checked before)
  bool idat_ended = false;
  for (int index = 0;; ++index) {
    if (bytes.size() - at < 12) return std::nullopt;
    const std::uint32_t length = bigEndian32(bytes.data() + at);
    if (length > 0x7fffffffu || length > bytes.size() - at - 12) return std::nullopt;
    const std::uint8_t* type = bytes.data() + at + 4;
    // CRC-32 over the type and the data.
    if (libdeflate_crc32(0, type, 4 + std::size_t{length}) != bigEndian32(type + 4 + length)) {
      return std::nullopt;
    }
    if (isType(type, "IHDR")) {
      if (index != 0) return std::nullopt;
    } else if (isType(type, "IDAT")) {
      if (index == 0 || idat_ended) return std::nullopt;
      payloads.emplace_back(type + 4, length);
    } else if (isType(type, "IEND")) {
      if (length != 0 || payloads.empty()) return std::nullopt;
      return payloads;
    } else {
      return std::nullopt;  // any other chunk: libspng judges it
    }
    if (!payloads.empty() && !isType(type, "IDAT")) idat_ended = true;
    at += 12 + std::size_t{length};
  }
}

/// The Paeth predictor of PNG's filter type 4 (PNG specification, 9.4).
std::uint8_t paeth(int left, int up, int up_left) {
  const int p = left + up - up_left;
  const int pa = std::abs(p - left), pb = std::abs(p - up), pc = std::abs(p - up_left);
  if (pa <= pb && pa <= pc) return static_cast<std::uint8_t>(left);
  return static_cast<std::uint8_t>(pb <= pc ? up : up_left);
}

/// Undoes the row filters in place: filtered row y (its filter byte first) at y · (stride + 1)
/// becomes row y at y · stride. Each output byte lies before every input byte still to be read,
/// and the previous row, already unfiltered, lies before the current one. False for a filter type
/// above 4.
bool unfilterInPlace(std::uint8_t* data, std::size_t stride, std::uint32_t height, int bpp) {
  const std::size_t b = static_cast<std::size_t>(bpp);
  for (std::uint32_t y = 0; y < height; ++y) {
    const std::uint8_t* in = data + std::size_t{y} * (stride + 1);
    const std::uint8_t filter = *in++;
    std::uint8_t* row = data + std::size_t{y} * stride;
    const std::uint8_t* up = y > 0 ? row - stride : nullptr;
    switch (filter) {
      case 0:  // None
        std::memmove(row, in, stride);
        break;
      case 1:  // Sub: x + a
        for (std::size_t i = 0; i < stride; ++i) {
          row[i] = static_cast<std::uint8_t>(in[i] + (i >= b ? row[i - b] : 0));
        }
        break;
      case 2:  // Up: x + b
        for (std::size_t i = 0; i < stride; ++i) {
          row[i] = static_cast<std::uint8_t>(in[i] + (up ? up[i] : 0));
        }
        break;
      case 3:  // Average: x + ⌊(a + b) / 2⌋
        for (std::size_t i = 0; i < stride; ++i) {
          const int a = i >= b ? row[i - b] : 0, u = up ? up[i] : 0;
          row[i] = static_cast<std::uint8_t>(in[i] + ((a + u) >> 1));
        }
        break;
      case 4:  // Paeth: x + PaethPredictor(a, b, c)
        for (std::size_t i = 0; i < stride; ++i) {
          const int a = i >= b ? row[i - b] : 0, u = up ? up[i] : 0;
          const int c = (up && i >= b) ? up[i - b] : 0;
          row[i] = static_cast<std::uint8_t>(in[i] + paeth(a, u, c));
        }
        break;
      default:
        return false;
    }
  }
  return true;
}

struct DecompressorDeleter {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

}  // namespace

std::optional<std::vector<std::uint8_t>> decodePngFast(
    std::span<const std::uint8_t> bytes, std::uint32_t width, std::uint32_t height, int channels,
    void (*reserve)(std::vector<std::uint8_t>&, std::size_t)) {
  if (channels != 3 && channels != 4) return std::nullopt;
  const auto payloads = idatPayloads(bytes);
  if (!payloads) return std::nullopt;
  std::vector<std::uint8_t> joined;
  std::span<const std::uint8_t> stream = payloads->front();
  if (payloads->size() > 1) {
    for (const auto& payload : *payloads)
      joined.insert(joined.end(), payload.begin(), payload.end());
    stream = joined;
  }
  const std::size_t stride = std::size_t{width} * static_cast<std::size_t>(channels);
  const std::size_t raw_size = (stride + 1) * std::size_t{height};
  std::vector<std::uint8_t> pixels;
  reserve(pixels, raw_size);
  pixels.resize(raw_size);
  const std::unique_ptr<libdeflate_decompressor, DecompressorDeleter> decompressor(
      libdeflate_alloc_decompressor());
  if (!decompressor) return std::nullopt;
  // The zlib stream must fill the filtered rows exactly (no actual_out: a short stream fails),
  // verify its Adler-32 and be all of the IDAT data.
  std::size_t consumed = 0;
  if (libdeflate_zlib_decompress_ex(decompressor.get(), stream.data(), stream.size(), pixels.data(),
                                    raw_size, &consumed, nullptr) != LIBDEFLATE_SUCCESS ||
      consumed != stream.size()) {
    return std::nullopt;
  }
  if (!unfilterInPlace(pixels.data(), stride, height, channels)) return std::nullopt;
  pixels.resize(stride * std::size_t{height});
  return pixels;
}

}  // namespace dqanim::image::detail
