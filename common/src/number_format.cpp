// Numbers as text (see number_format.hpp).
#include "dqanim/common/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "dqanim/common/assert.hpp"

namespace dqanim {

std::string formatShortest(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "infinity" : "-infinity";
  // Integral values as integers ("2", not "2.0"); below 2⁵³ the conversion is exact.
  if (x == std::floor(x) && std::abs(x) < 9007199254740992.0) {
    return std::to_string(static_cast<long long>(x));
  }
  // The shortest round-trip digits, as "-d.ddde±XX".
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::scientific);
  DQANIM_ASSERT(result.ec == std::errc(), "dqanim::formatShortest(): std::to_chars failed");
  std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  std::string out;
  if (text.front() == '-') {
    out += '-';
    text.remove_prefix(1);
  }
  const std::size_t e_at = text.find('e');
  std::string digits(text.substr(0, e_at));
  if (digits.size() > 1) digits.erase(1, 1);  // the decimal point after the first digit
  std::string_view exponent_text = text.substr(e_at + 1);
  if (exponent_text.front() == '+') exponent_text.remove_prefix(1);
  int exponent = 0;
  std::from_chars(exponent_text.data(), exponent_text.data() + exponent_text.size(), exponent);
  // x = 0.d₁d₂…d_k · 10^point: the decimal point sits `point` digits into the digits.
  const int point = exponent + 1;
  const auto k = static_cast<int>(digits.size());
  if (point > 0 && point <= 15) {
    // Non-integral, so the point falls inside the digits (point < k): "123.5".
    out += digits.substr(0, static_cast<std::size_t>(point));
    out += '.';
    out += digits.substr(static_cast<std::size_t>(point));
  } else if (point > -4 && point <= 0) {
    out += "0.";  // "0.0001"
    out.append(static_cast<std::size_t>(-point), '0');
    out += digits;
  } else {
    out += digits[0];  // "1.5e+20", "1e-05"
    if (k > 1) out.append(".").append(digits, 1);
    out += exponent < 0 ? "e-" : "e+";
    const int magnitude = std::abs(exponent);
    if (magnitude < 10) out += '0';
    out += std::to_string(magnitude);
  }
  return out;
}

std::string formatFixed(double x, int decimals) {
  DQANIM_ASSERT(decimals >= 0 && decimals <= 17,
                "dqanim::formatFixed(): decimals must be in [0, 17]");
  if (!std::isfinite(x)) return formatShortest(x);
  // 1e308 with 17 decimals needs 309 + 1 + 17 characters.
  char buffer[400];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed, decimals);
  DQANIM_ASSERT(result.ec == std::errc(), "dqanim::formatFixed(): std::to_chars failed");
  std::string out(buffer, static_cast<std::size_t>(result.ptr - buffer));
  // "-0.00": a negative number that rounds to zero reads as zero.
  if (out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos) out.erase(0, 1);
  return out;
}

std::string formatSignificant(double x, int digits) {
  DQANIM_ASSERT(digits >= 1 && digits <= 17,
                "dqanim::formatSignificant(): digits is not in [1, 17]");
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

std::string countText(std::uint64_t count, std::string_view singular, std::string_view plural) {
  std::string out = std::to_string(count) + " ";
  if (count == 1) return out.append(singular);
  return plural.empty() ? out.append(singular).append("s") : out.append(plural);
}

std::string formatByteSize(std::uint64_t bytes) {
  static constexpr const char* kUnits[] = {"GiB", "MiB", "KiB"};
  for (int u = 0; u < 3; ++u) {
    const std::uint64_t unit = std::uint64_t{1} << (10 * (3 - u));
    if (bytes >= unit && bytes % unit == 0) return std::to_string(bytes / unit) + " " + kUnits[u];
  }
  for (int u = 0; u < 2; ++u) {
    const std::uint64_t unit = std::uint64_t{1} << (10 * (3 - u));
    if (bytes >= unit) {
      char text[32];
      std::snprintf(text, sizeof text, "%.1f %s", static_cast<double>(bytes) / unit, kUnits[u]);
      return text;
    }
  }
  return std::to_string(bytes) + " bytes";
}

std::string formatImageSize(int width, int height, std::string_view times) {
  return std::to_string(width).append(times).append(std::to_string(height));
}

}  // namespace dqanim
