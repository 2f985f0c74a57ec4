#pragma once
/// \file
/// Parsing of the plain decimal numbers in option values such as `--frames 10:20` and `--size
/// 640x480` (the command line's, and a golden manifest's `--size`; scene files hold JSON numbers).
/// Internal: the scene module's parseImageSize() and the command line use it.

#include <charconv>
#include <cstdint>
#include <string_view>

namespace dqanim::scene {

/// Parses `text` as a non-negative decimal integer of digits only: false for empty text, signs,
/// spaces, anything else, or more than 18 digits (so the value always fits, below 10^18).
inline bool parseDecimalDigits(std::string_view text, std::int64_t& value) {
  if (text.empty() || text.size() > 18) return false;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
  }
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace dqanim::scene
