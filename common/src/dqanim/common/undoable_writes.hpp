#pragma once
/// \file
/// A group of files written atomically one by one that is undone as a whole when a later write
/// fails: the files it created are removed, the files it replaced get their old content back,
/// and the folders it created are removed again. A report of many images (image/diff_report.hpp)
/// is written this way, so that a full disk half-way leaves the folder as it was.
///
/// How a replaced file is kept: before the new content is renamed over it, its old content is
/// hard-linked (no data copied, no space needed beyond a directory entry) to a temporary of the
/// destination's own name (".NAME.PID.N.tmp", writeFileAtomically()'s scheme, so that the stale
/// temporaries a killed run leaves are cleaned like any other: removeStaleTemporaries()). Where
/// the file system has no hard links, the old file is renamed there instead (the destination is
/// then briefly missing). undo() renames it back; commit() removes it.
///
///   UndoableWrites writes;
///   writes.willCreate(dir);                       // before create_directories(dir)
///   if (auto ok = writes.write(dir / "a.png", a); !ok) return writes.undo(ok.error());
///   if (auto ok = writes.write(dir / "b.png", b); !ok) return writes.undo(ok.error());
///   writes.commit();

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/result.hpp"

namespace dqanim {

class UndoableWrites {
 public:
  UndoableWrites() = default;
  /// Undoes what was neither committed nor undone (an early return on an error path).
  ~UndoableWrites();
  UndoableWrites(const UndoableWrites&) = delete;
  UndoableWrites& operator=(const UndoableWrites&) = delete;

  /// Notes the folders of `dir` that do not exist yet (the caller creates them next), so that
  /// undo() removes them again, the deepest first. Existing ones are never removed.
  void willCreate(const std::filesystem::path& dir);

  /// writeFileAtomically(path, bytes, call), keeping `path`'s old content first when it exists.
  /// Errors: that of the write (nothing written). When the old content cannot be kept but the
  /// write succeeds (a file system without links nor renames of it), undo() leaves the new one.
  Result<void> write(const std::filesystem::path& path, std::span<const std::uint8_t> bytes,
                     const WriteCall& call = {});

  /// Puts everything back as it was before the first write and returns `error`.
  Error undo(Error error);

  /// Keeps everything written: the old contents kept for undo() are removed.
  void commit();

 private:
  struct Replaced {
    std::filesystem::path path;
    std::filesystem::path kept;  ///< the old content, a temporary beside `path`
  };
  void undoAll();

  std::vector<std::filesystem::path> created_files_;
  std::vector<Replaced> replaced_;
  std::vector<std::filesystem::path> created_folders_;  ///< the deepest last
  bool done_ = false;
};

}  // namespace dqanim
