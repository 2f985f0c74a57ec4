#pragma once
/// \file
/// The command line's `--size WxH`, checked against the scene module's image limits.

#include <string_view>

#include "dqanim/common/result.hpp"

namespace dqanim::cli {

/// A width and height in pixels.
struct ImageSize {
  int width = 0;
  int height = 0;
};

/// Parses "WxH" (decimal integers, 'x' or 'X', no spaces, no sign) and checks it with
/// checkImageSize(). Errors read "--size 'abc': expected WxH, e.g. 640x480".
Result<ImageSize> parseImageSize(std::string_view text);

}  // namespace dqanim::cli
