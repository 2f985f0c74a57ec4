#pragma once
/// \file
/// Running the import helper in a child process under limits and collecting its answer (layer 2
/// of mesh_loader.hpp).
///
/// The child is started with vfork() and execve(). Between the two it makes raw system calls only,
/// on its own stack frame, touching no heap and no lock: dup2() of stdin and stderr to /dev/null
/// and of stdout to the answer pipe, close_range() of every other descriptor, setrlimit() of
/// RLIMIT_AS (the memory limit), RLIMIT_CPU (the time limit + 1 s: SIGXCPU, then SIGKILL a second
/// later) and RLIMIT_CORE (0: a crash leaves no core file), prctl(PR_SET_PDEATHSIG, SIGKILL) so
/// that the child dies with its parent, and an empty signal mask; an execve() failure is reported
/// through a close-on-exec pipe. The limits are per process: the parent's stay as they were. The
/// child gets this process's environment with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 added (huge
/// pages for its heap: a quarter of the CPU time of a fresh OBJ import; isolated_import.cpp).
///
/// Why vfork() and not fork(): fork() copied the page tables of the render process (the GL pool
/// makes it hundreds of MB resident) and then made the parent take a copy-on-write fault on every
/// page it wrote — 150 ms of CPU per mesh for `dqanim render` of the mesh scene on this VM, against
/// 15 ms with vfork(), which shares the address space until execve() (measured; docs/robustness.md).
///
/// The parent reads the answer with poll() until a wall-clock deadline, at most
/// `max_answer_bytes`, then kills the child (SIGKILL) if it is still there and reaps it.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"

namespace dqanim::renderer {

struct HelperLimits {
  std::uint64_t memory_bytes = 0;  ///< RLIMIT_AS; 0: none
  double seconds = 0;              ///< the wall-clock deadline (> 0)
  std::uint64_t max_answer_bytes = 0;
  /// Optional: the answer's total length as its first bytes announce it (0: not known yet), so
  /// that the buffer is allocated once instead of grown (growing copied a large mesh twice and
  /// touched twice the pages). Only a hint: the length read is what counts.
  std::function<std::uint64_t(std::span<const std::uint8_t>)> announced_size;
};

/// Runs `helper args… file` and returns what it wrote to stdout when it exited with status 0.
///
/// Errors are the reason alone: "the importer crashed (SIGSEGV)" (any signal but the limits'),
/// "the import ran out of the 4 GiB memory limit" (exit status kMeshImportOutOfMemoryExit; the
/// limit as applied, which an inherited lower hard limit lowers),
/// "the import took longer than 20 s" (the deadline or SIGXCPU), "the importer failed (exit
/// status 5)", "the importer's answer is longer than N bytes", "the import helper … could not be
/// started (No such file or directory)".
Result<std::vector<std::uint8_t>> runImportHelper(const std::filesystem::path& helper,
                                                  const std::vector<std::string>& args,
                                                  const std::filesystem::path& file,
                                                  const HelperLimits& limits);

/// The name of signal `sig`: "SIGSEGV", or "signal 77" for one without a name.
std::string signalName(int sig);

}  // namespace dqanim::renderer
