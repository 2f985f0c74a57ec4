#pragma once
/// \file
/// Numbers of the factorization and design inputs as exact rationals (GMP's mpq_class): what a
/// number string ("-3/7", "0.25", "1e-3") or a JSON number spells, as a user wrote it, and the
/// text of a rational in the outputs.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "dqanim/kinematics/exact/rational.hpp"

namespace dqanim::mechanism {

/// The exact rational a number string spells that parseNumberText() (common/number_text.hpp)
/// accepted: "p/q" and integers exactly, decimals with an optional exponent as a decimal
/// fraction; anything else (and exponents beyond ±1000) as the exact value of the double
/// parseNumberText() gives, `value`.
mpq_class exactNumber(const std::string& text, double value);

/// The exact rational of a JSON number: integers exactly, others by their shortest round-trip
/// decimal (0.1 is 1/10, as a user typed it). Precondition: finite.
mpq_class exactJsonNumber(const nlohmann::ordered_json& x);

/// The exact rational of a JSON number or of a number string ("-3/7", "0.25"); std::nullopt for
/// anything else (a non-finite number, another type, a string that is no number).
std::optional<mpq_class> exactJsonValue(const nlohmann::ordered_json& x);

/// "p/q" in lowest terms, "p" for an integer (GMP's canonical form): every exact number of the
/// JSON and text outputs.
std::string rationalText(const mpq_class& x);

}  // namespace dqanim::mechanism
