#include "dqanim/scene/image_size.hpp"

#include <string>

#include "dqanim/common/message_text.hpp"
#include "dqanim/scene/decimal_digits.hpp"

namespace dqanim::scene {

Result<void> checkImageSize(std::int64_t width, std::int64_t height) {
  const std::string range = "[1, " + std::to_string(kMaxImageSide) + "]";
  if (width < 1 || width > kMaxImageSide) {
    return Error{"width " + std::to_string(width) + " is not in " + range};
  }
  if (height < 1 || height > kMaxImageSide) {
    return Error{"height " + std::to_string(height) + " is not in " + range};
  }
  return {};
}

Result<void> checkImagePixels(std::int64_t width, std::int64_t height, int samples,
                              const policy::Policy& policy) {
  const auto w = static_cast<std::uint64_t>(std::max<std::int64_t>(width, 0));
  const auto h = static_cast<std::uint64_t>(std::max<std::int64_t>(height, 0));
  const auto s = static_cast<std::uint64_t>(std::max(samples, 1));
  const std::uint64_t pixels = policy::saturatingProduct(policy::saturatingProduct(w, h), s);
  return policy.check(policy::Limit::kImagePixels, pixels,
                      std::to_string(width) + "×" + std::to_string(height) + " at " +
                          std::to_string(samples) + (samples == 1 ? " sample" : " samples"));
}

Result<ImageSize> parseImageSize(std::string_view text) {
  const std::string quoted = "--size " + quotedName(text, '\'') + ": ";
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
