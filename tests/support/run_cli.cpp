// Running programs from tests (see run_cli.hpp): fork and execve with three pipes, no shell.
#include "support/run_cli.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <stdexcept>

#include "dqanim/common/sanitizers.hpp"

extern char** environ;

namespace dqanim::test {
namespace {

/// The test's environment with `changes` applied ("NAME=VALUE" sets, "NAME" removes).
std::vector<std::string> environment(const std::vector<std::string>& changes) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) env.emplace_back(*e);
  for (const std::string& change : changes) {
    const std::string name = change.substr(0, change.find('='));
    std::erase_if(env, [&](const std::string& e) { return e.rfind(name + "=", 0) == 0; });
    if (change.find('=') != std::string::npos) env.push_back(change);
  }
  return env;
}

/// Pointers to the strings, null-terminated, for execve().
std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

void makePipe(int fds[2]) {
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("pipe2: ") + std::strerror(errno));
  }
}

/// Writes `input` to `in_fd` and reads `out_fd` and `err_fd` to their ends, all at once (so that
/// neither side waits on a full pipe); closes the three descriptors.
void collect(int in_fd, int out_fd, int err_fd, const std::string& input, CliRun& run) {
  std::size_t written = 0;
  if (input.empty()) {
    ::close(in_fd);
    in_fd = -1;
  }
  char buffer[1 << 16];
  while (out_fd >= 0 || err_fd >= 0) {
    pollfd fds[3] = {{in_fd, POLLOUT, 0}, {out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
    if (::poll(fds, 3, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (in_fd >= 0 && fds[0].revents != 0) {
      const ssize_t n = ::write(in_fd, input.data() + written, input.size() - written);
      if (n > 0) written += static_cast<std::size_t>(n);
      // All written, or the program stopped reading (EPIPE): its standard input ends here.
      if (written == input.size() || (n < 0 && errno != EAGAIN && errno != EINTR)) {
        ::close(in_fd);
        in_fd = -1;
      }
    }
    for (int k = 1; k <= 2; ++k) {
      int& fd = k == 1 ? out_fd : err_fd;
      if (fd < 0 || fds[k].revents == 0) continue;
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n > 0) {
        (k == 1 ? run.out : run.err).append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
        ::close(fd);
        fd = -1;
      }
    }
  }
  if (in_fd >= 0) ::close(in_fd);
}

}  // namespace

RunningProgram::~RunningProgram() {
  if (!finished_) finish();
}

CliRun RunningProgram::finish() {
  if (finished_) return *finished_;
  int status = 0;
  rusage usage{};  // the child's (and the children it waited for) peak resident set size
  if (time_limit_s_ > 0) {
    // Wait before joining the collector: a hanging process keeps its pipes open.
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(time_limit_s_);
    pid_t done = 0;
    while ((done = ::wait4(pid_, &status, WNOHANG, &usage)) == 0 &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (done == 0) {
      ::kill(pid_, SIGKILL);
      run_.timed_out = true;
      while (::wait4(pid_, &status, 0, &usage) < 0 && errno == EINTR) {
      }
    }
  } else {
    while (::wait4(pid_, &status, 0, &usage) < 0 && errno == EINTR) {
    }
  }
  run_.peak_rss_bytes = static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;  // Linux: KiB
  if (collector_.joinable()) collector_.join();
  run_.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  finished_ = run_;
  return run_;
}

std::unique_ptr<RunningProgram> startProgram(const std::filesystem::path& program,
                                             const std::vector<std::string>& args,
                                             const RunOptions& options) {
  // A program that exits without reading all of its input must not kill the test with SIGPIPE;
  // the child gets the default action back before execve().
  std::signal(SIGPIPE, SIG_IGN);
  // Everything the child needs is prepared before fork(): after it, only async-signal-safe calls.
  std::vector<std::string> argv_strings = {program.string()};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<std::string> env_strings = environment(options.env);
  std::vector<char*> argv = pointers(argv_strings), envp = pointers(env_strings);
  const std::string cwd = options.cwd.string();
  const std::string stdout_path = options.stdout_path.string();
  const rlim_t memory_limit = kSanitizerShadowMemory ? 0 : options.memory_limit_bytes;
  int in[2], out[2], err[2];
  makePipe(in);
  makePipe(out);
  makePipe(err);

  auto started = std::unique_ptr<RunningProgram>(new RunningProgram());
  const pid_t pid = ::fork();
  if (pid == 0) {
    if ((!cwd.empty() && ::chdir(cwd.c_str()) != 0) || ::dup2(in[0], 0) < 0 ||
        ::dup2(out[1], 1) < 0 || ::dup2(err[1], 2) < 0) {
      ::_exit(127);
    }
    if (!stdout_path.empty()) {
      const int fd = ::open(stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
      if (fd < 0 || ::dup2(fd, 1) < 0) ::_exit(127);
      ::close(fd);
    }
    std::signal(SIGPIPE, SIG_DFL);
    if (memory_limit != 0) {
      const rlimit limit{memory_limit, memory_limit};
      if (::setrlimit(RLIMIT_AS, &limit) != 0) ::_exit(127);
    }
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  ::close(err[1]);
  if (pid < 0) {
    const int error_number = errno;
    ::close(in[1]);
    ::close(out[0]);
    ::close(err[0]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(error_number));
  }
  ::fcntl(in[1], F_SETFL, O_NONBLOCK);
  started->pid_ = pid;
  started->time_limit_s_ = options.time_limit_s;
  started->collector_ =
      std::thread(collect, in[1], out[0], err[0], options.stdin_text, std::ref(started->run_));
  return started;
}

CliRun runProgram(const std::filesystem::path& program, const std::vector<std::string>& args,
                  const RunOptions& options) {
  return startProgram(program, args, options)->finish();
}

std::filesystem::path cliPath() { return DQANIM_CLI; }

CliRun runCli(const std::vector<std::string>& args, const RunOptions& options) {
  return runProgram(cliPath(), args, options);
}

std::unique_ptr<RunningProgram> startCli(const std::vector<std::string>& args,
                                         const RunOptions& options) {
  return startProgram(cliPath(), args, options);
}

}  // namespace dqanim::test
