#pragma once
/// \file
/// A 64-bit fingerprint of bytes (FNV-1a), to tell whether inputs changed between two runs — not
/// for security: anyone can make two inputs with the same fingerprint on purpose.

#include <cstdint>
#include <string>
#include <string_view>

namespace dqanim {

class ContentHash {
 public:
  /// Adds `bytes`, then their length (so that "ab" + "c" and "a" + "bc" differ).
  void add(std::string_view bytes);
  /// "fnv1a64:" and 16 lowercase hex digits.
  std::string text() const;

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;  // the FNV-1a 64-bit offset basis
};

}  // namespace dqanim
