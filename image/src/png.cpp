#include "dqanim/image/png.hpp"

#include <libdeflate.h>
#include <spng.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/huge_pages.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/image/run_deflate.hpp"
#include "png_fast_decode.hpp"

namespace dqanim::image {
namespace {

/// Owns a libspng context.
struct SpngContextDeleter {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using SpngContext = std::unique_ptr<spng_ctx, SpngContextDeleter>;

/// Memory libspng may spend on ancillary chunks (text, ICC profiles, EXIF), including what
/// compressed text chunks inflate to: a cap against decompression bombs. Rendered frames carry
/// none; real-world files carry a few kilobytes.
constexpr std::size_t kMaxAncillaryChunkMemory = std::size_t{64} << 20;

/// deflate cannot expand data by more than about 1032:1 (a 258-byte match costs at least two
/// bits); a little slack on top. Used to refuse headers that promise more pixels than the file
/// could hold, before allocating for them.
constexpr std::uint64_t kMaxDeflateRatio = 1100;

/// The largest PNG file read, in bytes: above what kMaxPngPixels of the worst compressible
/// content need, so that only a wrong path to some huge file is refused for its size.
constexpr std::uintmax_t kMaxPngFileBytes = std::uintmax_t{1} << 31;

int spngFilterChoice(PngFilter filter) {
  switch (filter) {
    case PngFilter::kNone:
      return SPNG_FILTER_CHOICE_NONE;
    case PngFilter::kSub:
      return SPNG_FILTER_CHOICE_SUB;
    case PngFilter::kUp:
      return SPNG_FILTER_CHOICE_UP;
    case PngFilter::kAverage:
      return SPNG_FILTER_CHOICE_AVG;
    case PngFilter::kPaeth:
      return SPNG_FILTER_CHOICE_PAETH;
    case PngFilter::kAdaptive:
      return SPNG_FILTER_CHOICE_ALL;
  }
  return SPNG_FILTER_CHOICE_ALL;
}

int zlibStrategy(PngZlibStrategy strategy) {
  switch (strategy) {
    case PngZlibStrategy::kDefault:
      return Z_DEFAULT_STRATEGY;
    case PngZlibStrategy::kFiltered:
      return Z_FILTERED;
    case PngZlibStrategy::kRle:
      return Z_RLE;
  }
  return Z_DEFAULT_STRATEGY;
}

/// libspng's stream callback for the encoder: appends to a byte vector.
int appendToVector(spng_ctx*, void* user, void* source, std::size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(user);
  const auto* begin = static_cast<const std::uint8_t*>(source);
  out->insert(out->end(), begin, begin + length);
  return 0;
}

std::string spngText(int code) { return spng_strerror(code); }

/// Reads the big-endian IHDR width and height straight from the bytes (for messages only).
bool peekIhdrSize(std::span<const std::uint8_t> bytes, std::uint32_t& width,
                  std::uint32_t& height) {
  if (bytes.size() < 24) return false;
  auto u32 = [&](std::size_t at) {
    return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
           (std::uint32_t{bytes[at + 2]} << 8) | std::uint32_t{bytes[at + 3]};
  };
  width = u32(16);
  height = u32(20);
  return true;
}

/// Turns a libspng decoder error into a sentence naming the file.
Error decodeError(std::string_view name, int code, std::span<const std::uint8_t> bytes) {
  const std::string prefix = std::string(name) + ": ";
  switch (code) {
    case SPNG_ESIGNATURE:
      return Error{prefix + "not a PNG file (it does not start with the PNG signature)"};
    case SPNG_IO_EOF:
    case SPNG_EOF:
      return Error{prefix + "the file is truncated (it ends after " + std::to_string(bytes.size()) +
                   " bytes, before the PNG's end marker IEND)"};
    case SPNG_EIDAT_TOO_SHORT:
      return Error{prefix + "the image data is incomplete (the IDAT stream ends early)"};
    case SPNG_ECHUNK_CRC:
      return Error{prefix + "corrupt PNG: a chunk's CRC checksum does not match its data"};
    case SPNG_EIDAT_STREAM:
    case SPNG_EZLIB:
      return Error{prefix + "corrupt PNG: the compressed image data is damaged (" + spngText(code) +
                   ")"};
    case SPNG_EUSER_WIDTH:
    case SPNG_EUSER_HEIGHT: {
      std::uint32_t width = 0, height = 0;
      std::string size;
      if (peekIhdrSize(bytes, width, height)) {
        size = " (" + std::to_string(width) + "×" + std::to_string(height) + ")";
      }
      return Error{prefix + "the image is too large" + size + ": at most " +
                   std::to_string(kMaxPngSide) + " pixels per side are accepted"};
    }
    default:
      return Error{prefix + "corrupt or unsupported PNG: " + spngText(code)};
  }
}

}  // namespace

namespace {

void putBigEndian(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int k = 3; k >= 0; --k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

/// Appends a chunk: length, type, data, CRC-32 of type and data (PNG specification §5.3).
void putChunk(std::vector<std::uint8_t>& out, const char (&type)[5],
              std::span<const std::uint8_t> data) {
  putBigEndian(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const auto crc = libdeflate_crc32(0, out.data() + type_at, 4 + data.size());
  putBigEndian(out, static_cast<std::uint32_t>(crc));
}

/// The PNG of `image` (already validated) with runDeflate() for the pixel data: signature, IHDR,
/// one IDAT, IEND; rows unfiltered (filter byte 0).
std::vector<std::uint8_t> encodeWithRuns(const Image& image, std::uint8_t color_type) {
  const std::size_t row = static_cast<std::size_t>(image.width) * image.channels;
  // Scratch memory kept per thread between frames (fresh pages cost page faults and zeroing).
  thread_local std::vector<std::uint8_t> scanline_memory;
  scanline_memory.resize((row + 1) * static_cast<std::size_t>(image.height));
  const std::span<std::uint8_t> scanlines(scanline_memory);
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* out = scanlines.data() + static_cast<std::size_t>(y) * (row + 1);
    out[0] = 0;  // filter type None
    std::memcpy(out + 1, image.pixels.data() + static_cast<std::size_t>(y) * row, row);
  }
  const std::vector<std::uint8_t> idat =
      runDeflate(scanlines, static_cast<std::size_t>(image.channels), row + 1);
  std::vector<std::uint8_t> png = {137, 80, 78, 71, 13, 10, 26, 10};
  png.reserve(idat.size() + 64);
  std::vector<std::uint8_t> ihdr;
  putBigEndian(ihdr, static_cast<std::uint32_t>(image.width));
  putBigEndian(ihdr, static_cast<std::uint32_t>(image.height));
  ihdr.insert(ihdr.end(),
              {8, color_type, 0, 0, 0});  // depth, colour type, deflate, filters, no interlace
  putChunk(png, "IHDR", ihdr);
  putChunk(png, "IDAT", idat);
  putChunk(png, "IEND", {});
  return png;
}

}  // namespace

Result<std::vector<std::uint8_t>> encodePng(const Image& image, const PngEncodeOptions& options) {
  if (image.width <= 0 || image.height <= 0 || image.width > kMaxPngSide ||
      image.height > kMaxPngSide) {
    return Error{"cannot encode a PNG of " + std::to_string(image.width) + "×" +
                 std::to_string(image.height) + " pixels: width and height must be 1 to " +
                 std::to_string(kMaxPngSide)};
  }
  std::uint8_t color_type = 0;
  switch (image.channels) {
    case 1:
      color_type = SPNG_COLOR_TYPE_GRAYSCALE;
      break;
    case 3:
      color_type = SPNG_COLOR_TYPE_TRUECOLOR;
      break;
    case 4:
      color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
      break;
    default:
      return Error{"cannot encode a PNG with " + std::to_string(image.channels) +
                   " channels: an Image has 1 (grey), 3 (RGB) or 4 (RGBA) channels"};
  }
  const std::size_t expected_bytes = Image::byteCount(image.width, image.height, image.channels);
  if (image.pixels.size() != expected_bytes) {
    return Error{"cannot encode a PNG: the Image is " + std::to_string(image.width) + "×" +
                 std::to_string(image.height) + "×" + std::to_string(image.channels) +
                 " but holds " + std::to_string(image.pixels.size()) + " bytes instead of " +
                 std::to_string(expected_bytes)};
  }
  if (options.compression_level < 0 || options.compression_level > 9) {
    return Error{"cannot encode a PNG: compression level " +
                 std::to_string(options.compression_level) + " is outside 0–9"};
  }

  if (options.compressor == PngCompressor::kRuns) return encodeWithRuns(image, color_type);

  SpngContext ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) return Error{"cannot encode a PNG: libspng could not create a context (out of memory)"};

  std::vector<std::uint8_t> out;
  // A raw image is an upper bound for a compressed one in practice; reserving a fraction of it
  // avoids most reallocations without over-committing.
  out.reserve(expected_bytes / 4 + 1024);

  int rc = spng_set_png_stream(ctx.get(), appendToVector, &out);
  if (rc == 0)
    rc = spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, options.compression_level);
  if (rc == 0)
    rc = spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, spngFilterChoice(options.filter));
  if (rc == 0) {
    rc = spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_STRATEGY, zlibStrategy(options.strategy));
  }
  spng_ihdr ihdr{};
  ihdr.width = static_cast<std::uint32_t>(image.width);
  ihdr.height = static_cast<std::uint32_t>(image.height);
  ihdr.bit_depth = 8;
  ihdr.color_type = color_type;
  ihdr.compression_method = 0;
  ihdr.filter_method = 0;
  ihdr.interlace_method = SPNG_INTERLACE_NONE;
  if (rc == 0) rc = spng_set_ihdr(ctx.get(), &ihdr);
  if (rc == 0) {
    rc = spng_encode_image(ctx.get(), image.pixels.data(), image.pixels.size(), SPNG_FMT_PNG,
                           SPNG_ENCODE_FINALIZE);
  }
  if (rc != 0) return Error{"cannot encode a PNG: " + spngText(rc)};
  return out;
}

namespace {

// The steps of decodePng(), in the order it takes them; each returns the error that ends the
// decoding, naming the file.

/// An empty file, or one that does not start with the PNG signature. Checked before libspng sees
/// the bytes, so that a short non-PNG file is called "not a PNG" rather than "truncated".
std::optional<Error> signatureProblem(std::span<const std::uint8_t> bytes, std::string_view name) {
  if (bytes.empty()) return Error{std::string(name) + ": the file is empty (0 bytes), not a PNG"};
  constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (!std::equal(bytes.begin(), bytes.begin() + std::min<std::size_t>(bytes.size(), 8),
                  kSignature)) {
    return decodeError(name, SPNG_ESIGNATURE, bytes);
  }
  return std::nullopt;
}

/// A libspng decoder over `bytes` with dqanim's limits: damaged ancillary chunks are errors,
/// sides at most kMaxPngSide, ancillary chunks at most kMaxAncillaryChunkMemory.
Result<SpngContext> openDecoder(std::span<const std::uint8_t> bytes, const std::string& prefix) {
  SpngContext ctx(spng_ctx_new(0));
  if (!ctx) return Error{prefix + "libspng could not create a context (out of memory)"};
  // Damaged ancillary chunks are errors too (libspng would silently drop them by default).
  int rc = spng_set_crc_action(ctx.get(), SPNG_CRC_ERROR, SPNG_CRC_ERROR);
  if (rc == 0) {
    rc = spng_set_image_limits(ctx.get(), static_cast<std::uint32_t>(kMaxPngSide),
                               static_cast<std::uint32_t>(kMaxPngSide));
  }
  if (rc == 0) {
    // libspng requires chunk size limit <= cache limit; neither applies to IDAT (checked with a
    // 75 MB single-IDAT file).
    rc = spng_set_chunk_limits(ctx.get(), kMaxAncillaryChunkMemory, kMaxAncillaryChunkMemory);
  }
  if (rc == 0) rc = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size());
  if (rc != 0) return Error{prefix + "libspng set-up failed: " + spngText(rc)};
  return ctx;
}

/// Samples per pixel of a PNG colour type (a palette index is one sample).
unsigned samplesPerPixel(std::uint8_t color_type) {
  switch (color_type) {
    case SPNG_COLOR_TYPE_TRUECOLOR:
      return 3;
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA:
      return 2;
    case SPNG_COLOR_TYPE_TRUECOLOR_ALPHA:
      return 4;
    default:
      return 1;
  }
}

/// Absurd sizes, refused before anything is allocated for the pixels: more than the policy's
/// `png_pixels`, or more raw bytes than deflate could have packed into the file
/// (kMaxDeflateRatio).
std::optional<Error> sizeProblem(const spng_ihdr& ihdr, std::span<const std::uint8_t> bytes,
                                 const std::string& prefix, const policy::Policy& policy) {
  const std::uint64_t pixel_count = std::uint64_t{ihdr.width} * ihdr.height;
  if (auto ok = policy.check(policy::Limit::kPngPixels, pixel_count,
                             std::to_string(ihdr.width) + "×" + std::to_string(ihdr.height));
      !ok) {
    return Error{prefix + ok.error().message, ErrorKind::kBadInput};
  }
  const std::uint64_t row_bytes =
      (std::uint64_t{ihdr.width} * samplesPerPixel(ihdr.color_type) * ihdr.bit_depth + 7) / 8;
  const std::uint64_t raw_bytes = row_bytes * ihdr.height;
  if (raw_bytes > kMaxDeflateRatio * bytes.size()) {
    return Error{prefix + "the file is truncated or corrupt: its header promises " +
                 std::to_string(ihdr.width) + "×" + std::to_string(ihdr.height) +
                 " pixels, which cannot be compressed into " + std::to_string(bytes.size()) +
                 " bytes"};
  }
  return std::nullopt;
}

/// What libspng decodes into, and how that becomes the Image's channels (the table in png.hpp).
struct DecodeFormat {
  int format = SPNG_FMT_RGB8;  ///< libspng's output format
  int channels = 3;            ///< the Image's channels
  bool collapse_grey = false;  ///< decoded as RGB8, of which one channel is kept
  bool has_trns = false;       ///< a tRNS chunk makes the image RGBA
};

/// The output format for the file's colour type, bit depth and tRNS chunk.
Result<DecodeFormat> decodeFormat(spng_ctx* ctx, const spng_ihdr& ihdr, std::string_view name,
                                  std::span<const std::uint8_t> bytes) {
  spng_trns trns{};
  const int rc = spng_get_trns(ctx, &trns);
  if (rc != 0 && rc != SPNG_ECHUNKAVAIL) return decodeError(name, rc, bytes);
  DecodeFormat f;
  f.has_trns = rc == 0;
  switch (ihdr.color_type) {
    case SPNG_COLOR_TYPE_GRAYSCALE:
      if (f.has_trns) {
        f.format = SPNG_FMT_RGBA8, f.channels = 4;
      } else if (ihdr.bit_depth <= 8) {
        f.format = SPNG_FMT_G8, f.channels = 1;
      } else {
        f.format = SPNG_FMT_RGB8, f.channels = 1, f.collapse_grey = true;
      }
      break;
    case SPNG_COLOR_TYPE_TRUECOLOR:
    case SPNG_COLOR_TYPE_INDEXED:
      if (f.has_trns) f.format = SPNG_FMT_RGBA8, f.channels = 4;
      break;
    default:  // grey + alpha, RGBA
      f.format = SPNG_FMT_RGBA8, f.channels = 4;
      break;
  }
  return f;
}

/// The decoded pixels in format `f`, after reading the file up to IEND (so that a file cut after
/// its pixel data is still refused as truncated).
Result<std::vector<std::uint8_t>> decodePixels(spng_ctx* ctx, const spng_ihdr& ihdr,
                                               const DecodeFormat& f, std::string_view name,
                                               std::span<const std::uint8_t> bytes) {
  std::size_t decoded_size = 0;
  int rc = spng_decoded_image_size(ctx, f.format, &decoded_size);
  if (rc != 0) return decodeError(name, rc, bytes);
  const std::uint64_t pixel_count = std::uint64_t{ihdr.width} * ihdr.height;
  const std::size_t decoded_channels = f.collapse_grey ? 3 : static_cast<std::size_t>(f.channels);
  if (decoded_size != pixel_count * decoded_channels) {
    return Error{std::string(name) + ": internal error: libspng reports " +
                 std::to_string(decoded_size) + " bytes for a " + std::to_string(ihdr.width) + "×" +
                 std::to_string(ihdr.height) + " image"};
  }
  std::vector<std::uint8_t> decoded;
  reserveWithHugePages(decoded, decoded_size);
  decoded.resize(decoded_size);
  rc = spng_decode_image(ctx, decoded.data(), decoded.size(), f.format,
                         f.has_trns ? SPNG_DECODE_TRNS : 0);
  if (rc != 0) return decodeError(name, rc, bytes);
  rc = spng_decode_chunks(ctx);
  if (rc != 0) return decodeError(name, rc, bytes);
  // libspng stops at IEND's type without reading its CRC; a file cut inside those last 4 bytes
  // is truncated too. IEND's chunk is always these 12 bytes (empty data, fixed CRC).
  constexpr std::uint8_t kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  if (std::search(bytes.begin(), bytes.end(), std::begin(kIend), std::end(kIend)) == bytes.end()) {
    return decodeError(name, SPNG_EOF, bytes);
  }
  return decoded;
}

}  // namespace

namespace {

/// A decoder over `bytes` that has read the chunks before the image data: the header, the sizes
/// judged, the output format chosen.
struct OpenedDecoder {
  SpngContext ctx;
  spng_ihdr ihdr{};
  DecodeFormat format;
};

Result<OpenedDecoder> openAndJudge(std::span<const std::uint8_t> bytes, std::string_view name,
                                   const policy::Policy& policy) {
  const std::string prefix = std::string(name) + ": ";
  if (std::optional<Error> problem = signatureProblem(bytes, name)) return *problem;
  Result<SpngContext> ctx = openDecoder(bytes, prefix);
  if (!ctx) return ctx.error();
  OpenedDecoder out{std::move(*ctx), {}, {}};
  if (const int rc = spng_get_ihdr(out.ctx.get(), &out.ihdr); rc != 0) {
    return decodeError(name, rc, bytes);
  }
  if (std::optional<Error> problem = sizeProblem(out.ihdr, bytes, prefix, policy)) return *problem;
  const Result<DecodeFormat> format = decodeFormat(out.ctx.get(), out.ihdr, name, bytes);
  if (!format) return format.error();
  out.format = *format;
  return out;
}

}  // namespace

Result<PngInfo> inspectPng(std::span<const std::uint8_t> bytes, std::string_view name,
                           const policy::Policy& policy) {
  Result<OpenedDecoder> opened = openAndJudge(bytes, name, policy);
  if (!opened) return opened.error();
  return PngInfo{static_cast<int>(opened->ihdr.width), static_cast<int>(opened->ihdr.height),
                 opened->format.channels};
}

Result<Image> decodePng(std::span<const std::uint8_t> bytes, std::string_view name,
                        const policy::Policy& policy) {
  Result<OpenedDecoder> opened = openAndJudge(bytes, name, policy);
  if (!opened) return opened.error();
  const spng_ihdr& ihdr = opened->ihdr;
  const DecodeFormat* format = &opened->format;
  SpngContext* ctx = &opened->ctx;
  Image image;
  image.width = static_cast<int>(ihdr.width);
  image.height = static_cast<int>(ihdr.height);
  image.channels = format->channels;
  // dqanim's own frames (8-bit RGB or RGBA, nothing but IHDR, IDAT and IEND) take the fast path;
  // everything else, and every irregular file, is decoded and judged by libspng.
  if (ihdr.bit_depth == 8 && ihdr.interlace_method == SPNG_INTERLACE_NONE && !format->has_trns &&
      (ihdr.color_type == SPNG_COLOR_TYPE_TRUECOLOR ||
       ihdr.color_type == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA)) {
    if (auto fast = detail::decodePngFast(bytes, ihdr.width, ihdr.height, format->channels,
                                          reserveWithHugePages<std::uint8_t>)) {
      image.pixels = std::move(*fast);
      return image;
    }
  }
  Result<std::vector<std::uint8_t>> decoded = decodePixels(ctx->get(), ihdr, *format, name, bytes);
  if (!decoded) return decoded.error();

  if (format->collapse_grey) {
    const std::size_t pixel_count = std::size_t{ihdr.width} * ihdr.height;
    image.pixels.resize(pixel_count);
    for (std::size_t i = 0; i < pixel_count; ++i) image.pixels[i] = (*decoded)[3 * i];
  } else {
    image.pixels = std::move(decoded).value();
  }
  return image;
}

namespace {
std::span<const std::uint8_t> byteSpan(const std::string& bytes) {
  return {reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()};
}
}  // namespace

Result<PngFile> openPng(const std::filesystem::path& path, const policy::Policy& policy) {
  Result<std::string> bytes = readFileBounded(path, kMaxPngFileBytes, "a PNG file");
  if (!bytes) return bytes.error();
  const Result<PngInfo> info = inspectPng(byteSpan(*bytes), path.string(), policy);
  if (!info) return info.error();
  return PngFile{path, std::move(*bytes), *info};
}

Result<Image> decodePng(const PngFile& file, const policy::Policy& policy) {
  return decodePng(byteSpan(file.bytes), file.path.string(), policy);
}

Result<Image> readPng(const std::filesystem::path& path, const policy::Policy& policy) {
  const Result<std::string> bytes = readFileBounded(path, kMaxPngFileBytes, "a PNG file");
  if (!bytes) return bytes.error();
  return decodePng(byteSpan(*bytes), path.string(), policy);
}

Result<void> writePng(const std::filesystem::path& path, const Image& image,
                      const PngEncodeOptions& options) {
  auto encoded = encodePng(image, options);
  if (!encoded) return Error{"cannot write " + path.string() + ": " + encoded.error().message};
  return writeFileAtomically(path, *encoded);
}

}  // namespace dqanim::image
