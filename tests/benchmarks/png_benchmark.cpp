// PNG encoder settings, measured: time and size of encoding a 640×480 RGB frame that looks like
// a render (gradient background, shaded anti-aliased spheres), for zlib levels, filters and
// strategies, as ratios against libspng's defaults (level 6, adaptive filter, Z_FILTERED) in the
// same process. Also the decoder, for reference. Built, not run by ctest:
//   build/default/tests/benchmarks/png_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "dqanim/image/png.hpp"
#include "fastest_reporter.hpp"

namespace dqanim {
namespace {

/// A synthetic frame: vertical grey-blue gradient, three Lambert-shaded spheres with 4×4
/// supersampled edges — smooth shading, flat regions and anti-aliased silhouettes, like dqanim's
/// renders.
image::Image renderLikeFrame(int width, int height) {
  image::Image image(width, height, 3);
  struct Sphere {
    double cx, cy, r, red, green, blue;
  };
  const Sphere spheres[] = {
      {200, 240, 120, 0.9, 0.3, 0.2}, {420, 200, 90, 0.2, 0.6, 0.9}, {500, 360, 60, 0.8, 0.8, 0.3}};
  const double light[3] = {-0.4, -0.5, 0.77};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double rgb[3] = {0, 0, 0};
      constexpr int kSamples = 4;
      for (int s = 0; s < kSamples * kSamples; ++s) {
        const double px = x + (s % kSamples + 0.5) / kSamples;
        const double py = y + (s / kSamples + 0.5) / kSamples;
        const double t = py / height;
        double c[3] = {0.25 + 0.2 * t, 0.28 + 0.2 * t, 0.35 + 0.25 * t};
        for (const Sphere& sp : spheres) {
          const double dx = (px - sp.cx) / sp.r, dy = (py - sp.cy) / sp.r;
          const double d2 = dx * dx + dy * dy;
          if (d2 >= 1) continue;
          const double nz = std::sqrt(1 - d2);
          const double lambert =
              std::max(0.0, dx * light[0] + dy * light[1] + nz * light[2]) * 0.85 + 0.15;
          c[0] = sp.red * lambert, c[1] = sp.green * lambert, c[2] = sp.blue * lambert;
        }
        for (int k = 0; k < 3; ++k) rgb[k] += c[k];
      }
      for (int k = 0; k < 3; ++k) {
        image.pixel(x, y)[k] = static_cast<std::uint8_t>(
            std::lround(std::clamp(rgb[k] / (kSamples * kSamples), 0.0, 1.0) * 255));
      }
    }
  }
  return image;
}

const image::Image& frame() {
  static const image::Image image = renderLikeFrame(640, 480);
  return image;
}

const char* filterName(image::PngFilter f) {
  switch (f) {
    case image::PngFilter::kNone:
      return "none";
    case image::PngFilter::kSub:
      return "sub";
    case image::PngFilter::kUp:
      return "up";
    case image::PngFilter::kAverage:
      return "avg";
    case image::PngFilter::kPaeth:
      return "paeth";
    case image::PngFilter::kAdaptive:
      return "adaptive";
  }
  return "?";
}

const char* strategyName(image::PngZlibStrategy s) {
  switch (s) {
    case image::PngZlibStrategy::kDefault:
      return "default";
    case image::PngZlibStrategy::kFiltered:
      return "filtered";
    case image::PngZlibStrategy::kRle:
      return "rle";
  }
  return "?";
}

void encode(benchmark::State& state, image::PngEncodeOptions options) {
  std::size_t size = 0;
  for (auto _ : state) {
    auto encoded = image::encodePng(frame(), options);
    if (!encoded) {
      state.SkipWithError(encoded.error().message.c_str());
      return;
    }
    size = encoded->size();
    benchmark::DoNotOptimize(encoded->data());
  }
  state.counters["bytes"] = static_cast<double>(size);
}

void decode(benchmark::State& state) {
  auto encoded = image::encodePng(frame());
  for (auto _ : state) {
    auto image = image::decodePng(*encoded, "frame.png");
    benchmark::DoNotOptimize(image->pixels.data());
  }
}

/// Time and size of each encoder setting relative to the baseline run, after the usual table.
void printRatios(const bench::FastestReporter& reporter) {
  const bench::FastestReporter::NamedRun* base = nullptr;
  for (const auto& run : reporter.runs()) {
    if (run.name.find("baseline") != std::string::npos) base = &run;
  }
  if (base == nullptr) return;
  const auto bytes = [](const bench::FastestReporter::NamedRun& run) {
    const auto it = run.counters.find("bytes");
    return it == run.counters.end() ? 0.0 : it->second;
  };
  std::printf("\n%-44s %10s %10s %10s\n", "encoder setting (640x480 RGB)", "time", "bytes",
              "vs base t/size");
  for (const auto& run : reporter.runs()) {
    if (bytes(run) == 0) continue;
    std::printf("%-44s %8.3fms %10.0f %6.3f / %5.3f\n", run.name.c_str(), run.wall / 1e6,
                bytes(run), run.wall / base->wall, bytes(run) / bytes(*base));
  }
}

}  // namespace
}  // namespace dqanim

int main(int argc, char** argv) {
  using namespace dqanim;
  using namespace dqanim::image;
  benchmark::RegisterBenchmark(
      "encode/baseline_spng_defaults_l6_adaptive_filtered", encode,
      image::PngEncodeOptions{image::PngCompressor::kZlib, 6, image::PngFilter::kAdaptive,
                              image::PngZlibStrategy::kFiltered});
  for (int level : {1, 2, 3, 6}) {
    for (image::PngFilter filter :
         {image::PngFilter::kNone, image::PngFilter::kSub, image::PngFilter::kUp,
          image::PngFilter::kPaeth, image::PngFilter::kAdaptive}) {
      for (image::PngZlibStrategy strategy :
           {image::PngZlibStrategy::kDefault, image::PngZlibStrategy::kFiltered,
            image::PngZlibStrategy::kRle}) {
        const std::string name = "encode/l" + std::to_string(level) + "_" + filterName(filter) +
                                 "_" + strategyName(strategy);
        benchmark::RegisterBenchmark(
            name.c_str(), encode,
            image::PngEncodeOptions{image::PngCompressor::kZlib, level, filter, strategy});
      }
    }
  }
  benchmark::RegisterBenchmark("encode/dqanim_default", encode, image::PngEncodeOptions{});
  benchmark::RegisterBenchmark("encode/runs", encode,
                               image::PngEncodeOptions{.compressor = image::PngCompressor::kRuns});
  benchmark::RegisterBenchmark("decode/dqanim_default_file", decode);
  benchmark::Initialize(&argc, argv);
  bench::FastestReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printRatios(reporter);
  benchmark::Shutdown();
  return 0;
}
