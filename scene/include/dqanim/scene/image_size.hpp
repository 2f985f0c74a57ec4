#pragma once
/// \file
/// Limits on image sizes, shared by the scene file ("output": width, height) and the command line
/// (`--size WxH`): a size is refused before anything allocates a pixel.

#include <cstdint>
#include <string_view>

#include "dqanim/common/result.hpp"

namespace dqanim::scene {

/// The largest width or height accepted, in pixels.
inline constexpr std::int64_t kMaxImageSide = 16384;
/// The largest RGBA frame accepted, in bytes (width · height · 4): 256 MiB, i.e. 8192 × 8192.
inline constexpr std::int64_t kMaxImageBytes = std::int64_t{1} << 28;

/// Checks 1 ≤ width, height ≤ kMaxImageSide and width · height · 4 ≤ kMaxImageBytes.
///
/// The error is a sentence without location, e.g. "width 0 is not in [1, 16384]" or
/// "16384×16384 pixels need 1073741824 bytes a frame (4 bytes a pixel), more than the limit of
/// 268435456"; callers put the file/option in front. Never overflows (64-bit arithmetic on
/// values already bounded by kMaxImageSide).
Result<void> checkImageSize(std::int64_t width, std::int64_t height);

}  // namespace dqanim::scene
