#pragma once
// A Google Benchmark console reporter that also keeps, per benchmark function, the fastest wall
// and CPU time of its runs (repetitions included), for the ratios a benchmark prints at its end
// against a baseline of the same run. The fastest run is the one least disturbed by other work
// on a shared machine.
#include <benchmark/benchmark.h>

#include <algorithm>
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
    }
  }

  /// The fastest wall (or CPU) time of the function's runs, in its time unit; NaN when it did
  /// not run.
  double fastest(const std::string& name, bool cpu = false) const {
    const std::map<std::string, double>& map = cpu ? cpu_ : wall_;
    const auto it = map.find(name);
    return it == map.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
  }

 private:
  std::map<std::string, double> wall_;
  std::map<std::string, double> cpu_;
};

}  // namespace dqanim::bench
