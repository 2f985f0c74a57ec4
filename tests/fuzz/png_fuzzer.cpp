// libFuzzer harness for the PNG reader: decodePng() must decode any byte string or refuse it with
// a message naming the file, never crash, abort or allocate beyond its documented bounds. A
// decoded image must be consistent and must survive an encode/decode round trip unchanged.
// Built by the `fuzz` preset; tools/fuzz.sh seeds it with tests/fuzz/seeds/png and
// tests/bad_inputs/diff.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "dqanim/image/png.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  const dqanim::Result<dqanim::image::Image> image = dqanim::image::decodePng(bytes, "fuzz.png");
  if (!image.ok()) {
    if (image.error().message.rfind("fuzz.png: ", 0) != 0) std::abort();
    return 0;
  }
  const dqanim::image::Image& decoded = *image;
  if (decoded.width <= 0 || decoded.height <= 0 ||
      decoded.pixels.size() !=
          dqanim::image::Image::byteCount(decoded.width, decoded.height, decoded.channels)) {
    std::abort();
  }
  // Small images only: the round trip must reproduce the pixels exactly.
  if (decoded.pixels.size() <= (std::size_t{1} << 16)) {
    const auto encoded = dqanim::image::encodePng(decoded, {});
    if (!encoded.ok()) std::abort();
    const auto again = dqanim::image::decodePng(*encoded, "round-trip.png");
    if (!again.ok() || again->pixels != decoded.pixels || again->channels != decoded.channels) {
      std::abort();
    }
  }
  return 0;
}
