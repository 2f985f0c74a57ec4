// The front door: a scene, its motion, meshes and GL in one object (see scene_renderer.hpp).
#include "dqanim/preview/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <utility>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/preview/contact_sheet.hpp"
#include "dqanim/preview/frame_budget.hpp"
#include "dqanim/preview/frame_label.hpp"
#include "dqanim/preview/gltf_export.hpp"
#include "dqanim/preview/scene_gl.hpp"
#include "dqanim/preview/scene_view.hpp"
#include "dqanim/renderer/mesh_loader.hpp"
#include "dqanim/scene/image_size.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace dqanim::preview {

namespace fs = std::filesystem;

namespace {

/// `error` with the scene's name in front when it is about the caller's input (its message then
/// starts with a JSON pointer or an option, "/bodies/3/mesh: …").
Error named(const SceneSource& source, Error error) {
  if (error.kind == ErrorKind::kBadInput) error.message = source.name + ": " + error.message;
  return error;
}

/// The options' size and samples over the scene's output, checked against the policy.
Result<void> applyOutputOptions(scene::Scene& scene, const SceneRendererOptions& options) {
  if ((options.width > 0) != (options.height > 0)) {
    return Error{"the options give a width without a height or a height without a width",
                 ErrorKind::kBadInput};
  }
  if (options.samples != 0 && options.samples != 1 && options.samples != 4) {
    return Error{"samples " + std::to_string(options.samples) + ": expected 1 or 4",
                 ErrorKind::kBadInput};
  }
  if (options.width <= 0 && options.samples == 0) return {};
  scene::OutputSettings& out = scene.output;
  if (options.width > 0) {
    out.width = options.width;
    out.height = options.height;
  }
  if (options.samples > 0) out.samples = options.samples;
  auto ok = scene::checkImagePixels(out.width, out.height, out.samples, options.policy);
  if (!ok)
    return Error{"/output with the options' size: " + ok.error().message, ErrorKind::kBadInput};
  return {};
}

}  // namespace

/// The GL side, made on first use: a pool of one renderer with the bodies' meshes uploaded, and
/// the view that builds each frame's draw list.
struct WarmGl {
  ScenePool gl;
  SceneView view;

  WarmGl(ScenePool gl_in, const scene::Scene& scene, const scene::SceneMotion& motion)
      : gl(std::move(gl_in)),
        view(scene, motion, gl.meshes.handles, gl.meshes.bounds,
             static_cast<double>(scene.output.width) / scene.output.height) {}

  /// Draws `frame` and waits for it (nothing else is in flight: the SceneRenderer's lock). The
  /// pool has no after-render step of its own (a render job on it sets and leaves one).
  Result<image::Image> draw(renderer::DrawList frame) {
    renderer::RenderPool& pool = *gl.pool;
    pool.setAfterRender({});
    auto submitted = pool.submit(0, std::move(frame));
    if (!submitted) return submitted.error();
    if (*submitted) return std::move((*submitted)->image);
    auto next = pool.next();
    if (!next) return next.error();
    return std::move((*next)->image);
  }
};

struct SceneRenderer::Impl {
  Impl(scene::Scene scene_in, scene::SceneMotion motion_in, SceneRendererOptions options_in,
       SceneSource source_in, std::vector<std::string> warnings_in)
      : scene(std::move(scene_in)),
        motion(std::move(motion_in)),
        options(std::move(options_in)),
        source(std::move(source_in)),
        warnings(std::move(warnings_in)) {
    if (scene.label) label.emplace(scene);
  }

  const scene::Scene scene;
  const scene::SceneMotion motion;
  const SceneRendererOptions options;
  const SceneSource source;
  std::vector<std::string> warnings;  // set once, by open()
  std::optional<FrameLabel> label;

  mutable std::mutex mutex;  // guards what follows: the meshes, the GL, every draw, the stats
  std::shared_ptr<const SceneMeshes> meshes;
  std::unique_ptr<WarmGl> warm;
  RenderJobStats last_stats;

  /// The bodies' meshes, built once. Errors name the scene and the body.
  Result<std::shared_ptr<const SceneMeshes>> builtMeshes() {
    if (meshes) return meshes;
    auto built = buildSceneMeshes(scene, options.mesh_import, options.policy);
    if (!built) return Error{source.name + ": " + built.error().message, ErrorKind::kBadInput};
    meshes = std::make_shared<const SceneMeshes>(std::move(*built));
    return meshes;
  }

  /// The warm GL, started on first use.
  Result<WarmGl*> gl() {
    if (warm) return warm.get();
    auto built = builtMeshes();
    if (!built) return built.error();
    ScenePoolOptions pool_options;
    pool_options.backend = options.backend;
    pool_options.renderers = 1;
    pool_options.frames = 1;
    pool_options.mesh_import = options.mesh_import;
    pool_options.meshes = *built;
    auto pool = createScenePool(scene, std::move(pool_options));
    if (!pool) return named(source, pool.error());
    warm = std::make_unique<WarmGl>(std::move(*pool), scene, motion);
    return warm.get();
  }

  Result<void> checkFrame(int i) const {
    if (i >= 0 && i < scene.output.frames) return {};
    return Error{
        source.name + ": frame " + std::to_string(i) +
            " is not one of the scene's frames 0:" + std::to_string(scene.output.frames - 1),
        ErrorKind::kBadInput};
  }

  Result<image::Image> frame(int i) {
    if (auto ok = checkFrame(i); !ok) return ok.error();
    auto warm_gl = gl();
    if (!warm_gl) return warm_gl.error();
    const double t = scene::frameTime(scene, i);
    auto image = (*warm_gl)->draw((*warm_gl)->view.frameAt(t, motion.worldPoses(t)));
    if (image && label) label->draw(*image, label->frameLines(i));
    return image;
  }

  /// A file this renderer writes: a usable path (common/output_path.hpp) and none of the inputs.
  Result<void> checkOutput(const fs::path& path) const {
    if (auto usable = checkOutputFile(path); !usable) {
      return Error{usable.error().message, ErrorKind::kBadInput};
    }
    return scene::checkOutputIsNoInput("output", path, scene::sceneInputFiles(scene, source.file));
  }

  /// The render job's options for `files` that decide which frames it keeps and writes: the
  /// identity is files.identity, else identity() when a manifest is wanted and the scene has a
  /// source to fingerprint. No GL, no meshes.
  Result<RenderJobOptions> fileOptions(const FrameFilesOptions& files) const {
    RenderJobOptions job;
    job.directory = files.directory;
    job.frames = files.frames;
    job.frame_list = files.frame_list;
    job.write = files.write;
    job.existing = files.existing;
    job.png = files.png;
    job.write_call = files.write_call;
    job.identity = files.identity;
    if (!job.identity && files.write && files.manifest &&
        (!source.file.empty() || !source.text.empty())) {
      auto id = identity(files.png);
      if (!id) return id.error();
      job.identity = std::move(*id);
    }
    return job;
  }

  /// The render job's options for `files`: drawn on files.pool, on the warm renderer when the job
  /// would use one anyway, else on a pool of its own.
  Result<RenderJobOptions> jobOptions(const FrameFilesOptions& files) {
    auto job = fileOptions(files);
    if (!job) return job.error();
    job->jobs = options.renderers;
    job->backend = options.backend;
    job->mesh_import = options.mesh_import;
    job->policy = options.policy;
    auto built = builtMeshes();
    if (!built) return built.error();
    job->meshes = *built;
    job->pool = files.pool;
    if (!job->pool && (warm || options.renderers == 1) && jobRenderers(files) == 1) {
      auto warm_gl = gl();
      if (!warm_gl) return warm_gl.error();
      job->pool = (*warm_gl)->gl.pool;
    }
    return job;
  }

  scene::FrameRange range(const FrameFilesOptions& files) const {
    return files.frames.value_or(scene::FrameRange{0, scene.output.frames - 1});
  }

  /// The renderers a job of `files` would start (renderer::defaultRenderers()).
  int jobRenderers(const FrameFilesOptions& files) const {
    const scene::OutputSettings& out = scene.output;
    const int frames = !files.frame_list.empty() ? static_cast<int>(files.frame_list.size())
                       : files.frames            ? files.frames->count()
                                                 : out.frames;
    if (options.renderers > 0) return options.renderers;  // as the pool takes it
    return renderer::defaultRenderers(frames, out.width, out.height, out.samples);
  }

  Result<RenderIdentity> identity(image::PngCompressor png) const {
    std::string text = source.text;
    std::string file_name = source.name;
    if (!source.file.empty()) {
      auto bytes = readFileBounded(source.file, renderer::kMaxMeshFileBytes, "an input file");
      if (!bytes) return Error{bytes.error().message, ErrorKind::kBadInput};
      text = std::move(*bytes);
      file_name = source.file.filename().string();
    } else if (text.empty()) {
      return Error{source.name + ": a scene made in code has no file or text to fingerprint",
                   ErrorKind::kBadInput};
    }
    auto id = renderIdentity(file_name, text, scene::sceneInputFiles(scene), scene.output, png,
                             renderer::Antialiasing::kSupersample);
    if (!id) return Error{id.error().message, ErrorKind::kBadInput};
    return id;
  }
};

Result<SceneRenderer> SceneRenderer::open(const fs::path& scene, Options options) {
  auto loaded = scene::loadSceneFile(scene, options.policy);
  if (!loaded) return Error{loaded.error().message, ErrorKind::kBadInput};
  SceneSource source{scene.string(), scene, {}};
  auto opened = open(std::move(loaded->scene), std::move(options), std::move(source));
  if (opened) opened->impl_->warnings = std::move(loaded->warnings);
  return opened;
}

Result<SceneRenderer> SceneRenderer::openJson(std::string_view json, const fs::path& base_dir,
                                              std::string_view name, Options options) {
  auto parsed = scene::parseScene(json, name, base_dir, options.policy);
  if (!parsed) return Error{parsed.error().message, ErrorKind::kBadInput};
  SceneSource source{std::string(name), {}, std::string(json)};
  auto opened = open(std::move(parsed->scene), std::move(options), std::move(source));
  if (opened) opened->impl_->warnings = std::move(parsed->warnings);
  return opened;
}

Result<SceneRenderer> SceneRenderer::open(scene::Scene scene, Options options, SceneSource source) {
  if (auto ok = applyOutputOptions(scene, options); !ok) return named(source, ok.error());
  if (auto ok = checkFrameBudget(scene, options.policy); !ok) return named(source, ok.error());
  auto motion = scene::SceneMotion::build(scene);
  if (!motion) return Error{source.name + ": " + motion.error().message, ErrorKind::kBadInput};
  return SceneRenderer(std::make_unique<Impl>(std::move(scene), std::move(*motion),
                                              std::move(options), std::move(source),
                                              std::vector<std::string>{}));
}

SceneRenderer::SceneRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;
SceneRenderer::~SceneRenderer() = default;

const scene::Scene& SceneRenderer::scene() const { return impl_->scene; }
const scene::SceneMotion& SceneRenderer::motion() const { return impl_->motion; }
const std::vector<std::string>& SceneRenderer::warnings() const { return impl_->warnings; }
const SceneSource& SceneRenderer::source() const { return impl_->source; }
int SceneRenderer::frameCount() const { return impl_->scene.output.frames; }

std::vector<double> SceneRenderer::times() const {
  std::vector<double> times(static_cast<std::size_t>(frameCount()));
  for (int i = 0; i < frameCount(); ++i)
    times[static_cast<std::size_t>(i)] = scene::frameTime(impl_->scene, i);
  return times;
}

std::vector<DualQuaterniond> SceneRenderer::poses(int frame) const {
  DQANIM_ASSERT(frame >= 0 && frame < frameCount(),
                "dqanim::preview::SceneRenderer::poses(): the frame is not one of the scene's");
  return impl_->motion.worldPoses(scene::frameTime(impl_->scene, frame));
}

std::vector<DualQuaterniond> SceneRenderer::poses(double time) const {
  DQANIM_ASSERT(!std::isnan(time), "dqanim::preview::SceneRenderer::poses(): the time is NaN");
  return impl_->motion.worldPoses(time);
}

Result<image::Image> SceneRenderer::frame(int i) {
  const std::lock_guard lock(impl_->mutex);
  return impl_->frame(i);
}

Result<void> SceneRenderer::writeFrame(int i, const fs::path& path, image::PngCompressor png) {
  const std::lock_guard lock(impl_->mutex);
  if (auto ok = impl_->checkOutput(path); !ok) return ok.error();
  if (auto removed = removeStaleTemporariesOf(path); !removed) return removed.error();
  auto image = impl_->frame(i);
  if (!image) return image.error();
  image::PngEncodeOptions encode;
  encode.compressor = png;  // as the render job encodes (render_job.cpp: pngOptions())
  auto bytes = image::encodePng(*image, encode);
  if (!bytes) return bytes.error();
  if (const fs::path folder = path.parent_path(); !folder.empty()) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) return Error{"cannot create " + folder.string() + ": " + ec.message()};
  }
  return writeFileAtomically(path, *bytes);
}

Result<RenderJobStats> SceneRenderer::render(const FrameFilesOptions& files,
                                             const RenderJobCallbacks& callbacks) {
  const std::lock_guard lock(impl_->mutex);
  auto options = impl_->jobOptions(files);
  if (!options) return options.error();
  auto job = RenderJob::create(impl_->scene, impl_->motion, std::move(*options));
  if (!job) return named(impl_->source, job.error());
  auto ran = job->run(callbacks);
  impl_->last_stats = job->stats();
  return ran;
}

RenderJobStats SceneRenderer::lastRenderStats() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->last_stats;
}

Result<bool> SceneRenderer::keepsExistingFrames(const FrameFilesOptions& files) const {
  auto job = impl_->fileOptions(files);
  if (!job) return job.error();
  return preview::keepsExistingFrames(*job, impl_->range(files), frameCount());
}

bool SceneRenderer::framesUpToDate(const FrameFilesOptions& files) const {
  auto job = impl_->fileOptions(files);
  if (!job || !job->identity) return false;
  const scene::OutputSettings& out = impl_->scene.output;
  return preview::framesUpToDate(*job, impl_->range(files), out.frames, out.width, out.height);
}

Result<RenderIdentity> SceneRenderer::identity(image::PngCompressor png) const {
  return impl_->identity(png);
}

Result<image::Image> SceneRenderer::strobe(int count) {
  DQANIM_ASSERT(count >= 1, "dqanim::preview::SceneRenderer::strobe(): the count is below 1");
  const std::lock_guard lock(impl_->mutex);
  Impl& impl = *impl_;
  if (auto ok = checkFrameBudget(impl.scene, impl.options.policy, count); !ok) {
    return named(impl.source, ok.error());
  }
  auto warm_gl = impl.gl();
  if (!warm_gl) return warm_gl.error();
  auto image = (*warm_gl)->draw((*warm_gl)->view.strobe(count));
  if (image && impl.label) impl.label->draw(*image, impl.label->strobeLines(count));
  return image;
}

Result<image::Image> SceneRenderer::sheet(int columns, int rows, int tile_width, int tile_height) {
  const std::lock_guard lock(impl_->mutex);
  Impl& impl = *impl_;
  // The library's callers have no --sheet parser in front: a grid of no tile divides by zero.
  if (columns < 1 || rows < 1) {
    return named(impl.source,
                 Error{"a contact sheet of " + std::to_string(columns) + "x" +
                           std::to_string(rows) + " tiles: columns and rows must be at least 1",
                       ErrorKind::kBadInput});
  }
  if ((tile_width != 0 || tile_height != 0) && (tile_width < 1 || tile_height < 1)) {
    return named(impl.source, Error{"a contact sheet tile of " + std::to_string(tile_width) + "x" +
                                        std::to_string(tile_height) +
                                        " pixels: give both sides, at least 1, or neither",
                                    ErrorKind::kBadInput});
  }
  const SheetGrid grid{columns, rows};
  scene::Scene tiles = impl.scene;
  const TileSize tile = tile_width > 0 && tile_height > 0
                            ? TileSize{tile_width, tile_height}
                            : defaultSheetTile(grid, tiles.output.width, tiles.output.height);
  tiles.output.width = tile.width;
  tiles.output.height = tile.height;
  auto built = impl.builtMeshes();
  if (!built) return built.error();
  ContactSheetOptions options;
  options.backend = impl.options.backend;
  options.jobs = impl.options.renderers;
  options.mesh_import = impl.options.mesh_import;
  options.policy = impl.options.policy;
  options.meshes = *built;
  auto sheet = renderContactSheet(std::move(tiles), impl.motion, grid, options);
  if (!sheet) return named(impl.source, sheet.error());
  return sheet;
}

Result<void> SceneRenderer::exportGltf(const fs::path& path) { return exportGltf(path, {}); }

Result<void> SceneRenderer::exportGltf(const fs::path& path, const std::function<bool()>& stop) {
  const std::lock_guard lock(impl_->mutex);
  Impl& impl = *impl_;
  const std::optional<GltfContainer> container = gltfContainerOf(path);
  if (!container) {
    return Error{
        path.string() + ": expected a file ending in .glb (binary glTF) or .gltf (glTF JSON)",
        ErrorKind::kBadInput};
  }
  if (auto ok = impl.checkOutput(path); !ok) return ok.error();
  if (auto ok = checkSceneGltfExport(impl.scene, impl.motion, impl.options.policy); !ok) {
    return named(impl.source, ok.error());
  }
  auto built = impl.builtMeshes();
  if (!built) return built.error();
  const std::vector<std::uint8_t> bytes =
      exportSceneGltf(impl.scene, impl.motion, **built, *container);
  if (stop && stop()) return Error{"interrupted: nothing written", ErrorKind::kFailure};
  if (auto removed = removeStaleTemporariesOf(path); !removed) return removed.error();
  return writeFileAtomically(path, bytes);
}

std::vector<scene::InputFile> SceneRenderer::inputFiles() const {
  return scene::sceneInputFiles(impl_->scene, impl_->source.file);
}

}  // namespace dqanim::preview
