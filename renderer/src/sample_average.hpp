#pragma once
/// \file
/// Averaging supersamples: the CPU half of 2 × 2 (and 3 × 3, 4 × 4) supersampling, run on each
/// band of rows the renderer reads back (renderer.cpp, Renderer::Impl::readBand()).

#include <cstddef>
#include <cstdint>

namespace dqanim::renderer {

/// One output row from `factor` RGBA8 rows (`stride` bytes apart) of factor·width pixels: each
/// factor × factor block averaged per channel, rounded to nearest ((Σ + n/2) / n with n = factor²,
/// exact integers), written as `channels` (3: alpha dropped, or 4) bytes per pixel. Factor 1 to 4.
/// Factor 2 uses SSSE3 where the processor has it (3.6× faster than the portable code on a
/// band of 640 × 102 output pixels); every path gives the same bytes (tests/renderer).
void averageRow(const std::uint8_t* in, std::size_t stride, int factor, int width,
                std::uint8_t* out, int channels);

/// averageRow() without the SSSE3 path (the reference the tests compare it with).
void averageRowPortable(const std::uint8_t* in, std::size_t stride, int factor, int width,
                        std::uint8_t* out, int channels);

}  // namespace dqanim::renderer
