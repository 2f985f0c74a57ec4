#pragma once
// The bytes of the font built into the library (embedded_font.cpp), for Font::dejaVuSans().
#include <cstdint>
#include <span>

namespace dqanim::image::detail {

/// DejaVu Sans's .ttf file as it was when the library was built.
std::span<const std::uint8_t> embeddedFontBytes();

}  // namespace dqanim::image::detail
