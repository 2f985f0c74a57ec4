#pragma once
/// \file
/// Numbers as text, for every message and text output of dqanim: the exact form (the shortest
/// digits that read back as the same double) and the rounded form (a number of significant
/// digits, like printf's %g).
///
/// JSON files are written by nlohmann::json, whose numbers are the same shortest round-trip
/// digits in the same layout (formatShortest() mirrors it, so a number in a message reads as in
/// the JSON output) and which writes NaN and ±∞ as null, JSON having neither.

#include <cstdint>
#include <string>
#include <string_view>

namespace dqanim {

/// The shortest decimal text that reads back as exactly x (std::to_chars' round-trip digits).
///
/// Layout: an integral |x| < 2⁵³ as an integer ("2", "-7", "0" for ±0); otherwise, with the
/// digits d₁d₂…d_k and the decimal exponent e of x = d₁.d₂…d_k · 10^e, plain decimals for
/// −5 < e < 15 ("0.25", "123.5", "0.0001") and d₁.d₂…d_k e±XX with at least two exponent digits
/// beyond ("1e-05", "1.5e+20") — nlohmann::json's layout, so that messages show numbers as the
/// JSON output does. Not finite: "NaN", "infinity", "-infinity" (the words of the scene-format
/// documentation).
std::string formatShortest(double x);

/// x rounded to `digits` significant digits with trailing zeros dropped, exactly printf's
/// "%.*g" (and std::ostream's default output at that precision): formatSignificant(2.0 / 3, 3)
/// is "0.667", formatSignificant(1234567, 3) "1.23e+06", formatSignificant(0.5, 6) "0.5"; NaN and
/// ±∞ are "nan", "inf", "-inf". For figures a reader compares (errors, measures, tolerances),
/// where all digits of a double would be noise. Precondition: 1 ≤ digits ≤ 17 (asserted).
std::string formatSignificant(double x, int digits);

/// x with exactly `decimals` digits after the point ("1.25", "0.050", "3" for 0 decimals), rounded
/// to nearest (std::to_chars, so whatever the C locale says); a result that rounds to zero is
/// written without a minus sign ("0.00" for -0.001). For values shown on a scale, such as a frame
/// label's times. Not finite: as formatShortest(). Precondition: 0 ≤ decimals ≤ 17 (asserted).
std::string formatFixed(double x, int decimals);

/// "1 frame", "3 frames", "0 frames": `count` and the noun in the number it needs. `plural`
/// defaults to `singular` + "s" ("bodies" must be given).
std::string countText(std::uint64_t count, std::string_view singular, std::string_view plural = {});

/// A size in bytes for messages: in the largest binary unit that divides it ("2 GiB", "64 MiB",
/// "16 KiB"), else with one decimal in GiB or MiB ("3.7 GiB"), else in bytes ("1000 bytes").
std::string formatByteSize(std::uint64_t bytes);

/// An image size for messages and reports: WIDTH, the multiplication sign U+00D7, HEIGHT
/// ("640×480"). `times` replaces the sign where the text is typed or read back, like the "x" of
/// `--size 640x480` and of a render manifest's size line: formatImageSize(640, 480, "x") is
/// "640x480".
std::string formatImageSize(int width, int height, std::string_view times = "×");

}  // namespace dqanim
