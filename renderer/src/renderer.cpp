// The offscreen renderer (see renderer.hpp): a frame is planned without GL (frame_plan.hpp), its
// segments uploaded, then drawn (band_drawer.hpp), read back and averaged one band of rows at a
// time. The GL objects are made and released in gl_resources.hpp.
#include "dqanim/renderer/renderer.hpp"

#include <chrono>
#include <thread>
#include <unordered_map>
#include <vector>

#include "band_drawer.hpp"
#include "dqanim/common/message_text.hpp"
#include "frame_plan.hpp"
#include "gl_context.hpp"
#include "gl_resources.hpp"
#include "sample_average.hpp"

namespace dqanim::renderer {

std::vector<DirectionalLight> defaultLights() {
  // Camera space: x right, y up, −z into the picture; `direction` is the way the light travels.
  DirectionalLight key;  // from the upper left, slightly behind the camera
  key.direction = {0.55f, -0.70f, -0.45f};
  key.intensity = 0.85f;
  // From the lower right, weaker, a little cooler: it reaches the faces the key light misses
  // (those whose normals point down or right in the picture), so every face the camera sees is
  // lit by one of the two.
  DirectionalLight fill;
  fill.direction = {-0.60f, 0.35f, -0.72f};
  fill.intensity = 0.30f;
  fill.colour = {0.9f, 0.95f, 1.0f};
  DirectionalLight rim;  // from behind and above, to separate the silhouette from the background
  rim.direction = {0.0f, -0.55f, 0.85f};
  rim.intensity = 0.25f;
  return {key, fill, rim};
}

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Output rows from this height on are converted on two threads.
constexpr int kParallelConvertRows = 128;

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<GlContext> context;
  int width = 0, height = 0;
  Framebuffers framebuffers;
  MeshPrograms mesh_programs;
  LinePipeline lines;
  // Every uploaded mesh twice under its handle id: its GL objects and its shape for planning.
  std::unordered_map<std::uint32_t, GpuMesh> gpu_meshes;
  std::unordered_map<std::uint32_t, MeshShape> shapes;
  std::uint32_t next_id = 1;
  MeshHandle cylinder, cone;  // built-in, for arrows and axis lines
  RenderTimings timings;
  StartupTimings startup;
  std::vector<std::uint8_t> readback;  // one band, RGBA
  int readback_threads = 2;

  const GladGLContext& gl() const { return context->gl(); }

  ~Impl() {
    if (!context || !context->makeCurrent()) return;
    const GladGLContext& g = gl();
    for (auto& [id, m] : gpu_meshes) releaseMesh(g, m);
    releaseLinePipeline(g, lines);
    mesh_programs.release(g);
    releaseFramebuffers(g, framebuffers);
  }

  /// The line program and its buffer, made by the first frame that draws lines.
  Result<void> ensureLinePipeline(const FramePlan& plan) {
    if (lines.program != 0 || plan.uploadedLines().empty()) return {};
    const Clock::time_point start = Clock::now();
    auto made = createLinePipeline(gl(), lines, context->description());
    timings.compile_s += secondsSince(start);
    return made;
  }

  Result<MeshHandle> upload(const Mesh& mesh) {
    if (const std::string problem = validateMesh(mesh); !problem.empty()) {
      return Error{"mesh \"" + sanitizeForMessage(mesh.name) + "\" cannot be uploaded: " + problem};
    }
    if (mesh.indices.empty()) {
      return Error{"mesh \"" + sanitizeForMessage(mesh.name) +
                   "\" cannot be uploaded: it has no triangles"};
    }
    if (auto made = context->makeCurrent(); !made) return made.error();
    auto uploaded = uploadMesh(gl(), mesh, context->description());
    if (!uploaded) return uploaded.error();
    const std::uint32_t id = next_id++;
    gpu_meshes.emplace(id, *uploaded);
    shapes.emplace(id, makeMeshShape(mesh));
    return MeshHandle{id};
  }

  void remove(MeshHandle handle) {
    if (handle == cylinder || handle == cone) return;
    auto it = gpu_meshes.find(handle.id);
    if (it == gpu_meshes.end() || !context->makeCurrent()) return;
    releaseMesh(gl(), it->second);
    gpu_meshes.erase(it);
    shapes.erase(handle.id);
  }

  Result<void> render(const DrawList& frame, image::Image& image, PixelFormat format);
  /// The framebuffer the plan is drawn into: the multisampled one, else the whole-image one for a
  /// frame drawn whole (made on first use), else the banded one.
  Result<BandTarget> targetFor(const FramePlan& plan);
  /// Reads the drawn band back from `fbo` and averages it into its rows of `image`.
  Result<void> readBand(const BandPlan& band, GLuint fbo, image::Image& image);
  /// Output rows [first, last) of `image` from `readback`, which holds the band of framebuffer
  /// rows from `band_first` on (see averageRow()).
  void convertRows(image::Image& image, int first, int last, int band_first) const;
};

Result<Renderer> Renderer::create(int width, int height, int samples, GlBackend backend,
                                  Antialiasing antialiasing, GlLibrary library,
                                  int rasterizer_threads) {
  Clock::time_point step = Clock::now();
  auto context = GlContext::create(backend, library, rasterizer_threads);
  if (!context) return context.error();
  auto impl = std::make_unique<Impl>();
  impl->startup.library_s = (*context)->libraryLoadSeconds();
  impl->startup.context_s = secondsSince(step) - impl->startup.library_s;
  impl->context = std::move(*context);
  impl->width = width;
  impl->height = height;
  const auto fail = [&](const Error& e) {
    return Error{"cannot create the renderer: " + e.message};
  };
  step = Clock::now();
  if (auto made = createFramebuffers(impl->gl(), impl->framebuffers, width, height, samples,
                                     antialiasing, impl->context->description());
      !made) {
    return fail(made.error());
  }
  impl->startup.framebuffers_s = secondsSince(step);
  step = Clock::now();
  auto cylinder = impl->upload(makeCylinder(1.0f, 1.0f, 24));
  if (!cylinder) return fail(cylinder.error());
  impl->cylinder = *cylinder;
  auto cone = impl->upload(makeCone(1.0f, 1.0f, 24));
  if (!cone) return fail(cone.error());
  impl->cone = *cone;
  impl->startup.meshes_s = secondsSince(step);
  return Renderer(std::move(impl));
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Result<MeshHandle> Renderer::addMesh(const Mesh& mesh) { return impl_->upload(mesh); }

void Renderer::removeMesh(MeshHandle handle) { impl_->remove(handle); }

Bounds Renderer::meshBounds(MeshHandle handle) const {
  auto it = impl_->shapes.find(handle.id);
  return it == impl_->shapes.end() ? Bounds{} : it->second.bounds;
}

Result<image::Image> Renderer::render(const DrawList& frame, PixelFormat format) {
  image::Image image;
  if (auto ok = impl_->render(frame, image, format); !ok) return ok.error();
  return image;
}

Result<void> Renderer::renderInto(const DrawList& frame, image::Image& image, PixelFormat format) {
  return impl_->render(frame, image, format);
}

int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }
int Renderer::samples() const { return impl_->framebuffers.samples; }
Antialiasing Renderer::antialiasing() const { return impl_->framebuffers.antialiasing; }
GlBackend Renderer::backend() const { return impl_->context->backend(); }
const std::string& Renderer::glDescription() const { return impl_->context->description(); }
const RenderTimings& Renderer::lastTimings() const { return impl_->timings; }
const StartupTimings& Renderer::startupTimings() const { return impl_->startup; }
void Renderer::setReadbackThreads(int threads) { impl_->readback_threads = threads; }

Result<void> Renderer::Impl::render(const DrawList& frame, image::Image& image,
                                    PixelFormat format) {
  const Clock::time_point start = Clock::now();
  if (auto made = context->makeCurrent(); !made) return made.error();
  const GladGLContext& g = gl();
  const int factor = framebuffers.factor;
  auto planned = planFrame(frame, {width, height, factor, framebuffers.band_rows},
                           {shapes, cylinder.id, cone.id});
  if (!planned) return planned.error();
  const FramePlan& plan = *planned;
  auto target = targetFor(plan);
  if (!target) return target.error();
  timings.compile_s = 0.0;
  const double compiled_before = mesh_programs.compileSeconds();
  if (auto ok = ensureLinePipeline(plan); !ok) return ok;
  uploadLines(g, lines, plan.uploadedLines());

  const int channels = format == PixelFormat::kRgba ? 4 : 3;
  if (image.width != width || image.height != height || image.channels != channels) {
    image = image::Image(width, height, channels);
  }
  readback.resize(static_cast<std::size_t>(factor * width) *
                  static_cast<std::size_t>(plan.band_rows) * 4);
  timings.draw_s = secondsSince(start);  // the frame's preparation, then each band's drawing
  timings.readback_s = 0.0;
  // Each band is cleared, drawn, finished, read back and averaged into its image rows before the
  // next, so that it stays in the processor's caches (kBandBytes).
  BandDrawer drawer(g, plan, mesh_programs, lines, gpu_meshes, *target);
  for (const BandPlan& band : plan.bands) {
    const Clock::time_point band_start = Clock::now();
    if (auto ok = drawer.draw(band); !ok) return ok;
    // Finished, so that the draw time includes rasterization.
    g.Finish();
    if (auto ok = checkGl(g, "drawing the frame", context->description()); !ok) return ok;
    const Clock::time_point drawn = Clock::now();
    timings.draw_s += std::chrono::duration<double>(drawn - band_start).count();
    if (auto ok = readBand(band, drawer.readFramebuffer(), image); !ok) return ok;
    timings.readback_s += secondsSince(drawn);
  }
  timings.compile_s += mesh_programs.compileSeconds() - compiled_before;
  return {};
}

Result<BandTarget> Renderer::Impl::targetFor(const FramePlan& plan) {
  Framebuffers& fbs = framebuffers;
  BandTarget target;
  target.width = fbs.factor * width;
  target.multisample = fbs.samples > 1;
  if (fbs.samples > 1 && fbs.factor == 1) {
    target.fbo = fbs.multisampled.fbo;
    target.resolve_fbo = fbs.resolved.fbo;
    target.resolve_width = width;
    target.resolve_height = height;
  } else if (plan.whole_frame) {
    if (fbs.whole.fbo == 0) {
      if (auto made = makeFramebuffer(gl(), fbs.whole, 0, fbs.factor * width, fbs.factor * height);
          !made) {
        return made.error();
      }
    }
    target.fbo = fbs.whole.fbo;
  } else {
    target.fbo = fbs.banded.fbo;
  }
  return target;
}

Result<void> Renderer::Impl::readBand(const BandPlan& band, GLuint fbo, image::Image& image) {
  const GladGLContext& g = gl();
  const int factor = framebuffers.factor;
  // Read back as RGBA (Mesa's memcpy path; GL_RGB goes through a generic conversion), then
  // average the supersamples, drop alpha and flip rows (GL's row 0 is the bottom) in one pass.
  g.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  g.PixelStorei(GL_PACK_ALIGNMENT, 4);
  g.ReadPixels(0, 0, factor * width, band.rows, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
  if (auto ok = checkGl(g, "reading the frame back", context->description()); !ok) return ok;
  // Image rows [top, bottom) come from this band (GL rows [first_row, first_row + rows)).
  const int top = height - (band.first_row + band.rows) / factor;
  const int bottom = height - band.first_row / factor;
  // Two halves on two threads for tall bands (llvmpipe's threads are idle by now).
  const int split = readback_threads > 1 && bottom - top >= kParallelConvertRows &&
                            std::thread::hardware_concurrency() > 1
                        ? (top + bottom) / 2
                        : top;
  if (split > top) {
    std::thread upper([&] { convertRows(image, top, split, band.first_row); });
    convertRows(image, split, bottom, band.first_row);
    upper.join();
  } else {
    convertRows(image, top, bottom, band.first_row);
  }
  return {};
}

void Renderer::Impl::convertRows(image::Image& image, int first, int last, int band_first) const {
  const int channels = image.channels;
  const int factor = framebuffers.factor;
  const std::size_t read_row = static_cast<std::size_t>(factor * width) * 4;
  for (int y = first; y < last; ++y) {
    // Output row y (top first) comes from the factor rows starting at GL row factor·(height−1−y),
    // row factor·(height−1−y) − band_first of the band in `readback`.
    const int gl_row = factor * (height - 1 - y) - band_first;
    const std::uint8_t* in = readback.data() + static_cast<std::size_t>(gl_row) * read_row;
    std::uint8_t* out = image.pixels.data() + static_cast<std::size_t>(y) * width * channels;
    averageRow(in, read_row, factor, width, out, channels);
  }
}

}  // namespace dqanim::renderer
