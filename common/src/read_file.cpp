// Reading whole input files with a size limit (see read_file.hpp).
#include "dqanim/common/read_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "dqanim/common/errno_text.hpp"
#include "dqanim/common/huge_pages.hpp"
#include "dqanim/common/number_format.hpp"

namespace dqanim {
namespace {

/// read(2) into `at`, retrying EINTR; the bytes read (0 at the end) or the error.
Result<std::size_t> readSome(int fd, char* at, std::size_t room, std::string_view name) {
  for (;;) {
    const ssize_t got = ::read(fd, at, room);
    if (got >= 0) return static_cast<std::size_t>(got);
    const int error_number = errno;
    if (error_number != EINTR) {
      return Error{std::string(name) + ": cannot read: " + errnoText(error_number)};
    }
  }
}

/// Reads `fd` to its end; `expected` is the size fstat() reported (0 when unknown). A regular
/// file is read straight into one allocation of its size, faulted in at once (huge_pages.hpp:
/// page faults were most of the time of reading a 157 MB trajectory file); what comes after
/// `expected` bytes (a file that grew, a pipe) is read through a buffer.
Result<std::string> readToEnd(int fd, std::uintmax_t max_bytes, std::uintmax_t expected,
                              std::string_view name, std::string_view what) {
  std::string text;
  text.reserve(static_cast<std::size_t>(expected));
  adviseHugePages(text.data(), static_cast<std::size_t>(expected));
  text.resize(static_cast<std::size_t>(expected));
  std::size_t filled = 0;
  while (filled < text.size()) {
    auto got = readSome(fd, text.data() + filled, text.size() - filled, name);
    if (!got) return got.error();
    if (*got == 0) {  // shorter than fstat() said (it shrank meanwhile)
      text.resize(filled);
      return text;
    }
    filled += *got;
  }
  char buffer[1 << 16];
  for (;;) {
    auto got = readSome(fd, buffer, sizeof buffer, name);
    if (!got) return got.error();
    if (*got == 0) return text;
    if (*got > max_bytes - text.size()) {
      return Error{std::string(name) + ": is larger than " + formatByteSize(max_bytes) +
                   ", the limit for " + std::string(what)};
    }
    text.append(buffer, *got);
  }
}

}  // namespace

Result<std::string> readDescriptorBounded(int fd, std::uintmax_t max_bytes, std::string_view name,
                                          std::string_view what) {
  return readToEnd(fd, max_bytes, 0, name, what);
}

Result<std::string> readFileBounded(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                    std::string_view what) {
  const std::string name = path.string();
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const int error_number = errno;
    // open(2) refuses a socket (and a device without a driver) with ENXIO before fstat() below
    // could tell what it is.
    struct stat info {};
    if (error_number == ENXIO && ::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
      return Error{name + ": is not a regular file"};
    }
    return Error{name + ": cannot open: " + errnoText(error_number)};
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    const int error_number = errno;
    return Error{name + ": cannot read: " + errnoText(error_number)};
  }
  if (S_ISDIR(info.st_mode)) return Error{name + ": is a directory, not " + std::string(what)};
  if (!S_ISREG(info.st_mode)) return Error{name + ": is not a regular file"};
  const auto size = static_cast<std::uintmax_t>(info.st_size);
  if (size > max_bytes) {
    return Error{name + ": is larger than " + formatByteSize(max_bytes) + " (" +
                 std::to_string(size) + " bytes), the limit for " + std::string(what)};
  }
  // A regular file: O_NONBLOCK changes nothing for its reads, but it is cleared all the same.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return readToEnd(fd, max_bytes, size, name, what);
}

}  // namespace dqanim
