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

/// The frame index of a temporary's name ".frame_NNNN.png.PID.N.tmp" (any index), when it is one.
std::optional<int> temporaryFrameIndex(const std::string& name) {
  constexpr std::string_view kPrefix = ".frame_";
  if (name.rfind(kPrefix, 0) != 0) return {};
  const std::size_t dot = name.find(".png.", kPrefix.size());
  if (dot == std::string::npos) return {};
  const auto index =
      parseNumber(std::string_view(name).substr(kPrefix.size(), dot - kPrefix.size()));
  if (!index || *index > std::numeric_limits<int>::max()) return {};
  return static_cast<int>(*index);
}

/// Whether process `pid` is gone (or is this one): its temporary files are then stale.
bool stalePid(long pid) {
  if (pid <= 0) return false;
  if (pid == static_cast<long>(::getpid())) return true;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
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
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) return 0;
  int removed = 0;
  for (fs::directory_iterator it(directory, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::optional<int> index = temporaryFrameIndex(name);
    long pid = 0;
    if (!index || *index < range.first || *index > range.last ||
        !isFrameTemporary(name, *index, frame_count, &pid) || !stalePid(pid)) {
      continue;
    }
    std::error_code type_ec;
    if (!it->is_regular_file(type_ec) || it->is_symlink(type_ec)) continue;
    if (::unlink(it->path().c_str()) != 0 && errno != ENOENT) {
      return Error{"cannot remove the stale temporary file " + it->path().string() + ": " +
                       std::strerror(errno),
                   ErrorKind::kFailure};
    }
    ++removed;
  }
  return removed;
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
