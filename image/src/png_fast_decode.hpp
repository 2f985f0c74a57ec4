#pragma once
/// \file
/// Private to image/: the fast path of decodePng() for the files dqanim itself writes — 8-bit RGB
/// or RGBA, not interlaced, no tRNS and no chunk but IHDR, IDAT and IEND. The pixel data is
/// inflated with libdeflate in one call (4× zlib's speed on a 1920×1080 frame: 1.5 against
/// 6.3 ms) and unfiltered in place. Anything else, and any irregularity at all (a CRC, a chunk
/// order, a zlib stream that does not exactly fill the image, a filter type), makes it decline,
/// and decodePng() decodes with libspng, whose checks and messages stay the only ones.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace dqanim::image::detail {

/// The decoded pixels (width · height · channels bytes, rows top to bottom) of the PNG file
/// `bytes`, whose header libspng has already read and judged: `channels` 3 (colour type 2) or 4
/// (colour type 6), bit depth 8, no interlacing. nullopt: not decoded here (see the file comment).
/// `reserve` reserves a buffer (decodePng()'s huge-page reservation).
std::optional<std::vector<std::uint8_t>> decodePngFast(
    std::span<const std::uint8_t> bytes, std::uint32_t width, std::uint32_t height, int channels,
    void (*reserve)(std::vector<std::uint8_t>&, std::size_t));

}  // namespace dqanim::image::detail
