#pragma once
/// \file
/// Numbers typed as text where a JSON number cannot say what the user means: fractions such as
/// "-3/7" (the input of `dqanim factor`, the poses of `dqanim design`), integers and decimals.
/// The exact rational each text spells is read by the command line (cli/factor_io.hpp,
/// exactNumber()); this gives its nearest double and says why a text is no number.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "dqanim/common/result.hpp"

namespace dqanim {

/// A decimal integer with an optional sign ("12", "-3", "+7"), nothing else; std::nullopt for
/// anything else and for values beyond int64.
std::optional<std::int64_t> parseIntegerText(std::string_view text);

/// The double a number text spells, whitespace ignored: "p/q" (two integers, one correctly
/// rounded division, exact up to 2⁵³), an integer, or a decimal with optional exponent ("0.25",
/// "1e-3"). An Error reading "\"TEXT\" is not a number (expected e.g. 2, \"-3/7\", \"0.25\" or
/// \"1e-3\")", or "\"TEXT\" divides by zero"; the caller prefixes the location.
Result<double> parseNumberText(const std::string& text);

}  // namespace dqanim
