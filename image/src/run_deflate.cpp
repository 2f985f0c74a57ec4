// Deflate with fixed Huffman codes and two match distances (see run_deflate.hpp).
#include "dqanim/image/run_deflate.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

namespace dqanim::image {
namespace {

constexpr std::size_t kMinMatch = 3;
constexpr std::size_t kMaxMatch = 258;
constexpr std::size_t kWindow = 32768;
constexpr std::size_t kGoodRun = 32;

/// `count` low bits of `code` in reverse order: deflate sends Huffman codes most significant bit
/// first into an otherwise least-significant-bit-first stream.
std::uint32_t reverseBits(std::uint32_t code, int count) {
  std::uint32_t r = 0;
  for (int i = 0; i < count; ++i) r |= ((code >> i) & 1u) << (count - 1 - i);
  return r;
}

/// A symbol's bits ready for the stream: the (reversed) code, then its extra bits.
struct Bits {
  std::uint32_t value = 0;
  int count = 0;
};

/// The fixed literal/length code of symbol s (RFC 1951 §3.2.6).
Bits fixedLiteral(int s) {
  if (s < 144) return {reverseBits(0x30u + static_cast<std::uint32_t>(s), 8), 8};
  if (s < 256) return {reverseBits(0x190u + static_cast<std::uint32_t>(s - 144), 9), 9};
  if (s < 280) return {reverseBits(static_cast<std::uint32_t>(s - 256), 7), 7};
  return {reverseBits(0xC0u + static_cast<std::uint32_t>(s - 280), 8), 8};
}

constexpr std::array<int, 29> kLengthBase = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                             15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                             67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<int, 29> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                              2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<int, 30> kDistanceBase = {
    1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::array<int, 30> kDistanceExtra = {0, 0, 0,  0,  1,  1,  2,  2,  3,  3,
                                                4, 4, 5,  5,  6,  6,  7,  7,  8,  8,
                                                9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

/// Every literal and every match length (3 … 258) as stream bits, computed once.
struct Tables {
  std::array<Bits, 256> literal;
  std::array<Bits, kMaxMatch + 1> length;
  Bits end_of_block;
  Tables() {
    for (int s = 0; s < 256; ++s) literal[static_cast<std::size_t>(s)] = fixedLiteral(s);
    end_of_block = fixedLiteral(256);
    for (int code = 0; code < 29; ++code) {
      const int first = kLengthBase[static_cast<std::size_t>(code)];
      const int last = code == 28 ? 258 : kLengthBase[static_cast<std::size_t>(code) + 1] - 1;
      const Bits symbol = fixedLiteral(257 + code);
      for (int l = first; l <= last; ++l) {  // (258 has code 285 alone; 284 stops at 257)
        const auto extra = static_cast<std::uint32_t>(l - first);
        length[static_cast<std::size_t>(l)] = {
            symbol.value | (extra << symbol.count),
            symbol.count + kLengthExtra[static_cast<std::size_t>(code)]};
      }
    }
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

/// A distance as stream bits: its 5-bit fixed code, then its extra bits.
Bits distanceBits(std::size_t distance) {
  int code = 29;
  while (kDistanceBase[static_cast<std::size_t>(code)] > static_cast<int>(distance)) --code;
  const auto extra = static_cast<std::uint32_t>(distance) -
                     static_cast<std::uint32_t>(kDistanceBase[static_cast<std::size_t>(code)]);
  return {reverseBits(static_cast<std::uint32_t>(code), 5) | (extra << 5),
          5 + kDistanceExtra[static_cast<std::size_t>(code)]};
}

/// Least-significant-bit-first output to memory the caller sized for the worst case (every byte
/// a 9-bit literal), so that writing needs no capacity checks.
class BitWriter {
 public:
  explicit BitWriter(std::uint8_t* at) : at_(at) {}
  void put(Bits b) {
    buffer_ |= static_cast<std::uint64_t>(b.value) << filled_;
    filled_ += b.count;
    if (filled_ >= 32) {
      const auto word = static_cast<std::uint32_t>(buffer_);
      std::memcpy(at_, &word, 4);  // little-endian: the first bits in the first byte
      at_ += 4;
      buffer_ >>= 32;
      filled_ -= 32;
    }
  }
  /// Writes the last partial byte (zero-padded); returns the end of the output.
  std::uint8_t* finish() {
    while (filled_ > 0) {
      *at_++ = static_cast<std::uint8_t>(buffer_);
      buffer_ >>= 8;
      filled_ = std::max(0, filled_ - 8);
    }
    return at_;
  }

 private:
  std::uint8_t* at_;
  std::uint64_t buffer_ = 0;
  int filled_ = 0;
};

/// How many bytes from `at` on repeat those `distance` bytes earlier (at most `limit`).
std::size_t matchLength(const std::uint8_t* data, std::size_t at, std::size_t distance,
                        std::size_t limit) {
  const std::uint8_t* a = data + at;
  const std::uint8_t* b = a - distance;
  std::size_t n = 0;
  while (n + 8 <= limit) {
    std::uint64_t x, y;
    std::memcpy(&x, a + n, 8);
    std::memcpy(&y, b + n, 8);
    if (x != y) return n + static_cast<std::size_t>(std::countr_zero(x ^ y) / 8);  // little-endian
    n += 8;
  }
  while (n < limit && a[n] == b[n]) ++n;
  return n;
}

}  // namespace

std::vector<std::uint8_t> runDeflate(std::span<const std::uint8_t> data, std::size_t pixel_bytes,
                                     std::size_t stride) {
  static_assert(std::endian::native == std::endian::little, "matchLength() assumes little-endian");
  const Tables& t = tables();
  // The stream is built in the calling thread's scratch memory, kept between calls (a fresh
  // worst-case megabyte per frame cost more in page faults and zeroing than the compression),
  // then copied out at its real size.
  thread_local std::vector<std::uint8_t> scratch;
  const std::size_t worst = 2 + data.size() * 9 / 8 + 64;
  if (scratch.size() < worst) scratch.resize(worst);
  scratch[0] = 0x78;  // CMF: deflate, 32 KiB window
  scratch[1] = 0x01;  // FLG: no dictionary, (0x7801 % 31 == 0)
  BitWriter bits(scratch.data() + 2);
  bits.put({0b011, 3});  // BFINAL = 1, BTYPE = 01 (fixed Huffman codes)
  const Bits pixel_distance = distanceBits(pixel_bytes);
  const bool use_row = stride <= kWindow;
  const Bits row_distance = distanceBits(use_row ? stride : 1);
  const std::uint8_t* p = data.data();
  const std::size_t n = data.size();
  std::size_t i = 0;
  while (i < n) {
    const std::size_t limit = std::min(kMaxMatch, n - i);
    std::size_t best = 0;
    Bits distance;
    if (i >= pixel_bytes) {
      best = matchLength(p, i, pixel_bytes, limit);
      distance = pixel_distance;
    }
    // A pixel run of kGoodRun bytes or more is taken as it is: looking for a longer row repeat
    // too doubled the time spent in flat areas (where both usually reach 258) for ~1% smaller
    // files.
    if (use_row && i >= stride && best < kGoodRun && best < limit) {
      const std::size_t up = matchLength(p, i, stride, limit);
      if (up > best) {
        best = up;
        distance = row_distance;
      }
    }
    if (best >= kMinMatch) {
      bits.put(t.length[best]);
      bits.put(distance);
      i += best;
    } else {
      bits.put(t.literal[p[i]]);
      ++i;
    }
  }
  bits.put(t.end_of_block);
  std::vector<std::uint8_t> out(scratch.data(), bits.finish());
  // libdeflate's Adler-32 is vectorized (zlib's took 40% of the time here).
  const std::uint32_t adler = libdeflate_adler32(1, data.data(), data.size());
  for (int k = 3; k >= 0; --k) out.push_back(static_cast<std::uint8_t>(adler >> (8 * k)));
  return out;
}

}  // namespace dqanim::image
