#pragma once
/// \file
/// Frame ranges for the command line (`--frames A:B`).

#include <string_view>

#include "dqanim/common/result.hpp"
#include "dqanim/scene/frame_range.hpp"

namespace dqanim::cli {

using scene::FrameRange;

/// Parses a frame range against a scene of `frame_count` frames (numbered 0 to frame_count − 1).
///
/// Accepted forms (decimal, no sign, no spaces): "A:B" (A to B, both included), "A:" (A to the
/// last frame), ":B" (the first frame to B), ":" (all frames) and "N" (frame N alone). Errors
/// (text not of these forms, A > B, an index ≥ frame_count, numbers too large) read e.g.
/// "--frames '5:200': frame 200 does not exist (the scene has frames 0 to 119)".
/// Precondition: frame_count ≥ 1.
Result<FrameRange> parseFrameRange(std::string_view text, int frame_count);

}  // namespace dqanim::cli
