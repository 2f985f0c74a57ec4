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
///
/// Example:
///
///     const std::vector<std::uint8_t> bytes = {'h', 'i', '\n'};
///     auto written = writeFileAtomically("out/hi.txt", bytes);
///     if (!written) report(written.error().message);  // names the path and errno's text

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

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

/// The write(2) of the bytes to the temporary file: `destination` is the file being written
/// (`path` above), `fd` the temporary's descriptor. Same contract as write(2): the number of
/// bytes written, or -1 with errno set.
///
/// A test seam for faults no test can cause at will: a replacement that fails a chosen file's
/// write with ENOSPC is a full disk at exactly that file (tests/preview/render_job_test.cpp,
/// tests/image/atomic_file_test.cpp). Production code passes none.
using WriteCall = std::function<ssize_t(const std::filesystem::path& destination, int fd,
                                        const void* data, std::size_t size)>;

/// writeFileAtomically() with its write(2) calls made by `write` (write(2) itself when empty).
/// Every failure of `write` is handled as a failing write(2) is: the temporary file is removed and
/// the error names `path` and errno's text.
Result<void> writeFileAtomically(const std::filesystem::path& path,
                                 std::span<const std::uint8_t> bytes, const WriteCall& write);

/// What a temporary file name of writeFileAtomically() says: ".NAME.PID.N.tmp".
struct AtomicTemporaryName {
  std::string destination;  ///< NAME, the file name the temporary was to become
  long pid = 0;             ///< the process that wrote it
};

/// `name` (a file name, no folder) read as writeFileAtomically()'s temporary, or nothing when it is
/// not one (PID and N must be decimal numbers, NAME non-empty).
std::optional<AtomicTemporaryName> parseAtomicTemporaryName(std::string_view name);

/// Removes the temporaries that killed writers left in `directory`: regular files (not links)
/// named as writeFileAtomically() names them whose destination name `ours` accepts (every name
/// when empty) and whose process is gone. Every command that writes calls it for the folders it
/// writes, with the names it writes, before it writes. The number removed; errors: a file that
/// cannot be removed. A missing `directory` removes nothing.
///
/// Stale means: the PID is not a running process (kill(PID, 0) fails with ESRCH), or is this
/// process's own (none of its writes has begun when it cleans). Not an age: a temporary is
/// written in one go from bytes already in memory, but a large one on a slow or network disk may
/// take minutes, and a killed run's temporaries should go at the next run, not after a delay. A
/// PID reused by an unrelated process keeps its file until that process ends (harmless: a
/// temporary is never read). A writer on another machine sharing the folder has a PID of that
/// machine; `ours` restricts the cleaning to names this run is about to replace itself, which two
/// machines writing the same file would race for anyway.
Result<int> removeStaleAtomicTemporaries(
    const std::filesystem::path& directory,
    const std::function<bool(const std::string& destination)>& ours = {});

/// removeStaleAtomicTemporaries() of the one file `file` in its folder, before it is written.
Result<int> removeStaleTemporariesOf(const std::filesystem::path& file);

}  // namespace dqanim
