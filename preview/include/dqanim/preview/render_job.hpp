#pragma once
/// \file
/// A render job: frames first…last of a scene drawn by a pool of renderers
/// (renderer/render_pool.hpp), encoded as PNG on the renderers' threads and written atomically as
/// DIR/frame_0000.png, … (image/frame_writer.hpp). What `dqanim render` runs, and the benchmarks
/// measure; a binding would call the same object.
///
///   RenderJobOptions options;
///   options.directory = "out/helix_cube";
///   auto job = RenderJob::create(std::move(scene), std::move(motion), options);
///   if (!job) return job.error();                 // ErrorKind says whose fault it is
///   RenderJobCallbacks callbacks;
///   callbacks.progress = [](int done, int total) { … };
///   auto stats = job->run(callbacks);             // may be called again: the same frames
///
/// Per frame i: the scene time frameTime(scene, i), the bodies' world poses
/// (SceneMotion::worldPoses()), the renderer DrawList (SceneView::frameAt()), then the pool; on the
/// renderer's thread, the scene's label (frame_label.hpp) is drawn over the read-back image and
/// the PNG encoded. Frames come back in order; each goes to the frame sink (when there is one),
/// then to the writer.
///
/// Existing frames (ExistingFramePolicy): refused, overwritten, or kept when good — their bytes
/// match the SHA-256 a run recorded for them, or, without a record, they are complete
/// (frame_records.hpp, checkFrame()) — and rendered again otherwise, so a resumed render gives
/// the bytes of an uninterrupted one. With an identity, each run ends by recording the SHA-256 of
/// the frames it wrote or kept in a file of its range's own (writeFrameRecords()): shards of one
/// render may run at the same time into one directory. Resuming and overwriting first remove the temporary files of the range's
/// frames that a killed render left (removeStaleTemporaries()).
///
/// A failing write (a full disk): run() returns the error, which names the frame; the frames in
/// flight are dropped, the failed frame's temporary file is removed, and the frames written
/// before it are complete files. A later run with kResume finishes the sequence.
///
/// Stopping: the stop query is asked before each frame is submitted; once it answers true, the
/// frames in flight are finished and written, nothing more is submitted, and run() returns the
/// stats with `stopped` set. Only complete files remain. The job installs no signal handlers and
/// prints nothing: the caller's callbacks do.
///
/// Threading: a RenderJob is used from one thread; the callbacks are called on that thread.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/policy/policy.hpp"
#include "dqanim/preview/render_manifest.hpp"
#include "dqanim/preview/scene_gl.hpp"
#include "dqanim/renderer/gl_backend.hpp"
#include "dqanim/renderer/mesh_loader.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "dqanim/scene/frame_range.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_motion.hpp"

namespace dqanim::preview {

/// What a job does with frames of its range that its directory already holds.
enum class ExistingFramePolicy {
  kRefuse,     ///< run() fails (ErrorKind::kBadInput) when any exists
  kOverwrite,  ///< render every frame and replace the files (`--force`)
  kResume,     ///< keep the complete ones, render the missing and incomplete ones (`--resume`)
};

struct RenderJobOptions {
  /// Where the frames go (created with its parents when missing).
  std::filesystem::path directory;
  /// The frames to render, under their own numbers; all of the scene's when empty.
  std::optional<scene::FrameRange> frames;
  /// When not empty, only these frames are rendered, in this order (e.g. a contact sheet's
  /// tiles): increasing frame numbers of the scene, replacing `frames`. Only with write = false
  /// (the frames go to the frame sink; a sparse set of files would defeat the existing-frame
  /// checks).
  std::vector<int> frame_list;
  /// false: render, but encode and write nothing (to measure the renderer alone); the existing
  /// frames are then neither looked at nor kept.
  bool write = true;
  ExistingFramePolicy existing = ExistingFramePolicy::kRefuse;
  /// kRuns: fast, pixel and row repeats only; kZlib: about 2.5× smaller, 3× slower to encode.
  image::PngCompressor png = image::PngCompressor::kRuns;
  /// Renderers drawing at once; 0 = as many as pay: renderer::defaultRenderers() (one per free
  /// core, at most renderer::kMaxRenderPoolSize, fewer for short jobs: a renderer costs
  /// about 0.15 s to start, so a one-frame job gets one).
  int jobs = 0;
  renderer::GlBackend backend = renderer::GlBackend::kAuto;
  renderer::Antialiasing antialiasing = renderer::Antialiasing::kSupersample;
  /// What makes these frames (render_manifest.hpp). Set: run() writes it into the directory as
  /// the manifest, and existing frames are judged by the manifest there — under kRefuse, frames
  /// whose manifest equals it are this render's and run() renders only the missing or incomplete
  /// ones (as kResume); under kRefuse and kResume, a manifest that differs is refused
  /// (ErrorKind::kBadInput, naming the difference). Empty: no manifest is read or written.
  std::optional<RenderIdentity> identity;
  /// How mesh files are imported (in this process by default; the command line isolates them in a
  /// child process: renderer/mesh_loader.hpp).
  renderer::MeshImportOptions mesh_import;
  /// The write(2) of each frame file's bytes (common/atomic_file.hpp: WriteCall); write(2) itself
  /// when empty. A test seam: the full-disk tests fail a chosen frame's write with ENOSPC.
  WriteCall write_call;
  /// A pool to draw with instead of making one, shared by several jobs in turn (`dqanim golden
  /// check` renders a whole suite on one): it must draw the scene's size and samples. The job
  /// uploads its meshes to it and removes them when it is destroyed; `jobs`, `backend` and
  /// `antialiasing` are then the pool's. Jobs sharing a pool must not run at the same time.
  std::shared_ptr<renderer::RenderPool> pool;
  /// The bodies' meshes built already (buildSceneMeshes() of the job's scene): mesh files are then
  /// not imported again; empty: the job builds them with mesh_import.
  std::shared_ptr<const SceneMeshes> meshes;
  /// The resource policy the scene's frames are judged by before the pool is made
  /// (checkFrameBudget(): image pixels, mesh draws and trail points of one frame).
  policy::Policy policy;
};

/// What a run may be told and asked while it runs; each is optional.
struct RenderJobCallbacks {
  /// After each frame of the range is finished (rendered, or kept): done of total, done rising
  /// by one from 1 to total (less when the run stops or fails early).
  std::function<void(int done, int total)> progress;
  /// Every frame of the range, in frame order, rendered or kept (e.g. a video encoder's pipe).
  /// An error ends the run with that error.
  std::function<Result<void>(const image::Image& frame)> frame_sink;
  /// Asked before each frame is submitted: true stops the run (see the file comment).
  std::function<bool()> stop;
};

/// Where the time before the first frame went (seconds, wall clock): RenderJob::create(), then
/// the first frame of run(). Before the job, the process itself started (the caller's to
/// measure: `dqanim render --stats` adds the time before main() and the scene's reading).
struct JobStartup {
  ScenePoolTimings pool;  ///< meshes built, the pool until its first renderer was ready, uploads
  renderer::StartupTimings renderer;  ///< of the first renderer, within pool.pool_s
  double first_frame_s = 0.0;    ///< run()'s start until the first frame came back from the pool
  double first_draw_s = 0.0;     ///< that frame's draw, with llvmpipe's JIT of its shader variants
  double first_compile_s = 0.0;  ///< of first_draw_s: the programs it was the first to need
  double first_after_render_s = 0.0;  ///< its label and PNG encoding
};

/// The figures of one run. Times are seconds; "summed" ones add up several threads' time and may
/// exceed the wall time.
struct RenderJobStats {
  int rendered = 0;  ///< frames drawn
  int kept = 0;      ///< complete frames kept (ExistingFramePolicy::kResume)
  /// Temporary files of frames of the range left by a killed render and removed at the start
  /// (kResume and kOverwrite; removeStaleTemporaries(), frame_set.hpp).
  int stale_temporaries_removed = 0;
  int written = 0;       ///< frame files written
  bool stopped = false;  ///< the stop query ended the run before its last frame
  /// The whole run, from the writer's start to the last file written; 0 when run() failed before
  /// the first frame (existing frames refused, the writer could not start).
  double wall_s = 0.0;
  double pose_s = 0.0;               ///< SceneMotion::worldPoses()
  double frame_build_s = 0.0;        ///< SceneView::frameAt()
  double draw_s = 0.0;               ///< summed over the renderers
  double readback_s = 0.0;           ///< summed over the renderers
  double encode_s = 0.0;             ///< PNG encoding, summed over the renderers' threads
  double write_s = 0.0;              ///< file writes, summed over the writer's threads
  double queue_wait_s = 0.0;         ///< waiting for room in the writer's queue
  double sink_s = 0.0;               ///< in RenderJobCallbacks::frame_sink
  std::uint64_t bytes = 0;           ///< PNG bytes written
  int renderers = 0;                 ///< renderers at work
  int private_libraries = 0;         ///< of them on a private copy of the GL library
  int requested_renderers = 0;       ///< renderers asked for (RenderJobOptions::jobs or default)
  int renderers_fitting_memory = 0;  ///< of them, how many fit in memory (renderersThatFit())
  std::uint64_t renderer_bytes = 0;  ///< the memory estimate of one renderer
  std::uint64_t usable_memory_bytes =
      0;                       ///< the memory the pool was sized by (UINT64_MAX: no bound)
  int samples = 0;             ///< samples per pixel
  std::string gl_description;  ///< the GL implementation (renderer::RenderPool::glDescription())
  JobStartup startup;          ///< where the time before the first frame went
};

/// Whether a run with `options` keeps the complete frames of `range` that the directory holds
/// (true) or renders every frame (false), as run() decides before it starts. Errors
/// (ErrorKind::kBadInput): the directory is a file; it holds frames of the range under kRefuse
/// and no manifest says they are this render's (describeExistingFrames()); under kRefuse or
/// kResume, a manifest that differs from options.identity while the directory holds frames of the
/// sequence ("DIR holds N frames of another render (FIRST, ...): the size was 640x480, now
/// 320x240"). For a caller that checks before GL starts.
Result<bool> keepsExistingFrames(const RenderJobOptions& options, scene::FrameRange range,
                                 int frame_count);

/// Whether the frames of `range` in `options.directory` are already this render's and complete:
/// the manifest there equals options.identity (which must be set) and every frame of the range has
/// the bytes its SHA-256 record says (frame_records.hpp). Then run() would render nothing, and a
/// command can stop before starting GL. False when anything is missing, damaged, different or
/// unrecorded (a run then keeps the complete unrecorded frames and records them).
bool framesUpToDate(const RenderJobOptions& options, scene::FrameRange range, int frame_count,
                    int width, int height);

class RenderJob {
 public:
  /// Sets up the job for `scene` moving by `motion` (SceneMotion::build(scene)): checks the frame
  /// range (or list), creates the pool of options.jobs renderers of the scene's size and samples, and
  /// uploads the bodies' meshes (scene_gl.hpp). Mesh files are read from the paths in the scene
  /// (the scene parser made them absolute). Errors: ErrorKind::kBadInput for a frame range
  /// outside the scene's frames or a mesh that cannot be built ("/bodies/I/mesh: …", for the
  /// caller to prefix with the scene file); ErrorKind::kFailure when no GL context can be made.
  /// Precondition: motion has one body per scene body.
  static Result<RenderJob> create(scene::Scene scene, scene::SceneMotion motion,
                                  RenderJobOptions options);

  RenderJob(RenderJob&&) noexcept;
  RenderJob& operator=(RenderJob&&) noexcept;
  ~RenderJob();

  /// Renders the range (see the file comment). Errors: existing frames under kRefuse
  /// (ErrorKind::kBadInput, describeExistingFrames()); a frame that fails to render, encode or be
  /// written, or a frame sink error (ErrorKind::kFailure). After an error, the frames in flight
  /// are dropped and only complete files remain; stats() still has the figures so far.
  Result<RenderJobStats> run(const RenderJobCallbacks& callbacks = {});

  /// The figures of the last run (also of one that failed); zero before the first.
  const RenderJobStats& stats() const;
  const scene::Scene& scene() const;
  const RenderJobOptions& options() const;
  /// The frames run() renders (options().frames, or all of the scene's; for a frame list, its
  /// first to its last).
  scene::FrameRange frames() const;

  struct Impl;

 private:
  explicit RenderJob(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace dqanim::preview
