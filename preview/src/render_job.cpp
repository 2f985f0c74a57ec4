// A scene's frames through a renderer pool into PNG files (see render_job.hpp).
#include "dqanim/preview/render_job.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/content_hash.hpp"
#include "dqanim/image/frame_writer.hpp"
#include "dqanim/preview/frame_budget.hpp"
#include "dqanim/preview/frame_label.hpp"
#include "dqanim/preview/frame_records.hpp"
#include "dqanim/preview/frame_set.hpp"
#include "dqanim/preview/scene_gl.hpp"
#include "dqanim/preview/scene_view.hpp"

namespace dqanim::preview {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct RenderJob::Impl {
  Impl(scene::Scene scene_in, scene::SceneMotion motion_in, RenderJobOptions options_in,
       std::vector<int> order_in, ScenePool gl_in)
      : scene(std::move(scene_in)),
        motion(std::move(motion_in)),
        options(std::move(options_in)),
        order(std::move(order_in)),
        range{order.front(), order.back()},
        gl(std::move(gl_in)),
        view(scene, motion, gl.meshes.handles, gl.meshes.bounds,
             static_cast<double>(scene.output.width) / scene.output.height) {}

  /// A shared pool outlives the job: the job's meshes leave it (each handle once).
  ~Impl() {
    if (!options.pool) return;
    std::vector<renderer::MeshHandle> handles = gl.meshes.handles;
    std::sort(handles.begin(), handles.end(),
              [](renderer::MeshHandle a, renderer::MeshHandle b) { return a.id < b.id; });
    handles.erase(std::unique(handles.begin(), handles.end()), handles.end());
    for (const renderer::MeshHandle handle : handles) gl.pool->removeMesh(handle);
  }

  // The view refers to scene and motion: an Impl never moves (RenderJob holds it by pointer).
  scene::Scene scene;
  scene::SceneMotion motion;
  RenderJobOptions options;
  std::vector<int> order;  // the frames run() renders, in order
  scene::FrameRange range;
  ScenePool gl;
  SceneView view;
  RenderJobStats stats;
  /// Whether run() keeps the complete frames (kResume, or kRefuse over this render's own frames).
  bool resume = false;
  /// The SHA-256 records in the directory when run() started (frame_records.hpp), and those of
  /// the frames this run wrote or kept, which run() records at its end.
  FrameRecords records;
  std::map<int, std::string> sha256;
};

namespace {

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

image::PngEncodeOptions pngOptions(const RenderJobOptions& options) {
  image::PngEncodeOptions png;
  png.compressor = options.png;
  return png;
}

/// One run() of a job: the frames of the range, submitted in order, each one back from the pool
/// handed to the sink and the writer.
class FrameLoop {
 public:
  FrameLoop(RenderJob::Impl& job, const RenderJobCallbacks& callbacks, image::FrameWriter& writer)
      : job_(job),
        pool_(*job.gl.pool),
        callbacks_(callbacks),
        writer_(writer),
        stats_(job.stats),
        resume_(job.resume) {}

  /// Every frame of the range (until the stop query says so or something fails), then the frames
  /// in flight: finished, or dropped after a failure (the pool is then empty for the next run).
  /// Returns the failure.
  std::optional<Error> run() {
    std::optional<Error> failure;
    for (const int i : job_.order) {
      if (callbacks_.stop && callbacks_.stop()) {
        stats_.stopped = true;
        break;
      }
      Result<bool> kept = resume_ ? keepComplete(i) : Result<bool>(false);
      if (!kept) {
        failure = kept.error();
        break;
      }
      if (*kept) continue;
      if (auto ok = submit(i); !ok) {
        failure = ok.error();
        break;
      }
    }
    if (!failure) {
      if (auto ok = drain(); !ok) failure = ok.error();
    }
    if (failure) dropInFlight();
    return failure;
  }

 private:
  /// Keeps frame i when its file is good (true): its recorded SHA-256 matches, or, none
  /// recorded, it is complete (checkFrame()). The sink still gets it, in frame order.
  Result<bool> keepComplete(int i) {
    const scene::OutputSettings& out = job_.scene.output;
    const FrameCheck check =
        checkFrame(job_.records, job_.options.directory, i, out.frames, out.width, out.height);
    if (check.state != FrameState::kGood) return false;
    if (callbacks_.frame_sink) {
      const std::optional<image::Image> existing = readCompleteFrame(
          framePath(job_.options.directory, i, out.frames), out.width, out.height);
      if (!existing) return false;
      // The frames in flight come before this one.
      if (auto ok = drain(); !ok) return ok.error();
      if (auto ok = sink(*existing); !ok) return ok.error();
    }
    ++stats_.kept;
    job_.sha256[i] = check.sha256;
    advance();
    return true;
  }

  /// Poses, frame, pool; finishes the frame the pool hands back, if any.
  Result<void> submit(int i) {
    const double t = scene::frameTime(job_.scene, i);
    Clock::time_point t0 = Clock::now();
    const std::vector<DualQuaterniond> poses = job_.motion.worldPoses(t);
    stats_.pose_s += since(t0);
    t0 = Clock::now();
    renderer::DrawList frame = job_.view.frameAt(t, poses);
    stats_.frame_build_s += since(t0);
    // Images back from the pool are drawn into again (no allocation per frame).
    image::Image image;
    if (!spare_.empty()) {
      image = std::move(spare_.back());
      spare_.pop_back();
    }
    auto finished = pool_.submit(static_cast<std::uint64_t>(i), std::move(frame), std::move(image));
    if (!finished) return finished.error();
    if (*finished) return finish(**finished);
    return {};
  }

  /// A frame back from the pool (they come in frame order): to the sink, then to the writer.
  Result<void> finish(renderer::RenderedFrame& frame) {
    if (stats_.rendered == 0) noteFirstFrame(frame);
    stats_.draw_s += frame.timings.draw_s;
    stats_.readback_s += frame.timings.readback_s;
    if (auto ok = sink(frame.image); !ok) return ok;
    const int index = static_cast<int>(frame.tag);
    if (job_.options.write && job_.options.identity) {
      job_.sha256[index] = sha256Hex(
          std::string_view(reinterpret_cast<const char*>(frame.bytes.data()), frame.bytes.size()));
    }
    // Without writing, the writer only counts (nothing was encoded).
    if (auto ok = job_.options.write
                      ? writer_.submitEncoded(index, std::move(frame.bytes), frame.after_render_s)
                      : writer_.submit(index, image::Image());
        !ok) {
      return ok;
    }
    spare_.push_back(std::move(frame.image));
    ++stats_.rendered;
    advance();
    return {};
  }

  Result<void> sink(const image::Image& image) {
    if (!callbacks_.frame_sink) return {};
    const Clock::time_point t0 = Clock::now();
    Result<void> ok = callbacks_.frame_sink(image);
    stats_.sink_s += since(t0);
    return ok;
  }

  /// Finishes every frame in flight.
  Result<void> drain() {
    for (;;) {
      auto next = pool_.next();
      if (!next) return next.error();
      if (!*next) return {};
      if (auto ok = finish(**next); !ok) return ok;
    }
  }

  /// Waits for the frames in flight and drops them (their errors too).
  void dropInFlight() {
    for (;;) {
      auto next = pool_.next();
      if (next && !*next) return;
    }
  }

  void noteFirstFrame(const renderer::RenderedFrame& frame) {
    JobStartup& startup = stats_.startup;
    startup.first_frame_s = since(start_);
    startup.first_draw_s = frame.timings.draw_s;
    startup.first_compile_s = frame.timings.compile_s;
    startup.first_after_render_s = frame.after_render_s;
  }

  void advance() {
    ++done_;
    if (callbacks_.progress) callbacks_.progress(done_, static_cast<int>(job_.order.size()));
  }

  RenderJob::Impl& job_;
  renderer::RenderPool& pool_;
  const RenderJobCallbacks& callbacks_;
  image::FrameWriter& writer_;
  RenderJobStats& stats_;
  const bool resume_;
  const Clock::time_point start_ = Clock::now();
  std::vector<image::Image> spare_;
  int done_ = 0;
};

/// The stats that do not depend on the run: the pool's.
RenderJobStats poolStats(const renderer::RenderPool& pool) {
  RenderJobStats stats;
  stats.renderers = pool.renderers();
  stats.private_libraries = pool.privateLibraries();
  stats.requested_renderers = pool.requestedRenderers();
  stats.renderers_fitting_memory = pool.renderersFittingMemory();
  stats.renderer_bytes = pool.rendererBytes();
  stats.usable_memory_bytes = pool.memoryFigures().usable();
  stats.samples = pool.samples();
  stats.gl_description = pool.glDescription();
  stats.startup.renderer = pool.startupTimings();
  return stats;
}

/// The writer's figures into the stats.
void addWriterStats(const image::FrameOutputTimings& out, RenderJobStats& stats) {
  stats.encode_s = out.encode_s;
  stats.write_s = out.write_s;
  stats.queue_wait_s = out.queue_wait_s;
  stats.bytes = out.bytes;
  stats.written = out.frames;
}

/// The frames a job renders: options.frame_list, else the range, else every frame. Errors
/// (kBadInput): a range or list outside the scene's frames, a list that does not increase, a list
/// with write on.
Result<std::vector<int>> frameOrder(const RenderJobOptions& options, int frame_count) {
  const std::string frames_text = "0:" + std::to_string(frame_count - 1);
  if (!options.frame_list.empty()) {
    if (options.write) {
      return Error{"a frame list is rendered without writing files", ErrorKind::kBadInput};
    }
    const std::vector<int>& list = options.frame_list;
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (list[k] < 0 || list[k] >= frame_count || (k > 0 && list[k] <= list[k - 1])) {
        return Error{"frame list element " + std::to_string(k) + " (" + std::to_string(list[k]) +
                         ") is not an increasing frame number of the scene's frames " + frames_text,
                     ErrorKind::kBadInput};
      }
    }
    return list;
  }
  const scene::FrameRange range = options.frames.value_or(scene::FrameRange{0, frame_count - 1});
  if (range.first < 0 || range.last < range.first || range.last >= frame_count) {
    return Error{"frames " + std::to_string(range.first) + ":" + std::to_string(range.last) +
                     " are not a range of the scene's frames " + frames_text,
                 ErrorKind::kBadInput};
  }
  std::vector<int> order;
  for (int i = range.first; i <= range.last; ++i) order.push_back(i);
  return order;
}

/// What each renderer does to a frame it drew: the scene's label over it, then (when writing) the
/// PNG. PNGs are encoded on the renderers' threads, right after each frame is drawn: the cores
/// are then shared by the renderers alone (a separate encoding thread competed with them).
std::function<Result<void>(renderer::RenderedFrame&)> afterRender(const scene::Scene& scene,
                                                                  const RenderJobOptions& options) {
  std::optional<FrameLabel> label;
  if (scene.label) label.emplace(scene);
  if (!label && !options.write) return {};
  return [label, write = options.write, png = pngOptions(options)](renderer::RenderedFrame& frame) {
    if (label) label->draw(frame.image, label->frameLines(static_cast<int>(frame.tag)));
    if (!write) return Result<void>();
    auto bytes = image::encodePng(frame.image, png);
    if (!bytes) return Result<void>(bytes.error());
    frame.bytes = std::move(*bytes);
    return Result<void>();
  };
}

/// Writes the record file of the job's range (frame_records.hpp): the frames this run wrote or
/// kept, and for the frames of the range it did not reach (stopped), the entries found at the
/// start, so that a stopped re-run of a range forgets none.
Result<void> recordFrames(RenderJob::Impl& job) {
  std::map<int, std::string> sha256 = job.sha256;
  const auto from = job.records.sha256.lower_bound(job.range.first);
  const auto to = job.records.sha256.upper_bound(job.range.last);
  for (auto it = from; it != to; ++it) sha256.insert(*it);  // keeps this run's entries
  return writeFrameRecords(job.options.directory, *job.options.identity, job.range,
                           job.scene.output.frames, sha256);
}

}  // namespace

Result<bool> keepsExistingFrames(const RenderJobOptions& options, scene::FrameRange range,
                                 int frame_count) {
  if (!options.write) return false;
  auto existing = findExistingFrames(options.directory, range, frame_count);
  if (!existing) return existing.error();
  const bool resume = options.existing == ExistingFramePolicy::kResume;
  if (options.existing == ExistingFramePolicy::kOverwrite) return resume;
  std::optional<RenderIdentity> found;
  if (options.identity) {
    auto manifest = readManifest(options.directory);
    if (!manifest) return manifest.error();
    found = *manifest;
  }
  if (found && *found != *options.identity) {
    // Frames of another render anywhere in the sequence, not only in the range: a part rendered
    // now would replace the manifest that names them.
    auto any =
        findExistingFrames(options.directory, scene::FrameRange{0, frame_count - 1}, frame_count);
    if (!any) return any.error();
    existing = any;
  }
  if (existing->count == 0) return resume;
  if (found && *found != *options.identity) {
    const std::string frames =
        std::to_string(existing->count) + (existing->count == 1 ? " frame" : " frames");
    return Error{options.directory.string() + " holds " + frames + " of another render (" +
                     existing->first.string() + (existing->count > 1 ? ", ..." : "") +
                     "): " + describeDifference(*found, *options.identity),
                 ErrorKind::kBadInput};
  }
  if (found) return true;  // this render's own frames: keep the complete ones
  if (!resume) {
    return Error{describeExistingFrames(options.directory, *existing), ErrorKind::kBadInput};
  }
  return true;
}

bool framesUpToDate(const RenderJobOptions& options, scene::FrameRange range, int frame_count,
                    int width, int height) {
  DQANIM_ASSERT(options.identity.has_value(),
                "dqanim::preview::framesUpToDate(): the options have no identity");
  const auto manifest = readManifest(options.directory);
  if (!manifest || !*manifest || **manifest != *options.identity) return false;
  const FrameRecords records = readFrameRecords(options.directory, *options.identity, frame_count);
  for (int i = range.first; i <= range.last; ++i) {
    const FrameCheck check = checkFrame(records, options.directory, i, frame_count, width, height);
    // An unrecorded frame is good, but a run records it (keeping it, rendering nothing).
    if (check.state != FrameState::kGood || !check.recorded) return false;
  }
  return true;
}

Result<RenderJob> RenderJob::create(scene::Scene scene, scene::SceneMotion motion,
                                    RenderJobOptions options) {
  DQANIM_ASSERT(motion.bodyCount() == scene.bodies.size(),
                "dqanim::preview::RenderJob::create(): the motion is not of this scene");
  auto order = frameOrder(options, scene.output.frames);
  if (!order) return order.error();
  if (auto ok = checkFrameBudget(scene, options.policy); !ok) return ok.error();
  ScenePoolOptions pool_options;
  pool_options.backend = options.backend;
  pool_options.antialiasing = options.antialiasing;
  pool_options.renderers = options.jobs;
  pool_options.mesh_import = options.mesh_import;
  pool_options.frames = static_cast<int>(order->size());
  pool_options.pool = options.pool;
  pool_options.meshes = options.meshes;
  auto gl = createScenePool(scene, std::move(pool_options));
  if (!gl) return gl.error();
  return RenderJob(std::make_unique<Impl>(std::move(scene), std::move(motion), std::move(options),
                                          std::move(*order), std::move(*gl)));
}

RenderJob::RenderJob(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RenderJob::RenderJob(RenderJob&&) noexcept = default;
RenderJob& RenderJob::operator=(RenderJob&&) noexcept = default;
RenderJob::~RenderJob() = default;

Result<RenderJobStats> RenderJob::run(const RenderJobCallbacks& callbacks) {
  Impl& job = *impl_;
  const RenderJobOptions& options = job.options;
  job.gl.pool->setAfterRender(afterRender(job.scene, options));
  job.stats = poolStats(*job.gl.pool);
  job.stats.startup.pool = job.gl.timings;
  auto resume = keepsExistingFrames(options, job.range, job.scene.output.frames);
  if (!resume) return resume.error();
  job.resume = *resume;
  // Every render that writes (a refusing one too: a render killed before its first frame
  // finished left temporaries and no frame) removes the stale temporaries of its range.
  if (options.write) {
    auto removed = removeStaleTemporaries(options.directory, job.range, job.scene.output.frames);
    if (!removed) return removed.error();
    job.stats.stale_temporaries_removed = *removed;
  }
  image::FrameWriterOptions writer_options;
  writer_options.directory = options.directory;
  writer_options.frame_count = job.scene.output.frames;
  writer_options.write = options.write;
  writer_options.png = pngOptions(options);
  writer_options.write_call = options.write_call;
  auto writer = image::FrameWriter::create(writer_options);
  if (!writer) return writer.error();
  // Before the frames: an interrupted render leaves frames its re-run recognises.
  if (options.write && options.identity) {
    if (auto ok = writeManifest(options.directory, *options.identity); !ok) return ok.error();
    job.records = readFrameRecords(options.directory, *options.identity, job.scene.output.frames);
  }
  job.sha256.clear();

  const Clock::time_point start = Clock::now();
  std::optional<Error> failure = FrameLoop(job, callbacks, *writer).run();
  if (auto ok = writer->finish(); !ok && !failure) failure = ok.error();
  job.stats.wall_s = since(start);
  // The renderers that had started by the end (the later ones join while the job runs).
  job.stats.renderers = job.gl.pool->renderers();
  job.stats.private_libraries = job.gl.pool->privateLibraries();
  addWriterStats(writer->timings(), job.stats);
  if (!failure && options.write && options.identity) {
    if (auto ok = recordFrames(job); !ok) failure = ok.error();
  }
  if (failure) return *failure;
  return job.stats;
}

const RenderJobStats& RenderJob::stats() const { return impl_->stats; }
const scene::Scene& RenderJob::scene() const { return impl_->scene; }
const RenderJobOptions& RenderJob::options() const { return impl_->options; }
scene::FrameRange RenderJob::frames() const { return impl_->range; }

}  // namespace dqanim::preview
