// Loading trajectory files (dqanim/scene/trajectory_file.hpp): a 10^6-row TUM file and the same
// poses as CSV, written once into a temporary directory, read by the shipped reader; against two
// baselines in the same process, reading the file's bytes only (readFileBounded()) and the same
// rows parsed with std::strtod line by line (the usual hand-written loop). A scene naming the TUM
// file is also loaded whole, parser and keyframe track (parseScene() + SceneMotion::build()).
// After the runs the program prints the fastest repetition of each and the ratios the project
// tracks (goal: the 10^6-row file loads "well under a second"), and the memory a row costs once
// it is a keyframe track. Run e.g.
//   build/default/tests/benchmarks/trajectory_benchmark --benchmark_repetitions=3

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "dqanim/common/read_file.hpp"
#include "dqanim/scene/scene_motion.hpp"
#include "dqanim/scene/scene_parser.hpp"
#include "dqanim/scene/trajectory_file.hpp"
#include "fastest_reporter.hpp"

namespace {

namespace fs = std::filesystem;
using dqanim::DualQuaterniond;
using dqanim::Quaterniond;

constexpr int kRows = 1'000'000;

// The files, written on first use and removed at exit.
struct Files {
  fs::path dir;
  fs::path tum;
  fs::path csv;
  fs::path scene;
  std::uintmax_t tum_bytes = 0;

  Files() {
    dir = fs::temp_directory_path() / ("dqanim_trajectory_benchmark_" + std::to_string(getpid()));
    fs::create_directories(dir);
    tum = dir / "run.tum";
    csv = dir / "run.csv";
    scene = dir / "scene.json";
    std::FILE* t = std::fopen(tum.c_str(), "w");
    std::FILE* c = std::fopen(csv.c_str(), "w");
    std::fputs("# timestamp tx ty tz qx qy qz qw\n", t);
    std::fputs("t,x,y,z,qw,qx,qy,qz\n", c);
    // A figure-eight at 100 Hz from a Unix time, turning and banking: every row a general pose.
    for (int i = 0; i < kRows; ++i) {
      const double s = i * 0.01;
      const double time = 1305031102.0 + s;
      const Eigen::Vector3d p(3 * std::sin(s), 1.5 * std::sin(2 * s), 1 + 0.2 * std::sin(3 * s));
      const Quaterniond q = Quaterniond::fromAxisAngle(
          Eigen::Vector3d(0.3 * std::cos(s), 0.2, 1).normalized(), std::fmod(s, 6.28));
      std::fprintf(t, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", time, p.x(), p.y(),
                   p.z(), q.x(), q.y(), q.z(), q.w());
      std::fprintf(c, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", time, p.x(), p.y(),
                   p.z(), q.w(), q.x(), q.y(), q.z());
    }
    std::fclose(t);
    std::fclose(c);
    std::ofstream(scene) << R"({"time": {"start": 0, "end": 10000}, "bodies": [{"name": "b", )"
                         << R"("mesh": {"primitive": "cube"}, "motion": {"type": "trajectory", )"
                         << R"("file": "run.tum"}}]})";
    tum_bytes = fs::file_size(tum);
  }
  ~Files() { fs::remove_all(dir); }
};

const Files& files() {
  static const Files f;
  return f;
}

constexpr std::uint64_t kMaxBytes = std::uint64_t{1} << 31;

void BM_ReadBytes(benchmark::State& state) {
  for (auto _ : state) {
    auto text = dqanim::readFileBounded(files().tum, kMaxBytes, "a trajectory file");
    if (!text) state.SkipWithError(text.error().message.c_str());
    benchmark::DoNotOptimize(text);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * files().tum_bytes));
}
BENCHMARK(BM_ReadBytes)->Unit(benchmark::kMillisecond);

// The baseline parser: the bytes, then std::strtod through each line (no checks but the count).
void BM_StrtodParse(benchmark::State& state) {
  for (auto _ : state) {
    auto text = dqanim::readFileBounded(files().tum, kMaxBytes, "a trajectory file");
    std::vector<std::array<double, 8>> rows;
    rows.reserve(kRows);
    const char* p = text->c_str();
    while (*p != '\0') {
      if (*p == '#') {
        while (*p != '\0' && *p != '\n') ++p;
        if (*p == '\n') ++p;
        continue;
      }
      std::array<double, 8> row{};
      for (double& v : row) {
        char* end = nullptr;
        v = std::strtod(p, &end);
        p = end;
      }
      rows.push_back(row);
      while (*p != '\0' && *p != '\n') ++p;
      if (*p == '\n') ++p;
    }
    if (rows.size() != static_cast<std::size_t>(kRows)) state.SkipWithError("wrong row count");
    benchmark::DoNotOptimize(rows);
  }
}
BENCHMARK(BM_StrtodParse)->Unit(benchmark::kMillisecond);

void readTrajectory(benchmark::State& state, const fs::path& path,
                    dqanim::scene::TrajectoryFormat format) {
  for (auto _ : state) {
    auto trajectory = dqanim::scene::readTrajectoryFile(path, format, "run");
    if (!trajectory) {
      state.SkipWithError(trajectory.error().message.c_str());
      break;
    }
    if (trajectory->samples.size() != static_cast<std::size_t>(kRows)) {
      state.SkipWithError("wrong row count");
    }
    benchmark::DoNotOptimize(trajectory);
  }
}

void BM_ReadTrajectoryTum(benchmark::State& state) {
  readTrajectory(state, files().tum, dqanim::scene::TrajectoryFormat::kTum);
}
BENCHMARK(BM_ReadTrajectoryTum)->Unit(benchmark::kMillisecond);

void BM_ReadTrajectoryCsv(benchmark::State& state) {
  readTrajectory(state, files().csv, dqanim::scene::TrajectoryFormat::kCsv);
}
BENCHMARK(BM_ReadTrajectoryCsv)->Unit(benchmark::kMillisecond);

// The parse alone, the file's text already in memory.
void BM_ParseTum(benchmark::State& state) {
  const auto text = dqanim::readFileBounded(files().tum, kMaxBytes, "a trajectory file");
  for (auto _ : state) {
    auto trajectory =
        dqanim::scene::parseTrajectory(*text, dqanim::scene::TrajectoryFormat::kTum, "run");
    if (!trajectory) state.SkipWithError(trajectory.error().message.c_str());
    benchmark::DoNotOptimize(trajectory);
  }
}
BENCHMARK(BM_ParseTum)->Unit(benchmark::kMillisecond);

// The keyframe track alone (its ScLerp segments), from the rows already read.
void BM_BuildTrack(benchmark::State& state) {
  const auto trajectory =
      dqanim::scene::readTrajectoryFile(files().tum, dqanim::scene::TrajectoryFormat::kTum, "run");
  for (auto _ : state) {
    dqanim::KeyframeTrack track(trajectory->samples);
    benchmark::DoNotOptimize(track);
  }
}
BENCHMARK(BM_BuildTrack)->Unit(benchmark::kMillisecond);

// What `dqanim render` does before its first frame: the scene, its file, the keyframe track.
void BM_SceneWithTrajectory(benchmark::State& state) {
  for (auto _ : state) {
    auto loaded = dqanim::scene::loadSceneFile(files().scene);
    if (!loaded) {
      state.SkipWithError(loaded.error().message.c_str());
      break;
    }
    auto motion = dqanim::scene::SceneMotion::build(loaded->scene);
    if (!motion) state.SkipWithError(motion.error().message.c_str());
    benchmark::DoNotOptimize(motion);
  }
}
BENCHMARK(BM_SceneWithTrajectory)->Unit(benchmark::kMillisecond);

// Resident memory of this process, bytes (/proc/self/statm).
double residentBytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0;
  double resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  files();
  dqanim::bench::FastestReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  std::printf("\n%d rows, TUM file %.1f MB.\n", kRows,
              static_cast<double>(files().tum_bytes) / 1e6);
  for (const bool cpu : {false, true}) {
    const auto ms = [&](const char* name) { return reporter.fastest(name, cpu); };
    std::printf("Fastest repetition, %s time:\n", cpu ? "CPU" : "wall");
    std::printf(
        "  read bytes %.1f ms, strtod parse %.1f ms, TUM reader %.1f ms, CSV reader %.1f "
        "ms, scene + track %.1f ms\n",
        ms("BM_ReadBytes"), ms("BM_StrtodParse"), ms("BM_ReadTrajectoryTum"),
        ms("BM_ReadTrajectoryCsv"), ms("BM_SceneWithTrajectory"));
    std::printf("  of which: TUM parse in memory %.1f ms; keyframe track alone %.1f ms\n",
                ms("BM_ParseTum"), ms("BM_BuildTrack"));
    std::printf("  TUM reader / read bytes   = %.2f\n",
                ms("BM_ReadTrajectoryTum") / ms("BM_ReadBytes"));
    std::printf("  TUM reader / strtod parse = %.2f\n",
                ms("BM_ReadTrajectoryTum") / ms("BM_StrtodParse"));
    std::printf("  scene + track             = %.3f s   (goal: well under 1 s)\n",
                ms("BM_SceneWithTrajectory") / 1e3);
  }

  // The memory of a loaded scene's motion: resident bytes per row while the track exists.
  const double before = residentBytes();
  {
    auto loaded = dqanim::scene::loadSceneFile(files().scene);
    auto motion = dqanim::scene::SceneMotion::build(loaded->scene);
    const double with_track = residentBytes();
    std::printf("  resident memory of the scene and its track: %.0f bytes a row\n",
                (with_track - before) / kRows);
  }
  return 0;
}
