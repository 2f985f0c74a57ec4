// The import helper in a child process under limits (see isolated_import.hpp).
#include "isolated_import.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <thread>

#include "dqanim/common/number_format.hpp"
#include "dqanim/common/regular_file.hpp"
#include "dqanim/common/sanitizers.hpp"
#include "dqanim/renderer/mesh_loader.hpp"

namespace dqanim::renderer {
namespace {

using Clock = std::chrono::steady_clock;

/// The descriptor the child reports an execve() failure on (close-on-exec: success closes it).
constexpr int kExecErrorFd = 3;
/// Read the answer this much at a time.
constexpr std::size_t kReadChunk = std::size_t{1} << 20;

/// Everything the child needs between vfork() and execve(), prepared before vfork() so that the
/// child allocates nothing.
struct ChildSetup {
  const char* program;
  char* const* argv;
  char* const* envp;
  int devnull;
  int answer_write;
  int exec_error_write;
  bool limit_memory;
  struct rlimit memory;
  struct rlimit cpu;
  pid_t parent;
};

/// A descriptor moved to 10 or above (so that putting descriptors at 0–3 clobbers none of them);
/// -1 on failure.
int raised(int fd) { return ::fcntl(fd, F_DUPFD_CLOEXEC, 10); }

/// The child between vfork() and execve(): raw system calls only (it shares the parent's memory, and
/// the parent may have other threads holding locks), no heap, no C++ objects.
[[noreturn]] void execChild(const ChildSetup& s) {
  const int devnull = raised(s.devnull);
  const int answer = raised(s.answer_write);
  const int exec_error = raised(s.exec_error_write);
  if (devnull < 0 || answer < 0 || exec_error < 0) ::_exit(126);
  if (::dup2(devnull, 0) < 0 || ::dup2(answer, 1) < 0 || ::dup2(devnull, 2) < 0 ||
      ::dup3(exec_error, kExecErrorFd, O_CLOEXEC) < 0) {
    ::_exit(126);
  }
  // Nothing else of the parent's (GL drivers, other pipes) reaches the helper.
  if (::close_range(kExecErrorFd + 1, ~0U, 0) != 0) {
    for (int fd = kExecErrorFd + 1; fd < 1024; ++fd) ::close(fd);
  }
  if (s.limit_memory) ::setrlimit(RLIMIT_AS, &s.memory);
  ::setrlimit(RLIMIT_CPU, &s.cpu);
  const struct rlimit no_core = {0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != s.parent) ::_exit(126);  // the parent died before prctl()
  sigset_t none;
  ::sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::execve(s.program, s.argv, s.envp);
  const int error = errno;
  [[maybe_unused]] const ssize_t written = ::write(kExecErrorFd, &error, sizeof error);
  ::_exit(127);
}

/// A limit of `value`, never above the hard limit this process already has (which it cannot raise).
struct rlimit limitOf(int resource, rlim_t soft, rlim_t hard) {
  struct rlimit current {};
  if (::getrlimit(resource, &current) == 0 && current.rlim_max != RLIM_INFINITY) {
    soft = std::min(soft, current.rlim_max);
    hard = std::min(hard, current.rlim_max);
  }
  return {soft, hard};
}

/// This process's environment, with glibc's malloc told to use transparent huge pages. A fresh
/// process faults in every page it touches, and assimp's OBJ reader alone zeroes a 16 MiB buffer:
/// 4,600 page faults and 68 ms of CPU per OBJ import on this VM, against 520 faults and 17 ms with
/// huge pages (measured; docs/robustness.md). No effect where huge pages are off.
std::vector<std::string> childEnvironment() {
  constexpr std::string_view kTunables = "GLIBC_TUNABLES=";
  constexpr const char* kHugePages = "glibc.malloc.hugetlb=1";
  std::vector<std::string> out;
  std::string tunables;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    const std::string_view entry(*e);
    if (entry.substr(0, kTunables.size()) == kTunables) {
      tunables = std::string(entry) + ":" + kHugePages;
    } else {
      out.emplace_back(entry);
    }
  }
  out.push_back(tunables.empty() ? std::string(kTunables) + kHugePages : tunables);
  return out;
}

std::string formatSeconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", seconds);
  return text;
}

/// Waits for `pid` until `deadline`; true with its status when it exited by then.
bool reapBy(pid_t pid, Clock::time_point deadline, int& status) {
  auto pause = std::chrono::microseconds(100);
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return true;
    if (r < 0 && errno != EINTR) {
      status = 0;  // ECHILD: SIGCHLD ignored, the child reaped by the system
      return true;
    }
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(10000));
  }
}

}  // namespace

std::string signalName(int sig) {
  if (const char* abbreviation = ::sigabbrev_np(sig)) return std::string("SIG") + abbreviation;
  return "signal " + std::to_string(sig);
}

namespace {

/// A started helper: its process and the read end of its answer pipe.
struct StartedHelper {
  pid_t pid = -1;
  UniqueFd answer;
};

Error cannotStart(const char* what) {
  return Error{std::string("the importer cannot be started (") + what + ": " +
               std::strerror(errno) + ")"};
}

/// Starts `words[0] words[1…]` as execChild() describes, under `limits`. On success the caller
/// must reap the child.
Result<StartedHelper> startHelper(std::vector<std::string>& words, const HelperLimits& limits,
                                  ChildSetup& setup) {
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::vector<std::string> environment = childEnvironment();
  std::vector<char*> envp;
  for (std::string& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);

  int answer[2] = {-1, -1};
  int exec_error[2] = {-1, -1};
  if (::pipe2(answer, O_CLOEXEC) != 0) return cannotStart("pipe");
  UniqueFd answer_read(answer[0]), answer_write(answer[1]);
  if (::pipe2(exec_error, O_CLOEXEC) != 0) return cannotStart("pipe");
  UniqueFd exec_error_read(exec_error[0]), exec_error_write(exec_error[1]);
  UniqueFd devnull(::open("/dev/null", O_RDWR | O_CLOEXEC));
  if (devnull.get() < 0) return cannotStart("/dev/null");

  setup.program = words[0].c_str();
  setup.argv = argv.data();
  setup.envp = envp.data();
  setup.devnull = devnull.get();
  setup.answer_write = answer_write.get();
  setup.exec_error_write = exec_error_write.get();
  // Sanitizers' shadow memory needs terabytes of address space: those builds import unlimited.
  setup.limit_memory = !kSanitizerShadowMemory && limits.memory_bytes > 0;
  setup.memory = limitOf(RLIMIT_AS, limits.memory_bytes, limits.memory_bytes);
  // SIGXCPU at the soft limit, SIGKILL at the hard one; one second past the wall-clock deadline,
  // so that the CPU limit only ends a child whose parent no longer watches it.
  const auto cpu_seconds = static_cast<rlim_t>(std::ceil(limits.seconds)) + 1;
  setup.cpu = limitOf(RLIMIT_CPU, cpu_seconds, cpu_seconds + 1);
  setup.parent = ::getpid();

  const pid_t pid = ::vfork();
  if (pid < 0) return cannotStart("vfork");
  if (pid == 0) execChild(setup);
  answer_write = UniqueFd();
  exec_error_write = UniqueFd();

  // The exec-error pipe closes at execve() (close-on-exec) or carries its errno.
  int exec_errno = 0;
  ssize_t got = 0;
  do {
    got = ::read(exec_error_read.get(), &exec_errno, sizeof exec_errno);
  } while (got < 0 && errno == EINTR);
  if (got == static_cast<ssize_t>(sizeof exec_errno)) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return Error{"the import helper " + words[0] + " could not be started (" +
                 std::strerror(exec_errno) + ")"};
  }
  return StartedHelper{pid, std::move(answer_read)};
}

/// What reading the answer came to.
enum class AnswerEnd { kComplete, kTimedOut, kTooLong };

/// Reads the answer from `fd` into `data` until the child closes it, the deadline passes or the
/// answer outgrows limits.max_answer_bytes.
AnswerEnd readAnswer(int fd, Clock::time_point deadline, const HelperLimits& limits,
                     std::vector<std::uint8_t>& data) {
  // A larger pipe buffer means fewer wake-ups for a big mesh (best effort: 64 KiB otherwise).
  ::fcntl(fd, F_SETPIPE_SZ, static_cast<int>(kReadChunk));
  std::vector<std::uint8_t> chunk(kReadChunk);
  bool sized = false;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return AnswerEnd::kTimedOut;
    struct pollfd p = {fd, POLLIN, 0};
    const int ready =
        ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count() + 1, INT_MAX)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return AnswerEnd::kComplete;
    if (ready == 0) continue;
    const ssize_t n = ::read(fd, chunk.data(), chunk.size());
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) return AnswerEnd::kComplete;  // 0: the child closed its end
    if (data.size() + static_cast<std::size_t>(n) > limits.max_answer_bytes) {
      return AnswerEnd::kTooLong;
    }
    data.insert(data.end(), chunk.data(), chunk.data() + n);
    if (!sized && limits.announced_size) {
      const std::uint64_t announced = limits.announced_size(data);
      if (announced > 0) {
        sized = true;
        if (announced <= limits.max_answer_bytes) data.reserve(static_cast<std::size_t>(announced));
      }
    }
  }
}

/// The error for a child that ended with `status` without a usable answer; none for exit 0.
Result<void> judgeExit(int status, const HelperLimits& limits, const ChildSetup& setup) {
  if (WIFSIGNALED(status)) {
    if (WTERMSIG(status) == SIGXCPU) {  // RLIMIT_CPU
      return Error{"the import took longer than " + formatSeconds(limits.seconds)};
    }
    return Error{"the importer crashed (" + signalName(WTERMSIG(status)) + ")"};
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == kMeshImportOutOfMemoryExit) {
    return Error{setup.limit_memory
                     ? "the import ran out of the " +
                           formatByteSize(static_cast<std::uint64_t>(setup.memory.rlim_cur)) +
                           " memory limit"
                     : std::string("the import ran out of memory")};
  }
  if (code != 0) return Error{"the importer failed (exit status " + std::to_string(code) + ")"};
  return {};
}

}  // namespace

Result<std::vector<std::uint8_t>> runImportHelper(const std::filesystem::path& helper,
                                                  const std::vector<std::string>& args,
                                                  const std::filesystem::path& file,
                                                  const HelperLimits& limits) {
  std::vector<std::string> words;
  words.push_back(helper.string());
  words.insert(words.end(), args.begin(), args.end());
  words.push_back(file.string());
  ChildSetup setup{};
  const Clock::time_point deadline =
      Clock::now() +
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.seconds));
  auto started = startHelper(words, limits, setup);
  if (!started) return started.error();

  std::vector<std::uint8_t> data;
  AnswerEnd end = readAnswer(started->answer.get(), deadline, limits, data);
  started->answer = UniqueFd();
  int status = 0;
  if (end != AnswerEnd::kComplete || !reapBy(started->pid, deadline, status)) {
    // Still running: no answer is coming that can be used.
    ::kill(started->pid, SIGKILL);
    while (::waitpid(started->pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (end != AnswerEnd::kTooLong) end = AnswerEnd::kTimedOut;
  }
  if (end == AnswerEnd::kTooLong) {
    return Error{"the importer's answer is longer than " + formatByteSize(limits.max_answer_bytes)};
  }
  if (end == AnswerEnd::kTimedOut) {
    return Error{"the import took longer than " + formatSeconds(limits.seconds)};
  }
  if (auto judged = judgeExit(status, limits, setup); !judged) return judged.error();
  return data;
}

}  // namespace dqanim::renderer
