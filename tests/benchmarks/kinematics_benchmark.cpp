// Speed of the kinematics core: the dual quaternion product, the point transform, Slerp and
// ScLerp, with Eigen's Quaternion::slerp and GLM's slerp as baselines in the same process.
//
// Every benchmark cycles through the same 1024 seeded random inputs (converted once to Eigen and
// GLM types), so the branches taken are those of general keys. Slerp baselines are shortest-path,
// like slerpShortestPath(). After the runs the program prints the ratios the project tracks:
//   Slerp / min(Eigen slerp, GLM slerp)   (goal ≤ 1.2)
//   ScLerp / Slerp                        (goal ≤ 3)
//   spline track poseAt / ScLerp          (goal ≤ 2; with the ScLerp and B-spline tracks)
// using the fastest repetition of each benchmark (robust against a busy machine). Run e.g.
//   build/default/tests/benchmarks/kinematics_benchmark --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/interpolation.hpp"
#include "dqanim/kinematics/keyframe_track.hpp"
#include "fastest_reporter.hpp"

namespace {

using dqanim::DualQuaterniond;
using dqanim::Quaterniond;

constexpr std::uint32_t kSeed = 20161207;
constexpr std::size_t kCount = 1024;  // a power of two: the index wraps with a mask
constexpr std::size_t kMask = kCount - 1;

struct Inputs {
  std::vector<Quaterniond> p, q;
  std::vector<Eigen::Quaterniond> eigen_p, eigen_q;
  std::vector<glm::dquat> glm_p, glm_q;
  std::vector<DualQuaterniond> dp, dq;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> t;

  Inputs() {
    std::mt19937 engine(kSeed);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const auto rotation = [&] {
      return Quaterniond(normal(engine), normal(engine), normal(engine), normal(engine))
          .normalized();
    };
    const auto vector = [&] {
      return Eigen::Vector3d(normal(engine), normal(engine), normal(engine));
    };
    for (std::size_t i = 0; i < kCount; ++i) {
      p.push_back(rotation());
      q.push_back(rotation());
      eigen_p.push_back(p.back().toEigen());
      eigen_q.push_back(q.back().toEigen());
      glm_p.emplace_back(p.back().w(), p.back().x(), p.back().y(), p.back().z());
      glm_q.emplace_back(q.back().w(), q.back().x(), q.back().y(), q.back().z());
      dp.push_back(DualQuaterniond::fromRotationTranslation(p.back(), vector()));
      dq.push_back(DualQuaterniond::fromRotationTranslation(q.back(), vector()));
      points.push_back(vector());
      t.push_back(uniform(engine));
    }
  }
};

const Inputs& inputs() {
  static const Inputs kInputs;
  return kInputs;
}

void BM_DualQuaternionProduct(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.dp[i] * in.dq[i]);
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_DualQuaternionProduct);

void BM_TransformPoint(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.dp[i].transformPoint(in.points[i]));
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_TransformPoint);

void BM_Slerp(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dqanim::slerpShortestPath(in.p[i], in.q[i], in.t[i]));
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_Slerp);

void BM_SlerpPowerForm(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const Quaterniond& p = in.p[i];
    const Quaterniond q = p.dot(in.q[i]) < 0 ? -in.q[i] : in.q[i];
    benchmark::DoNotOptimize(dqanim::slerpPowerForm(p, q, in.t[i]));
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_SlerpPowerForm);

void BM_NLerp(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dqanim::nlerpShortestPath(in.p[i], in.q[i], in.t[i]));
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_NLerp);

void BM_EigenSlerp(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.eigen_p[i].slerp(in.t[i], in.eigen_q[i]));
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_EigenSlerp);

void BM_GlmSlerp(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(glm::slerp(in.glm_p[i], in.glm_q[i], in.t[i]));
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_GlmSlerp);

void BM_ScLerp(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dqanim::sclerpShortestPath(in.dp[i], in.dq[i], in.t[i]));
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_ScLerp);

// A keyframe track's case: the segment (and its relative log) built once, evaluated often.
void BM_ScLerpSegmentEvaluate(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<dqanim::ScLerpSegment<double>> segments;
  for (std::size_t k = 0; k < kCount; ++k) segments.emplace_back(in.dp[k], in.dq[k]);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(segments[i](in.t[i]));
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_ScLerpSegmentEvaluate);

// Keyframe tracks through the same 1024 random poses at times 0, 1, …, 1023, evaluated at the
// same scattered times (a binary search plus one segment evaluation each): piecewise ScLerp, the
// C² spline (one exp of a cubic of twists) and the cumulative B-spline (three exps).
const dqanim::KeyframeTrack& track(dqanim::KeyframeInterpolation interpolation) {
  static std::map<dqanim::KeyframeInterpolation, dqanim::KeyframeTrack> tracks;
  auto it = tracks.find(interpolation);
  if (it == tracks.end()) {
    std::vector<dqanim::Keyframe> keys;
    for (std::size_t k = 0; k < kCount; ++k) keys.push_back({double(k), inputs().dp[k]});
    dqanim::KeyframeTrackOptions options;
    options.interpolation = interpolation;
    it = tracks.emplace(interpolation, dqanim::KeyframeTrack(keys, options)).first;
  }
  return it->second;
}

void trackEvaluate(benchmark::State& state, dqanim::KeyframeInterpolation interpolation) {
  const Inputs& in = inputs();
  const dqanim::KeyframeTrack& keys = track(interpolation);
  std::size_t i = 0;
  for (auto _ : state) {
    // Segment (37 i mod 1024) at s = t[i]: scattered, the same sequence for every track.
    benchmark::DoNotOptimize(keys.poseAt(double((i * 37) & kMask) + in.t[i] * 0.999));
    i = (i + 1) & kMask;
  }
}
void BM_TrackScLerp(benchmark::State& state) {
  trackEvaluate(state, dqanim::KeyframeInterpolation::kScLerp);
}
BENCHMARK(BM_TrackScLerp);
void BM_TrackSpline(benchmark::State& state) {
  trackEvaluate(state, dqanim::KeyframeInterpolation::kSpline);
}
BENCHMARK(BM_TrackSpline);
void BM_TrackBSpline(benchmark::State& state) {
  trackEvaluate(state, dqanim::KeyframeInterpolation::kBSpline);
}
BENCHMARK(BM_TrackBSpline);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  dqanim::bench::FastestReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  const double slerp = reporter.fastest("BM_Slerp", /*cpu=*/true);
  const double eigen = reporter.fastest("BM_EigenSlerp", /*cpu=*/true);
  const double glm_slerp = reporter.fastest("BM_GlmSlerp", /*cpu=*/true);
  const double sclerp = reporter.fastest("BM_ScLerp", /*cpu=*/true);
  const double baseline = std::min(eigen, glm_slerp);
  std::printf("\nFastest repetition, CPU time per call:\n");
  std::printf("  Slerp %.2f ns, Eigen slerp %.2f ns, GLM slerp %.2f ns, ScLerp %.2f ns\n", slerp,
              eigen, glm_slerp, sclerp);
  std::printf("  Slerp / min(Eigen, GLM) = %.3f   (goal <= 1.2)\n", slerp / baseline);
  std::printf("  ScLerp / Slerp          = %.3f   (goal <= 3)\n", sclerp / slerp);
  const double track_sclerp = reporter.fastest("BM_TrackScLerp", /*cpu=*/true);
  const double track_spline = reporter.fastest("BM_TrackSpline", /*cpu=*/true);
  const double track_bspline = reporter.fastest("BM_TrackBSpline", /*cpu=*/true);
  std::printf("  Track poseAt: ScLerp %.2f ns, spline %.2f ns, bspline %.2f ns\n", track_sclerp,
              track_spline, track_bspline);
  std::printf("  spline track / ScLerp   = %.3f   (goal <= 2)\n", track_spline / sclerp);
  std::printf("  spline / ScLerp track   = %.3f\n", track_spline / track_sclerp);
  std::printf("  bspline / ScLerp track  = %.3f\n", track_bspline / track_sclerp);
  return 0;
}
