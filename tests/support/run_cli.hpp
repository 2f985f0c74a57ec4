#pragma once
/// \file
/// Running programs from tests, the built `dqanim` above all: arguments passed as they are (no
/// shell, so no quoting), standard input given as text, standard output and error captured
/// separately, the exit code. Every test that starts a process goes through here.

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace dqanim::test {

/// What a finished process left.
struct CliRun {
  /// The exit status, or 128 + the signal number when a signal ended the process (as shells
  /// report it); 127 when the program could not be started.
  int exit_code = -1;
  /// Whether the process was killed for running past RunOptions::time_limit_s (exit_code is then
  /// 128 + SIGKILL).
  bool timed_out = false;
  /// The peak resident set size of the process in bytes (wait4()'s ru_maxrss: the largest of the
  /// process and the children it waited for, such as the isolated mesh import; it starts from
  /// the test's own size at the fork).
  std::uint64_t peak_rss_bytes = 0;
  std::string out;  ///< everything written to standard output
  std::string err;  ///< everything written to standard error
};

/// How to start a process (each member has a default, so that designated initializers may name
/// only some: `{.cwd = dir}`).
struct RunOptions {
  /// The working directory; empty: the test's own.
  std::filesystem::path cwd{};
  /// Standard input, written to a pipe that is then closed; an empty text reads as at the end of
  /// /dev/null.
  std::string stdin_text{};
  /// Changes to the test's environment: "NAME=VALUE" sets NAME, "NAME" alone removes it.
  std::vector<std::string> env{};
  /// Wall-clock seconds after which the process is killed (SIGKILL) and CliRun::timed_out set, so
  /// that a hang fails fast; 0: no limit.
  double time_limit_s = 0;
  /// The process's address-space limit (RLIMIT_AS) in bytes, so that runaway memory fails fast
  /// instead of taking the machine; 0: the test's own. Not applied in AddressSanitizer builds,
  /// whose shadow memory needs terabytes of address space.
  std::uint64_t memory_limit_bytes = 0;
  /// A file standard output goes to instead of the pipe (opened for writing, created when
  /// missing), e.g. "/dev/full" to make every write fail with ENOSPC; CliRun::out stays empty.
  /// Empty: captured.
  std::filesystem::path stdout_path{};
};

/// A process started by startProgram(), its output collected in the background (so that it never
/// blocks on a full pipe) until finish().
class RunningProgram {
 public:
  RunningProgram(const RunningProgram&) = delete;
  RunningProgram& operator=(const RunningProgram&) = delete;
  RunningProgram(RunningProgram&&) = delete;
  ~RunningProgram();  ///< finishes the process if finish() was not called

  pid_t pid() const { return pid_; }

  /// Waits for the process to end and returns what it wrote and its exit code.
  CliRun finish();

 private:
  friend std::unique_ptr<RunningProgram> startProgram(const std::filesystem::path&,
                                                      const std::vector<std::string>&,
                                                      const RunOptions&);
  RunningProgram() = default;

  pid_t pid_ = -1;
  double time_limit_s_ = 0;
  std::thread collector_;
  CliRun run_;
  std::optional<CliRun> finished_;
};

/// Starts `program ARGS...` (argv[0] is the program's path) with `options`. For tests that act
/// on the process while it runs (e.g. send it a signal); runProgram() waits for it.
std::unique_ptr<RunningProgram> startProgram(const std::filesystem::path& program,
                                             const std::vector<std::string>& args,
                                             const RunOptions& options = {});

/// Runs `program ARGS...` with `options` and waits for it.
CliRun runProgram(const std::filesystem::path& program, const std::vector<std::string>& args,
                  const RunOptions& options = {});

/// The built `dqanim` binary (the test suite's CMake gives its path once, to this library).
std::filesystem::path cliPath();

/// Runs `dqanim ARGS...` with `options` and waits for it.
CliRun runCli(const std::vector<std::string>& args, const RunOptions& options = {});

/// Starts `dqanim ARGS...` with `options` (see startProgram()).
std::unique_ptr<RunningProgram> startCli(const std::vector<std::string>& args,
                                         const RunOptions& options = {});

}  // namespace dqanim::test
