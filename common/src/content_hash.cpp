// FNV-1a fingerprints (see content_hash.hpp).
#include "dqanim/common/content_hash.hpp"

#include <cstdio>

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
