#include "cli/size_option.hpp"

#include <cstdint>
#include <string>

#include "cli/decimal_digits.hpp"
#include "dqanim/scene/image_size.hpp"

namespace dqanim::cli {

Result<ImageSize> parseImageSize(std::string_view text) {
  const std::string quoted = "--size '" + std::string(text) + "': ";
  const std::size_t x = text.find_first_of("xX");
  std::int64_t width = 0, height = 0;
  if (x == std::string_view::npos || !parseDecimalDigits(text.substr(0, x), width) ||
      !parseDecimalDigits(text.substr(x + 1), height)) {
    return Error{quoted + "expected WxH, e.g. 640x480"};
  }
  if (Result<void> ok = scene::checkImageSize(width, height); !ok) {
    return Error{quoted + ok.error().message};
  }
  return ImageSize{static_cast<int>(width), static_cast<int>(height)};
}

}  // namespace dqanim::cli
