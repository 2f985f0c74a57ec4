// Speed and accuracy of motion polynomial factorization (docs/motion-polynomials.md, "Accuracy").
//
// Inputs: P = (t − H_1)⋯(t − H_n) for random rotation quaternions (seed 20161207), as in the tests.
// Measured: all 720 factorizations at n = 6 with shared prefixes against the baseline that
// recomputes every factorization from scratch; one factorization at n = 8 and n = 16 (analysis,
// i.e. the norm polynomial's roots, included). Counters report the largest backward error; after
// the run the ratios against the baselines are printed (FastestReporter: the fastest wall time of
// each benchmark's runs, repetitions included).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "dqanim/kinematics/exact/exact_design.hpp"
#include "dqanim/kinematics/exact/exact_factorization.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"
#include "fastest_reporter.hpp"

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

/// P = (t − H_1)⋯(t − H_n) for rotation quaternions with small rational coefficients (entries
/// k/(i+1), |k| ≤ 3, for factor i), exactly and rounded to double: what `factor --exact` splits.
std::pair<RationalDualQuaternionPolynomial, DualQuaternionPolynomiald>
randomRationalMotionPolynomial(int n) {
  std::mt19937 engine(kSeed + static_cast<std::uint32_t>(n));
  std::uniform_int_distribution<int> k(-3, 3);
  std::vector<RationalDualQuaternion> h;
  std::vector<DualQuaterniond> hd;
  for (int i = 0; i < n; ++i) {
    const auto r = [&]() {
      mpq_class q(k(engine), i + 1);
      q.canonicalize();
      return q;
    };
    Eigen::Matrix<mpq_class, 3, 1> v(r(), r(), r());
    if (v == Eigen::Matrix<mpq_class, 3, 1>::Zero()) v[2] = 1;
    const Eigen::Matrix<mpq_class, 3, 1> c(r(), r(), r());
    h.emplace_back(Quaternion<mpq_class>(r(), v), Quaternion<mpq_class>::pure(c.cross(v)));
    hd.push_back(toDouble(h.back()));
  }
  return {RationalDualQuaternionPolynomial::fromLinearFactors(h),
          DualQuaternionPolynomiald::fromLinearFactors(hd)};
}

// Baseline of the exact one: the floating analysis and one factorization of the same input.
void BM_OneFloatingFactorizationOfRational(benchmark::State& state) {
  const auto p = randomRationalMotionPolynomial(static_cast<int>(state.range(0))).second;
  for (auto _ : state) benchmark::DoNotOptimize(factorizeAll(analyzeMotionPolynomial(p), 1));
}
BENCHMARK(BM_OneFloatingFactorizationOfRational)
    ->Arg(2)
    ->Arg(4)
    ->Arg(6)
    ->Unit(benchmark::kMicrosecond);

// `factor --exact`'s work: the floating analysis and factorization (it guides the exact one),
// then the exact analysis (norm polynomial, rounding, product check) and one exact factorization.
void BM_OneExactFactorization(benchmark::State& state) {
  const auto [exact, p] = randomRationalMotionPolynomial(static_cast<int>(state.range(0)));
  bool split = false;
  for (auto _ : state) {
    const auto a = analyzeMotionPolynomial(p);
    const auto fs = factorizeAll(a, 1);
    const ExactMotionPolynomialAnalysis e = analyzeExactly(exact, a);
    split = e.split;
    if (split) benchmark::DoNotOptimize(factorizeExactlyInOrder(e, fs.front().order));
  }
  state.counters["split"] = split ? 1 : 0;
}
BENCHMARK(BM_OneExactFactorization)->Arg(2)->Arg(4)->Arg(6)->Unit(benchmark::kMicrosecond);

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

// `dqanim design --exact` on three poses of Example 6.24 (poses as exact Study numbers): the
// floating design that guides it plus designExactly() (the rational conic, its exact analysis and
// both exact factorizations), against the floating design alone.
dqanim::ExactDesignInput example624Poses() {
  const auto q = [](std::initializer_list<long> c) {
    std::vector<mpq_class> v(c.begin(), c.end());
    return dqanim::RationalDualQuaternion(dqanim::RationalQuaternion(v[0], v[1], v[2], v[3]),
                                          dqanim::RationalQuaternion(v[4], v[5], v[6], v[7]));
  };
  dqanim::ExactDesignInput input;
  input.poses = {q({-1, 1, 0, 2, -2, 0, -1, -1}), q({-1, 2, -1, 0, -2, -1, 0, -3}),
                 q({1, 0, 0, 0, 0, 0, 0, 0})};
  return input;
}

std::vector<DualQuaterniond> floatingPoses(const dqanim::ExactDesignInput& input) {
  std::vector<DualQuaterniond> poses;
  for (const auto& p : input.poses) poses.push_back(dqanim::toDouble(p));
  return poses;
}

void BM_DesignExample624Floating(benchmark::State& state) {
  const std::vector<DualQuaterniond> poses = floatingPoses(example624Poses());
  for (auto _ : state) {
    auto d = interpolatePoses(poses);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_DesignExample624Floating)->Unit(benchmark::kMicrosecond);

void BM_DesignExample624Exact(benchmark::State& state) {
  const dqanim::ExactDesignInput input = example624Poses();
  const std::vector<DualQuaterniond> poses = floatingPoses(input);
  for (auto _ : state) {
    auto d = interpolatePoses(poses);
    auto e = dqanim::designExactly(input, d.value());
    if (!e.exact) state.SkipWithError("Example 6.24 did not split");
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_DesignExample624Exact)->Unit(benchmark::kMicrosecond);

/// The ratios against the baselines of the same run (fastest wall times), after the usual table:
/// how many times its baseline's time each subject takes, or for the shared prefixes how many
/// times faster they are than recomputing from scratch.
void printRatios(const dqanim::bench::FastestReporter& reporter) {
  std::printf("\n");
  for (const std::string n : {"2", "4", "6"}) {
    reporter.printRatio(("exact (with its floating guide) / floating, n = " + n).c_str(),
                        "BM_OneExactFactorization/" + n,
                        "BM_OneFloatingFactorizationOfRational/" + n);
  }
  reporter.printSpeedUp("from-scratch / shared prefixes, all 720 at n = 6",
                        "BM_AllFactorizationsFromScratch_n6", "BM_AllFactorizationsShared_n6");
  reporter.printRatio("three-pose design / factoring its quadratic", "BM_DesignThreePoses",
                      "BM_FactorDesignedQuadratic");
  reporter.printRatio("four-pose design / factoring its cubic", "BM_DesignFourPoses",
                      "BM_FactorDesignedCubic");
  reporter.printRatio("exact three-pose design (Example 6.24) / floating design",
                      "BM_DesignExample624Exact", "BM_DesignExample624Floating");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  dqanim::bench::FastestReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printRatios(reporter);
  benchmark::Shutdown();
  return 0;
}
