#pragma once
/// \file
/// PNG encoding and decoding (libspng + zlib) for dqanim::image::Image.
///
/// Encoding writes as many channels as the Image has (1 → greyscale, 3 → RGB, 4 → RGBA), 8 bits
/// per channel, no interlacing, and no ancillary chunks (no time stamp, no gamma): the same Image
/// and options always give the same bytes with the same zlib. The default settings were chosen by
/// measurement (tests/benchmarks/png_benchmark.cpp, numbers in docs/diff.md): on a render-like
/// 640×480 RGB frame, zlib level 3 without row filters and the default strategy was the fastest
/// of 60 combinations (levels 1, 2, 3, 6 × 5 filters × 3 strategies), 11–16× faster than
/// libspng's defaults (level 6, adaptive filter, Z_FILTERED) for 1.34× the size.
///
/// Decoding accepts every PNG colour type and bit depth and converts to 8 bits per channel:
///   greyscale (1, 2, 4, 8, 16 bit)    → 1 channel (16 bit: the high byte; low depths scaled
///                                        to 0–255)
///   greyscale + alpha (8, 16 bit)     → 4 channels (grey replicated into R, G and B)
///   RGB (8, 16 bit)                   → 3 channels
///   palette (1, 2, 4, 8 bit)          → 3 channels, or 4 when the file has a tRNS chunk
///   RGBA (8, 16 bit)                  → 4 channels
///   greyscale or RGB with tRNS        → 4 channels (the tRNS colour becomes alpha 0)
/// Interlaced (Adam7) files are de-interlaced. Gamma, colour profiles and other ancillary chunks
/// are ignored (pixels are taken as stored).
///
/// The decoder is meant to survive any byte string (it will be fuzzed): it refuses images wider
/// or taller than kMaxPngSide or with more pixels than the policy's `png_pixels`, and images whose pixel
/// data could not possibly fit in the file (deflate expands at most ~1032:1), before allocating
/// the pixel buffer; CRCs and the zlib checksum are verified; a file that ends before IEND is
/// refused as truncated.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::image {

/// Largest width or height the decoder accepts (and the encoder writes).
inline constexpr int kMaxPngSide = 32768;
/// Largest number of pixels (width × height) the decoder accepts by default: the resource
/// policy's `png_pixels` (dqanim/policy/policy.hpp), 2^28, i.e. at most 1 GiB of RGBA pixels. A
/// Policy passed to the functions below may raise or lower it.
inline constexpr std::uint64_t kMaxPngPixels = policy::defaultLimit(policy::Limit::kPngPixels);

/// The PNG row filter the encoder applies (PNG specification §9). kAdaptive lets the encoder pick
/// the filter per row (libspng's heuristic: smallest sum of absolute differences), which is
/// slower.
enum class PngFilter { kNone, kSub, kUp, kAverage, kPaeth, kAdaptive };

/// The zlib strategy (zlib.h deflateInit2): kDefault (Z_DEFAULT_STRATEGY), kFiltered
/// (Z_FILTERED), kRle (Z_RLE: matches only at distance 1, i.e. runs; fast and good on filtered
/// rendered images with flat areas).
enum class PngZlibStrategy { kDefault, kFiltered, kRle };

/// Which compressor writes the pixel data: zlib (with the level, filter and strategy below), or
/// runDeflate() (dqanim/image/run_deflate.hpp: only pixel and row repeats, fixed codes, no row
/// filter; the three settings below are ignored): several times faster on rendered frames, for
/// larger files.
enum class PngCompressor { kZlib, kRuns };

struct PngEncodeOptions {
  PngCompressor compressor = PngCompressor::kZlib;
  int compression_level = 3;            ///< zlib level 0 (store) … 9 (smallest, slowest)
  PngFilter filter = PngFilter::kNone;  ///< row filter (measured: see above)
  PngZlibStrategy strategy = PngZlibStrategy::kDefault;  ///< zlib strategy
};

/// Encodes `image` as a PNG file in memory.
///
/// Channels: 1 → greyscale, 3 → RGB, 4 → RGBA, 8 bits each; rows top to bottom. Deterministic:
/// no time stamp or other metadata is written.
/// Errors: an Image that is inconsistent (width or height ≤ 0 or > kMaxPngSide, channels not 1,
/// 3 or 4, pixels.size() != width × height × channels), a compression level outside 0–9, or a
/// failure inside libspng (out of memory).
Result<std::vector<std::uint8_t>> encodePng(const Image& image, const PngEncodeOptions& = {});

/// Decodes a PNG file held in memory; the channel mapping is in the file comment above.
///
/// `name_for_messages` (usually the file's path) starts every error message, e.g.
/// "golden/a.png: the file is truncated (it ends inside the IDAT chunk)".
/// Errors: empty input, not a PNG (wrong signature), truncated, bad CRC or zlib checksum, invalid
/// header or chunk, dimensions beyond kMaxPngSide or the policy's `png_pixels` (kind kBadInput:
/// "NAME: W×H is N pixels, above the limit of L (png_pixels); raise it …"), pixel data larger
/// than the file could hold. Never crashes and never allocates more than a small multiple of the
/// pixel buffer a valid file of that size could need.
/// Speed: 8-bit RGB/RGBA files without interlacing and with no chunk but IHDR, IDAT and IEND (the
/// files dqanim writes) are inflated by libdeflate in one call and unfiltered in place, ~4× faster
/// than libspng's zlib; every other file, and any such file with an irregularity, is decoded by
/// libspng (same pixels, and its errors are the only ones).
Result<Image> decodePng(std::span<const std::uint8_t> bytes, std::string_view name_for_messages,
                        const policy::Policy& policy = {});

/// What decodePng() would make of a file, known from its chunks before the image data: the size
/// and the channels of the Image (the table above).
struct PngInfo {
  int width = 0;
  int height = 0;
  int channels = 0;
  /// The bytes of the decoded Image: width × height × channels.
  std::uint64_t imageBytes() const {
    return std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(channels);
  }
};

/// The PngInfo of a PNG file held in memory, allocating nothing for its pixels. Errors: those of
/// decodePng() that its header and the chunks before the image data show.
Result<PngInfo> inspectPng(std::span<const std::uint8_t> bytes, std::string_view name_for_messages,
                           const policy::Policy& policy = {});

/// A PNG file read into memory but not decoded, with what decoding it gives: a caller judges the
/// memory of several images (image_compare.hpp) before decoding any.
struct PngFile {
  std::filesystem::path path;
  std::string bytes;
  PngInfo info;
};

/// Reads the PNG file at `path` with readFileBounded() (at most 2 GiB) and inspects it
/// (inspectPng()). Errors as readPng().
Result<PngFile> openPng(const std::filesystem::path& path, const policy::Policy& policy = {});
/// Decodes an opened file (decodePng() of its bytes, named by its path).
Result<Image> decodePng(const PngFile& file, const policy::Policy& policy = {});

/// Reads the PNG file at `path` with readFileBounded() (at most 2 GiB) and decodes it (see
/// decodePng). Errors name the path: readFileBounded()'s (missing, unreadable, a directory, not a
/// regular file, larger than 2 GiB) or any decodePng error.
Result<Image> readPng(const std::filesystem::path& path, const policy::Policy& policy = {});

/// Encodes `image` (see encodePng) and writes it to `path` atomically (see writeFileAtomically:
/// temporary file + rename, no partial file on error).
Result<void> writePng(const std::filesystem::path& path, const Image& image,
                      const PngEncodeOptions& = {});

}  // namespace dqanim::image
