#include "dqanim/scene/image_size.hpp"

#include <string>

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

}  // namespace dqanim::scene
