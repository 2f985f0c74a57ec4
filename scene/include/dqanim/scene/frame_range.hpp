#pragma once
/// \file
/// A range of frames of a scene: the plain data a render job takes (the command line parses it
/// from `--frames A:B`, tools/cli/frame_range.hpp).
///
/// Example:
///
///     const scene::FrameRange range{10, 19};  // frames 10 … 19: range.count() == 10

namespace dqanim::scene {

/// The frames first..last, both included, 0-based (frame i is at frameTime(scene, i)).
struct FrameRange {
  int first = 0;
  int last = 0;
  /// Number of frames in the range: last − first + 1.
  int count() const { return last - first + 1; }
};

}  // namespace dqanim::scene
