#pragma once
/// \file
/// Checks on a path before anything is written to it: that it is not one of the command's inputs
/// (so that no output ever replaces a file it was made from), and that it can become the output
/// directory or file it is meant to be. Both run before any work starts, so that the same mistake
/// always gets the same answer, before a GL context or a comparison has cost anything.
///
/// Identity: two paths name the same file when stat(2) of both succeeds and gives the same
/// st_dev and st_ino (symbolic links followed, so a link to a file is that file, and hard links
/// are one file); when either does not exist, when their absolute, lexically normal forms with
/// the symbolic links of their existing parents resolved (std::filesystem::weakly_canonical) are
/// equal.

#include <filesystem>
#include <string>

#include "dqanim/common/input_file.hpp"
#include "dqanim/common/result.hpp"

namespace dqanim {

/// Whether `a` and `b` name the same file (see the file comment). Never fails: a path that
/// cannot be examined is compared by its lexically normal absolute form.
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

/// Whether `directory` is `path` or one of the directories above it (by identity, after the
/// symbolic links of `path` are resolved): writing into `directory`'s tree may then reach
/// `path`. False when `directory` does not exist.
bool isSameOrAncestor(const std::filesystem::path& directory, const std::filesystem::path& path);

/// Checks that `directory` is, or can be created as, a directory (with its parents). Errors
/// (ErrorKind::kBadInput), each starting with `directory`:
///   "DIR: exists and is not a directory"
///   "DIR: is a dangling symbolic link (to TARGET)"
///   "DIR: is a symbolic link loop"
///   "DIR: cannot be created: PARENT is not a directory (it is a regular file)"
///   "DIR: cannot be created: PARENT is a dangling symbolic link (to TARGET)"
///   "DIR: cannot be examined: REASON" (e.g. Permission denied)
/// Whether the directory is writable is found out by the first write (a failure while running).
Result<void> checkOutputDirectory(const std::filesystem::path& directory);

/// Checks that `file` can be written as a file whose missing parent directories are created:
/// it is not an existing directory ("FILE: is a directory"), and its parent passes
/// checkOutputDirectory() ("FILE: cannot be written: " and that error). An existing file, or a symbolic
/// link (which the atomic write replaces, leaving its target alone), is fine.
Result<void> checkOutputFile(const std::filesystem::path& file);

}  // namespace dqanim
