// The SHA-256 records of a render's frames (see frame_records.hpp).
#include "dqanim/preview/frame_records.hpp"

#include <algorithm>
#include <charconv>
#include <span>
#include <sstream>
#include <tuple>
#include <vector>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/content_hash.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/image/frame_writer.hpp"
#include "dqanim/preview/frame_set.hpp"

namespace dqanim::preview {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMagic = "dqanim-render-frames 1";
/// About 75 bytes a frame: room for 10^6 frames in one file.
constexpr std::uintmax_t kMaxRecordBytes = 128ull << 20;
/// A frame file larger than this is not one dqanim wrote (4K RGBA stored uncompressed is 33 MB).
constexpr std::uintmax_t kMaxFrameBytes = 1ull << 30;

/// One record file: its render fingerprint and entries; nothing when it is not one.
struct RecordFile {
  fs::file_time_type written;
  std::string name;
  std::string render;
  std::map<int, std::string> sha256;
};

std::optional<RecordFile> readRecordFile(const fs::directory_entry& entry) {
  auto text = readFileBounded(entry.path(), kMaxRecordBytes, "a frame record file");
  std::error_code ec;
  const fs::file_time_type written = entry.last_write_time(ec);
  if (!text || ec) return std::nullopt;
  std::istringstream in(*text);
  std::string line;
  RecordFile file{written, entry.path().filename().string(), {}, {}};
  if (!std::getline(in, line) || line != kMagic) return std::nullopt;
  if (!std::getline(in, line) || line.rfind("render ", 0) != 0) return std::nullopt;
  file.render = line.substr(7);
  while (std::getline(in, line)) {
    const std::size_t space = line.find(' ');
    // A torn or edited file: trust none of it.
    if (space == std::string::npos || line.size() != space + 65) return std::nullopt;
    int index = -1;
    const auto [end, error] = std::from_chars(line.data(), line.data() + space, index);
    if (error != std::errc() || end != line.data() + space || index < 0) return std::nullopt;
    file.sha256[index] = line.substr(space + 1);
  }
  return file;
}

}  // namespace

std::string renderFingerprint(const RenderIdentity& identity) {
  ContentHash hash;
  hash.add(encodeManifest(identity));
  return hash.text();
}

std::string frameRecordName(scene::FrameRange range, int frame_count) {
  // The digits of the frame names: "frame_0007.png" → "0007".
  const auto digits = [frame_count](int i) {
    const std::string name = image::FrameWriter::frameName(i, frame_count);
    return name.substr(6, name.size() - 10);
  };
  return kFrameRecordPrefix + digits(range.first) + "-" + digits(range.last);
}

FrameRecords readFrameRecords(const fs::path& directory, const RenderIdentity& identity,
                              int frame_count) {
  std::vector<RecordFile> files;
  std::error_code ec;
  for (fs::directory_iterator it(directory, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename().string().rfind(kFrameRecordPrefix, 0) != 0) continue;
    if (auto file = readRecordFile(*it)) files.push_back(std::move(*file));
  }
  // Oldest first, so that the newest entry of a frame is the one left.
  std::sort(files.begin(), files.end(), [](const RecordFile& a, const RecordFile& b) {
    return std::tie(a.written, a.name) < std::tie(b.written, b.name);
  });
  const std::string mine = renderFingerprint(identity);
  FrameRecords records;
  for (const RecordFile& file : files) {
    for (const auto& [index, sha] : file.sha256) {
      if (index >= frame_count) continue;
      if (file.render == mine) {
        records.sha256[index] = sha;
      } else {
        records.foreign.insert(index);
      }
    }
  }
  for (const auto& entry : records.sha256) records.foreign.erase(entry.first);
  return records;
}

Result<void> writeFrameRecords(const fs::path& directory, const RenderIdentity& identity,
                               scene::FrameRange range, int frame_count,
                               const std::map<int, std::string>& sha256) {
  std::string text = std::string(kMagic) + "\nrender " + renderFingerprint(identity) + "\n";
  for (const auto& [index, sha] : sha256) text += std::to_string(index) + " " + sha + "\n";
  return writeFileAtomically(
      directory / frameRecordName(range, frame_count),
      std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

FrameCheck checkFrame(const FrameRecords& records, const fs::path& directory, int index,
                      int frame_count, int width, int height) {
  const fs::path path = framePath(directory, index, frame_count);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return {FrameState::kMissing, {}, false};
  const auto recorded = records.sha256.find(index);
  if (recorded != records.sha256.end()) {
    auto bytes = readFileBounded(path, kMaxFrameBytes, "a frame");
    if (!bytes) return {FrameState::kDamaged, {}, true};
    std::string sha = sha256Hex(*bytes);
    const bool same = sha == recorded->second;
    return {same ? FrameState::kGood : FrameState::kDamaged, std::move(sha), true};
  }
  if (records.foreign.count(index) != 0) return {FrameState::kForeign, {}, false};
  if (!readCompleteFrame(path, width, height)) return {FrameState::kDamaged, {}, false};
  auto bytes = readFileBounded(path, kMaxFrameBytes, "a frame");
  if (!bytes) return {FrameState::kDamaged, {}, false};
  return {FrameState::kGood, sha256Hex(*bytes), false};
}

}  // namespace dqanim::preview
