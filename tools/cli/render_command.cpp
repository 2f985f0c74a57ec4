// `dqanim render [SCENE]`: the scene's frames as a PNG sequence (and optionally a video).
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/mesh_import_mode.hpp"
#include "cli/scene_support.hpp"
#include "cli/video_pipe.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/preview/frame_set.hpp"
#include "dqanim/preview/render_job.hpp"
#include "dqanim/renderer/render_pool.hpp"

namespace dqanim::cli {
namespace {

namespace fs = std::filesystem;

struct RenderArguments {
  std::string scene;
  std::string output;
  std::string frames;
  std::string size;
  int samples = 0;
  std::string gl;
  bool resume = false;
  bool force = false;
  bool no_write = false;
  bool quiet = false;
  bool stats = false;
  std::string video;
  int jobs = 0;
  std::string png = "fast";
};

constexpr const char* kDescription =
    "Render a scene file to a PNG frame sequence DIR/frame_0000.png, frame_0001.png, ...\n"
    "(four digits, more when the scene has more than 10000 frames). Frame i of N is at scene\n"
    "time start + i*(end - start)/(N - 1); docs/scene-format.md describes scene files.\n"
    "\n"
    "SCENE defaults to scenes/helix_cube.json (looked up in the current directory, then in\n"
    "dqanim's source tree); DIR defaults to out/<scene file stem>/ in the current directory.\n"
    "\n"
    "Existing frames: when DIR already holds any of the frames to render, dqanim refuses\n"
    "(exit 2) unless --force (render and overwrite them) or --resume (keep every frame that is\n"
    "complete - a valid PNG of the scene's size - and render the others again). Files are\n"
    "written atomically: a frame is either complete or absent.\n"
    "\n"
    "--frames A:B renders frames A through B, both included, counted from 0 (also A:, :B, N),\n"
    "under their own numbers, so a long render splits across processes or machines:\n"
    "  dqanim render scene.json --frames 0:59 -o out/s    (machine 1)\n"
    "  dqanim render scene.json --frames 60:119 -o out/s  (machine 2)\n"
    "\n"
    "Interrupting (SIGINT, SIGTERM): the frames in flight are finished or dropped, only complete\n"
    "files remain, and the exit status is 1; `--resume` then finishes the sequence with the same\n"
    "bytes as an uninterrupted render. A second signal ends the process at once.\n"
    "\n"
    "Speed: frames are drawn by several renderers at once (--jobs; by default one per core, at\n"
    "most 4), each with its own copy of the GL library; the bytes are those of one renderer.\n"
    "Fewer renderers run when they would not fit in memory (MemAvailable, RLIMIT_AS).\n"
    "\n"
    "Limits: width x height x samples at most 268435456 pixels to draw, at most 1000000 mesh\n"
    "draws (bodies and ghosts) and 3000000 trail points a frame (DQANIM_POLICY=FILE or\n"
    "DQANIM_LIMIT_<NAME>=N raise them; docs/robustness.md, \"Resource policy\").\n"
    "\n"
    "Output: a progress bar (frames, frames/s, ETA) when stderr is a terminal, one summary line\n"
    "otherwise, nothing with --quiet. --stats adds the time split (pose evaluation, draw,\n"
    "readback, PNG encode, write), frames/s and peak memory on stdout.\n"
    "\n"
    "Exit status: 0 success, 1 a failure while running (no GL context, a write error such as a\n"
    "full disk, ffmpeg missing or failing, interrupted), 2 bad input (invalid scene, bad option,\n"
    "existing frames without --force/--resume).\n"
    "\n"
    "Examples:\n"
    "  dqanim render                                  the default scene to out/helix_cube/\n"
    "  dqanim render scenes/sclerp_keyframes.json --size 1280x720 -o frames/\n"
    "  dqanim render --frames 0:9 --size 320x240 --samples 1    a quick preview\n"
    "  dqanim render --resume                         finish an interrupted render\n"
    "  dqanim render --no-write --stats               measure the renderer alone\n"
    "  dqanim render scenes/helix_cube.json --video helix.mp4   also a video (needs ffmpeg)";

/// Refuses an output that is a file, or that holds frames of this render without --force or
/// --resume (printing why; the caller exits with kExitBadInput).
bool outputUsable(const fs::path& dir, scene::FrameRange range, int frame_count,
                  const RenderArguments& args) {
  auto existing = preview::findExistingFrames(dir, range, frame_count);
  if (!existing) {
    std::cerr << "dqanim: " << existing.error().message << "\n";
    return false;
  }
  if (existing->count > 0 && !args.force && !args.resume) {
    std::cerr << "dqanim: " << preview::describeExistingFrames(dir, *existing)
              << "; use --force to overwrite them or --resume to render only the missing and "
                 "incomplete ones\n";
    return false;
  }
  return true;
}

/// Starts `--video FILE` (when given) into `video`. Returns the exit code: kExitSuccess, or after
/// printing the error kExitFailure (no ffmpeg, a failed start) or kExitBadInput (an extension
/// other than .mp4 and .gif).
int startVideo(const std::string& file, const scene::OutputSettings& out,
               std::optional<VideoPipe>& video) {
  if (file.empty()) return kExitSuccess;
  auto started = VideoPipe::start(file, out.width, out.height, out.fps);
  if (!started) {
    std::cerr << "dqanim: " << started.error().message << "\n";
    const fs::path extension = fs::path(file).extension();
    return extension == ".mp4" || extension == ".gif" ? kExitFailure : kExitBadInput;
  }
  video.emplace(std::move(*started));
  // A failing ffmpeg is reported by the write that finds its pipe closed, not by a signal.
  std::signal(SIGPIPE, SIG_IGN);
  return kExitSuccess;
}

preview::RenderJobOptions jobOptions(const RenderArguments& args, const fs::path& dir,
                                     scene::FrameRange range, renderer::GlBackend backend) {
  preview::RenderJobOptions options;
  options.directory = dir;
  options.frames = range;
  options.write = !args.no_write;
  options.existing = args.resume  ? preview::ExistingFramePolicy::kResume
                     : args.force ? preview::ExistingFramePolicy::kOverwrite
                                  : preview::ExistingFramePolicy::kRefuse;
  options.png = args.png == "small" ? image::PngCompressor::kZlib : image::PngCompressor::kRuns;
  options.jobs = args.jobs;
  options.backend = backend;
  options.mesh_import = isolatedMeshImport();
  options.policy = commandPolicy();
  return options;
}

/// Bytes as "4.25 GiB".
std::string gibibytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f GiB", static_cast<double>(bytes) / (1u << 30));
  return text;
}

/// `--stats` on stdout.
void printStats(const preview::RenderJobStats& stats, const scene::OutputSettings& out) {
  const double fps = stats.wall_s > 0 ? stats.rendered / stats.wall_s : 0.0;
  std::printf(
      "frames: %d rendered, %d kept (--resume), %dx%d, %d samples, %s\n"
      "renderers: %d at once (%d on private GL library copies)\n"
      "wall: %s, %.2f frames/s\n"
      "pose evaluation: %s\n"
      "frame building: %s\n"
      "draw: %s (summed over renderers)\n"
      "readback: %s (summed over renderers)\n"
      "encode: %s (summed over the renderers' threads)\n"
      "write: %s (summed over writer threads), %llu bytes\n"
      "queue wait: %s\n"
      "video pipe: %s\n"
      "peak RSS: %.1f MiB\n"
      "renderer memory: %s each (estimate), %s usable, %d of %d requested renderers fit\n",
      stats.rendered, stats.kept, out.width, out.height, stats.samples,
      stats.gl_description.c_str(), stats.renderers, stats.private_libraries,
      formatSeconds(stats.wall_s).c_str(), fps, formatSeconds(stats.pose_s, 4).c_str(),
      formatSeconds(stats.frame_build_s, 4).c_str(), formatSeconds(stats.draw_s).c_str(),
      formatSeconds(stats.readback_s).c_str(), formatSeconds(stats.encode_s).c_str(),
      formatSeconds(stats.write_s).c_str(), static_cast<unsigned long long>(stats.bytes),
      formatSeconds(stats.queue_wait_s).c_str(), formatSeconds(stats.sink_s).c_str(),
      static_cast<double>(peakRssBytes()) / (1024.0 * 1024.0),
      gibibytes(stats.renderer_bytes).c_str(),
      stats.usable_memory_bytes == UINT64_MAX ? "unbounded"
                                              : gibibytes(stats.usable_memory_bytes).c_str(),
      stats.renderers_fitting_memory, stats.requested_renderers);
  std::fflush(stdout);
}

/// The one summary line on stderr (without --quiet).
void printSummary(const preview::RenderJobStats& stats, const scene::OutputSettings& out,
                  const RenderArguments& args, const fs::path& dir, const fs::path& scene_file) {
  const bool write = !args.no_write;
  const double wall = stats.wall_s;
  std::fprintf(stderr, "dqanim: %s %d frames (%dx%d) %s %s in %.2f s (%.1f frames/s)%s%s\n",
               write ? "rendered" : "rendered (not written)", stats.rendered, out.width, out.height,
               write ? "to" : "of", write ? dir.string().c_str() : scene_file.string().c_str(),
               wall, wall > 0 ? stats.rendered / wall : 0.0,
               stats.kept > 0 ? (", kept " + std::to_string(stats.kept) + " complete").c_str() : "",
               args.video.empty() ? "" : (", video " + args.video).c_str());
}

int runRender(const RenderArguments& args) {
  auto input = loadSceneInput(args.scene);
  if (!input) return kExitBadInput;
  scene::Scene& s = input->scene;
  if (!applyOutputOptions(s, args.size, args.samples)) return kExitBadInput;
  const std::optional<scene::FrameRange> range = selectFrames(args.frames, s.output.frames);
  if (!range) return kExitBadInput;
  auto motion = buildSceneMotion(*input);
  if (!motion) return kExitBadInput;
  const fs::path dir = args.output.empty() ? fs::path("out") / input->stem : fs::path(args.output);
  if (!args.no_write && !outputUsable(dir, *range, s.output.frames, args)) return kExitBadInput;
  std::optional<VideoPipe> video;
  if (const int code = startVideo(args.video, s.output, video); code != kExitSuccess) return code;
  const std::optional<renderer::GlBackend> backend = glBackendOption(args.gl);
  if (!backend) return kExitBadInput;
  const scene::OutputSettings out = s.output;
  auto job = preview::RenderJob::create(std::move(s), std::move(*motion),
                                        jobOptions(args, dir, *range, *backend));
  if (!job) return reportSceneError(*input, job.error());

  InterruptGuard guard;
  Progress progress(range->count(), !args.quiet);
  preview::RenderJobCallbacks callbacks;
  callbacks.progress = [&progress](int done, int) { progress.update(done); };
  callbacks.stop = [] { return InterruptGuard::signal() != 0; };
  if (video) callbacks.frame_sink = [&video](const image::Image& f) { return video->write(f); };
  auto ran = job->run(callbacks);
  progress.finish();
  const int sig = InterruptGuard::signal();
  std::optional<Error> failure;
  if (!ran) failure = ran.error();
  if (video) {
    if (failure || sig != 0) {
      video->abandon();
    } else if (auto ok = video->commit(); !ok) {
      failure = ok.error();
    }
  }
  // The figures of a run that got to its frames (also when it failed or was interrupted).
  if (args.stats && job->stats().wall_s > 0) printStats(job->stats(), out);
  if (failure) {
    std::cerr << "dqanim: " << failure->message << "\n";
    return failure->kind == ErrorKind::kBadInput ? kExitBadInput : kExitFailure;
  }
  if (sig != 0) {
    std::cerr << "dqanim: interrupted by " << (sig == SIGINT ? "SIGINT" : "SIGTERM") << " after "
              << job->stats().written << " frames written to " << dir.string()
              << "; run again with --resume to finish\n";
    return kExitFailure;
  }
  if (!args.quiet) printSummary(job->stats(), out, args, dir, input->path);
  return kExitSuccess;
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArguments>();
  CLI::App* sub = app.add_subcommand("render", kDescription);
  sub->add_option("SCENE", args->scene, "scene file (default scenes/helix_cube.json)");
  sub->add_option("-o,--output", args->output, "frame directory DIR (default out/<scene stem>/)");
  sub->add_option("--frames", args->frames,
                  "frames A:B to render, both included, from 0 (also A:, :B, N); default all");
  sub->add_option("--size", args->size, "image size WxH, e.g. 640x480 (default: the scene's)");
  sub->add_option("--samples", args->samples, "multisampling: 1 (off) or 4 (default: the scene's)")
      ->check(CLI::IsMember({1, 4}));
  sub->add_option("--gl", args->gl, "GL backend: osmesa or egl (default: OSMesa, else EGL)")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}));
  auto* resume = sub->add_flag("--resume", args->resume,
                               "keep complete existing frames, render the missing and broken ones");
  auto* force = sub->add_flag("--force", args->force, "overwrite existing frames");
  resume->excludes(force);
  sub->add_flag("--no-write", args->no_write, "render but write nothing (for measuring)");
  sub->add_flag("-q,--quiet", args->quiet, "print nothing but errors");
  sub->add_flag("--stats", args->stats, "print the time split, frames/s and peak memory on stdout");
  sub->add_option("--video", args->video, "also write a video FILE.mp4 or FILE.gif (needs ffmpeg)");
  sub->add_option("--png", args->png,
                  "PNG compression: fast (pixel and row repeats only; the default) or small (zlib, "
                  "about 2.5x smaller files, 3x slower to encode)")
      ->check(CLI::IsMember({"fast", "small"}));
  sub->add_option("-j,--jobs", args->jobs,
                  "renderers drawing at once (default: one per core, at most 4; 1 = one)")
      ->check(CLI::Range(1, renderer::kMaxRenderPoolSize));
  sub->callback([args, &exit_code] { exit_code = runRender(*args); });
}

}  // namespace dqanim::cli
