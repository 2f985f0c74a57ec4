// DejaVu Sans built into the library: the assembler's .incbin copies the font file (its path is
// DQANIM_FONT_FILE, found by image/CMakeLists.txt) into read-only data, so that text looks the same
// wherever the binary runs, whatever fonts are installed there. DQANIM_FONT_SHA256, the file's
// digest at configure time, is part of this file's preprocessed text so that a compiler cache
// never hands back an object with another font's bytes; the build also depends on the font file
// (OBJECT_DEPENDS), which the compiler's dependency scan cannot see through .incbin.
//
// DejaVu's licence (Bitstream Vera's terms) allows embedding the font in software and
// redistributing it; see /usr/share/doc/fonts-dejavu-core/copyright.
#include "embedded_font.hpp"

#ifndef DQANIM_FONT_FILE
#error "DQANIM_FONT_FILE must name the .ttf file to embed (set by image/CMakeLists.txt)"
#endif
#ifndef DQANIM_FONT_SHA256
#error "DQANIM_FONT_SHA256 must be the font file's digest (set by image/CMakeLists.txt)"
#endif

// Hidden symbols: the static library's users never see them.
__asm__(
    ".pushsection .rodata.dqanim_font, \"a\"\n"
    ".balign 16\n"
    ".hidden dqanim_font_begin\n"
    ".hidden dqanim_font_end\n"
    "dqanim_font_begin:\n"
    ".incbin \"" DQANIM_FONT_FILE
    "\"\n"
    "dqanim_font_end:\n"
    ".popsection\n");

extern "C" const std::uint8_t dqanim_font_begin[];
extern "C" const std::uint8_t dqanim_font_end[];

namespace dqanim::image::detail {

std::span<const std::uint8_t> embeddedFontBytes() {
  // The digest is referenced so that it stays in the preprocessed text (see above).
  static_assert(sizeof(DQANIM_FONT_SHA256) == 65, "DQANIM_FONT_SHA256 is a SHA-256 in hex");
  return {dqanim_font_begin, static_cast<std::size_t>(dqanim_font_end - dqanim_font_begin)};
}

}  // namespace dqanim::image::detail
