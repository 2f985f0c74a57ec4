#pragma once
// Running the built `dqanim` binary from tests: argument vectors, exit codes, captured output.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "image/image_test_support.hpp"

namespace dqanim::test {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Starts `dqanim ARGS...` in `cwd` with stdout/stderr to files in `scratch`; returns the pid.
inline pid_t startDqanim(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                         const std::filesystem::path& scratch,
                         const std::vector<std::string>& env = {}) {
  const std::string out = (scratch / "stdout.txt").string();
  const std::string err = (scratch / "stderr.txt").string();
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(126);
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, 1);
    dup2(e, 2);
    for (const std::string& kv : env) putenv(const_cast<char*>(kv.c_str()));
    std::vector<std::string> all = {DQANIM_CLI};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

inline CliRun finishDqanim(pid_t pid, const std::filesystem::path& scratch) {
  int status = 0;
  waitpid(pid, &status, 0);
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  const auto o = readBytes(scratch / "stdout.txt"), e = readBytes(scratch / "stderr.txt");
  run.out.assign(o.begin(), o.end());
  run.err.assign(e.begin(), e.end());
  return run;
}

/// Runs `dqanim ARGS...` in `cwd` and waits for it.
inline CliRun runDqanim(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                        const std::filesystem::path& scratch,
                        const std::vector<std::string>& env = {}) {
  return finishDqanim(startDqanim(args, cwd, scratch, env), scratch);
}

/// The names of the files in `dir`, sorted (empty when it does not exist).
inline std::vector<std::string> fileNames(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

inline std::string sceneFile(const std::string& name) {
  return (std::filesystem::path(DQANIM_SOURCE_DIR) / "scenes" / name).string();
}

}  // namespace dqanim::test
