#pragma once
/// \file
/// Fingerprints of bytes. ContentHash: 64-bit FNV-1a, to tell whether inputs changed between two
/// runs — not for security: anyone can make two inputs with the same fingerprint on purpose.
/// Sha256: SHA-256 (FIPS 180-4), for a file that must be the same bytes as when it was written
/// (the frames of a render, render_manifest.hpp): a damaged or replaced file does not match.

#include <array>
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

/// SHA-256 of a byte stream given in pieces: sha256("abc") is "ba7816bf…f20015ad" (FIPS 180-4,
/// appendix B.1), whatever the pieces. With the x86 SHA extensions when the CPU has them (about
/// 1.5 GB/s on one core), else portable C++ (about 0.25 GB/s): the same digests.
class Sha256 {
 public:
  /// portable = true: the portable code even where the CPU has the SHA extensions (for the tests
  /// that hold both to the same digests).
  explicit Sha256(bool portable = false) : portable_(portable) {}
  /// Appends `bytes` to the stream. Precondition: hex() was not called yet.
  void add(std::string_view bytes);
  /// The digest of the stream as 64 lowercase hex digits; ends the stream (pads it, §5.1.1).
  std::string hex();

 private:
  void block(const unsigned char* data);                      ///< one 64-byte block, §6.2.2
  void blocks(const unsigned char* data, std::size_t count);  ///< `count` blocks, fastest way

  std::array<std::uint32_t, 8> state_{0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                      0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};  // §5.3.3
  std::array<unsigned char, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  // bytes added
  bool portable_ = false;
};

/// Sha256 of `bytes` in one call.
std::string sha256Hex(std::string_view bytes);

}  // namespace dqanim
