// The process's start, for --stats (see process_start.hpp).
#include "cli/process_start.hpp"

#include <sys/resource.h>

namespace dqanim::cli {
namespace {

ProcessStart g_start;

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; }

}  // namespace

void noteProcessStart() {
  g_start.main = std::chrono::steady_clock::now();
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) == 0) {
    g_start.cpu_before_main_s = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  }
}

const ProcessStart& processStart() { return g_start; }

double secondsSinceMain() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - g_start.main).count();
}

}  // namespace dqanim::cli
