#include "cli/frame_range.hpp"

#include <charconv>
#include <cstdint>
#include <string>

#include "dqanim/common/assert.hpp"
#include "dqanim/scene/decimal_digits.hpp"

namespace dqanim::cli {

Result<FrameRange> parseFrameRange(std::string_view text, int frame_count) {
  DQANIM_ASSERT(frame_count >= 1, "dqanim::cli::parseFrameRange(): frame_count must be >= 1");
  const std::string quoted = "--frames '" + std::string(text) + "': ";
  const std::string bad_form = quoted + "expected A:B, A:, :B, : or N (frame numbers from 0)";
  std::int64_t first = 0;
  std::int64_t last = frame_count - 1;
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) {
    if (!scene::parseDecimalDigits(text, first)) return Error{bad_form};
    last = first;
  } else {
    const std::string_view a = text.substr(0, colon);
    const std::string_view b = text.substr(colon + 1);
    if (!a.empty() && !scene::parseDecimalDigits(a, first)) return Error{bad_form};
    if (!b.empty() && !scene::parseDecimalDigits(b, last)) return Error{bad_form};
  }
  const std::string frames = " (the scene has frames 0 to " + std::to_string(frame_count - 1) + ")";
  for (const std::int64_t index : {first, last}) {
    if (index >= frame_count) {
      return Error{quoted + "frame " + std::to_string(index) + " does not exist" + frames};
    }
  }
  if (first > last) {
    return Error{quoted + "the first frame " + std::to_string(first) + " comes after the last " +
                 std::to_string(last)};
  }
  return FrameRange{static_cast<int>(first), static_cast<int>(last)};
}

}  // namespace dqanim::cli
