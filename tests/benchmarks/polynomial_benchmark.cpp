// Speed and accuracy of motion polynomial factorization (docs/motion-polynomials.md, "Accuracy").
//
// Inputs: P = (t − H_1)⋯(t − H_n) for random rotation quaternions (seed 20161207), as in the tests.
// Measured: all 720 factorizations at n = 6 with shared prefixes against the baseline that
// recomputes every factorization from scratch; one factorization at n = 8 and n = 16 (analysis,
// i.e. the norm polynomial's roots, included). Counters report the largest backward error; after
// the run the ratios against the baseline are printed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"

namespace {

using namespace dqanim;

constexpr std::uint32_t kSeed = 20161207;

DualQuaternionPolynomiald randomMotionPolynomial(int n, std::uint32_t seed = kSeed) {
  std::mt19937 engine(seed + static_cast<std::uint32_t>(n));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> len(0.3, 1.5);
  std::vector<DualQuaterniond> h;
  for (int i = 0; i < n; ++i) {
    const double h0 = u(engine);
    Eigen::Vector3d v(g(engine), g(engine), g(engine));
    v = v.normalized() * len(engine);
    const Eigen::Vector3d c(u(engine), u(engine), u(engine));
    h.emplace_back(Quaterniond(h0, v), Quaterniond::pure(c.cross(v)));
  }
  return DualQuaternionPolynomiald::fromLinearFactors(h);
}

double worstBackwardError(const std::vector<Factorization<double>>& fs) {
  double e = 0.0;
  for (const auto& f : fs) e = std::max(e, f.backward_error);
  return e;
}

void BM_AllFactorizationsShared_n6(benchmark::State& state) {
  const auto p = randomMotionPolynomial(6);
  double err = 0.0;
  std::size_t count = 0;
  for (auto _ : state) {
    const auto a = analyzeMotionPolynomial(p);
    auto fs = factorizeAll(a);
    count = fs.size();
    err = worstBackwardError(fs);
    benchmark::DoNotOptimize(fs);
  }
  state.counters["factorizations"] = static_cast<double>(count);
  state.counters["max_backward_error"] = err;
}
BENCHMARK(BM_AllFactorizationsShared_n6)->Unit(benchmark::kMicrosecond);

// Baseline: every ordering factored from scratch (no shared prefixes).
void BM_AllFactorizationsFromScratch_n6(benchmark::State& state) {
  const auto p = randomMotionPolynomial(6);
  double err = 0.0;
  std::size_t count = 0;
  for (auto _ : state) {
    const auto a = analyzeMotionPolynomial(p);
    std::vector<int> order(6);
    std::iota(order.begin(), order.end(), 0);
    std::vector<Factorization<double>> fs;
    do {
      fs.push_back(factorizeInOrder(a, order).value());
    } while (std::next_permutation(order.begin(), order.end()));
    count = fs.size();
    err = worstBackwardError(fs);
    benchmark::DoNotOptimize(fs);
  }
  state.counters["factorizations"] = static_cast<double>(count);
  state.counters["max_backward_error"] = err;
}
BENCHMARK(BM_AllFactorizationsFromScratch_n6)->Unit(benchmark::kMicrosecond);

void BM_OneFactorization(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto p = randomMotionPolynomial(n);
  double err = 0.0;
  for (auto _ : state) {
    const auto a = analyzeMotionPolynomial(p);
    auto fs = factorizeAll(a, 1);
    err = worstBackwardError(fs);
    benchmark::DoNotOptimize(fs);
  }
  state.counters["max_backward_error"] = err;
}
BENCHMARK(BM_OneFactorization)->Arg(6)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);

// The analysis alone (norm polynomial, roots, pairing, refinement, primal-factor checks).
void BM_Analysis(benchmark::State& state) {
  const auto p = randomMotionPolynomial(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(analyzeMotionPolynomial(p));
}
BENCHMARK(BM_Analysis)->Arg(6)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);

// Accuracy over many inputs (not a timing): the worst backward error over 20 seeds for each n.
void BM_AccuracySweep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  double err = 0.0;
  for (auto _ : state) {
    err = 0.0;
    for (std::uint32_t s = 0; s < 20; ++s) {
      const auto a = analyzeMotionPolynomial(randomMotionPolynomial(n, kSeed + 1000 * s));
      if (a.status != MotionPolynomialStatus::kFactorizable) continue;
      err = std::max(err, worstBackwardError(factorizeAll(a, n <= 6 ? 720 : 24)));
    }
  }
  state.counters["max_backward_error"] = err;
}
BENCHMARK(BM_AccuracySweep)
    ->Arg(2)
    ->Arg(4)
    ->Arg(6)
    ->Arg(8)
    ->Arg(12)
    ->Arg(16)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// Three-pose design (interpolatePoses(): the conic, its analysis, both factorizations and the
// Bennett loop's DH parameters) against the baseline of `dqanim factor`'s work on the same
// quadratic (analysis and both factorizations). Random poses, seed kSeed.
std::vector<DualQuaterniond> randomPoses(std::size_t count, std::uint32_t seed = kSeed) {
  std::mt19937 engine(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<DualQuaterniond> poses;
  for (std::size_t i = 0; i < count; ++i) {
    const Quaterniond r = Quaterniond(g(engine), g(engine), g(engine), g(engine)).normalized();
    poses.push_back(DualQuaterniond::fromRotationTranslation(
        r, Eigen::Vector3d(g(engine), g(engine), g(engine))));
  }
  return poses;
}

void BM_DesignThreePoses(benchmark::State& state) {
  const std::vector<DualQuaterniond> poses = randomPoses(3);
  for (auto _ : state) {
    auto d = interpolatePoses(poses);
    if (!d) state.SkipWithError("the random poses are not designable");
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_DesignThreePoses)->Unit(benchmark::kMicrosecond);

// Four-pose design (the fourth parameter, the default free parameter, the cubic, its analysis,
// all six factorizations and the 6R loop). The first seed whose poses carry real lines.
std::vector<DualQuaterniond> designableFourPoses() {
  for (std::uint32_t s = 0;; ++s) {
    std::vector<DualQuaterniond> poses = randomPoses(4, kSeed + s);
    if (interpolatePoses(poses)) return poses;
  }
}

void BM_DesignFourPoses(benchmark::State& state) {
  const std::vector<DualQuaterniond> poses = designableFourPoses();
  for (auto _ : state) {
    auto d = interpolatePoses(poses);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_DesignFourPoses)->Unit(benchmark::kMicrosecond);

void BM_FactorDesignedCubic(benchmark::State& state) {
  const auto p = interpolatePoses(designableFourPoses()).value().polynomial;
  for (auto _ : state) {
    const auto a = analyzeMotionPolynomial(p);
    auto fs = factorizeAll(a);
    benchmark::DoNotOptimize(fs);
  }
}
BENCHMARK(BM_FactorDesignedCubic)->Unit(benchmark::kMicrosecond);

void BM_FactorDesignedQuadratic(benchmark::State& state) {
  const auto p = interpolatePoses(randomPoses(3)).value().polynomial;
  for (auto _ : state) {
    const auto a = analyzeMotionPolynomial(p);
    auto fs = factorizeAll(a);
    benchmark::DoNotOptimize(fs);
  }
}
BENCHMARK(BM_FactorDesignedQuadratic)->Unit(benchmark::kMicrosecond);

// Collects real times per benchmark name so that ratios can be printed after the run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      times_[r.benchmark_name()] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void printRatios() const {
    const auto find = [&](const std::string& n) {
      const auto it = times_.find(n);
      return it == times_.end() ? 0.0 : it->second;
    };
    const double shared = find("BM_AllFactorizationsShared_n6");
    const double scratch = find("BM_AllFactorizationsFromScratch_n6");
    if (shared > 0.0 && scratch > 0.0) {
      std::printf("ratio from-scratch / shared prefixes, all 720 at n = 6: %.2f\n",
                  scratch / shared);
    }
    const double design = find("BM_DesignThreePoses");
    const double factor = find("BM_FactorDesignedQuadratic");
    if (design > 0.0 && factor > 0.0) {
      std::printf("ratio three-pose design / factoring its quadratic: %.2f\n", design / factor);
    }
    const double design4 = find("BM_DesignFourPoses");
    const double factor3 = find("BM_FactorDesignedCubic");
    if (design4 > 0.0 && factor3 > 0.0) {
      std::printf("ratio four-pose design / factoring its cubic: %.2f\n", design4 / factor3);
    }
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.printRatios();
  benchmark::Shutdown();
  return 0;
}
