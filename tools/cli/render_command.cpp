// `dqanim render [SCENE]`: the scene's frames as a PNG sequence (and optionally a video).
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "cli/commands.hpp"
#include "cli/mesh_import_mode.hpp"
#include "cli/process_start.hpp"
#include "cli/scene_support.hpp"
#include "cli/shard.hpp"
#include "cli/video_pipe.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/preview/frame_set.hpp"
#include "dqanim/preview/render_job.hpp"
#include "dqanim/preview/render_pool_cache.hpp"
#include "dqanim/preview/scene_renderer.hpp"
#include "dqanim/renderer/render_pool.hpp"

namespace dqanim::cli {
namespace {

namespace fs = std::filesystem;

struct RenderArguments {
  std::vector<std::string> scenes;
  std::string output;
  std::string frames;
  std::string shard;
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

constexpr const char* kRenderDescription =
    "Render a scene file to a PNG frame sequence DIR/frame_0000.png, frame_0001.png, ...\n"
    "(four digits, more when the scene has more than 10000 frames). Frame i of N is at scene\n"
    "time start + i*(end - start)/(N - 1); docs/scene-format.md describes scene files.\n"
    "\n"
    "SCENE defaults to scenes/helix_cube.json, looked up in the current directory, then in\n"
    "PREFIX/share/dqanim for an installed PREFIX/bin/dqanim, then in the source tree dqanim was\n"
    "built from. SCENE - reads the scene from standard input (its relative paths resolve against\n"
    "the current directory). DIR defaults to out/<scene file stem>/ in the current directory\n"
    "(out/stdin/ for -).\n"
    "Several scenes (dqanim render a.json b.json) render one after another, each into\n"
    "out/<stem>/ (DIR/<stem>/ with -o DIR), on the same renderers, so the GL start-up is paid\n"
    "once; the first scene that fails ends the run with its exit status.\n"
    "\n"
    "Re-running: every render leaves a manifest DIR/.dqanim-render (dqanim version, a\n"
    "fingerprint of the scene file and its meshes, size, samples, frame count, --png). Run\n"
    "again with the same scene and options, dqanim keeps the complete frames and renders only\n"
    "the missing or damaged ones - none: it says so and exits 0 at once. Frames of another\n"
    "scene or other options are refused (exit 2, naming what changed) unless --force.\n"
    "Existing frames without a manifest: dqanim refuses (exit 2) unless --force (render and\n"
    "overwrite them) or --resume (keep every frame that is complete - a valid PNG of the\n"
    "scene's size - and render the others again). Files are written atomically: a frame is\n"
    "either complete or absent. --resume and --force first remove the temporary files\n"
    "(.frame_NNNN.png.PID.N.tmp) of frames to render that a killed render left, when process\n"
    "PID is no longer running.\n"
    "\n"
    "DIR is checked before rendering starts: it must be a directory or creatable as one (not a\n"
    "file, a dangling symbolic link, or under a file), not the scene file's own folder, and no\n"
    "frame of it may be the scene file or a mesh file (exit 2).\n"
    "\n"
    "--frames A:B renders frames A through B, both included, counted from 0 (also A:, :B, N),\n"
    "under their own numbers, so a long render splits across processes or machines:\n"
    "  dqanim render scene.json --frames 0:59 -o out/s    (machine 1)\n"
    "  dqanim render scene.json --frames 60:119 -o out/s  (machine 2)\n"
    "--shard K/N does the arithmetic: the K-th of N balanced contiguous ranges of the frames (of\n"
    "--frames when given), K counted from 0 like the frames, so 0/4 ... 3/4 are the whole render.\n"
    "--shard auto reads a Slurm array task's SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_MIN (and\n"
    "_STEP) and SLURM_ARRAY_TASK_MAX or _COUNT, so --array=0-7 and --array=1-8 both make shards\n"
    "0/8 ... 7/8; --shard auto/N reads a Kubernetes indexed Job's JOB_COMPLETION_INDEX (0 to "
    "N-1).\n"
    "The command says which shard it took and from where. A shard with no frames (more shards\n"
    "than frames) exits 0. Shards may write into one DIR at the same time; each records its\n"
    "frames' SHA-256 in a file of its own beside the manifest, and `dqanim verify DIR` checks\n"
    "that they add up to the whole render.\n"
    "\n"
    "Interrupting (SIGINT, SIGTERM): the frames in flight are finished or dropped, only complete\n"
    "files remain, and the exit status is 1; `--resume` then finishes the sequence with the same\n"
    "bytes as an uninterrupted render. A second signal ends the process at once.\n"
    "\n"
    "Speed: frames may be drawn by several renderers at once (--jobs), each with its own copy\n"
    "of the GL library; the bytes are those of one renderer. By default one per core that no\n"
    "other process keeps busy (renderers share llvmpipe's rasterizer threads, so another one\n"
    "only pays with a core of its own), at most 4, and only as many as the job can use: a\n"
    "renderer takes about 0.15 s to start, so a short render uses one. The first renderer\n"
    "draws while the others start.\n"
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
    "full disk - the message names the frame; the frames before it are complete and --resume\n"
    "finishes the sequence -, ffmpeg missing or failing, interrupted, standard output not\n"
    "writable with --stats), 2 bad input (invalid scene, bad option, an unusable DIR, existing\n"
    "frames without --force/--resume).\n"
    "\n"
    "Examples:\n"
    "  dqanim render                                  the default scene to out/helix_cube/\n"
    "  dqanim render scenes/sclerp_keyframes.json --size 1280x720 -o frames/\n"
    "  dqanim render --frames 0:9 --size 320x240 --samples 1    a quick preview\n"
    "  dqanim render --resume                         finish an interrupted render\n"
    "  dqanim render --no-write --stats               measure the renderer alone\n"
    "  dqanim render scenes/helix_cube.json --video helix.mp4   also a video (needs ffmpeg)";

/// The input a frame of `range` in `dir` would replace, with that frame's path: a frame path is
/// the directory entry DIR/frame_NNNN.png, so an input is compared by its folder (identity) and
/// its name, both as given and with its symbolic links resolved.
std::optional<std::pair<fs::path, const scene::InputFile*>> frameOverInput(
    const fs::path& dir, scene::FrameRange range, int frame_count,
    const std::vector<scene::InputFile>& inputs) {
  for (const scene::InputFile& input : inputs) {
    std::error_code ec;
    const fs::path resolved = fs::canonical(input.path, ec);
    for (const fs::path& path : {input.path, ec ? input.path : resolved}) {
      const std::optional<int> index = preview::frameIndex(path.filename().string(), frame_count);
      if (!index || *index < range.first || *index > range.last) continue;
      const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
      if (sameFile(folder, dir))
        return std::pair{preview::framePath(dir, *index, frame_count), &input};
    }
  }
  return std::nullopt;
}

/// Refuses (printing why; the caller exits with kExitBadInput) an output directory that cannot
/// be one (a file, a dangling symbolic link, under a file: checkOutputDirectory()), that is the
/// scene file's own folder, whose frames would replace an input, or that holds frames of this
/// render without --force or --resume. All of it before GL starts.
bool outputUsable(const preview::SceneRenderer& renderer, const preview::FrameFilesOptions& files,
                  const SceneInput& input) {
  const fs::path& dir = files.directory;
  const scene::FrameRange range = *files.frames;
  const int frame_count = renderer.frameCount();
  auto existing = preview::findExistingFrames(dir, range, frame_count);
  if (!existing) {
    std::cerr << "dqanim: " << existing.error().message << "\n";
    return false;
  }
  // A scene on standard input has no folder of its own.
  const fs::path scene_folder = input.path.has_parent_path() ? input.path.parent_path() : ".";
  if (!input.path.empty() && sameFile(dir, scene_folder)) {
    std::cerr << "dqanim: -o " << dir.string() << ": is the folder of the scene file ("
              << input.path.string() << "); frames go to a folder of their own\n";
    return false;
  }
  const std::vector<scene::InputFile> inputs = renderer.inputFiles();
  if (auto clash = frameOverInput(dir, range, frame_count, inputs)) {
    std::cerr << "dqanim: "
              << scene::outputIsInputMessage(
                     "-o", dir, *clash->second,
                     "its frame " + clash->first.string() + " would replace")
              << "\n";
    return false;
  }
  if (auto keeps = renderer.keepsExistingFrames(files); !keeps) {
    const bool another = keeps.error().message.find(" of another render ") != std::string::npos;
    std::cerr << "dqanim: " << keeps.error().message
              << (another ? "; use --force to replace them"
                          : "; use --force to overwrite them or --resume to render only the "
                            "missing and incomplete ones")
              << "\n";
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

/// How the command's renderer draws: -j, --gl, meshes imported in a child process, the policy.
preview::SceneRendererOptions rendererOptions(const RenderArguments& args,
                                              renderer::GlBackend backend) {
  preview::SceneRendererOptions options;
  options.renderers = args.jobs;
  options.backend = backend;
  options.mesh_import = isolatedMeshImport();
  options.policy = commandPolicy();
  return options;
}

/// What the command writes: DIR, --frames, --no-write, --resume / --force, --png.
preview::FrameFilesOptions filesOptions(const RenderArguments& args, const fs::path& dir,
                                        scene::FrameRange range) {
  preview::FrameFilesOptions files;
  files.directory = dir;
  files.frames = range;
  files.write = !args.no_write;
  files.existing = args.resume  ? preview::ExistingFramePolicy::kResume
                   : args.force ? preview::ExistingFramePolicy::kOverwrite
                                : preview::ExistingFramePolicy::kRefuse;
  files.png = args.png == "small" ? image::PngCompressor::kZlib : image::PngCompressor::kRuns;
  return files;
}

/// printf-style text (the figures of --stats and the summary line).
template <typename... Args>
std::string format(const char* pattern, Args... args) {
  const int size = std::snprintf(nullptr, 0, pattern, args...);
  std::string text(static_cast<std::size_t>(std::max(size, 0)) + 1, '\0');
  std::snprintf(text.data(), text.size(), pattern, args...);
  text.pop_back();
  return text;
}

/// When the render job was created and run, in seconds since main() (process_start.hpp).
struct JobClock {
  double created_at = 0.0;  ///< RenderJob::create() called: the scene was read and checked
  double run_at = 0.0;      ///< RenderJob::run() called
};

/// The start-up lines of --stats: where the time until the first frame went.
std::string startupText(const preview::JobStartup& s, const JobClock& clock) {
  const renderer::StartupTimings& r = s.renderer;
  const double first_at = clock.run_at + s.first_frame_s;
  return format(
             "start-up: first frame back %.3f s after main(), which began after %.3f s of "
             "CPU (exec, libraries)\n",
             first_at, processStart().cpu_before_main_s) +
         format("  scene read and checked: %.3f s\n", clock.created_at) +
         format("  meshes built: %.3f s, uploaded: %.3f s\n", s.pool.meshes_s, s.pool.upload_s) +
         format(
             "  first renderer: %.3f s (GL library %.3f, context %.3f, framebuffers %.3f, "
             "built-in meshes %.3f)\n",
             s.pool.pool_s, r.library_s, r.context_s, r.framebuffers_s, r.meshes_s) +
         format(
             "  first frame: %.3f s (draw %.3f with programs compiled %.3f and llvmpipe's "
             "shader JIT; label and PNG %.3f)\n",
             s.first_frame_s, s.first_draw_s, s.first_compile_s, s.first_after_render_s);
}

/// `--stats` on stdout (through std::cout, whose write errors cli::run() reports).
void printStats(const preview::RenderJobStats& stats, const scene::OutputSettings& out,
                const JobClock& clock) {
  const double fps = stats.wall_s > 0 ? stats.rendered / stats.wall_s : 0.0;
  std::cout << format("frames: %d rendered, %d kept (--resume), %dx%d, %d samples, ",
                      stats.rendered, stats.kept, out.width, out.height, stats.samples)
            << stats.gl_description << "\n"
            << format("renderers: %d at once (%d on private GL library copies)\n", stats.renderers,
                      stats.private_libraries)
            << "wall: " << formatSeconds(stats.wall_s) << format(", %.2f frames/s\n", fps)
            << "pose evaluation: " << formatSeconds(stats.pose_s, 4) << "\n"
            << "frame building: " << formatSeconds(stats.frame_build_s, 4) << "\n"
            << "draw: " << formatSeconds(stats.draw_s) << " (summed over renderers)\n"
            << "readback: " << formatSeconds(stats.readback_s) << " (summed over renderers)\n"
            << "encode: " << formatSeconds(stats.encode_s)
            << " (summed over the renderers' threads)\n"
            << "write: " << formatSeconds(stats.write_s) << " (summed over writer threads), "
            << stats.bytes << " bytes\n"
            << "queue wait: " << formatSeconds(stats.queue_wait_s) << "\n"
            << "video pipe: " << formatSeconds(stats.sink_s) << "\n"
            << format("peak RSS: %.1f MiB\n",
                      static_cast<double>(peakRssBytes()) / (1024.0 * 1024.0))
            << "renderer memory: " << formatByteSize(stats.renderer_bytes) << " each (estimate), "
            << (stats.usable_memory_bytes == UINT64_MAX ? std::string("unbounded")
                                                        : formatByteSize(stats.usable_memory_bytes))
            << format(" usable, %d of %d requested renderers fit\n", stats.renderers_fitting_memory,
                      stats.requested_renderers)
            << startupText(stats.startup, clock) << std::flush;
}

/// The one summary line on stderr (without --quiet).
void printSummary(const preview::RenderJobStats& stats, const scene::OutputSettings& out,
                  const RenderArguments& args, const fs::path& dir, const std::string& scene) {
  const bool write = !args.no_write;
  const double wall = stats.wall_s;
  std::cerr << "dqanim: " << (write ? "rendered" : "rendered (not written)") << " "
            << countText(static_cast<std::uint64_t>(stats.rendered), "frame")
            << format(" (%dx%d) ", out.width, out.height)
            << (write ? "to " + dir.string() : "of " + scene)
            << format(" in %.2f s (%.1f frames/s)", wall, wall > 0 ? stats.rendered / wall : 0.0)
            << (stats.kept > 0 ? ", kept " + std::to_string(stats.kept) + " complete" : "")
            << (args.video.empty() ? "" : ", video " + args.video) << "\n";
}

void printUpToDate(const fs::path& dir, int frames) {
  std::cerr << "dqanim: " << dir.string() << " already holds the " << frames
            << (frames == 1 ? " frame" : " frames")
            << " of this scene and these options; nothing to render\n";
}

/// A scene read for rendering: its input with -s/--size/--samples applied and the frames chosen.
struct SceneToRender {
  SceneInput input;
  scene::FrameRange range;      ///< --frames (all by default), then its --shard part
  std::optional<Shard> shard;   ///< --shard, when given
  bool empty_shard = false;     ///< the shard has no frames (more shards than frames)
  scene::FrameRange unsharded;  ///< the frames before --shard
};

/// Reads `given` and applies the command's output options, --frames and --shard; prints the
/// error and returns nothing on bad input.
std::optional<SceneToRender> readSceneToRender(const RenderArguments& args,
                                               const std::string& given) {
  auto input = loadSceneInput(given);
  if (!input) return std::nullopt;
  if (!applyOutputOptions(input->scene, args.size, args.samples)) return std::nullopt;
  const std::optional<scene::FrameRange> range =
      selectFrames(args.frames, input->scene.output.frames);
  if (!range) return std::nullopt;
  SceneToRender read{std::move(*input), *range, std::nullopt, false, *range};
  if (args.shard.empty()) return read;
  auto shard = parseShard(args.shard, processEnvironment());
  if (!shard) {
    std::cerr << "dqanim: " << shard.error().message << "\n";
    return std::nullopt;
  }
  const std::optional<scene::FrameRange> part = shardFrames(*range, *shard);
  read.shard = std::move(*shard);
  read.empty_shard = !part;
  if (part) read.range = *part;
  return read;
}

/// "dqanim: shard 3/8 (SLURM_ARRAY_TASK_ID=4 …): frames 375:499 of 0:999", so that a task's log
/// says what it did.
void printShard(const SceneToRender& read) {
  const auto text = [](scene::FrameRange r) {
    return std::to_string(r.first) + ":" + std::to_string(r.last);
  };
  std::cerr << "dqanim: shard " << read.shard->index << "/" << read.shard->count << " ("
            << read.shard->source
            << "): " << (read.empty_shard ? std::string("no frames") : "frames " + text(read.range))
            << " of " << text(read.unsharded) << "\n";
}

/// The render's frames to `files.directory` with the progress bar, SIGINT/SIGTERM and --video;
/// the exit code.
int renderFrames(const RenderArguments& args, preview::SceneRenderer& renderer,
                 const preview::FrameFilesOptions& files, std::optional<VideoPipe>& video) {
  JobClock clock;
  clock.created_at = secondsSinceMain();
  InterruptGuard guard;
  Progress progress(files.frames->count(), !args.quiet);
  preview::RenderJobCallbacks callbacks;
  callbacks.progress = [&progress](int done, int) { progress.update(done); };
  callbacks.stop = [] { return InterruptGuard::signal() != 0; };
  if (video) callbacks.frame_sink = [&video](const image::Image& f) { return video->write(f); };
  clock.run_at = secondsSinceMain();
  auto ran = renderer.render(files, callbacks);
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
  const preview::RenderJobStats stats = ran ? *ran : renderer.lastRenderStats();
  const scene::OutputSettings& out = renderer.scene().output;
  // The figures of a run that got to its frames (also when it failed or was interrupted).
  if (args.stats && stats.wall_s > 0) printStats(stats, out, clock);
  if (failure) return reportRendererError(*failure);
  if (sig != 0) {
    std::cerr << "dqanim: interrupted by " << signalName(sig) << " after "
              << countText(static_cast<std::uint64_t>(stats.written), "frame") << " written to "
              << files.directory.string() << "; run again with --resume to finish\n";
    return kExitFailure;
  }
  if (!args.quiet) printSummary(stats, out, args, files.directory, renderer.source().name);
  return kExitSuccess;
}

/// Renders one scene (`given` as typed) into its folder: -o DIR, or out/<stem>; with several
/// scenes (`pools` set) DIR/<stem> or out/<stem>, drawn by the command's shared pools.
int renderScene(const RenderArguments& args, const std::string& given,
                preview::RenderPoolCache* pools) {
  std::optional<SceneToRender> read = readSceneToRender(args, given);
  if (!read) return kExitBadInput;
  if (read->shard && !args.quiet) printShard(*read);
  if (read->empty_shard) return kExitSuccess;  // more shards than frames: nothing to do here
  const std::optional<renderer::GlBackend> backend = glBackendOption(args.gl);
  if (!backend) return kExitBadInput;
  SceneInput& input = read->input;
  auto renderer = preview::SceneRenderer::open(std::move(input.scene),
                                               rendererOptions(args, *backend), input.source());
  if (!renderer) return reportRendererError(renderer.error());
  const fs::path dir =
      pools != nullptr
          ? (args.output.empty() ? fs::path("out") : fs::path(args.output)) / input.stem
          : (args.output.empty() ? fs::path("out") / input.stem : fs::path(args.output));
  preview::FrameFilesOptions files = filesOptions(args, dir, read->range);
  const scene::OutputSettings& out = renderer->scene().output;
  if (files.write) {
    auto identity = renderer->identity(files.png);
    if (!identity) return reportRendererError(identity.error());
    files.identity = std::move(*identity);
    if (!outputUsable(*renderer, files, input)) return kExitBadInput;
    // The same scene and options again: nothing to render (a video still needs every frame).
    if (args.video.empty() && files.existing != preview::ExistingFramePolicy::kOverwrite &&
        renderer->framesUpToDate(files)) {
      if (!args.quiet) printUpToDate(dir, read->range.count());
      return kExitSuccess;
    }
  }
  std::optional<VideoPipe> video;
  if (const int code = startVideo(args.video, out, video); code != kExitSuccess) return code;
  if (pools != nullptr) {
    auto pool = pools->poolFor(out);
    if (!pool) return reportRendererError(pool.error());
    files.pool = *pool;
  }
  return renderFrames(args, *renderer, files, video);
}

/// Reads every scene and announces its frames to `pools` before any pool is made, so that each
/// size's renderer count is chosen for all the scenes of that size, and a bad scene anywhere in
/// the list is refused before the first frame is written.
int expectSceneFrames(const RenderArguments& args, preview::RenderPoolCache& pools) {
  for (const std::string& given : args.scenes) {
    const std::optional<SceneToRender> read = readSceneToRender(args, given);
    if (!read) return kExitBadInput;
    if (!read->empty_shard) pools.expectFrames(read->input.scene.output, read->range.count());
  }
  return kExitSuccess;
}

/// Several scenes, in order, on shared pools; the first that fails ends the run with its code.
int renderScenes(const RenderArguments& args) {
  if (!args.video.empty()) {
    std::cerr << "dqanim: --video takes one scene (" << args.scenes.size() << " given)\n";
    return kExitBadInput;
  }
  std::set<std::string> stems;
  for (const std::string& scene : args.scenes) {
    // Every scene is read twice (expectSceneFrames(), then renderScene()); a pipe only once.
    if (scene == kStandardInputScene) {
      std::cerr << "dqanim: - (the scene on standard input) renders alone, not with other "
                   "scenes\n";
      return kExitBadInput;
    }
    const std::string stem = fs::path(scene).stem().string();
    if (!stems.insert(stem).second) {
      std::cerr << "dqanim: two scenes named " << stem
                << " would render into one folder; render them one at a time with -o\n";
      return kExitBadInput;
    }
  }
  const std::optional<renderer::GlBackend> backend = glBackendOption(args.gl);
  if (!backend) return kExitBadInput;
  preview::RenderPoolCache pools(args.jobs, *backend);
  if (const int code = expectSceneFrames(args, pools); code != kExitSuccess) return code;
  for (const std::string& scene : args.scenes) {
    if (const int code = renderScene(args, scene, &pools); code != kExitSuccess) return code;
  }
  return kExitSuccess;
}

int runRender(const RenderArguments& args) {
  if (args.scenes.size() > 1) return renderScenes(args);
  return renderScene(args, args.scenes.empty() ? std::string() : args.scenes.front(), nullptr);
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArguments>();
  CLI::App* sub = app.add_subcommand("render", kRenderDescription);
  sub->add_option("SCENE", args->scenes,
                  "scene files (default scenes/helix_cube.json; - for standard input); several "
                  "render one after another into out/<stem>/ or DIR/<stem>/, sharing the "
                  "renderers");
  sub->add_option("-o,--output", args->output, "frame directory DIR (default out/<scene stem>/)");
  sub->add_option("--frames", args->frames,
                  "frames A:B to render, both included, from 0 (also A:, :B, N); default all");
  sub->add_option("--shard", args->shard,
                  "render part K/N of the frames (of --frames, default all): the K-th of N "
                  "balanced contiguous ranges, K from 0 to N-1; auto takes K and N from a Slurm "
                  "array task (SLURM_ARRAY_TASK_ID, _MIN, _MAX or _COUNT), auto/N from a "
                  "Kubernetes indexed Job (JOB_COMPLETION_INDEX)");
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
                  "renderers drawing at once (default: one per free core, at most 4; 1 = one)")
      ->check(CLI::Range(1, renderer::kMaxRenderPoolSize));
  sub->callback([args, &exit_code] { exit_code = runRender(*args); });
}

}  // namespace dqanim::cli
