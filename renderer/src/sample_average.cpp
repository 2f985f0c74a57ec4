// Supersample averaging (see sample_average.hpp).
#include "sample_average.hpp"

#include <algorithm>
#include <cstring>

#if defined(__x86_64__)
#include <tmmintrin.h>
#endif

namespace dqanim::renderer {
namespace {

/// One output row from `factor` RGBA8 rows (`stride` bytes apart) of factor·width pixels: each
/// factor × factor block averaged per channel, rounded to nearest ((Σ + n/2) / n with n = factor²,
/// exact integers), written as `channels` (3: alpha dropped, or 4) bytes per pixel.
template <int kChannels, int kFactor>
void averageRowFixed(const std::uint8_t* in, std::size_t stride, int width, std::uint8_t* out) {
  constexpr unsigned kCount = kFactor * kFactor;
  for (int x = 0; x < width; ++x) {
    const std::uint8_t* block = in + static_cast<std::size_t>(x) * kFactor * 4;
    for (int c = 0; c < kChannels; ++c) {
      unsigned sum = kCount / 2;
      for (int j = 0; j < kFactor; ++j) {
        for (int i = 0; i < kFactor; ++i) sum += block[j * stride + i * 4 + c];
      }
      out[static_cast<std::size_t>(x) * kChannels + c] = static_cast<std::uint8_t>(sum / kCount);
    }
  }
}

/// averageRowFixed() for factor 2, faster: vertical pair sums into 16 bits first (vectorizes).
template <int kChannels>
void averageRow2(const std::uint8_t* in, std::size_t stride, int width, std::uint8_t* out) {
  constexpr int kChunk = 64;
  std::uint16_t sums[kChunk * 8];
  for (int x0 = 0; x0 < width; x0 += kChunk) {
    const int n = std::min(kChunk, width - x0);
    const std::uint8_t* a = in + static_cast<std::size_t>(x0) * 8;
    const std::uint8_t* b = a + stride;
    for (int i = 0; i < n * 8; ++i) sums[i] = static_cast<std::uint16_t>(a[i] + b[i]);
    std::uint8_t* o = out + static_cast<std::size_t>(x0) * kChannels;
    for (int x = 0; x < n; ++x) {
      for (int c = 0; c < kChannels; ++c) {
        o[x * kChannels + c] =
            static_cast<std::uint8_t>((sums[8 * x + c] + sums[8 * x + 4 + c] + 2) >> 2);
      }
    }
  }
}

template <int kChannels>
void averageRowChannels(const std::uint8_t* in, std::size_t stride, int factor, int width,
                        std::uint8_t* out) {
  switch (factor) {
    case 1:
      if constexpr (kChannels == 4) {
        std::memcpy(out, in, static_cast<std::size_t>(width) * 4);
      } else {
        averageRowFixed<kChannels, 1>(in, stride, width, out);
      }
      return;
    case 2:
      return averageRow2<kChannels>(in, stride, width, out);
    case 3:
      return averageRowFixed<kChannels, 3>(in, stride, width, out);
    default:
      return averageRowFixed<kChannels, 4>(in, stride, width, out);
  }
}

#if defined(__x86_64__)
/// The 2 × 2 sums (16 bits per channel) of two output pixels from four RGBA pixels of rows a
/// and b: the shuffle puts the same channel of neighbouring pixels side by side (R0 R1 G0 G1 …),
/// maddubs adds those pairs.
__attribute__((target("ssse3"))) inline __m128i blockSums(const std::uint8_t* a,
                                                          const std::uint8_t* b, __m128i pair,
                                                          __m128i ones) {
  const __m128i ra = _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a)), pair);
  const __m128i rb = _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(b)), pair);
  return _mm_add_epi16(_mm_maddubs_epi16(ra, ones), _mm_maddubs_epi16(rb, ones));
}

/// averageRow2() four output pixels at a time.
template <int kChannels>
__attribute__((target("ssse3"))) void averageRow2Ssse3(const std::uint8_t* in, std::size_t stride,
                                                       int width, std::uint8_t* out) {
  const __m128i pair = _mm_setr_epi8(0, 4, 1, 5, 2, 6, 3, 7, 8, 12, 9, 13, 10, 14, 11, 15);
  const __m128i ones = _mm_set1_epi8(1);
  const __m128i two = _mm_set1_epi16(2);
  // RGBA → RGB for four pixels (the last four bytes are not stored).
  const __m128i rgb = _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
  int x = 0;
  for (; x + 4 <= width; x += 4) {
    const std::uint8_t* a = in + static_cast<std::size_t>(x) * 8;
    const std::uint8_t* b = a + stride;
    const __m128i lo = _mm_srli_epi16(_mm_add_epi16(blockSums(a, b, pair, ones), two), 2);
    const __m128i hi = _mm_srli_epi16(_mm_add_epi16(blockSums(a + 16, b + 16, pair, ones), two), 2);
    const __m128i rgba = _mm_packus_epi16(lo, hi);
    std::uint8_t* o = out + static_cast<std::size_t>(x) * kChannels;
    if constexpr (kChannels == 4) {
      _mm_storeu_si128(reinterpret_cast<__m128i*>(o), rgba);
    } else {
      alignas(16) std::uint8_t packed[16];
      _mm_store_si128(reinterpret_cast<__m128i*>(packed), _mm_shuffle_epi8(rgba, rgb));
      std::memcpy(o, packed, 12);
    }
  }
  if (x < width) {
    averageRow2<kChannels>(in + static_cast<std::size_t>(x) * 8, stride, width - x,
                           out + static_cast<std::size_t>(x) * kChannels);
  }
}

bool hasSsse3() {
  static const bool has = __builtin_cpu_supports("ssse3");
  return has;
}
#endif

}  // namespace

void averageRowPortable(const std::uint8_t* in, std::size_t stride, int factor, int width,
                        std::uint8_t* out, int channels) {
  if (channels == 4) {
    averageRowChannels<4>(in, stride, factor, width, out);
  } else {
    averageRowChannels<3>(in, stride, factor, width, out);
  }
}

void averageRow(const std::uint8_t* in, std::size_t stride, int factor, int width,
                std::uint8_t* out, int channels) {
#if defined(__x86_64__)
  if (factor == 2 && hasSsse3()) {
    if (channels == 4) return averageRow2Ssse3<4>(in, stride, width, out);
    return averageRow2Ssse3<3>(in, stride, width, out);
  }
#endif
  averageRowPortable(in, stride, factor, width, out, channels);
}

}  // namespace dqanim::renderer
