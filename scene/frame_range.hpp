#pragma once
/// \file
/// Frame ranges for the command line (`--frames A:B`).

#include <string_view>

#include "common/result.hpp"

namespace dqanim::scene {

/// The frames first..last, both included, 0-based (frame i is at frameTime(scene, i)).
struct FrameRange {
  int first = 0;
  int last = 0;
  /// Number of frames in the range: last − first + 1.
  int count() const { return last - first + 1; }
};

/// Parses a frame range against a scene of `frame_count` frames (numbered 0 to frame_count − 1).
///
/// Accepted forms (decimal, no sign, no spaces): "A:B" (A to B, both included), "A:" (A to the
/// last frame), ":B" (the first frame to B), ":" (all frames) and "N" (frame N alone). Errors
/// (text not of these forms, A > B, an index ≥ frame_count, numbers too large) read e.g.
/// "--frames '5:200': frame 200 does not exist (the scene has frames 0 to 119)".
/// Precondition: frame_count ≥ 1.
Result<FrameRange> parseFrameRange(std::string_view text, int frame_count);

}  // namespace dqanim::scene
