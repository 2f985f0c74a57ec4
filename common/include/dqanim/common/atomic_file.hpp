#pragma once
/// \file
/// Writing a file so that readers never see it half-written: the bytes go to a temporary file in
/// the same directory, which is then renamed over the destination (rename(2) is atomic within one
/// file system). Every file dqanim produces (frames, diff images, JSON) is written this way.
///
/// Durability: the temporary file is *not* fsync'ed before the rename. dqanim's outputs are
/// reproducible from their inputs, and an fsync per frame costs milliseconds on local disks and
/// much more on network file systems. The guarantee is therefore: while the system runs, the
/// destination holds either its old content or the complete new content, never a prefix; after a
/// power loss a just-written file may be empty or missing and must be regenerated.

#include <cstdint>
#include <filesystem>
#include <span>

#include "dqanim/common/result.hpp"

namespace dqanim {

/// Writes `bytes` to `path` atomically (temporary file + rename).
///
/// The temporary file is `<directory of path>/.<file name>.<pid>.<counter>.tmp`, created with
/// O_EXCL (a clash with another writer is retried with the next counter value) and mode 0666
/// filtered by the umask, like any newly created file. An existing file at `path` is replaced;
/// its permissions are not carried over.
///
/// Errors (returned, never thrown): the directory does not exist or is not writable, the disk is
/// full or a write fails, `path` is an existing directory, the rename fails. The message names
/// `path` and the errno text, e.g. "cannot write out/a.png: cannot create a temporary file in
/// out: Permission denied". On every error the temporary file is removed, so neither a partial
/// file under `path` nor a stray temporary is left behind; an existing file at `path` is left
/// untouched.
///
/// Precondition: none; an empty `path` is reported as an error.
Result<void> writeFileAtomically(const std::filesystem::path& path,
                                 std::span<const std::uint8_t> bytes);

}  // namespace dqanim
