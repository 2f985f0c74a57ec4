#pragma once
/// \file
/// An offscreen OpenGL 3.3 core context and its function table, from one of two backends:
///
/// - **OSMesa** (libOSMesa.so.8, Debian's libosmesa6): a core-profile 3.3 context with 24 depth bits
///   (OSMesa's default is 0), rendering into a small client buffer that is never read — dqanim
///   draws into its own framebuffer objects.
/// - **EGL** (libEGL.so.1 with any driver, e.g. Mesa's llvmpipe from libegl-mesa0 and
///   libgl1-mesa-dri): the surfaceless platform (`EGL_PLATFORM_SURFACELESS_MESA`, no surface at
///   all) when the client offers it, else the default display with a 16×16 pbuffer.
///
/// Upstream Mesa removed OSMesa in 25.1, so both libraries are opened with dlopen() at run time: the
/// program starts without either, and `GlBackend::kAuto` takes whichever works (OSMesa first, then
/// EGL). GL entry points are fetched through the active backend's GetProcAddress into a
/// GladGLContext owned by the context (python3-glad's multi-context loader), never from whichever
/// library's `gl*` symbols the linker would pick. The libraries stay loaded until the process exits
/// (Mesa does not support being unloaded).
///
/// A context is used from one thread at a time; makeCurrent() binds it to the calling thread.
///
/// Private to the renderer (renderer/src): it exposes glad's GladGLContext, and the installed
/// headers do not ship glad. The choices a user makes (GlBackend, GlLibrary) are in the public
/// gl_backend.hpp.

#include <glad/gl.h>

#include <memory>
#include <string>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/gl_backend.hpp"

namespace dqanim::renderer {

/// One offscreen GL 3.3 core context (see the file comment). Move-only through unique_ptr.
class GlContext {
 public:
  /// Creates a context with the requested backend, on the shared or a private copy of its
  /// library (see GlLibrary), and makes it current on the calling thread.
  ///
  /// kAuto tries OSMesa, then EGL. On failure the error says what was tried, why each attempt
  /// failed and which Debian packages provide a working backend. The context must offer at least
  /// OpenGL 3.3 core.
  ///
  /// `rasterizer_threads` (private copies only; ignored for the shared one, and when the process
  /// environment sets LP_NUM_THREADS): llvmpipe's LP_NUM_THREADS for the copy — 0 rasterizes on
  /// the thread that draws — or −1 for llvmpipe's default (one thread per core).
  static Result<std::unique_ptr<GlContext>> create(GlBackend requested,
                                                   GlLibrary library = GlLibrary::kShared,
                                                   int rasterizer_threads = -1);

  /// Whether this build can load private library copies (GlLibrary::kPrivate). Not under
  /// AddressSanitizer: its allocator replaces malloc in the main link namespace only, and a
  /// second set of private copies in one process then crashed inside the copies' own libc.
  static bool privateLibrariesSupported();

  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Binds the context to the calling thread (cheap when it already is). An error names the
  /// backend and its error code.
  virtual Result<void> makeCurrent() = 0;

  /// The backend that was actually created (never kAuto).
  GlBackend backend() const { return backend_; }
  /// E.g. "OSMesa: OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& description() const { return description_; }
  /// The GL function table of this context (valid while it is current).
  const GladGLContext& gl() const { return gl_; }
  /// The wall time create() spent opening the GL library (dlopen()/dlmopen(): Mesa, llvmpipe and
  /// LLVM mapped and relocated), seconds. Most of a renderer's start-up (docs/performance.md).
  double libraryLoadSeconds() const { return library_load_s_; }

 protected:
  GlContext() = default;
  /// Loads the function table through `load` and fills description(); fails below GL 3.3.
  Result<void> loadFunctions(GlBackend backend, GLADuserptrloadfunc load, void* user);
  void setLibraryLoadSeconds(double seconds) { library_load_s_ = seconds; }

 private:
  double library_load_s_ = 0.0;
  GlBackend backend_ = GlBackend::kAuto;
  std::string description_;
  GladGLContext gl_{};
};

}  // namespace dqanim::renderer
