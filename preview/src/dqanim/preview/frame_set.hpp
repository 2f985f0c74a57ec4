#pragma once
/// \file
/// The frame files of a render in its directory: their names, which of them exist already and
/// which are complete. What `--force` and `--resume` decide on; no GL here.
///
/// A frame is *complete* when its file is a PNG that decodes and has the scene's size. Frames are
/// written atomically (image/frame_writer.hpp), so an interrupted render leaves complete frames
/// and no others; a complete frame may still be damaged in ways a decode does not see, which is
/// what `--force` is for.

#include <filesystem>
#include <optional>
#include <string>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/scene/frame_range.hpp"

namespace dqanim::preview {

/// The path of frame `index` of a sequence of `frame_count` in `directory`:
/// directory / image::FrameWriter::frameName(index, frame_count).
std::filesystem::path framePath(const std::filesystem::path& directory, int index, int frame_count);

/// The index of the frame that `name` names in a sequence of `frame_count` ("frame_0007.png": 7),
/// when it is exactly the name image::FrameWriter::frameName() gives that frame; else nothing.
std::optional<int> frameIndex(const std::string& name, int frame_count);

/// The frames of a range whose files exist (complete or not).
struct ExistingFrames {
  int count = 0;
  std::filesystem::path first;  ///< the lowest-numbered one; empty when count is 0
};

/// Which frames of `range` (of a sequence of `frame_count`) already exist in `directory`. A
/// directory that does not exist holds none. Errors (ErrorKind::kBadInput): `directory` cannot be
/// the frame directory (checkOutputDirectory(), common/output_path.hpp: "DIR: exists and is not
/// a directory", "DIR: is a dangling symbolic link (to T)", "DIR: cannot be created: P is not a
/// directory (it is a regular file)", …).
Result<ExistingFrames> findExistingFrames(const std::filesystem::path& directory,
                                          scene::FrameRange range, int frame_count);

/// "DIR already holds N frames of this render (FIRST, ...)": `existing` as a sentence (the
/// ellipsis only for more than one frame; "frame" for one). Precondition: existing.count > 0.
std::string describeExistingFrames(const std::filesystem::path& directory,
                                   const ExistingFrames& existing);

/// Whether `name` is the name of a temporary file the atomic write of frame `index` of a sequence
/// of `frame_count` creates (common/atomic_file.hpp): ".frame_0007.png.PID.N.tmp"; its PID in
/// `*pid` when it is.
bool isFrameTemporary(const std::string& name, int index, int frame_count, long* pid);

/// Removes the temporary files of frames of `range` that a render killed in the middle of a write
/// (SIGKILL, a power loss) left in `directory`: every regular file named as isFrameTemporary()
/// says whose PID is not a running process (kill(PID, 0) fails with ESRCH) or is this process
/// (whose writes have not started yet when a render begins). A render of another range, or of
/// this one in a live process, keeps its files. Returns how many were removed; a directory that
/// does not exist holds none. Errors: a file that cannot be removed (ErrorKind::kFailure).
Result<int> removeStaleTemporaries(const std::filesystem::path& directory, scene::FrameRange range,
                                   int frame_count);

/// The frame at `path` when it is complete (a PNG that decodes, width × height pixels), else
/// nothing (missing, truncated, not a PNG, another size).
std::optional<image::Image> readCompleteFrame(const std::filesystem::path& path, int width,
                                              int height);

}  // namespace dqanim::preview
