#pragma once
/// \file
/// The SHA-256 of each frame a render wrote, kept beside the render manifest (render_manifest.hpp)
/// so that `dqanim verify` knows a folder's frames are the bytes that were written without
/// decoding or rendering them, and `--resume` redoes a frame whose bytes changed.
///
/// Each run of a render job writes one file for its frame range, named
/// `.dqanim-render.frames.FIRST-LAST` (frameRecordName()):
///     dqanim-render-frames 1
///     render fnv1a64:0123456789abcdef      (renderFingerprint() of the manifest it belongs to)
///     0 9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08
///     1 …                                   (frame number, SHA-256 of its file's bytes)
///
/// Concurrency: shards of one render may write into one folder at the same time, from several
/// machines over a network file system. One file per range, written whole and atomically
/// (tmp + rename, common/atomic_file.hpp), needs no coordination: no process ever rewrites
/// another's file, so no entry can be lost, and the reader merges them. A single shared file
/// would need a lock around read-modify-write — flock() and fcntl() locks are unreliable or
/// absent on NFS and Lustre, where array jobs write, and a killed holder leaves a stale lock;
/// appending with O_APPEND is not atomic on NFS either. Two processes on the same range render
/// the same bytes, so whichever rename comes last is right. The manifest itself is the same text
/// for every shard of a render and is replaced atomically too.
///
/// Merging (readFrameRecords()): of the files of this render, a frame's entry in the most recently
/// written file counts (a `--resume` of part of a range records the frames it redid later than
/// the shard that wrote them first). Files of another render (another fingerprint: the scene or
/// options changed, then `--force`) only say that their frames are foreign.

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "dqanim/common/result.hpp"
#include "dqanim/preview/render_manifest.hpp"
#include "dqanim/scene/frame_range.hpp"

namespace dqanim::preview {

/// The start of every frame-record file's name (a dot file, beside kManifestName).
inline constexpr const char* kFrameRecordPrefix = ".dqanim-render.frames.";

/// Which render a record file belongs to: the ContentHash text of encodeManifest(identity).
std::string renderFingerprint(const RenderIdentity& identity);

/// ".dqanim-render.frames.0000-0119": the record file of `range`, with the frame names' digits.
std::string frameRecordName(scene::FrameRange range, int frame_count);

/// The records of a folder, merged.
struct FrameRecords {
  std::map<int, std::string> sha256;  ///< frames recorded by this render (the newest entry)
  std::set<int> foreign;              ///< frames recorded only by another render
};

/// The merged records in `directory` for the render `identity` (see the file comment); none when
/// there are no record files. A record file that cannot be read or is not of this format is
/// skipped, as if it were not there (its frames are then checked by decoding).
FrameRecords readFrameRecords(const std::filesystem::path& directory,
                              const RenderIdentity& identity, int frame_count);

/// Writes the record file of `range` for `identity` with `sha256` (frame → digest; frames outside
/// the range are written too: the caller passes the range's), atomically.
Result<void> writeFrameRecords(const std::filesystem::path& directory,
                               const RenderIdentity& identity, scene::FrameRange range,
                               int frame_count, const std::map<int, std::string>& sha256);

/// What a frame file is to its render.
enum class FrameState {
  kGood,     ///< its bytes match the recorded SHA-256, or (none recorded) it is a complete PNG
  kMissing,  ///< no file
  kDamaged,  ///< its bytes differ from the record, or (none recorded) it does not decode at size
  kForeign,  ///< recorded only by another render
};

/// A frame judged by the records.
struct FrameCheck {
  FrameState state = FrameState::kMissing;
  std::string sha256;     ///< its file's digest (when it was read)
  bool recorded = false;  ///< judged by a recorded SHA-256 (else by decoding, when good)
};

/// Frame `index` of a sequence of `frame_count` in `directory`, by `records`: a recorded frame by
/// its SHA-256 only (no decoding: the record is of a complete PNG), an unrecorded one by
/// readCompleteFrame() at width × height.
FrameCheck checkFrame(const FrameRecords& records, const std::filesystem::path& directory,
                      int index, int frame_count, int width, int height);

}  // namespace dqanim::preview
