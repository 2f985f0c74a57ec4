#pragma once
/// \file
/// The one place where the command line's output meets the file descriptors: while a
/// StandardStreams lives, std::cout and std::cerr write to descriptors 1 and 2 through buffers of
/// their own that
///   - remember the first failed write to standard output (a full disk, /dev/full, a closed
///     pipe with SIGPIPE ignored), so that every command ends with exit 1 and the message
///     "dqanim: cannot write to standard output: REASON" instead of losing its output silently;
///   - cut every line written to standard error at kMaxMessageLineBytes, so that no input (a
///     1 MB body name, a path of any length) makes a message of the same size.
/// The libraries never print; everything the commands print goes through these two streams
/// (render's progress bar, the one writer to stderr besides them, writes short lines itself).

#include <cstddef>
#include <memory>
#include <streambuf>
#include <string>
#include <string_view>

namespace dqanim::cli {

/// The longest line dqanim writes to standard error, in bytes. Longer lines keep their first
/// bytes (whole UTF-8 characters) and end with "… (N more bytes)". 8 KiB holds the longest
/// message of the bad-input corpus (271 bytes) thirty times over and two maximal paths
/// (PATH_MAX = 4096) each.
inline constexpr std::size_t kMaxMessageLineBytes = 8192;

/// `line` (without its newline) as standard error shows it: unchanged up to `max_bytes`, else its
/// first whole UTF-8 characters within `max_bytes` and "… (N more bytes)".
std::string cutMessageLine(std::string_view line, std::size_t max_bytes = kMaxMessageLineBytes);

class StandardStreams {
 public:
  /// Installs the buffers on std::cout and std::cerr (the previous ones are restored by the
  /// destructor).
  StandardStreams();
  ~StandardStreams();
  StandardStreams(const StandardStreams&) = delete;
  StandardStreams& operator=(const StandardStreams&) = delete;

  /// Flushes standard output. Returns 0 when everything written so far reached it, else the
  /// errno of the first write that failed (nothing more was written after it).
  int finishStandardOutput();

  class OutputBuffer;
  class MessageBuffer;

 private:
  std::unique_ptr<OutputBuffer> out_;
  std::unique_ptr<MessageBuffer> err_;
  std::streambuf* previous_out_ = nullptr;
  std::streambuf* previous_err_ = nullptr;
};

}  // namespace dqanim::cli
