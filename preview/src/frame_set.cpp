// The frame files of a render (see frame_set.hpp).
#include "dqanim/preview/frame_set.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <limits>
#include <string_view>
#include <utility>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/image/frame_writer.hpp"
#include "dqanim/image/png.hpp"

namespace dqanim::preview {

namespace fs = std::filesystem;

fs::path framePath(const fs::path& directory, int index, int frame_count) {
  return directory / image::FrameWriter::frameName(index, frame_count);
}

Result<ExistingFrames> findExistingFrames(const fs::path& directory, scene::FrameRange range,
                                          int frame_count) {
  if (auto usable = checkOutputDirectory(directory); !usable) return usable.error();
  std::error_code ec;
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

namespace {

/// The number `text` is entirely, when it is one (digits only).
std::optional<long> parseNumber(std::string_view text) {
  long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return {};
  return value;
}

}  // namespace

std::optional<int> frameIndex(const std::string& name, int frame_count) {
  constexpr std::string_view kPrefix = "frame_", kSuffix = ".png";
  if (name.size() <= kPrefix.size() + kSuffix.size() || name.rfind(kPrefix, 0) != 0 ||
      name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0) {
    return {};
  }
  const auto index = parseNumber(
      std::string_view(name).substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size()));
  if (!index || *index > std::numeric_limits<int>::max()) return {};
  if (image::FrameWriter::frameName(static_cast<int>(*index), frame_count) != name) return {};
  return static_cast<int>(*index);
}

bool isFrameTemporary(const std::string& name, int index, int frame_count, long* pid) {
  // "." + frame name + "." + PID + "." + counter + ".tmp", as writeFileAtomically() names them.
  // Appended piece by piece: GCC 12's -Wrestrict misfires on "." + std::string + ".".
  std::string frame(1, '.');
  frame += image::FrameWriter::frameName(index, frame_count);
  frame += '.';
  constexpr std::string_view kSuffix = ".tmp";
  if (name.size() <= frame.size() + kSuffix.size() || name.rfind(frame, 0) != 0 ||
      name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0) {
    return false;
  }
  const std::string_view middle =
      std::string_view(name).substr(frame.size(), name.size() - frame.size() - kSuffix.size());
  const std::size_t dot = middle.find('.');
  if (dot == std::string_view::npos) return false;
  const auto process = parseNumber(middle.substr(0, dot));
  if (!process || !parseNumber(middle.substr(dot + 1))) return false;
  if (pid != nullptr) *pid = *process;
  return true;
}

Result<int> removeStaleTemporaries(const fs::path& directory, scene::FrameRange range,
                                   int frame_count) {
  // The one stale-temporary rule (common/atomic_file.hpp), for the frame names of the range.
  return removeStaleAtomicTemporaries(directory, [&](const std::string& destination) {
    const std::optional<int> index = frameIndex(destination, frame_count);
    return index && *index >= range.first && *index <= range.last;
  });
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
