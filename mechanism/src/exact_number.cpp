// Numbers of the inputs as exact rationals (see exact_number.hpp).
#include "dqanim/mechanism/exact_number.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "dqanim/common/number_format.hpp"
#include "dqanim/common/number_text.hpp"

namespace dqanim::mechanism {

using nlohmann::ordered_json;

std::string rationalText(const mpq_class& x) { return x.get_str(); }

mpq_class exactNumber(const std::string& text, double value) {
  std::string s = text;
  s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); }),
          s.end());
  if (!s.empty() && s.front() == '+') s.erase(0, 1);
  const std::size_t slash = s.find('/');
  if (slash != std::string::npos) {
    const auto p = parseIntegerText(std::string_view(s).substr(0, slash));
    const auto q = parseIntegerText(std::string_view(s).substr(slash + 1));
    if (p && q && *q != 0) {
      mpq_class r(mpz_class(std::to_string(*p), 10), mpz_class(std::to_string(*q), 10));
      r.canonicalize();
      return r;
    }
    return mpq_class(value);
  }
  // [-] digits [. digits] [e [±] digits]: mantissa digits as an integer times 10^(exponent −
  // number of fraction digits).
  std::size_t i = 0;
  const bool negative = i < s.size() && s[i] == '-';
  if (negative) ++i;
  std::string digits;
  long long exponent = 0;
  bool any_digit = false;
  for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i, any_digit = true)
    digits += s[i];
  if (i < s.size() && s[i] == '.') {
    for (++i; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) {
      digits += s[i];
      --exponent;
      any_digit = true;
    }
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    const std::optional<std::int64_t> e = parseIntegerText(std::string_view(s).substr(i + 1));
    if (!e || *e > 1000 || *e < -1000) return mpq_class(value);
    exponent += *e;
    i = s.size();
  }
  if (!any_digit || i != s.size() || exponent > 2000 || exponent < -2000) return mpq_class(value);
  // Base 10 explicitly: GMP's default (base 0) would read "025" as octal.
  mpz_class mantissa(digits.empty() ? std::string("0") : digits, 10), power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10,
                static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
  mpq_class r = exponent < 0 ? mpq_class(mantissa, power) : mpq_class(mantissa * power);
  r.canonicalize();
  return negative ? mpq_class(-r) : r;
}

mpq_class exactJsonNumber(const ordered_json& x) {
  if (x.is_number_unsigned()) return mpq_class(std::to_string(x.get<std::uint64_t>()), 10);
  if (x.is_number_integer()) return mpq_class(std::to_string(x.get<std::int64_t>()), 10);
  const double d = x.get<double>();
  return exactNumber(formatShortest(d), d);
}

std::optional<mpq_class> exactJsonValue(const ordered_json& x) {
  if (x.is_number()) {
    if (!std::isfinite(x.get<double>())) return std::nullopt;
    return exactJsonNumber(x);
  }
  if (!x.is_string()) return std::nullopt;
  const Result<double> value = parseNumberText(x.get<std::string>());
  if (!value) return std::nullopt;
  return exactNumber(x.get<std::string>(), *value);
}

}  // namespace dqanim::mechanism
