#pragma once
/// \file
/// Limits on image sizes, shared by the scene file ("output": width, height, samples), the
/// command line and golden manifests (`--size WxH`, `--samples`): a size is refused before
/// anything allocates a pixel.

#include <cstdint>
#include <string_view>

#include "dqanim/common/result.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::scene {

/// The largest width or height accepted, in pixels (GL's renderbuffer size on llvmpipe; a format
/// limit, not a resource one).
inline constexpr std::int64_t kMaxImageSide = 16384;

/// Checks 1 ≤ width, height ≤ kMaxImageSide.
///
/// The error is a sentence without location, e.g. "width 0 is not in [1, 16384]"; callers put the
/// file/option in front.
Result<void> checkImageSize(std::int64_t width, std::int64_t height);

/// A width and height in pixels.
struct ImageSize {
  int width = 0;
  int height = 0;
};

/// Parses "WxH" (decimal integers, 'x' or 'X', no spaces, no sign) and checks it with
/// checkImageSize(): the `--size WxH` of the command line and of golden manifests. Errors read
/// "--size 'abc': expected WxH, e.g. 640x480".
Result<ImageSize> parseImageSize(std::string_view text);

/// Checks width × height × samples (the pixels a frame draws, samples per pixel included: 4 is
/// 2 × 2 supersampling) against the policy's `image_pixels`. The error (kind kBadInput) reads
/// "16384×16384 at 4 samples is 1073741824 pixels to draw, above the limit of 268435456
/// (image_pixels); raise it …"; callers put the file/option in front. Never overflows.
Result<void> checkImagePixels(std::int64_t width, std::int64_t height, int samples,
                              const policy::Policy& policy);

}  // namespace dqanim::scene
