// The frame files of a render (see frame_set.hpp).
#include "dqanim/preview/frame_set.hpp"

#include <utility>

#include "dqanim/image/frame_writer.hpp"
#include "dqanim/image/png.hpp"

namespace dqanim::preview {

namespace fs = std::filesystem;

fs::path framePath(const fs::path& directory, int index, int frame_count) {
  return directory / image::FrameWriter::frameName(index, frame_count);
}

Result<ExistingFrames> findExistingFrames(const fs::path& directory, scene::FrameRange range,
                                          int frame_count) {
  std::error_code ec;
  if (fs::exists(directory, ec) && !fs::is_directory(directory, ec)) {
    return Error{directory.string() + ": exists and is not a directory", ErrorKind::kBadInput};
  }
  ExistingFrames existing;
  for (int i = range.first; i <= range.last; ++i) {
    const fs::path frame = framePath(directory, i, frame_count);
    if (!fs::exists(frame, ec)) continue;
    if (existing.count++ == 0) existing.first = frame;
  }
  return existing;
}

std::string describeExistingFrames(const fs::path& directory, const ExistingFrames& existing) {
  return directory.string() + " already holds " + std::to_string(existing.count) +
         (existing.count == 1 ? " frame" : " frames") + " of this render (" +
         existing.first.string() + (existing.count > 1 ? ", ..." : "") + ")";
}

std::optional<image::Image> readCompleteFrame(const fs::path& path, int width, int height) {
  // A missing file is the usual case when resuming: no need to try opening it.
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  auto image = image::readPng(path);
  if (!image || image->width != width || image->height != height) return std::nullopt;
  return std::move(*image);
}

}  // namespace dqanim::preview
