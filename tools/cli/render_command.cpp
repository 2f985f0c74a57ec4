// `dqanim render [SCENE]`: the scene's frames as a PNG sequence (and optionally a video).
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/frame_range.hpp"
#include "cli/scene_support.hpp"
#include "cli/video_pipe.hpp"
#include "dqanim/image/frame_writer.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/preview/scene_view.hpp"

namespace dqanim::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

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

struct Stats {
  double pose_s = 0;
  double frame_build_s = 0;
  double draw_s = 0;
  double readback_s = 0;
  double video_s = 0;
  int rendered = 0;
  int skipped = 0;
};

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Whether `path` holds a complete frame: a PNG that decodes, of the scene's size.
std::optional<image::Image> completeFrame(const fs::path& path, const scene::OutputSettings& out) {
  auto image = image::readPng(path);
  if (!image || image->width != out.width || image->height != out.height) return std::nullopt;
  return std::move(*image);
}

int runRender(const RenderArguments& args) {
  auto input = loadSceneInput(args.scene);
  if (!input) return kExitBadInput;
  scene::Scene& s = input->scene;
  if (!applyOutputOptions(s, args.size, args.samples)) return kExitBadInput;
  const std::optional<scene::FrameRange> selected = selectFrames(args.frames, s.output.frames);
  if (!selected) return kExitBadInput;
  const scene::FrameRange range = *selected;
  auto motion = buildSceneMotion(*input);
  if (!motion) return kExitBadInput;

  const fs::path dir = args.output.empty() ? fs::path("out") / input->stem : fs::path(args.output);
  const bool write = !args.no_write;
  std::vector<char> skip(static_cast<std::size_t>(range.count()), 0);
  if (write) {
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
      std::cerr << "dqanim: " << dir.string() << ": exists and is not a directory\n";
      return kExitBadInput;
    }
    int existing = 0;
    std::string first_existing;
    for (int i = range.first; i <= range.last; ++i) {
      const fs::path frame = dir / image::FrameWriter::frameName(i, s.output.frames);
      if (!fs::exists(frame, ec)) continue;
      if (existing++ == 0) first_existing = frame.string();
    }
    if (existing > 0 && !args.force && !args.resume) {
      std::cerr << "dqanim: " << dir.string() << " already holds " << existing
                << (existing == 1 ? " frame" : " frames") << " of this render (" << first_existing
                << (existing > 1 ? ", ..." : "")
                << "); use --force to overwrite them or --resume to render only the missing "
                   "and incomplete ones\n";
      return kExitBadInput;
    }
  }

  std::optional<VideoPipe> video;
  if (!args.video.empty()) {
    auto started = VideoPipe::start(args.video, s.output.width, s.output.height, s.output.fps);
    if (!started) {
      std::cerr << "dqanim: " << started.error().message << "\n";
      return fs::path(args.video).extension() == ".mp4" ||
                     fs::path(args.video).extension() == ".gif"
                 ? kExitFailure
                 : kExitBadInput;
    }
    video.emplace(std::move(*started));
    std::signal(SIGPIPE, SIG_IGN);
  }

  int exit_code = kExitSuccess;
  image::PngEncodeOptions png_options;
  png_options.compressor =
      args.png == "small" ? image::PngCompressor::kZlib : image::PngCompressor::kRuns;
  // PNGs are encoded on the renderers' threads, right after each frame is drawn: the cores are
  // then shared by the renderers alone (a separate encoding thread competed with them).
  std::function<Result<void>(renderer::RenderedFrame&)> encode;
  if (write) {
    encode = [png_options](renderer::RenderedFrame& frame) -> Result<void> {
      auto png = image::encodePng(frame.image, png_options);
      if (!png) return png.error();
      frame.bytes = std::move(*png);
      return {};
    };
  }
  auto gl = createScenePool(*input, args.gl, args.jobs, exit_code, encode);
  if (!gl) return exit_code;
  const preview::SceneView view(s, *motion, gl->meshes.handles, gl->meshes.bounds,
                                static_cast<double>(s.output.width) / s.output.height);

  image::FrameWriterOptions writer_options;
  writer_options.directory = dir;
  writer_options.frame_count = s.output.frames;
  writer_options.write = write;
  writer_options.png = png_options;
  auto writer = image::FrameWriter::create(writer_options);
  if (!writer) {
    std::cerr << "dqanim: " << writer.error().message << "\n";
    return kExitFailure;
  }

  InterruptGuard guard;
  Progress progress(range.count(), !args.quiet);
  Stats stats;
  const Clock::time_point start = Clock::now();
  std::optional<Error> failure;
  int done = 0;
  std::vector<image::Image> spare_images;  // images back from the pool, drawn into again
  // A frame back from the pool (in frame order): to the video, then to the writer.
  const auto finish_frame = [&](renderer::RenderedFrame& frame) -> bool {
    stats.draw_s += frame.timings.draw_s;
    stats.readback_s += frame.timings.readback_s;
    if (video) {
      const Clock::time_point t0 = Clock::now();
      if (auto ok = video->write(frame.image); !ok) {
        failure = ok.error();
        return false;
      }
      stats.video_s += since(t0);
    }
    const int index = static_cast<int>(frame.tag);
    if (auto ok = write ? writer->submitEncoded(index, std::move(frame.bytes), frame.after_render_s)
                        : writer->submit(index, image::Image());
        !ok) {
      failure = ok.error();
      return false;
    }
    spare_images.push_back(std::move(frame.image));
    ++stats.rendered;
    progress.update(++done);
    return true;
  };
  // Finishes every frame in flight (false on a failure).
  const auto drain = [&]() -> bool {
    for (;;) {
      auto next = gl->pool.next();
      if (!next) {
        failure = next.error();
        return false;
      }
      if (!*next) return true;
      if (!finish_frame(**next)) return false;
    }
  };
  for (int i = range.first; i <= range.last; ++i) {
    if (InterruptGuard::signal() != 0) break;
    const fs::path frame_path = dir / image::FrameWriter::frameName(i, s.output.frames);
    if (write && args.resume) {
      std::error_code ec;
      if (fs::exists(frame_path, ec)) {
        if (auto existing = completeFrame(frame_path, s.output)) {
          ++stats.skipped;
          if (video) {
            // The video takes frames in order: the ones in flight first.
            if (!drain()) break;
            if (auto ok = video->write(*existing); !ok) {
              failure = ok.error();
              break;
            }
          }
          progress.update(++done);
          continue;
        }
      }
    }
    const double t = scene::frameTime(s, i);
    Clock::time_point t0 = Clock::now();
    const std::vector<DualQuaterniond> poses = motion->worldPoses(t);
    stats.pose_s += since(t0);
    t0 = Clock::now();
    renderer::Frame frame = view.frameAt(t, poses);
    stats.frame_build_s += since(t0);
    image::Image image;
    if (!spare_images.empty()) {
      image = std::move(spare_images.back());
      spare_images.pop_back();
    }
    auto finished =
        gl->pool.submit(static_cast<std::uint64_t>(i), std::move(frame), std::move(image));
    if (!finished) {
      failure = finished.error();
      break;
    }
    if (*finished && !finish_frame(**finished)) break;
  }
  // The frames in flight are finished too (also after an interrupt); after a failure, dropped.
  if (!failure) {
    drain();
  } else {
    while (auto next = gl->pool.next()) {
      if (!*next) break;
    }
  }
  if (auto ok = writer->finish(); !ok && !failure) failure = ok.error();
  const double wall = since(start);
  progress.finish();
  const int sig = InterruptGuard::signal();
  if (video) {
    if (failure || sig != 0) {
      video->abandon();
    } else if (auto ok = video->commit(); !ok) {
      failure = ok.error();
    }
  }
  const image::FrameOutputTimings out = writer->timings();

  if (args.stats) {
    const double fps = wall > 0 ? stats.rendered / wall : 0.0;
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
        "peak RSS: %.1f MiB\n",
        stats.rendered, stats.skipped, s.output.width, s.output.height, gl->pool.samples(),
        gl->pool.glDescription().c_str(), gl->pool.renderers(), gl->pool.privateLibraries(),
        formatSeconds(wall).c_str(), fps, formatSeconds(stats.pose_s, 4).c_str(),
        formatSeconds(stats.frame_build_s, 4).c_str(), formatSeconds(stats.draw_s).c_str(),
        formatSeconds(stats.readback_s).c_str(), formatSeconds(out.encode_s).c_str(),
        formatSeconds(out.write_s).c_str(), static_cast<unsigned long long>(out.bytes),
        formatSeconds(out.queue_wait_s).c_str(), formatSeconds(stats.video_s).c_str(),
        static_cast<double>(peakRssBytes()) / (1024.0 * 1024.0));
    std::fflush(stdout);
  }
  if (failure) {
    std::cerr << "dqanim: " << failure->message << "\n";
    return kExitFailure;
  }
  if (sig != 0) {
    std::cerr << "dqanim: interrupted by " << (sig == SIGINT ? "SIGINT" : "SIGTERM") << " after "
              << out.frames << " frames written to " << dir.string()
              << "; run again with --resume to finish\n";
    return kExitFailure;
  }
  if (!args.quiet) {
    std::fprintf(
        stderr, "dqanim: %s %d frames (%dx%d) %s %s in %.2f s (%.1f frames/s)%s%s\n",
        write ? "rendered" : "rendered (not written)", stats.rendered, s.output.width,
        s.output.height, write ? "to" : "of",
        write ? dir.string().c_str() : input->path.string().c_str(), wall,
        wall > 0 ? stats.rendered / wall : 0.0,
        stats.skipped > 0 ? (", kept " + std::to_string(stats.skipped) + " complete").c_str() : "",
        video ? (", video " + args.video).c_str() : "");
  }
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
