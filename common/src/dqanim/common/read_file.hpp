#pragma once
/// \file
/// Reading a whole input file into memory, with a size limit and messages that name the file:
/// every file dqanim reads (scene files, factor input, PNG images, meshes) goes through here, so
/// that a wrong path to a huge file, a directory or a FIFO is refused the same way everywhere.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "dqanim/common/result.hpp"

namespace dqanim {

/// The whole content of the regular file at `path`, at most `max_bytes` long.
///
/// `what` names the kind of file the caller expects, with its article ("a scene file", "a PNG
/// file"); messages start with the path as given:
/// - "PATH: cannot open: ERRNO TEXT" ("No such file or directory", "Permission denied");
/// - "PATH: is a directory, not WHAT" and "PATH: is not a regular file" (a FIFO, a device, a
///   socket: /dev/stdin and /dev/zero included);
/// - "PATH: is larger than LIMIT (N bytes), the limit for WHAT", LIMIT in bytes or, when it is a
///   whole number of them, GiB / MiB / KiB ("64 MiB");
/// - "PATH: cannot read: ERRNO TEXT".
/// The file is opened with O_NONBLOCK before fstat() tells what it is, so that opening a FIFO
/// never waits for a writer; it is read with plain read(2) calls (EINTR retried) until the end,
/// and a file that grows past the limit while it is read is refused too. Never throws, except
/// std::bad_alloc when `max_bytes` of memory are not available.
Result<std::string> readFileBounded(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                    std::string_view what);

/// Everything readable from the open descriptor `fd` (a pipe, a terminal, a file) up to its end,
/// at most `max_bytes`; for input that is not a file, such as standard input. Messages start with
/// `name`: "NAME: is larger than LIMIT, the limit for WHAT" and "NAME: cannot read: ERRNO TEXT".
/// `fd` stays open. The sibling of readFileBounded(), which reads through this.
Result<std::string> readDescriptorBounded(int fd, std::uintmax_t max_bytes, std::string_view name,
                                          std::string_view what);

}  // namespace dqanim
