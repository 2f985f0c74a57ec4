#pragma once
/// \file
/// The offscreen renderer: draws a DrawList (draw_list.hpp) into an image of a fixed size.
///
/// It owns one GL context (renderer/src/gl_context.hpp) and all GL state — framebuffers, shaders, the
/// uploaded meshes — so several renderers can live in one process. The pipeline per frame:
/// the framebuffer (4 samples per pixel by default: 2 × 2 supersampling, or GL multisampling; see
/// Antialiasing) is cleared to the background; opaque meshes are drawn with depth test, Blinn–Phong lighting and outlines; then
/// arrows, axis lines, grids and polylines; then translucent meshes back to front (each one's
/// depth first, so only its front surface blends); the image is read back as RGBA and, in one CPU
/// pass, the samples averaged (supersampling; multisampling resolves with a blit first), alpha
/// dropped for RGB and the rows flipped (GL counts rows from the bottom).
///
/// Determinism: the output depends only on the DrawList, the meshes, the size, the sample count and
/// the GL implementation (no clocks, no random state). Mesa's llvmpipe gives the same pixels for
/// any LP_NUM_THREADS (tests/renderer checks it).
///
/// Threading: a Renderer is used from one thread at a time; render() makes its context current on
/// the calling thread.
///
/// Example:
///
///     auto r = renderer::Renderer::create(640, 480);  // 4 samples, OSMesa or EGL
///     if (!r) return r.error();                        // no GL context
///     auto cube = r->addMesh(renderer::makeCube(1.0f));
///     renderer::DrawList frame;
///     frame.meshes.push_back({.mesh = *cube});
///     auto image = r->render(frame);                   // Result<image::Image>, RGB

#include <memory>
#include <string>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/renderer/draw_list.hpp"
#include "dqanim/renderer/gl_backend.hpp"
#include "dqanim/renderer/mesh.hpp"

namespace dqanim::renderer {

/// How a renderer with more than one sample per pixel takes its samples.
enum class Antialiasing {
  /// n × n ordered-grid supersampling for a square sample count n² (4, 9, 16): the frame is drawn
  /// at n times the width and height with one sample per pixel, and each n × n block is averaged
  /// on the CPU during readback (exact integer rounding). Shading and line interiors are
  /// supersampled too. On llvmpipe this is faster than its 4× MSAA (whose resolve blit alone
  /// costs about 4 ms per 640×480 frame) and much faster for small triangles; see
  /// docs/performance.md. Other counts, or sizes over GL_MAX_RENDERBUFFER_SIZE / n, use
  /// kMultisample.
  kSupersample,
  /// GL multisampling (llvmpipe: 4 samples, rotated grid; shading once per pixel), resolved by
  /// glBlitFramebuffer.
  kMultisample,
};

/// What render() reads back.
enum class PixelFormat {
  kRgb,   ///< 3 channels (background alpha dropped)
  kRgba,  ///< 4 channels; alpha is the frame's background alpha where nothing was drawn
};

/// Where the time of the last render() went (seconds, wall clock on the calling thread).
struct RenderTimings {
  double draw_s = 0.0;      ///< GL commands until the resolved image is complete (glFinish)
  double readback_s = 0.0;  ///< glReadPixels, supersample averaging and the row flip into the Image
  /// Of draw_s: compiling and linking the programs this frame was the first to need (programs
  /// are compiled on first use: a frame without lines never compiles the line program). llvmpipe
  /// also compiles each new combination of program and GL state to machine code the first time
  /// it draws with it; that JIT is inside draw_s and not separable from here.
  double compile_s = 0.0;
};

/// Where a renderer's creation went (seconds, wall clock on the creating thread). The GL library
/// dominates: mapping and relocating Mesa and LLVM (libLLVM alone is 100 MB) costs 60–120 ms on
/// the development machine, mostly page faults (docs/performance.md, "Start-up").
struct StartupTimings {
  double library_s = 0.0;       ///< dlopen()/dlmopen() of libOSMesa or libEGL
  double context_s = 0.0;       ///< the context, its function table, the first makeCurrent()
  double framebuffers_s = 0.0;  ///< the framebuffers of the renderer's size and samples
  double meshes_s = 0.0;        ///< the built-in meshes (cylinder and cone of arrows and axes)
  double total() const { return library_s + context_s + framebuffers_s + meshes_s; }
};

class Renderer {
 public:
  /// Creates a renderer for width × height images with `samples` samples per pixel (1 = no
  /// antialiasing) on the given backend (kAuto: OSMesa, else EGL), taken as `antialiasing` says
  /// (see Antialiasing; antialiasing() tells which one is in use).
  ///
  /// Errors: no GL context (the message says what was tried and what to install), a size outside
  /// [1, GL_MAX_RENDERBUFFER_SIZE], more samples than GL_MAX_SAMPLES, an incomplete framebuffer. A
  /// sample count the driver lacks is rounded up by GL (see samples()). No program is compiled
  /// here: each is compiled by the first render() that needs it (a shader that does not compile
  /// fails that render()), so a renderer starts without the programs its frames never use.
  /// `library`: the shared or a private copy of the GL library (GlLibrary; RenderPool uses
  /// private copies so that its renderers rasterize at the same time), with llvmpipe's
  /// `rasterizer_threads` for a private copy (GlContext::create()).
  static Result<Renderer> create(int width, int height, int samples = 4,
                                 GlBackend backend = GlBackend::kAuto,
                                 Antialiasing antialiasing = Antialiasing::kSupersample,
                                 GlLibrary library = GlLibrary::kShared,
                                 int rasterizer_threads = -1);

  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  ~Renderer();

  /// Uploads a mesh and returns its handle for MeshInstance::mesh. The renderer computes the mesh's
  /// outline edges here (once; each frame then picks the creases, boundaries and silhouettes on the
  /// CPU) and whether it is closed (closed meshes cull back faces). Errors: an ill-formed mesh (validateMesh()), an empty mesh, a GL
  /// error.
  Result<MeshHandle> addMesh(const Mesh& mesh);
  /// Frees an uploaded mesh; its handle becomes invalid. Unknown handles are ignored.
  void removeMesh(MeshHandle handle);
  /// The body-frame bounds of an uploaded mesh (empty for an unknown handle).
  Bounds meshBounds(MeshHandle handle) const;

  /// Draws the frame and returns the image (top row first).
  ///
  /// Errors: a MeshInstance with an unknown handle (naming its index), a GL failure.
  Result<image::Image> render(const DrawList& frame, PixelFormat format = PixelFormat::kRgb);
  /// As render(), into an existing image (reusing its memory when the size matches).
  Result<void> renderInto(const DrawList& frame, image::Image& image,
                          PixelFormat format = PixelFormat::kRgb);

  int width() const;
  int height() const;
  /// The samples per pixel actually taken (GL may round a multisample count up).
  int samples() const;
  /// The antialiasing in use: kSupersample or kMultisample as requested and possible (see
  /// Antialiasing); kMultisample also for samples() == 1.
  Antialiasing antialiasing() const;
  /// The backend in use (never kAuto).
  GlBackend backend() const;
  /// E.g. "OSMesa: OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& glDescription() const;
  /// The time split of the last render().
  const RenderTimings& lastTimings() const;
  /// Where create() spent its time.
  const StartupTimings& startupTimings() const;
  /// Threads that average the samples after readback: 2 (the default) uses a second thread for
  /// images of 128 rows or more while llvmpipe's threads are idle; 1 keeps it on the calling
  /// thread (RenderPool's renderers, which already run side by side).
  void setReadbackThreads(int threads);

  struct Impl;

 private:
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace dqanim::renderer
