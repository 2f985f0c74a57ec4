#pragma once
/// \file
/// When this process started, for the start-up figures of `--stats`: run() notes the time it was
/// entered and the CPU time the process had used by then (exec, the dynamic linker mapping and
/// relocating the libraries, static constructors), which is the wall time before main() to within
/// page-cache misses: that part of start-up is single-threaded.

#include <chrono>

namespace dqanim::cli {

struct ProcessStart {
  std::chrono::steady_clock::time_point main{};  ///< when run() was entered
  double cpu_before_main_s = 0.0;                ///< user + system CPU time used by then
};

/// Notes the start (the first thing run() does).
void noteProcessStart();
/// What noteProcessStart() noted (zero before it).
const ProcessStart& processStart();
/// Seconds since run() was entered.
double secondsSinceMain();

}  // namespace dqanim::cli
