// Checks on output paths before anything is written (see output_path.hpp).
#include "dqanim/common/output_path.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <optional>

#include "dqanim/common/regular_file.hpp"

namespace dqanim {

namespace fs = std::filesystem;

namespace {

/// The device and inode of `path` (symbolic links followed), when it exists.
std::optional<std::pair<dev_t, ino_t>> identity(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return std::pair{st.st_dev, st.st_ino};
}

/// `path` absolute and lexically normal, with the symbolic links of its existing part resolved.
fs::path normalized(const fs::path& path) {
  std::error_code ec;
  fs::path out = fs::weakly_canonical(path, ec);
  if (ec) out = fs::absolute(path, ec).lexically_normal();
  return out;
}

/// Where the symbolic link `link` points, for messages.
std::string linkTarget(const fs::path& link) {
  std::error_code ec;
  const fs::path target = fs::read_symlink(link, ec);
  return ec ? std::string("?") : target.string();
}

Error badOutput(const fs::path& path, const std::string& reason) {
  return Error{path.string() + ": " + reason, ErrorKind::kBadInput};
}

/// What an existing path that should be a directory is, when it is not one: nothing when it is
/// a directory (or a link to one), else the reason ("is a dangling symbolic link (to T)", …).
/// `st` is its lstat().
std::optional<std::string> notADirectory(const fs::path& path, const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return std::nullopt;
  if (S_ISLNK(st.st_mode)) {
    struct stat target {};
    if (::stat(path.c_str(), &target) == 0) {
      if (S_ISDIR(target.st_mode)) return std::nullopt;
      return "is a symbolic link to " + describeFileType(target.st_mode) + ", not a directory";
    }
    if (errno == ELOOP) return "is a symbolic link loop";
    return "is a dangling symbolic link (to " + linkTarget(path) + ")";
  }
  if (S_ISREG(st.st_mode)) return "is not a directory (it is a regular file)";
  return "is not a directory (it is " + describeFileType(st.st_mode) + ")";
}

}  // namespace

bool sameFile(const fs::path& a, const fs::path& b) {
  const auto ia = identity(a), ib = identity(b);
  if (ia && ib) return *ia == *ib;
  return normalized(a) == normalized(b);
}

bool isSameOrAncestor(const fs::path& directory, const fs::path& path) {
  const auto dir = identity(directory);
  if (!dir) return false;
  for (fs::path p = normalized(path);; p = p.parent_path()) {
    if (identity(p) == dir) return true;
    if (p == p.parent_path()) return false;
  }
}

const InputFile* inputNamed(const std::vector<InputFile>& inputs, const fs::path& output) {
  for (const InputFile& input : inputs) {
    if (sameFile(output, input.path)) return &input;
  }
  return nullptr;
}

std::string outputIsInputMessage(const std::string& what, const fs::path& output,
                                 const InputFile& input, const std::string& detail) {
  return what + " " + output.string() + ": " + (detail.empty() ? "is" : detail) + " " + input.what +
         " (" + input.path.string() + "); an output never replaces an input";
}

Result<void> checkOutputIsNoInput(const std::string& what, const fs::path& output,
                                  const std::vector<InputFile>& inputs) {
  if (const InputFile* input = inputNamed(inputs, output)) {
    return Error{outputIsInputMessage(what, output, *input), ErrorKind::kBadInput};
  }
  return {};
}

Result<void> checkOutputFolderApart(const std::string& what, const fs::path& directory,
                                    const InputFile& input_dir) {
  if (directory.empty()) return {};
  const bool contains = isSameOrAncestor(directory, input_dir.path);
  if (!contains && !isSameOrAncestor(input_dir.path, directory)) return {};
  return Error{what + " " + directory.string() + ": " +
                   (contains ? "is or contains " : "lies in ") + input_dir.what + " (" +
                   input_dir.path.string() + "); an output never replaces an input",
               ErrorKind::kBadInput};
}

Result<void> checkOutputDirectory(const fs::path& directory) {
  struct stat st {};
  if (::lstat(directory.c_str(), &st) == 0) {
    const std::optional<std::string> reason = notADirectory(directory, st);
    if (!reason) return {};
    // The message the frame commands always gave for a file in the way.
    if (S_ISREG(st.st_mode)) return badOutput(directory, "exists and is not a directory");
    return badOutput(directory, *reason);
  }
  if (errno != ENOENT && errno != ENOTDIR) {
    if (errno == ELOOP) return badOutput(directory, "is a symbolic link loop");
    return badOutput(directory, std::string("cannot be examined: ") + std::strerror(errno));
  }
  // Missing: the nearest existing directory above it must be one, so that it can be created.
  for (fs::path parent = directory.parent_path(); !parent.empty(); parent = parent.parent_path()) {
    if (::lstat(parent.c_str(), &st) == 0) {
      const std::optional<std::string> reason = notADirectory(parent, st);
      if (!reason) return {};
      return badOutput(directory, "cannot be created: " + parent.string() + " " + *reason);
    }
    if (errno != ENOENT && errno != ENOTDIR) {
      return badOutput(directory, "cannot be created: " + parent.string() +
                                      " cannot be examined: " + std::strerror(errno));
    }
    if (parent == parent.parent_path()) break;
  }
  return {};  // a relative path whose first component is missing: created in the current one
}

Result<void> checkOutputFile(const fs::path& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) return badOutput(file, "is a directory");
  if (!file.has_parent_path()) return {};
  if (auto parent = checkOutputDirectory(file.parent_path()); !parent) {
    return badOutput(file, "cannot be written: " + parent.error().message);
  }
  return {};
}

}  // namespace dqanim
