#include "dqanim/common/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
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

namespace {

/// A decimal number, or nothing.
std::optional<long> decimal(std::string_view text) {
  if (text.empty() || text.size() > 18) return std::nullopt;
  long value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  return value;
}

/// Whether process `pid` is gone (or is this one): its temporary files are then stale.
bool stalePid(long pid) {
  if (pid <= 0) return false;
  if (pid == static_cast<long>(::getpid())) return true;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

std::optional<AtomicTemporaryName> parseAtomicTemporaryName(std::string_view name) {
  constexpr std::string_view kSuffix = ".tmp";
  if (name.size() < 1 + kSuffix.size() || name.front() != '.' || !name.ends_with(kSuffix)) {
    return std::nullopt;
  }
  std::string_view rest = name.substr(1, name.size() - 1 - kSuffix.size());  // NAME.PID.N
  const std::size_t last = rest.rfind('.');
  if (last == std::string_view::npos || !decimal(rest.substr(last + 1))) return std::nullopt;
  rest = rest.substr(0, last);
  const std::size_t middle = rest.rfind('.');
  if (middle == std::string_view::npos || middle == 0) return std::nullopt;
  const std::optional<long> pid = decimal(rest.substr(middle + 1));
  if (!pid) return std::nullopt;
  return AtomicTemporaryName{std::string(rest.substr(0, middle)), *pid};
}

Result<int> removeStaleAtomicTemporaries(
    const std::filesystem::path& directory,
    const std::function<bool(const std::string& destination)>& ours) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) return 0;
  int removed = 0;
  for (fs::directory_iterator it(directory, ec), end; !ec && it != end; it.increment(ec)) {
    const std::optional<AtomicTemporaryName> temporary =
        parseAtomicTemporaryName(it->path().filename().string());
    if (!temporary || (ours && !ours(temporary->destination)) || !stalePid(temporary->pid)) {
      continue;
    }
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    if (::unlink(it->path().c_str()) != 0 && errno != ENOENT) {
      return Error{
          "cannot remove the stale temporary file " + it->path().string() + ": " + errnoText(errno),
          ErrorKind::kFailure};
    }
    ++removed;
  }
  return removed;
}

Result<int> removeStaleTemporariesOf(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  return removeStaleAtomicTemporaries(file.has_parent_path() ? file.parent_path() : ".",
                                      [&name](const std::string& d) { return d == name; });
}

}  // namespace dqanim
