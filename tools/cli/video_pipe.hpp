#pragma once
/// \file
/// `--video FILE.mp4|.gif`: raw RGB frames piped to an ffmpeg child process, which writes the
/// video to a temporary name beside FILE; commit() renames it to FILE, so an interrupted or failed
/// run leaves no partial video.

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"

namespace dqanim::cli {

/// The full path of `program` found on $PATH, or nothing.
std::optional<std::filesystem::path> findOnPath(const std::string& program);

class VideoPipe {
 public:
  /// Starts ffmpeg for width × height RGB frames at `fps`, writing `output` (its extension, .mp4
  /// or .gif, picks the encoding: H.264 yuv420p, or a GIF with a palette made from the frames).
  /// Errors: ffmpeg not on PATH, an unsupported extension, a failed fork or pipe.
  static Result<VideoPipe> start(const std::filesystem::path& output, int width, int height,
                                 double fps);
  VideoPipe(VideoPipe&&) noexcept;
  VideoPipe& operator=(VideoPipe&&) = delete;
  /// Abandons the video (kills ffmpeg, removes the temporary file) unless committed.
  ~VideoPipe();

  /// Sends one frame (3 channels, the size given to start()).
  Result<void> write(const image::Image& image);
  /// Closes the pipe, waits for ffmpeg and renames the video into place.
  Result<void> commit();
  /// Kills ffmpeg and removes the temporary file.
  void abandon();

 private:
  VideoPipe() = default;
  std::filesystem::path output_;
  std::filesystem::path temporary_;
  int fd_ = -1;
  pid_t pid_ = -1;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace dqanim::cli
