// Writes undone as a group (see undoable_writes.hpp).
#include "dqanim/common/undoable_writes.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>

namespace dqanim {

namespace fs = std::filesystem;

namespace {

/// Makes the names of the kept contents of one process distinct (the pid separates processes);
/// counted from 2^31 so that they never meet writeFileAtomically()'s own counter, which counts
/// from 0 (a clash would only fail the link with EEXIST, never replace a file).
std::atomic<unsigned long> kept_counter{1UL << 31};

/// A free name ".NAME.PID.N.tmp" beside `path` (writeFileAtomically()'s scheme).
fs::path keptName(const fs::path& path) {
  const fs::path directory = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::string name = ".";
  name += path.filename().string();
  name += '.';
  name += std::to_string(::getpid());
  name += '.';
  name += std::to_string(kept_counter.fetch_add(1));
  name += ".tmp";
  return directory / name;
}

}  // namespace

UndoableWrites::~UndoableWrites() {
  if (!done_) undoAll();
}

void UndoableWrites::willCreate(const fs::path& dir) {
  std::vector<fs::path> missing;
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(p, ec))) break;
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  created_folders_.insert(created_folders_.end(), missing.begin(), missing.end());
}

Result<void> UndoableWrites::write(const fs::path& path, std::span<const std::uint8_t> bytes,
                                   const WriteCall& call) {
  struct stat st {};
  const bool exists = ::lstat(path.c_str(), &st) == 0;
  fs::path kept;
  bool keep_failed = false;
  if (exists && !S_ISDIR(st.st_mode)) {
    kept = keptName(path);
    // A link keeps the old content where it is; rename() where the file system has no links.
    if (::link(path.c_str(), kept.c_str()) != 0 &&
        (errno == EEXIST || ::rename(path.c_str(), kept.c_str()) != 0)) {
      kept.clear();
      keep_failed = true;  // e.g. a folder that is not writable: the write says so below
    }
  }
  if (auto ok = writeFileAtomically(path, bytes, call); !ok) {
    // The destination was not touched by the failed write: its extra link goes (rename() of
    // two links to one file does nothing), or, renamed away, it is put back.
    struct stat now {};
    if (!kept.empty()) {
      if (::lstat(path.c_str(), &now) == 0) {
        ::unlink(kept.c_str());
      } else {
        ::rename(kept.c_str(), path.c_str());
      }
    }
    return ok;
  }
  if (keep_failed) {
    // Written, but its old content could not be kept: undo() leaves the new one (removing it
    // would lose the file either way).
    return {};
  }
  if (kept.empty()) {
    created_files_.push_back(path);
  } else {
    replaced_.push_back({path, kept});
  }
  return {};
}

void UndoableWrites::undoAll() {
  done_ = true;
  std::error_code ec;
  for (auto it = replaced_.rbegin(); it != replaced_.rend(); ++it) {
    ::rename(it->kept.c_str(), it->path.c_str());
  }
  for (const fs::path& file : created_files_) fs::remove(file, ec);
  // Only folders that are empty again: remove() of a folder with entries fails and keeps it.
  for (auto it = created_folders_.rbegin(); it != created_folders_.rend(); ++it) {
    fs::remove(*it, ec);
  }
}

Error UndoableWrites::undo(Error error) {
  undoAll();
  return error;
}

void UndoableWrites::commit() {
  done_ = true;
  for (const Replaced& r : replaced_) ::unlink(r.kept.c_str());
}

}  // namespace dqanim
