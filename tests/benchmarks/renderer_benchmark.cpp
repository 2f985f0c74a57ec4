// Renderer benchmark (built, not run by ctest): the reference job of docs/performance.md.
//
//   build/default/tests/benchmarks/renderer_benchmark [--benchmark_filter=...]
//
// Reference job: `dqanim render` of the default scene scenes/helix_cube.json — the helix cube of
// Example 2.7 (rotation about z by 2πt/T, translation (α cos t − α, α sin t, β t), α = 2,
// β = 0.5, T = 2π, t ∈ [0, 4π]), 120 frames, 640×480, 4 samples per pixel, with outlines, ground
// grid, world axes, the moving frame and the 600-point trail — run by the shipped
// preview::RenderJob, PNG frames written (or not: the `NoWrite` variant). Per-frame counters give
// the time split (pose evaluation, draw, readback, encode, write). The steady-state and
// icosphere cases draw hand-made helix frames on a Renderer or RenderPool directly. The baseline
// in the same process is stb_image_write's default PNG encoder on the same frame; ratios are
// printed at the end.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <tuple>

#include "dqanim/image/png.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/preview/pose_conversion.hpp"
#include "dqanim/preview/render_job.hpp"
#include "dqanim/preview/scene_renderer.hpp"
#include "dqanim/renderer/render_pool.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "dqanim/scene/scene_motion.hpp"
#include "dqanim/scene/scene_parser.hpp"
#include "fastest_reporter.hpp"
#include "ground_shadow.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace dqanim {
namespace {

/// The reference job's scene (in the source tree): the helix cube of Example 2.7.
constexpr const char* kReferenceScene = "scenes/helix_cube.json";
/// The helix frames of the steady-state benchmarks: the poses of 120 frames over t ∈ [0, 2π].
constexpr int kFrames = 120;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// The helix pose of Example 2.7 as a unit dual quaternion (T = 2π, so the angle is t).
DualQuaterniond helixPose(double t) {
  const double a = 2.0, b = 0.5;
  return DualQuaterniond::fromRotationTranslation(
      Quaterniond::fromAxisAngle(Eigen::Vector3d::UnitZ(), t),
      Eigen::Vector3d(a * std::cos(t) - a, a * std::sin(t), b * t));
}

/// The scene around the moving body: camera framing the whole helix, grid, world axes.
renderer::DrawList baseFrame() {
  renderer::DrawList f;
  f.camera.position = {9.0f, -13.0f, 8.5f};
  f.camera.target = {-2.0f, 0.0f, 1.4f};
  f.camera.fov_deg = 38.0f;
  renderer::Grid grid;
  grid.origin = {-2.0f, 0.0f, -1.0f};
  grid.half_count = 5;
  f.grids.push_back(grid);
  renderer::AxisTriad world;
  world.length = 1.2f;
  f.triads.push_back(world);
  return f;
}

/// Renderers by size and antialiasing, alive until main() ends (destroyed before Mesa's own exit
/// handlers run).
using RendererKey = std::tuple<int, int, renderer::Antialiasing>;
std::map<RendererKey, std::unique_ptr<renderer::Renderer>>& renderers() {
  static std::map<RendererKey, std::unique_ptr<renderer::Renderer>> cache;
  return cache;
}

/// Benchmark argument → antialiasing: 0 = the default (2 × 2 supersampling), 1 = 4× MSAA (the
/// previous default, the baseline).
renderer::Antialiasing antialiasingArg(std::int64_t arg) {
  return arg == 0 ? renderer::Antialiasing::kSupersample : renderer::Antialiasing::kMultisample;
}

renderer::Renderer& rendererFor(int w, int h,
                                renderer::Antialiasing aa = renderer::Antialiasing::kSupersample) {
  auto& r = renderers()[{w, h, aa}];
  if (!r) {
    auto created = renderer::Renderer::create(w, h, 4, renderer::GlBackend::kAuto, aa);
    if (!created) {
      std::fprintf(stderr, "%s\n", created.error().message.c_str());
      std::exit(1);
    }
    r = std::make_unique<renderer::Renderer>(std::move(*created));
  }
  return *r;
}

/// Pools by size (one renderer per core, the default), alive until main() ends.
std::map<std::pair<int, int>, std::unique_ptr<renderer::RenderPool>>& pools() {
  static std::map<std::pair<int, int>, std::unique_ptr<renderer::RenderPool>> cache;
  return cache;
}

renderer::RenderPool& poolFor(int w, int h) {
  auto& p = pools()[{w, h}];
  if (!p) {
    renderer::RenderPoolOptions options;
    options.width = w;
    options.height = h;
    auto created = renderer::RenderPool::create(options);
    if (!created) {
      std::fprintf(stderr, "%s\n", created.error().message.c_str());
      std::exit(1);
    }
    p = std::make_unique<renderer::RenderPool>(std::move(*created));
  }
  return *p;
}

/// Reference jobs by renderer count (0: the default, one per core), antialiasing and whether
/// they write PNGs, alive until main() ends (like the pools: each owns one).
using JobKey = std::tuple<int, renderer::Antialiasing, bool>;
std::map<JobKey, std::unique_ptr<preview::RenderJob>>& jobs() {
  static std::map<JobKey, std::unique_ptr<preview::RenderJob>> cache;
  return cache;
}

/// The directory the reference job writes into.
std::filesystem::path jobDirectory() {
  return std::filesystem::temp_directory_path() / "dqanim_renderer_benchmark";
}

/// The reference job as `dqanim render` of the default scene runs it (preview::RenderJob):
/// `renderers` renderers (0 = one per core), overwriting the previous run's frames (--force) when
/// `write`, else writing nothing (--no-write). Null, with the reason in `error`, when the scene or
/// GL cannot be set up.
preview::RenderJob* jobFor(int renderers, renderer::Antialiasing aa, bool write,
                           std::string& error) {
  auto& job = jobs()[{renderers, aa, write}];
  if (job) return job.get();
  auto loaded = scene::loadSceneFile(std::filesystem::path(DQANIM_SOURCE_DIR) / kReferenceScene);
  if (!loaded) {
    error = loaded.error().message;
    return nullptr;
  }
  auto motion = scene::SceneMotion::build(loaded->scene);
  if (!motion) {
    error = motion.error().message;
    return nullptr;
  }
  preview::RenderJobOptions options;
  options.directory = jobDirectory();
  options.write = write;
  options.existing = preview::ExistingFramePolicy::kOverwrite;
  options.jobs = renderers;
  options.antialiasing = aa;
  auto created =
      preview::RenderJob::create(std::move(loaded->scene), std::move(*motion), std::move(options));
  if (!created) {
    error = created.error().message;
    return nullptr;
  }
  job = std::make_unique<preview::RenderJob>(std::move(*created));
  return job.get();
}

/// Runs `job` once per iteration (removing the previous run's frames first, untimed, when
/// `fresh`) and sets the counters from its stats (per frame).
void runJob(benchmark::State& state, preview::RenderJob& job, bool fresh) {
  preview::RenderJobStats sum;
  for (auto _ : state) {
    if (fresh) {
      state.PauseTiming();
      std::filesystem::remove_all(jobDirectory());
      state.ResumeTiming();
    }
    auto stats = job.run();
    if (!stats) {
      state.SkipWithError(stats.error().message.c_str());
      return;
    }
    sum.pose_s += stats->pose_s;
    sum.draw_s += stats->draw_s;
    sum.readback_s += stats->readback_s;
    sum.encode_s += stats->encode_s;
    sum.write_s += stats->write_s;
    sum.queue_wait_s += stats->queue_wait_s;
    sum.bytes += stats->bytes;
    sum.renderers = stats->renderers;
  }
  const double frames = static_cast<double>(state.iterations()) * job.frames().count();
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["renderers"] = sum.renderers;
  state.counters["pose_ms"] = 1e3 * sum.pose_s / frames;
  state.counters["draw_ms"] = 1e3 * sum.draw_s / frames;
  state.counters["readback_ms"] = 1e3 * sum.readback_s / frames;
  state.counters["encode_ms"] = 1e3 * sum.encode_s / frames;
  state.counters["write_ms"] = 1e3 * sum.write_s / frames;
  state.counters["queue_wait_ms"] = 1e3 * sum.queue_wait_s / frames;
  state.counters["png_kB"] = static_cast<double>(sum.bytes) / frames / 1e3;
}

/// The whole reference job on one renderer (`dqanim render -j 1`): PNGs written over the
/// previous iteration's (when `write`).
void helixJob(benchmark::State& state, bool write) {
  std::string error;
  preview::RenderJob* job = jobFor(1, antialiasingArg(state.range(0)), write, error);
  if (!job) {
    state.SkipWithError(error.c_str());
    return;
  }
  runJob(state, *job, false);
}

void BM_HelixJob(benchmark::State& state) { helixJob(state, true); }
void BM_HelixJobNoWrite(benchmark::State& state) { helixJob(state, false); }
// Argument: 0 = 2 × 2 supersampling (default), 1 = 4× MSAA (baseline).
BENCHMARK(BM_HelixJob)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_HelixJobNoWrite)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

/// The reference job on a pool of one renderer per core, as `dqanim render` runs it by default:
/// PNGs encoded on the renderers' threads, written by the frame writer. Argument: 1 = PNGs
/// written into a fresh directory (a first render; removing the previous iteration's files is
/// not timed), 2 = PNGs written over the previous iteration's (a re-render with --force: ext4
/// then flushes each replaced file's data at the rename), 0 = not written.
void BM_HelixJobPool(benchmark::State& state) {
  const bool write = state.range(0) != 0;
  std::string error;
  preview::RenderJob* job = jobFor(0, renderer::Antialiasing::kSupersample, write, error);
  if (!job) {
    state.SkipWithError(error.c_str());
    return;
  }
  runJob(state, *job, state.range(0) == 1);
}
BENCHMARK(BM_HelixJobPool)
    ->Arg(1)
    ->Arg(2)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

/// Steady state: one helix frame per iteration at width × height (range 0, 1), no output;
/// range 2 as antialiasingArg().
void BM_SteadyFrame(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  renderer::Renderer& renderer = rendererFor(w, h, antialiasingArg(state.range(2)));
  auto cube = renderer.addMesh(renderer::makeCube(2.0f));
  renderer::DrawList f = baseFrame();
  renderer::MeshInstance body;
  body.mesh = *cube;
  body.world_from_body = preview::toGlm(helixPose(1.0));
  f.meshes.push_back(body);
  image::Image image;
  (void)renderer.renderInto(f, image);  // warm-up: shader compilation
  double draw_s = 0, readback_s = 0;
  for (auto _ : state) {
    (void)renderer.renderInto(f, image);
    draw_s += renderer.lastTimings().draw_s;
    readback_s += renderer.lastTimings().readback_s;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["draw_ms"] = 1e3 * draw_s / n;
  state.counters["readback_ms"] = 1e3 * readback_s / n;
  renderer.removeMesh(*cube);
}
/// Steady state on a RenderPool: the steady frame submitted over and over (throughput with every
/// renderer busy).
void BM_SteadyFramePool(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  renderer::RenderPool& pool = poolFor(w, h);
  static std::map<std::pair<int, int>, renderer::MeshHandle> cubes;
  if (!cubes.count({w, h})) cubes[{w, h}] = *pool.addMesh(renderer::makeCube(2.0f));
  renderer::DrawList f = baseFrame();
  renderer::MeshInstance body;
  body.mesh = cubes[{w, h}];
  body.world_from_body = preview::toGlm(helixPose(1.0));
  f.meshes.push_back(body);
  std::vector<image::Image> spare(static_cast<std::size_t>(pool.renderers()) + 1);
  std::uint64_t n = 0;
  for (auto _ : state) {
    image::Image image = std::move(spare[n % spare.size()]);
    auto done = pool.submit(n, f, std::move(image));
    if (done && *done) spare[n % spare.size()] = std::move((*done)->image);
    ++n;
  }
  while (auto done = pool.next()) {
    if (!*done) break;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
  state.counters["renderers"] = pool.renderers();
}
BENCHMARK(BM_SteadyFramePool)
    ->Args({640, 480})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The cost of a contact shadow ("ground_shadow"): the steady frame without (range 2 = 0, the
/// baseline) and with the cube's shadow (1), 2 × 2 supersampling.
void BM_SteadyFrameShadow(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  renderer::Renderer& renderer = rendererFor(w, h, renderer::Antialiasing::kSupersample);
  auto cube = renderer.addMesh(renderer::makeCube(2.0f));
  renderer::DrawList f = baseFrame();
  renderer::MeshInstance body;
  body.mesh = *cube;
  body.world_from_body = preview::toGlm(helixPose(1.0));
  f.meshes.push_back(body);
  if (state.range(2) != 0) {
    f.meshes.push_back(preview::groundShadow(body, 0.0f, 0.02f, glm::vec3(f.background)));
  }
  image::Image image;
  (void)renderer.renderInto(f, image);  // warm-up: shader compilation
  double draw_s = 0;
  for (auto _ : state) {
    (void)renderer.renderInto(f, image);
    draw_s += renderer.lastTimings().draw_s;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["draw_ms"] = 1e3 * draw_s / n;
  renderer.removeMesh(*cube);
}
BENCHMARK(BM_SteadyFrameShadow)
    ->Args({640, 480, 0})
    ->Args({640, 480, 1})
    ->Args({1920, 1080, 0})
    ->Args({1920, 1080, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_SteadyFrame)
    ->Args({640, 480, 0})
    ->Args({640, 480, 1})
    ->Args({1920, 1080, 0})
    ->Args({1920, 1080, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The front door warm: SceneRenderer::frame(i) of the reference scene at 640×480, cycling through
/// its frames (poses, the scene view's draw list, the draw, the read-back, the label when there is
/// one), after a first frame that started GL and compiled the programs. Compare with
/// BM_SteadyFrame/640/480/0 (a hand-made frame drawn and read back on a Renderer) in the same run.
void BM_SceneRendererFrame(benchmark::State& state) {
  static std::unique_ptr<preview::SceneRenderer> renderer;
  if (!renderer) {
    auto opened =
        preview::SceneRenderer::open(std::filesystem::path(DQANIM_SOURCE_DIR) / kReferenceScene);
    if (!opened || !opened->frame(0)) {
      state.SkipWithError(opened ? "no GL" : opened.error().message.c_str());
      return;
    }
    renderer = std::make_unique<preview::SceneRenderer>(std::move(*opened));
  }
  int i = 0;
  for (auto _ : state) {
    auto image = renderer->frame(i++ % renderer->frameCount());
    benchmark::DoNotOptimize(image);
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SceneRendererFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

/// The 81,920-triangle icosphere on the helix path (one frame per iteration), with and without
/// outlines (range 2); range 3 as antialiasingArg().
void BM_Icosphere81920(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const renderer::Antialiasing aa = antialiasingArg(state.range(3));
  renderer::Renderer& renderer = rendererFor(w, h, aa);
  static std::map<RendererKey, renderer::MeshHandle> spheres;
  if (!spheres.count({w, h, aa}))
    spheres[{w, h, aa}] = *renderer.addMesh(renderer::makeIcosphere(1.0f, 6));
  renderer::DrawList f = baseFrame();
  renderer::MeshInstance body;
  body.mesh = spheres[{w, h, aa}];
  body.outline = state.range(2) != 0;
  f.meshes.push_back(body);
  image::Image image;
  int i = 0;
  double draw_s = 0, readback_s = 0;
  for (auto _ : state) {
    f.meshes[0].world_from_body =
        preview::toGlm(helixPose(kTwoPi * (i++ % kFrames) / (kFrames - 1)));
    (void)renderer.renderInto(f, image);
    draw_s += renderer.lastTimings().draw_s;
    readback_s += renderer.lastTimings().readback_s;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["draw_ms"] = 1e3 * draw_s / n;
  state.counters["readback_ms"] = 1e3 * readback_s / n;
}
BENCHMARK(BM_Icosphere81920)
    ->Args({640, 480, 1, 0})
    ->Args({640, 480, 1, 1})
    ->Args({640, 480, 0, 0})
    ->Args({1920, 1080, 1, 0})
    ->Args({1920, 1080, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// One rendered 640×480 helix frame, for the encoder comparisons.
const image::Image& sampleFrame() {
  static image::Image image = [] {
    renderer::Renderer& renderer = rendererFor(640, 480);
    auto cube = renderer.addMesh(renderer::makeCube(2.0f));
    renderer::DrawList f = baseFrame();
    renderer::MeshInstance body;
    body.mesh = *cube;
    body.world_from_body = preview::toGlm(helixPose(2.0));
    f.meshes.push_back(body);
    return *renderer.render(f);
  }();
  return image;
}

void BM_EncodeStbDefault(benchmark::State& state) {  // the baseline
  const image::Image& image = sampleFrame();
  int size = 0;
  for (auto _ : state) {
    int length = 0;
    unsigned char* png = stbi_write_png_to_mem(image.pixels.data(), image.width * 3, image.width,
                                               image.height, 3, &length);
    size = length;
    STBIW_FREE(png);
  }
  state.counters["png_kB"] = size / 1e3;
}
BENCHMARK(BM_EncodeStbDefault)->Unit(benchmark::kMillisecond);

void BM_EncodeSpng(benchmark::State& state) {  // dqanim's encoder with its defaults
  const image::Image& image = sampleFrame();
  std::size_t size = 0;
  for (auto _ : state) {
    auto png = image::encodePng(image);
    size = png->size();
    benchmark::DoNotOptimize(png->data());
  }
  state.counters["png_kB"] = static_cast<double>(size) / 1e3;
}
BENCHMARK(BM_EncodeSpng)->Unit(benchmark::kMillisecond);

/// The ratios against the baselines of the same run, after the usual table.
void printSpeedUps(const bench::FastestReporter& reporter) {
  std::printf("\n");
  reporter.printSpeedUp("PNG encoder speed-up over stb_image_write defaults", "BM_EncodeStbDefault",
                        "BM_EncodeSpng");
  reporter.printSpeedUp("job speed-up without PNG writing",
                        "BM_HelixJob/0/min_time:3.000/real_time",
                        "BM_HelixJobNoWrite/0/min_time:3.000/real_time");
  reporter.printSpeedUp("job (PNGs): 2x2 supersampling over 4x MSAA",
                        "BM_HelixJob/1/min_time:3.000/real_time",
                        "BM_HelixJob/0/min_time:3.000/real_time");
  reporter.printSpeedUp("job (no write): 2x2 supersampling over 4x MSAA",
                        "BM_HelixJobNoWrite/1/min_time:3.000/real_time",
                        "BM_HelixJobNoWrite/0/min_time:3.000/real_time");
  reporter.printSpeedUp("steady 640x480: pool over one renderer",
                        "BM_SteadyFrame/640/480/0/real_time",
                        "BM_SteadyFramePool/640/480/real_time");
  reporter.printSpeedUp("steady 1920x1080: pool over one renderer",
                        "BM_SteadyFrame/1920/1080/0/real_time",
                        "BM_SteadyFramePool/1920/1080/real_time");
  reporter.printSpeedUp("job (PNGs, overwriting): pool over one renderer",
                        "BM_HelixJob/0/min_time:3.000/real_time",
                        "BM_HelixJobPool/2/min_time:3.000/real_time");
  reporter.printSpeedUp("job (no write): pool over one renderer",
                        "BM_HelixJobNoWrite/0/min_time:3.000/real_time",
                        "BM_HelixJobPool/0/min_time:3.000/real_time");
  reporter.printRatio("warm SceneRenderer::frame() over the steady frame, 640x480",
                      "BM_SceneRendererFrame/min_time:2.000/real_time",
                      "BM_SteadyFrame/640/480/0/real_time");
  reporter.printSpeedUp("steady 640x480: supersampling over MSAA",
                        "BM_SteadyFrame/640/480/1/real_time", "BM_SteadyFrame/640/480/0/real_time");
  reporter.printSpeedUp("steady 1920x1080: supersampling over MSAA",
                        "BM_SteadyFrame/1920/1080/1/real_time",
                        "BM_SteadyFrame/1920/1080/0/real_time");
  reporter.printSpeedUp("icosphere 640x480: supersampling over MSAA",
                        "BM_Icosphere81920/640/480/1/1/real_time",
                        "BM_Icosphere81920/640/480/1/0/real_time");
  reporter.printSpeedUp("icosphere 1920x1080: supersampling over MSAA",
                        "BM_Icosphere81920/1920/1080/1/1/real_time",
                        "BM_Icosphere81920/1920/1080/1/0/real_time");
}

}  // namespace
}  // namespace dqanim

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  dqanim::bench::FastestReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  dqanim::printSpeedUps(reporter);
  benchmark::Shutdown();
  dqanim::jobs().clear();
  dqanim::pools().clear();
  dqanim::renderers().clear();
  return 0;
}
