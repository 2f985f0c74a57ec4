// Numbers typed as text (see number_text.hpp).
#include "dqanim/common/number_text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace dqanim {

std::optional<std::int64_t> parseIntegerText(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

Result<double> parseNumberText(const std::string& text) {
  const auto fail = [&]() {
    return Error{"\"" + text +
                 "\" is not a number (expected e.g. 2, \"-3/7\", \"0.25\" or \"1e-3\")"};
  };
  std::string s = text;
  s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); }),
          s.end());
  if (s.empty()) return fail();
  const std::size_t slash = s.find('/');
  if (slash != std::string::npos) {
    const auto p = parseIntegerText(std::string_view(s).substr(0, slash));
    const auto q = parseIntegerText(std::string_view(s).substr(slash + 1));
    if (!p || !q) return fail();
    if (*q == 0) return Error{"\"" + text + "\" divides by zero"};
    // One correctly rounded division (exact operands up to 2^53).
    return static_cast<double>(*p) / static_cast<double>(*q);
  }
  std::string_view v(s);
  if (v.front() == '+') v.remove_prefix(1);
  double x = 0.0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(x)) return fail();
  return x;
}

}  // namespace dqanim
