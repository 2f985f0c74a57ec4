// Opening regular files without blocking, and buffered reading (see regular_file.hpp).
#include "dqanim/common/regular_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace dqanim {
namespace {
// 64 KiB: below malloc's mmap threshold, so a reader costs no system call nor fresh pages.
constexpr std::size_t kReadChunk = std::size_t{64} << 10;
}  // namespace

UniqueFd::~UniqueFd() {
  if (fd_ >= 0) ::close(fd_);
}

UniqueFd& UniqueFd::operator=(UniqueFd&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.release();
  }
  return *this;
}

std::string describeFileType(unsigned mode) {
  switch (mode & S_IFMT) {
    case S_IFIFO:
      return "a FIFO";
    case S_IFDIR:
      return "a directory";
    case S_IFCHR:
      return "a character device";
    case S_IFBLK:
      return "a block device";
    case S_IFSOCK:
      return "a socket";
    case S_IFLNK:
      return "a symbolic link";
    default:
      return "not a regular file";
  }
}

Result<RegularFile> openRegularFile(const std::filesystem::path& path) {
  // O_NONBLOCK: opening a FIFO without a writer returns at once instead of waiting for one; it
  // makes no difference to reading a regular file. O_NOCTTY: a terminal never becomes ours.
  int fd = -1;
  do {
    fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT) return Error{kMissingFileReason};
    if (error == ENOTDIR) return Error{"does not exist (a parent is not a directory)"};
    if (error == ELOOP) return Error{"is a symbolic link loop (its path cannot be resolved)"};
    // open(2) refuses a socket (and a device without a driver) with ENXIO before fstat() could
    // tell what it is: stat() the path instead.
    struct stat st {};
    if (error == ENXIO && ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      return Error{"is not a regular file (it is " + describeFileType(st.st_mode) + ")"};
    }
    return Error{std::string("cannot be opened for reading (") + std::strerror(error) + ")"};
  }
  RegularFile file{UniqueFd(fd), 0};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    return Error{std::string("cannot be examined (") + std::strerror(errno) + ")"};
  }
  if (!S_ISREG(st.st_mode)) {
    return Error{"is not a regular file (it is " + describeFileType(st.st_mode) + ")"};
  }
  file.size = static_cast<std::uint64_t>(st.st_size);
  return file;
}

FileReader::FileReader(int fd) : fd_(fd), buffer_(kReadChunk) {}

bool FileReader::fill() {
  consumed_ += end_;
  pos_ = end_ = 0;
  if (failed_) return false;
  for (;;) {
    const ssize_t n = ::read(fd_, buffer_.data(), buffer_.size());
    if (n > 0) {
      end_ = static_cast<std::size_t>(n);
      return true;
    }
    if (n == 0) return false;
    if (errno != EINTR) {
      failed_ = true;
      return false;
    }
  }
}

bool FileReader::readLine(std::string& line, std::size_t max_length, bool* truncated) {
  line.clear();
  if (truncated != nullptr) *truncated = false;
  if (pos_ == end_ && !fill()) return false;
  for (;;) {
    const char* start = buffer_.data() + pos_;
    const auto* newline = static_cast<const char*>(std::memchr(start, '\n', end_ - pos_));
    const std::size_t length =
        newline != nullptr ? static_cast<std::size_t>(newline - start) : end_ - pos_;
    const std::size_t room = max_length > line.size() ? max_length - line.size() : 0;
    if (length > room && truncated != nullptr) *truncated = true;
    line.append(start, std::min(length, room));
    pos_ += length;
    if (newline != nullptr) {
      ++pos_;  // the '\n'
      break;
    }
    if (!fill()) break;  // the last line has no '\n'
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

bool FileReader::read(void* out, std::size_t size) {
  auto* to = static_cast<char*>(out);
  while (size > 0) {
    if (pos_ == end_ && !fill()) return false;
    const std::size_t n = std::min(size, end_ - pos_);
    std::memcpy(to, buffer_.data() + pos_, n);
    pos_ += n;
    to += n;
    size -= n;
  }
  return true;
}

std::uint64_t FileReader::skip(std::uint64_t size) {
  const std::uint64_t buffered = end_ - pos_;
  if (size <= buffered) {
    pos_ += static_cast<std::size_t>(size);
    return size;
  }
  // Past the buffer: seek instead of reading what is skipped, but never past the end.
  struct stat st {};
  if (failed_ || ::fstat(fd_, &st) != 0) {
    failed_ = true;
    return 0;
  }
  const std::uint64_t here = consumed_ + end_;  // the descriptor's offset
  const auto file_size = static_cast<std::uint64_t>(st.st_size);
  const std::uint64_t beyond = std::min(size - buffered, file_size > here ? file_size - here : 0);
  if (::lseek(fd_, static_cast<off_t>(here + beyond), SEEK_SET) < 0) {
    failed_ = true;
    return 0;
  }
  consumed_ = here + beyond;
  pos_ = end_ = 0;
  return buffered + beyond;
}

}  // namespace dqanim
