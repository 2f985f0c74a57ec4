#include "dqanim/common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

#include "dqanim/common/errno_text.hpp"

namespace dqanim {
namespace {

Error writeError(const std::filesystem::path& path, const std::string& what, int error_number) {
  return Error{"cannot write " + path.string() + ": " + what + ": " + errnoText(error_number)};
}

/// Process-wide counter that makes the temporary names of concurrent writers in one process
/// distinct; the pid separates processes.
std::atomic<unsigned long> temporary_counter{0};

}  // namespace

Result<void> writeFileAtomically(const std::filesystem::path& path,
                                 std::span<const std::uint8_t> bytes) {
  return writeFileAtomically(path, bytes, WriteCall());
}

Result<void> writeFileAtomically(const std::filesystem::path& path,
                                 std::span<const std::uint8_t> bytes, const WriteCall& write) {
  if (path.empty()) return Error{"cannot write a file: the path is empty"};
  if (!path.has_filename()) {
    return Error{"cannot write " + path.string() + ": the path names a directory, not a file"};
  }
  const std::filesystem::path directory =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");

  // Create a temporary file next to the destination; O_EXCL so that we never reuse someone
  // else's file, retrying with the next counter value on a clash.
  std::filesystem::path temporary;
  int fd = -1;
  constexpr int kAttempts = 100;
  for (int attempt = 0; attempt < kAttempts && fd < 0; ++attempt) {
    std::string name = ".";
    name += path.filename().string();
    name += '.';
    name += std::to_string(::getpid());
    name += '.';
    name += std::to_string(temporary_counter.fetch_add(1));
    name += ".tmp";
    temporary = directory / name;
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) {
      const int error_number = errno;
      return writeError(path, "cannot create a temporary file in " + directory.string(),
                        error_number);
    }
  }
  if (fd < 0) {
    return writeError(path, "cannot create a temporary file in " + directory.string(), EEXIST);
  }

  // From here on every failure removes the temporary file before returning.
  auto fail = [&](const std::string& what, int error_number) -> Result<void> {
    if (fd >= 0) ::close(fd);
    ::unlink(temporary.c_str());
    return writeError(path, what, error_number);
  };

  const std::uint8_t* data = bytes.data();
  std::size_t remaining = bytes.size();
  while (remaining > 0) {
    const ssize_t written = write ? write(path, fd, data, remaining) : ::write(fd, data, remaining);
    if (written < 0) {
      const int error_number = errno;
      if (error_number == EINTR) continue;
      return fail("writing " + temporary.string() + " failed", error_number);
    }
    data += written;
    remaining -= static_cast<std::size_t>(written);
  }
  // close() can report a deferred write error (e.g. on NFS), so it is checked too.
  const int close_result = ::close(fd);
  const int close_errno = errno;
  fd = -1;
  if (close_result != 0) return fail("closing " + temporary.string() + " failed", close_errno);

  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    return fail("renaming " + temporary.string() + " to " + path.string() + " failed",
                error_number);
  }
  return {};
}

}  // namespace dqanim
