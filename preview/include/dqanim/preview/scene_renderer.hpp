#pragma once
/// \file
/// The front door: one object that owns a scene, its motion, its meshes and its GL, and gives
/// the pictures and files of `dqanim render`, `strobe` and `export`, byte for byte.
///
/// \code
///   #include <dqanim/preview/scene_renderer.hpp>
///
///   auto renderer = dqanim::preview::SceneRenderer::open("scenes/helix_cube.json");
///   if (!renderer) return fail(renderer.error().message);   // names the file and the location
///   auto image = renderer->frame(12);                        // the pixels of frame_0012.png
///   renderer->writeFrame(12, "frame_0012.png");              // the bytes `dqanim render` writes
///   renderer->render({.directory = "out/helix_cube"});      // every frame, as the render job
/// \endcode
///
/// What it holds: the scene as parsed (scene()), its motion (SceneMotion::build() of it: poses()
/// are the poses `dqanim poses` prints and the frames draw), the bodies' meshes (imported on first
/// use, once) and a renderer. GL starts on the first call that draws and stays warm: a frame()
/// after the first costs the draw and the read-back (docs/performance.md, "SceneRenderer").
///
/// Conventions (docs/conventions.md): poses are unit dual quaternions Q = R + ε/2·T·R (Hamilton
/// product, scalar-first quaternions), mapping body points to world points by Q(1 + εv)Q̄; frame i
/// of N is at scene time start + i·(end − start)/(N − 1) (scene::frameTime()).
///
/// Same bytes whichever door: frame(i) draws what the render job draws for frame i (SceneView,
/// the scene's label over the read-back), writeFrame() encodes it as the job does (PNG "fast"
/// unless told otherwise), strobe() and sheet() are `dqanim strobe`'s and exportGltf() is
/// `dqanim export`'s. The CLI is built on this class.
///
/// Threading: every member function may be called from any thread. Those that draw or build
/// (frame, writeFrame, render, strobe, sheet, exportGltf) take turns on the object's lock, so one
/// SceneRenderer draws one thing at a time and two threads sharing one get the pixels one thread
/// would; two SceneRenderers draw at the same time, each on its own GL. The const queries
/// (frameCount, times, poses, scene) take no lock: the scene and motion do not change after
/// open(). The GL context lives on a thread of its own (a renderer::RenderPool), so the calling
/// thread does not matter.
///
/// Errors carry an ErrorKind: kBadInput for what the caller gave (a scene that cannot be read, a
/// frame number outside the scene's frames, a mesh that cannot be imported, an output that would
/// replace an input), with the scene's name first ("scenes/a.json: /bodies/2/mesh: …");
/// kFailure for what failed while running (no GL context, a full disk).

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/policy/policy.hpp"
#include "dqanim/preview/render_job.hpp"
#include "dqanim/renderer/gl_backend.hpp"
#include "dqanim/renderer/mesh_loader.hpp"
#include "dqanim/renderer/render_pool.hpp"
#include "dqanim/scene/frame_range.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_inputs.hpp"
#include "dqanim/scene/scene_motion.hpp"

namespace dqanim::preview {

/// How a SceneRenderer draws; every field has a default that gives `dqanim render`'s pictures.
struct SceneRendererOptions {
  /// The image size in pixels; 0 keeps the scene's "output" width / height (both or neither).
  int width = 0;
  int height = 0;
  /// Samples per pixel, 1 or 4; 0 keeps the scene's.
  int samples = 0;
  renderer::GlBackend backend = renderer::GlBackend::kAuto;
  /// The resource limits the scene and its frames are judged by (policy/policy.hpp).
  policy::Policy policy;
  /// Renderers drawing at once in render() (each a private copy of the GL library); 0: as many as
  /// pays (renderer::defaultRenderers()). frame(), strobe() draw on one.
  int renderers = 0;
  /// How mesh files are imported: in this process by default; the command line isolates each
  /// import in a child process with limits (renderer/mesh_loader.hpp).
  renderer::MeshImportOptions mesh_import;
};

/// What render() writes and how (the per-call part of RenderJobOptions).
struct FrameFilesOptions {
  /// Where the frames go: DIR/frame_0000.png, … (created with its parents when missing).
  std::filesystem::path directory;
  /// The frames to render, under their own numbers; all of the scene's when empty.
  std::optional<scene::FrameRange> frames;
  /// Only these increasing frames, in order, to the frame sink (write must be false).
  std::vector<int> frame_list;
  /// false: draw, encode nothing, write nothing (to measure, or for the frame sink alone).
  bool write = true;
  ExistingFramePolicy existing = ExistingFramePolicy::kRefuse;
  image::PngCompressor png = image::PngCompressor::kRuns;
  /// true: the render manifest (render_manifest.hpp) is written beside the frames and existing
  /// frames are judged by it, as `dqanim render` does; needs identity() to succeed.
  bool manifest = true;
  /// The identity computed already (identity()), so that a caller that checked the directory
  /// with it does not read the inputs again; empty: identity() when `manifest` is on.
  std::optional<RenderIdentity> identity;
  /// A pool of the scene's size and samples to draw on instead of one of the renderer's own,
  /// shared by several scenes in turn (`dqanim render a.json b.json`, `dqanim golden check`): the
  /// meshes are uploaded for the call and removed after it.
  std::shared_ptr<renderer::RenderPool> pool;
  /// A test seam: the write(2) of the frame files (common/atomic_file.hpp).
  WriteCall write_call;
};

/// Where a scene came from: the name its messages start with, and the file or the text that
/// identity() fingerprints (one of them, or neither for a scene made in code).
struct SceneSource {
  std::string name = "scene";
  std::filesystem::path file;
  std::string text;
};

class SceneRenderer {
 public:
  using Options = SceneRendererOptions;

  /// Reads the scene file at `scene` (scene::loadSceneFile(): messages start with the path as
  /// given), applies `options`' size and samples (checked against the policy), builds its motion
  /// and checks one frame's budget (checkFrameBudget()). No mesh is imported and no GL starts
  /// yet. Errors: ErrorKind::kBadInput, "scenes/a.json: /bodies/0/motion: …".
  static Result<SceneRenderer> open(const std::filesystem::path& scene, Options options = {});
  /// The same from scene JSON text; `name` starts the messages, relative mesh and trajectory
  /// paths resolve against `base_dir`.
  static Result<SceneRenderer> openJson(std::string_view json,
                                        const std::filesystem::path& base_dir = ".",
                                        std::string_view name = "scene", Options options = {});
  /// The same from a parsed scene (its mesh paths as the parser left them: absolute), which came
  /// from `source` (its name for messages; the file or text its fingerprint reads: without
  /// either, render() writes no manifest and identity() fails).
  static Result<SceneRenderer> open(scene::Scene scene, Options options = {},
                                    SceneSource source = {});

  SceneRenderer(SceneRenderer&&) noexcept;
  SceneRenderer& operator=(SceneRenderer&&) noexcept;
  ~SceneRenderer();

  /// The scene as drawn: parsed, with the options' size and samples applied.
  const scene::Scene& scene() const;
  /// Its motion (SceneMotion::build(scene())).
  const scene::SceneMotion& motion() const;
  /// The parser's warnings (e.g. a quaternion normalized), empty for open(Scene).
  const std::vector<std::string>& warnings() const;
  /// Where it came from; source().name starts the messages (the path as given, or openJson()'s
  /// `name`).
  const SceneSource& source() const;

  /// The scene's frame count N (output "frames").
  int frameCount() const;
  /// The time of every frame, frame i at start + i·(end − start)/(N − 1) (scene::frameTime()).
  std::vector<double> times() const;
  /// Every body's world pose world_T_body (SceneMotion::worldPoses()) at frame `frame` or at scene
  /// time `time`, in the scene's body order. Preconditions: 0 ≤ frame < frameCount(); time is
  /// not NaN (any other time is evaluated: motions extrapolate as documented per motion).
  std::vector<DualQuaterniond> poses(int frame) const;
  std::vector<DualQuaterniond> poses(double time) const;

  /// Frame i, exactly the pixels `dqanim render` writes for it (the label included): RGB, top row
  /// first. Starts GL on first use. Errors: kBadInput for an i outside 0 … N − 1 or a mesh that
  /// cannot be imported; kFailure when no GL context can be made or the draw fails.
  Result<image::Image> frame(int i);
  /// Writes frame i to `path` atomically, the same bytes as `dqanim render`'s frame file with
  /// `png` (creating the parent folders). Errors: frame()'s; kBadInput for a path that is one of
  /// the scene's inputs; kFailure for a write that fails (nothing is left at `path` then, or the
  /// file that was there).
  Result<void> writeFrame(int i, const std::filesystem::path& path,
                          image::PngCompressor png = image::PngCompressor::kRuns);

  /// The frames of `files` written as `dqanim render` writes them: the render job
  /// (render_job.hpp: a pool of renderers, resume, the manifest, progress and stop callbacks,
  /// stats). Draws on the warm renderer when the job would use one, else on a pool of its own.
  Result<RenderJobStats> render(const FrameFilesOptions& files,
                                const RenderJobCallbacks& callbacks = {});
  /// The figures of the last render() (also of one that failed or stopped); zero before it.
  RenderJobStats lastRenderStats() const;
  /// Whether render(files) would keep the complete frames the directory holds (true) or draw
  /// every frame (false), checked before any GL starts (keepsExistingFrames()). Errors
  /// (kBadInput): frames there that `files.existing` refuses, a manifest of another render.
  Result<bool> keepsExistingFrames(const FrameFilesOptions& files) const;
  /// Whether the directory holds every frame of files.frames already, complete and of this
  /// render's identity (framesUpToDate()): render(files) would draw nothing.
  bool framesUpToDate(const FrameFilesOptions& files) const;
  /// What makes this render's frames (render_manifest.hpp): the version, a fingerprint of the
  /// scene's text and every file it reads, the size, samples, frame count, `png`. Errors
  /// (kBadInput): an input that cannot be read; a scene with neither a source file nor a text.
  Result<RenderIdentity> identity(image::PngCompressor png = image::PngCompressor::kRuns) const;

  /// One still with `count` evenly spaced poses of every body (SceneView::strobe()) and the
  /// label's strobe lines: what `dqanim strobe -n COUNT` writes. Errors: the still beyond the
  /// policy's draws per frame (kBadInput), frame()'s. Precondition: count ≥ 1.
  Result<image::Image> strobe(int count = 7);
  /// A contact sheet of columns × rows frames (contact_sheet.hpp), tiles of tile_width ×
  /// tile_height, by default the scene's size made smaller so that the sheet is at most 1920
  /// pixels wide: what `dqanim strobe --sheet CxR` writes. Errors: planContactSheet()'s, the
  /// render's.
  Result<image::Image> sheet(int columns, int rows, int tile_width = 0, int tile_height = 0);
  /// Writes the scene as glTF 2.0 (gltf_export.hpp) to `path`, atomically: .glb binary, .gltf
  /// JSON with the buffer embedded. What `dqanim export` writes. Errors: kBadInput for another
  /// extension, a path that is an input, a mesh that cannot be imported; kFailure for the write.
  /// The stale temporaries of `path` a killed export left are removed first
  /// (removeStaleTemporariesOf(), common/atomic_file.hpp).
  Result<void> exportGltf(const std::filesystem::path& path);
  /// exportGltf() that asks `stop` once the glTF is built, before anything is written: when it
  /// says true, nothing is written and the error is "interrupted: nothing written" (kFailure).
  Result<void> exportGltf(const std::filesystem::path& path, const std::function<bool()>& stop);

  /// The files the scene reads (the scene file, meshes, trajectories, glTF motions, the buffers
  /// and images glTF files name), for output checks.
  std::vector<scene::InputFile> inputFiles() const;

  struct Impl;

 private:
  explicit SceneRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace dqanim::preview
