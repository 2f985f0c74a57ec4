#pragma once
/// \file
/// Opening a path only when it is a regular file, without ever blocking, and reading it buffered.
///
/// A mesh file, or a file it references, may be a FIFO, a device, a socket or a symbolic link
/// loop. A plain open() of a FIFO blocks until a writer appears, so the importer hung; here the
/// file is opened with O_NONBLOCK (which returns at once for a FIFO without a writer) and judged by
/// fstat() of the open descriptor, so what is read is what was judged.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"

namespace dqanim {

/// An open file descriptor, closed by the destructor (move-only).
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  ~UniqueFd();
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;

  int get() const { return fd_; }
  /// Gives up ownership: returns the descriptor and leaves this one empty (-1).
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_ = -1;
};

/// A regular file opened for reading, with its size at the time it was opened.
struct RegularFile {
  UniqueFd fd;
  std::uint64_t size = 0;
};

/// The reason openRegularFile() gives for a path that names nothing.
inline constexpr const char* kMissingFileReason = "does not exist";

/// Opens `path` for reading when it is a regular file (symbolic links followed).
///
/// Errors say what the file is, without a subject, so that the caller can write "the file …" or
/// "…, which …": kMissingFileReason, "is a symbolic link loop (its path cannot be resolved)",
/// "cannot be opened for reading (Permission denied)", "is not a regular file (it is a FIFO)" (or
/// a directory, a character device, a block device, a socket).
Result<RegularFile> openRegularFile(const std::filesystem::path& path);

/// What kind of file `mode` (st_mode) is, for messages: "a FIFO", "a directory", …
std::string describeFileType(unsigned mode);

/// Buffered sequential reading of an open file (64 KiB at a time). Does not own the descriptor.
class FileReader {
 public:
  explicit FileReader(int fd);

  /// The next byte, or -1 at the end of the file (or on a read error: see failed()).
  int get() {
    if (pos_ == end_ && !fill()) return -1;
    return static_cast<unsigned char>(buffer_[pos_++]);
  }
  /// Reads the next line into `line` without its '\n' (nor a '\r' before it). At most
  /// `max_length` bytes are kept; the rest of a longer line is skipped and `*truncated` (if given)
  /// set. False at the end of the file (nothing left to read).
  bool readLine(std::string& line, std::size_t max_length, bool* truncated = nullptr);
  /// Reads exactly `size` bytes into `out`; false when the file ends first.
  bool read(void* out, std::size_t size);
  /// Skips `size` bytes; returns how many were there (fewer at the end of the file).
  std::uint64_t skip(std::uint64_t size);
  /// Bytes consumed so far.
  std::uint64_t offset() const { return consumed_ + pos_; }
  /// Whether a read() system call failed (as opposed to the file ending).
  bool failed() const { return failed_; }

 private:
  bool fill();

  int fd_;
  std::vector<char> buffer_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  std::uint64_t consumed_ = 0;  ///< bytes before buffer_[0]
  bool failed_ = false;
};

}  // namespace dqanim
