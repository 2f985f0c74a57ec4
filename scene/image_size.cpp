#include "scene/image_size.hpp"

#include <charconv>
#include <string>

#include "scene/decimal_digits.hpp"

namespace dqanim::scene {

Result<void> checkImageSize(std::int64_t width, std::int64_t height) {
  const std::string range = "[1, " + std::to_string(kMaxImageSide) + "]";
  if (width < 1 || width > kMaxImageSide) {
    return Error{"width " + std::to_string(width) + " is not in " + range};
  }
  if (height < 1 || height > kMaxImageSide) {
    return Error{"height " + std::to_string(height) + " is not in " + range};
  }
  // Both factors are ≤ 2^14, so the product (≤ 2^30) cannot overflow 64 bits.
  const std::int64_t bytes = width * height * 4;
  if (bytes > kMaxImageBytes) {
    return Error{std::to_string(width) + "×" + std::to_string(height) + " pixels need " +
                 std::to_string(bytes) +
                 " bytes a frame (4 bytes a pixel), more than the limit of " +
                 std::to_string(kMaxImageBytes)};
  }
  return {};
}

Result<ImageSize> parseImageSize(std::string_view text) {
  const std::string quoted = "--size '" + std::string(text) + "': ";
  const std::size_t x = text.find_first_of("xX");
  std::int64_t width = 0, height = 0;
  if (x == std::string_view::npos || !parseDecimalDigits(text.substr(0, x), width) ||
      !parseDecimalDigits(text.substr(x + 1), height)) {
    return Error{quoted + "expected WxH, e.g. 640x480"};
  }
  if (Result<void> ok = checkImageSize(width, height); !ok) {
    return Error{quoted + ok.error().message};
  }
  return ImageSize{static_cast<int>(width), static_cast<int>(height)};
}

}  // namespace dqanim::scene
