// FNV-1a fingerprints and SHA-256 (see content_hash.hpp).
#include "dqanim/common/content_hash.hpp"

#include <algorithm>
#include <cstdio>

#if defined(__x86_64__)
#include <cpuid.h>
#include <immintrin.h>
#endif

namespace dqanim {

void ContentHash::add(std::string_view bytes) {
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;  // the FNV-1a 64-bit prime
  for (const char c : bytes) {
    state_ ^= static_cast<unsigned char>(c);
    state_ *= kPrime;
  }
  for (std::uint64_t length = bytes.size(), k = 0; k < 8; ++k, length >>= 8) {
    state_ ^= length & 0xffU;
    state_ *= kPrime;
  }
}

std::string ContentHash::text() const {
  char digits[17];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(state_));
  return std::string("fnv1a64:") + digits;
}

}  // namespace dqanim

// SHA-256, FIPS 180-4 (section numbers below are the standard's).
namespace dqanim {
namespace {

constexpr std::uint32_t kRound[64] = {  // §4.2.2
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

constexpr std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

#if defined(__x86_64__)
/// Whether the CPU has the SHA extensions (CPUID leaf 7, EBX bit 29) and the SSSE3 and SSE4.1
/// (leaf 1, ECX bits 9 and 19) the block function below also uses.
bool hasShaExtensions() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (__get_cpuid(1, &a, &b, &c, &d) == 0 || (c & (1u << 9)) == 0 || (c & (1u << 19)) == 0) {
    return false;
  }
  return __get_cpuid_count(7, 0, &a, &b, &c, &d) != 0 && (b & (1u << 29)) != 0;
}

/// `count` 64-byte blocks into `state` with the SHA extensions: the same function as
/// Sha256::block() (the frame files of a long render are hundreds of megabytes; this is about
/// 5× faster). The state lives as ABEF and CDGH in two registers, as sha256rnds2 takes it; each
/// sha256rnds2 does two rounds, each group four, with the schedule W_t of §6.2.2 step 1 made
/// four words at a time by sha256msg1 (the σ0 part) and sha256msg2 (the σ1 part).
__attribute__((target("sha,sse4.1,ssse3"))) void blocksWithShaExtensions(std::uint32_t* state,
                                                                         const unsigned char* data,
                                                                         std::size_t count) {
  const __m128i kByteSwap = _mm_set_epi64x(0x0c0d0e0f08090a0bLL, 0x0405060700010203LL);
  __m128i tmp = _mm_shuffle_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(state)), 0xB1);
  __m128i cdgh =
      _mm_shuffle_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(state + 4)), 0x1B);
  __m128i abef = _mm_alignr_epi8(tmp, cdgh, 8);
  cdgh = _mm_blend_epi16(cdgh, tmp, 0xF0);
  for (; count > 0; --count, data += 64) {
    const __m128i abef_before = abef, cdgh_before = cdgh;
    __m128i w[4];
    for (int k = 0; k < 4; ++k) {
      w[k] = _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(data + 16 * k)),
                              kByteSwap);
    }
#pragma GCC unroll 16
    for (int g = 0; g < 16; ++g) {  // rounds 4g … 4g + 3
      __m128i& now = w[g % 4];
      __m128i msg =
          _mm_add_epi32(now, _mm_loadu_si128(reinterpret_cast<const __m128i*>(kRound + 4 * g)));
      cdgh = _mm_sha256rnds2_epu32(cdgh, abef, msg);
      if (g >= 3 && g <= 14) {
        __m128i& next = w[(g + 1) % 4];
        next = _mm_add_epi32(next, _mm_alignr_epi8(now, w[(g + 3) % 4], 4));  // + W_{t−7}
        next = _mm_sha256msg2_epu32(next, now);
      }
      msg = _mm_shuffle_epi32(msg, 0x0E);
      abef = _mm_sha256rnds2_epu32(abef, cdgh, msg);
      if (g >= 1 && g <= 12) w[(g + 3) % 4] = _mm_sha256msg1_epu32(w[(g + 3) % 4], now);
    }
    abef = _mm_add_epi32(abef, abef_before);
    cdgh = _mm_add_epi32(cdgh, cdgh_before);
  }
  tmp = _mm_shuffle_epi32(abef, 0x1B);
  cdgh = _mm_shuffle_epi32(cdgh, 0xB1);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(state), _mm_blend_epi16(tmp, cdgh, 0xF0));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(state + 4), _mm_alignr_epi8(cdgh, tmp, 8));
}

const bool kShaExtensions = hasShaExtensions();
#endif

}  // namespace

void Sha256::blocks(const unsigned char* data, std::size_t count) {
#if defined(__x86_64__)
  if (kShaExtensions && !portable_) return blocksWithShaExtensions(state_.data(), data, count);
#endif
  for (; count > 0; --count, data += 64) block(data);
}

void Sha256::block(const unsigned char* data) {
  // The message schedule W (§6.2.2 step 1): 16 big-endian words, then
  // W_t = σ1(W_{t−2}) + W_{t−7} + σ0(W_{t−15}) + W_{t−16}.
  std::uint32_t w[64];
  for (int t = 0; t < 16; ++t) {
    w[t] = std::uint32_t{data[4 * t]} << 24 | std::uint32_t{data[4 * t + 1]} << 16 |
           std::uint32_t{data[4 * t + 2]} << 8 | std::uint32_t{data[4 * t + 3]};
  }
  for (int t = 16; t < 64; ++t) {
    const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
    const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
    w[t] = s1 + w[t - 7] + s0 + w[t - 16];
  }
  std::uint32_t a = state_[0], b = state_[1], c = state_[2], d = state_[3];
  std::uint32_t e = state_[4], f = state_[5], g = state_[6], h = state_[7];
  for (int t = 0; t < 64; ++t) {
    // T1 = h + Σ1(e) + Ch(e, f, g) + K_t + W_t;  T2 = Σ0(a) + Maj(a, b, c)  (§6.2.2 step 3)
    const std::uint32_t t1 =
        h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + kRound[t] + w[t];
    const std::uint32_t t2 =
        (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
    h = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  state_[0] += a, state_[1] += b, state_[2] += c, state_[3] += d;
  state_[4] += e, state_[5] += f, state_[6] += g, state_[7] += h;
}

void Sha256::add(std::string_view bytes) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t size = bytes.size();
  length_ += size;
  if (buffered_ > 0) {
    const std::size_t take = std::min(size, buffer_.size() - buffered_);
    std::copy_n(data, take, buffer_.data() + buffered_);
    buffered_ += take, data += take, size -= take;
    if (buffered_ < buffer_.size()) return;
    blocks(buffer_.data(), 1);
    buffered_ = 0;
  }
  blocks(data, size / 64);
  data += size / 64 * 64;
  size %= 64;
  std::copy_n(data, size, buffer_.data());
  buffered_ = size;
}

std::string Sha256::hex() {
  // Padding (§5.1.1): a 1 bit, zeros up to 56 mod 64 bytes, the length in bits (64-bit BE).
  const std::uint64_t bits = length_ * 8;
  unsigned char tail[72] = {0x80};
  const std::size_t zeros = (buffered_ < 56 ? 56 : 120) - buffered_;
  for (int k = 0; k < 8; ++k) tail[zeros + k] = static_cast<unsigned char>(bits >> (56 - 8 * k));
  add(std::string_view(reinterpret_cast<const char*>(tail), zeros + 8));
  char digits[65];
  for (int k = 0; k < 8; ++k) {
    std::snprintf(digits + 8 * k, 9, "%08x", static_cast<unsigned>(state_[k]));
  }
  return std::string(digits, 64);
}

std::string sha256Hex(std::string_view bytes) {
  Sha256 sha;
  sha.add(bytes);
  return sha.hex();
}

}  // namespace dqanim
