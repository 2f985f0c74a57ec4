#pragma once
/// \file
/// A fast zlib (RFC 1950/1951) compressor for rendered frames: deflate with the fixed Huffman
/// codes, whose only matches are repeats of the previous pixel (distance = bytes per pixel) and
/// of the row above (distance = the row stride). Rendered frames are mostly flat background and
/// flat-shaded faces, which these two distances capture; everything else is stored as literals.
/// About 5× faster than zlib's level 1 on a 640×480 frame, for 1.5–2.5× the size
/// (docs/performance.md); any inflater reads the stream. The output depends only on the input.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace dqanim::image {

/// Compresses `data` (PNG scanlines: each row's filter byte then its pixels, `stride` bytes per
/// row, `pixel_bytes` per pixel) into a zlib stream. Row-above matches are used only when the
/// stride fits deflate's 32 KiB window. Preconditions: pixel_bytes ≥ 1, stride ≥ 1.
std::vector<std::uint8_t> runDeflate(std::span<const std::uint8_t> data, std::size_t pixel_bytes,
                                     std::size_t stride);

}  // namespace dqanim::image
