#pragma once
// A Google Benchmark console reporter that also keeps, per benchmark function, the fastest wall
// and CPU time of its runs (repetitions included), for the ratios a benchmark prints at its end
// against a baseline of the same run. The fastest run is the one least disturbed by other work
// on a shared machine.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace dqanim::bench {

class FastestReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      const std::string name = run.run_name.function_name;
      for (auto [map, time] : {std::pair{&wall_, run.GetAdjustedRealTime()},
                               std::pair{&cpu_, run.GetAdjustedCPUTime()}}) {
        auto [it, inserted] = map->try_emplace(name, time);
        if (!inserted) it->second = std::min(it->second, time);
      }
      keepFastestRun(run);
    }
  }

  /// A whole benchmark (its name with arguments, e.g. "BM_SteadyFrame/640/480/0/real_time"):
  /// the wall time of its fastest run and that run's counters, in registration order.
  struct NamedRun {
    std::string name;
    double wall = 0;
    std::map<std::string, double> counters;
  };
  const std::vector<NamedRun>& runs() const { return runs_; }

  /// The fastest wall time of the benchmark with this whole name; NaN when it did not run.
  double fastestNamed(const std::string& name) const {
    for (const NamedRun& run : runs_) {
      if (run.name == name) return run.wall;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  /// Prints "what  N.Nx": the baseline's fastest time over the subject's (how many times faster
  /// the subject is), when both ran. printRatio() is the same quotient with the roles named the
  /// other way round.
  void printSpeedUp(const char* what, const std::string& baseline,
                    const std::string& subject) const {
    printRatio(what, baseline, subject);
  }

  /// Prints "what  N.Nx": the numerator's fastest time over the denominator's (e.g. a subject
  /// over its baseline: how many times the baseline's time it takes), when both ran.
  void printRatio(const char* what, const std::string& numerator,
                  const std::string& denominator) const {
    const double a = fastestNamed(numerator), b = fastestNamed(denominator);
    if (a == a && b == b && b > 0) std::printf("%-58s %6.1fx\n", what, a / b);
  }

  /// The fastest wall (or CPU) time of the function's runs, in its time unit; NaN when it did
  /// not run.
  double fastest(const std::string& name, bool cpu = false) const {
    const std::map<std::string, double>& map = cpu ? cpu_ : wall_;
    const auto it = map.find(name);
    return it == map.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
  }

 private:
  void keepFastestRun(const Run& run) {
    const std::string name = run.benchmark_name();
    auto it = std::find_if(runs_.begin(), runs_.end(),
                           [&](const NamedRun& kept) { return kept.name == name; });
    const double wall = run.GetAdjustedRealTime();
    if (it != runs_.end() && it->wall <= wall) return;
    if (it == runs_.end()) it = runs_.insert(runs_.end(), NamedRun{name, wall, {}});
    it->wall = wall;
    it->counters.clear();
    for (const auto& [counter, value] : run.counters) it->counters[counter] = value.value;
  }

  std::map<std::string, double> wall_;
  std::map<std::string, double> cpu_;
  std::vector<NamedRun> runs_;
};

}  // namespace dqanim::bench
