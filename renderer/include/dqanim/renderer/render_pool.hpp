#pragma once
/// \file
/// Several renderers drawing consecutive frames of a sequence at the same time.
///
/// Why: with one Renderer, a frame's work is partly serial (vertex processing and binning before
/// llvmpipe's threads start, the readback and the sample averaging after they stop), and all
/// contexts on one copy of Mesa take turns on its rasterizer. A RenderPool runs N renderers, each
/// on its own thread and its own private copy of the GL library (GlLibrary::kPrivate), and deals
/// the frames out in turn: frame k of the submission order goes to renderer k mod N. On the
/// 2-core development machine two renderers give 1.7× the frames per second of one
/// (docs/performance.md).
///
/// Finished frames come back in submission order, each with the tag it was submitted with. The
/// pixels are those of a single Renderer of the same settings (the same code draws every frame;
/// tests/renderer checks the bytes).
///
///   auto pool = RenderPool::create({.width = 640, .height = 480});
///   MeshHandle cube = *pool->addMesh(makeCube(2.0f));      // uploaded to every renderer
///   for (int i = 0; i < n; ++i) {
///     auto done = pool->submit(i, frameAt(i), Image{});    // may return an earlier frame
///     if (done && *done) consume(**done);
///   }
///   while (auto done = pool->next()) { if (!*done) break; consume(**done); }
///
/// Threading: a RenderPool is used from one thread; its renderers never leave their own threads.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/renderer.hpp"

namespace dqanim::renderer {

/// The most renderers a pool makes (each costs a link namespace; glibc has a few).
inline constexpr int kMaxRenderPoolSize = 4;

/// One renderer per hardware thread, from 1 to kMaxRenderPoolSize.
int defaultRenderPoolSize();

/// The memory a pool may use, as the system reports it: the lower of the two bounds limits it.
struct MemoryFigures {
  /// MemAvailable of /proc/meminfo (what can be allocated without swapping); UINT64_MAX unknown.
  std::uint64_t available_bytes = UINT64_MAX;
  /// RLIMIT_AS minus the address space in use (VmSize of /proc/self/status); UINT64_MAX when
  /// unlimited.
  std::uint64_t address_space_left_bytes = UINT64_MAX;
  /// The smaller of the two.
  std::uint64_t usable() const { return std::min(available_bytes, address_space_left_bytes); }
};

/// This process's MemoryFigures, read now.
MemoryFigures currentMemoryFigures();

/// Address space and memory of one renderer apart from its images: a private copy of the GL
/// library (libLLVM and Mesa mapped again), llvmpipe's threads and shader caches. Measured at
/// about 150 MB of address space per private copy; 256 MiB leaves room.
inline constexpr std::uint64_t kRendererBaseBytes = std::uint64_t{256} << 20;

/// An upper bound on the bytes one renderer holds for width × height frames at `samples` samples
/// per pixel: kRendererBaseBytes, plus
///   a whole-frame framebuffer, samples × w × h × 8 bytes (RGBA8 + 24-bit depth: GL multisampling,
///   or a supersampled frame drawn whole), and its single-sample resolve target w × h × 8 when
///   samples > 1;
///   the readback of a whole frame, samples × w × h × 4;
///   the frame it draws into, w × h × 4, and its encoded PNG, at most about as much again.
/// Banded frames need far less (2 MiB of framebuffer); the bound is what the worst frame may take.
/// Saturates instead of overflowing.
std::uint64_t rendererMemoryBytes(int width, int height, int samples);

/// How many renderers of `per_renderer_bytes` each fit in `figures`: ⌊usable / per_renderer⌋,
/// clamped to [1, wanted] (one renderer always runs; a frame too large even for it fails with an
/// out-of-memory error instead). Precondition: wanted ≥ 1.
int renderersThatFit(int wanted, std::uint64_t per_renderer_bytes, const MemoryFigures& figures);

/// What one more renderer costs before it draws its first frame: a private copy of the GL library
/// mapped and relocated, its context, programs and llvmpipe's first JIT — 0.1–0.2 s of a core on
/// the development machine (`dqanim render --stats`, "start-up"; docs/performance.md).
inline constexpr double kRendererStartSeconds = 0.15;
/// A frame's cost on one renderer per sample drawn (width × height × samples), from the steady
/// 640×480 frame at 4 samples: 4.5 ms for 1.2 million samples (docs/performance.md).
inline constexpr double kSecondsPerSample = 3.7e-9;
/// The least work, in units of kRendererStartSeconds, that one renderer would take for the job
/// before a pool starts another: two renderers finish a long job about 1.6× sooner, so a second
/// one pays for its start-up once the job takes one renderer about 2.5 start-ups or more.
inline constexpr double kStartUpsBeforeAnotherRenderer = 2.5;

/// The renderers worth starting for `frames` frames of width × height at `samples` samples, at
/// most `wanted`: one, plus one more for every kStartUpsBeforeAnotherRenderer ×
/// kRendererStartSeconds of estimated one-renderer work (frames × samples drawn ×
/// kSecondsPerSample). 120 frames at 640×480 ×4 get two; a one-frame job, or 24 frames at
/// 160×120, one. frames ≤ 0 (unknown): `wanted`. Precondition: wanted ≥ 1.
int usefulRenderers(int wanted, int frames, int width, int height, int samples);

/// The hardware threads that no other runnable thread of the machine keeps busy now: the
/// hardware threads minus the runnable threads of /proc/stat's `procs_running` other than the
/// caller, the least of three samples a millisecond apart (a short burst is not load; a compiler
/// or another render that keeps a core is). At least 1; hardware_concurrency() where /proc/stat
/// cannot be read.
int freeCores();

/// The renderers a pool starts by default for `frames` frames of width × height at `samples`:
/// usefulRenderers() of defaultRenderPoolSize(), and at most one per free core (freeCores()). Why:
/// renderers share llvmpipe's rasterizer threads (each gets cores / renderers), so a second one
/// pays only for the per-frame work that does not rasterize (vertex and setup, read-back, the
/// PNG) and only with a core of its own. On 2 cores the reference job takes 0.357 s on two
/// renderers and 0.384 s on one when both cores are free, but 0.485 s against 0.453 s while
/// another process keeps a core busy (docs/performance.md, "How many renderers").
/// `free_cores` is freeCores() unless given (tests).
int defaultRenderers(int frames, int width, int height, int samples, int free_cores);
int defaultRenderers(int frames, int width, int height, int samples);

/// A finished frame.
struct RenderedFrame {
  std::uint64_t tag = 0;            ///< as given to submit()
  image::Image image;               ///< top row first, as Renderer::render()
  RenderTimings timings;            ///< of this frame, on the renderer that drew it
  std::vector<std::uint8_t> bytes;  ///< what RenderPoolOptions::after_render made (e.g. a PNG)
  double after_render_s = 0.0;      ///< the time after_render took
};

struct RenderPoolOptions {
  int width = 640;
  int height = 480;
  int samples = 4;
  GlBackend backend = GlBackend::kAuto;
  Antialiasing antialiasing = Antialiasing::kSupersample;
  PixelFormat format = PixelFormat::kRgb;
  /// How many renderers; 0 = as many as are useful: defaultRenderers() of `frames` (the work
  /// and the free cores). 1 is a single renderer on the shared library on a thread of
  /// its own. Fewer are made when they would not fit in memory (renderersThatFit() of
  /// rendererMemoryBytes() and `memory`).
  int renderers = 0;
  /// The frames the pool is expected to draw (0: not known), for the default renderer count.
  int frames = 0;
  /// The memory figures the pool sizes itself by; empty: currentMemoryFigures().
  std::optional<MemoryFigures> memory;
  /// Optional work on each frame right after it is drawn, on the thread of the renderer that
  /// drew it (e.g. PNG encoding into RenderedFrame::bytes): it then spreads over the pool's
  /// threads instead of competing with them from another one. An error becomes the frame's.
  std::function<Result<void>(RenderedFrame&)> after_render;
};

class RenderPool {
 public:
  /// Creates the first renderer and returns once it is ready; the others start on their own
  /// threads meanwhile and join the rotation as soon as they are ready (each takes about
  /// kRendererStartSeconds, during which the first one already draws). Each one needs a private
  /// copy of the GL library (OSMesa only: with EGL the pool has one renderer); when glibc cannot
  /// load another (no namespace left, or the library refuses), that renderer is dropped and the
  /// pool works with the ones it has (renderers() tells how many). Renderers sharing one library
  /// would only take turns on its rasterizer. Errors: the first renderer cannot be created
  /// (Renderer::create()'s message).
  static Result<RenderPool> create(const RenderPoolOptions& options);

  RenderPool(RenderPool&&) noexcept;
  RenderPool& operator=(RenderPool&&) noexcept;
  ~RenderPool();

  /// Uploads the mesh to every renderer; the handle is valid with all of them. Errors: as
  /// Renderer::addMesh(). Precondition: no frame is in flight (everything submitted was returned).
  Result<MeshHandle> addMesh(const Mesh& mesh);
  /// Frees an uploaded mesh in every renderer (waiting for renderers still starting); its handle
  /// becomes invalid. Unknown handles are ignored. Precondition: no frame is in flight.
  void removeMesh(MeshHandle handle);
  /// The body-frame bounds of an uploaded mesh (empty for an unknown handle).
  Bounds meshBounds(MeshHandle handle) const;
  /// Replaces RenderPoolOptions::after_render (a pool that draws several scenes in turn, each
  /// with its own label). Precondition: no frame is in flight.
  void setAfterRender(std::function<Result<void>(RenderedFrame&)> after_render);

  /// Hands `frame` to an idle renderer (the renderers that have finished starting take turns),
  /// which draws it into `image` (its memory is reused when the size matches). When every ready
  /// renderer holds an earlier frame, waits for the oldest one not yet returned and returns it
  /// (its renderer then draws this one); otherwise returns nothing at once.
  /// Errors: the returned frame failed to render (Renderer::render()'s message); the frame just
  /// submitted is still queued.
  Result<std::optional<RenderedFrame>> submit(std::uint64_t tag, DrawList frame,
                                              image::Image image = {});
  /// Waits until every renderer has finished starting and joins it to the rotation (with the
  /// meshes added meanwhile). Not needed for correct frames: for callers that want every renderer
  /// drawing from the first frame on (benchmarks of the steady state, tests of the dealing).
  void waitUntilStarted();

  /// The oldest frame not yet returned (waiting for it), or nothing when every submitted frame
  /// has been returned. Errors: that frame failed to render.
  Result<std::optional<RenderedFrame>> next();

  /// The renderers at work or still starting (1 … the requested count); one that failed to
  /// start is not counted.
  int renderers() const;
  /// Where the first renderer's creation went (the one every job waits for).
  const StartupTimings& startupTimings() const;
  /// The renderers asked for (RenderPoolOptions::renderers, or the default), before memory and
  /// library copies limited them.
  int requestedRenderers() const;
  /// The renderers that fit in memory (renderersThatFit()), the estimate per renderer
  /// (rendererMemoryBytes()) and the figures it was judged by.
  int renderersFittingMemory() const;
  std::uint64_t rendererBytes() const;
  const MemoryFigures& memoryFigures() const;
  /// The renderers started so far on a private copy of the GL library (0 for a pool of one).
  int privateLibraries() const;
  int width() const;
  int height() const;
  int samples() const;
  GlBackend backend() const;
  /// The first renderer's description (all run the same GL implementation).
  const std::string& glDescription() const;

  struct Impl;

 private:
  explicit RenderPool(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace dqanim::renderer
