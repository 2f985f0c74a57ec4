// The OSMesa and EGL backends of GlContext, both opened with dlopen() (see gl_context.hpp).
#include "gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace dqanim::renderer {
namespace {

std::string hex(long value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "0x%lX", value);
  return buffer;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// dlopen() of the first library name that loads; GlLibrary::kPrivate: dlmopen() into a new link
/// namespace, so that the library and everything it loads — Mesa, llvmpipe, LLVM — are a separate
/// copy with their own global state. The error lists every name and dlerror().
///
/// A private copy is never unloaded nor reused by a later context: Mesa does not support
/// dlclose(), and a copy whose first context lived on a thread that has since ended crashed in
/// LLVM when a new context on another thread compiled its first shader (measured with Mesa 22.3;
/// see docs/performance.md). Each private context therefore takes a namespace of its own, of
/// the 16 glibc has.
Result<void*> openLibrary(std::initializer_list<const char*> names, GlLibrary library,
                          int rasterizer_threads) {
  std::string reasons;
  for (const char* name : names) {
    void* handle = nullptr;
    if (library == GlLibrary::kShared) {
      handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    } else {
      // The namespace's own C library first, so that the copy can have an environment of its
      // own: llvmpipe reads LP_NUM_THREADS from it when its first context is created. The
      // process's environment is left alone (and a value the user set there is kept).
      void* libc = dlmopen(LM_ID_NEWLM, "libc.so.6", RTLD_NOW | RTLD_LOCAL);
      Lmid_t lmid = LM_ID_NEWLM;
      if (libc != nullptr && dlinfo(libc, RTLD_DI_LMID, &lmid) == 0) {
        using SetEnv = int (*)(const char*, const char*, int);
        auto set_env = reinterpret_cast<SetEnv>(dlsym(libc, "setenv"));
        if (set_env != nullptr && rasterizer_threads >= 0 &&
            std::getenv("LP_NUM_THREADS") == nullptr) {
          set_env("LP_NUM_THREADS", std::to_string(rasterizer_threads).c_str(), 1);
        }
      }
      handle = dlmopen(lmid, name, RTLD_NOW | RTLD_LOCAL);
    }
    if (handle != nullptr) return handle;
    const char* why = dlerror();
    if (!reasons.empty()) reasons += "; ";
    reasons += why != nullptr ? why : name;
  }
  return Error{reasons};
}

/// dlsym() into `slot`; the error names the missing symbol.
template <class F>
Result<void> symbol(void* library, const char* library_name, const char* name, F& slot) {
  void* address = dlsym(library, name);
  if (address == nullptr) {
    return Error{std::string(library_name) + " has no symbol " + name};
  }
  slot = reinterpret_cast<F>(address);
  return {};
}

// ---------------------------------------------------------------------------------------------
// OSMesa

using OsmesaCreateContextAttribs = OSMesaContext (*)(const int*, OSMesaContext);
using OsmesaDestroyContext = void (*)(OSMesaContext);
using OsmesaMakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using OsmesaGetProcAddress = OSMESAproc (*)(const char*);

class OsmesaContext final : public GlContext {
 public:
  static Result<std::unique_ptr<GlContext>> create(GlLibrary copy, int rasterizer_threads) {
    const auto opening = std::chrono::steady_clock::now();
    auto library =
        openLibrary({"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}, copy, rasterizer_threads);
    const double library_s = secondsSince(opening);
    if (!library) return Error{"libOSMesa could not be opened (" + library.error().message + ")"};
    OsmesaCreateContextAttribs create_attribs = nullptr;
    OsmesaDestroyContext destroy = nullptr;
    OsmesaMakeCurrent make_current = nullptr;
    OsmesaGetProcAddress get_proc = nullptr;
    for (Result<void> found :
         {symbol(*library, "libOSMesa", "OSMesaCreateContextAttribs", create_attribs),
          symbol(*library, "libOSMesa", "OSMesaDestroyContext", destroy),
          symbol(*library, "libOSMesa", "OSMesaMakeCurrent", make_current),
          symbol(*library, "libOSMesa", "OSMesaGetProcAddress", get_proc)}) {
      if (!found) return found.error();
    }
    // Core profile 3.3 with a 24-bit depth buffer (OSMesa's default depth is 0 bits).
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    OSMesaContext handle = create_attribs(attributes, nullptr);
    if (handle == nullptr) {
      return Error{"OSMesaCreateContextAttribs() refused a 3.3 core context with 24 depth bits"};
    }
    std::unique_ptr<OsmesaContext> context(new OsmesaContext(handle, destroy, make_current));
    context->setLibraryLoadSeconds(library_s);
    if (auto made = context->makeCurrent(); !made) return made.error();
    if (auto loaded = context->loadFunctions(GlBackend::kOsmesa, &OsmesaContext::load,
                                             reinterpret_cast<void*>(get_proc));
        !loaded) {
      return loaded.error();
    }
    return std::unique_ptr<GlContext>(std::move(context));
  }

  ~OsmesaContext() override { destroy_(handle_); }

  Result<void> makeCurrent() override {
    // The client buffer only satisfies OSMesaMakeCurrent(); dqanim renders into its own FBOs.
    if (!make_current_(handle_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
      return Error{"OSMesaMakeCurrent() failed"};
    }
    return {};
  }

 private:
  static constexpr int kSide = 4;

  OsmesaContext(OSMesaContext handle, OsmesaDestroyContext destroy, OsmesaMakeCurrent make_current)
      : handle_(handle), destroy_(destroy), make_current_(make_current) {}

  static GLADapiproc load(void* user, const char* name) {
    return reinterpret_cast<GLADapiproc>(reinterpret_cast<OsmesaGetProcAddress>(user)(name));
  }

  OSMesaContext handle_;
  OsmesaDestroyContext destroy_;
  OsmesaMakeCurrent make_current_;
  std::array<std::uint8_t, kSide * kSide * 4> buffer_{};
};

// ---------------------------------------------------------------------------------------------
// EGL

struct EglFunctions {
  PFNEGLGETPROCADDRESSPROC get_proc_address = nullptr;
  PFNEGLGETDISPLAYPROC get_display = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLQUERYSTRINGPROC query_string = nullptr;
  PFNEGLBINDAPIPROC bind_api = nullptr;
  PFNEGLCHOOSECONFIGPROC choose_config = nullptr;
  PFNEGLCREATECONTEXTPROC create_context = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroy_context = nullptr;
  PFNEGLCREATEPBUFFERSURFACEPROC create_pbuffer = nullptr;
  PFNEGLDESTROYSURFACEPROC destroy_surface = nullptr;
  PFNEGLMAKECURRENTPROC make_current = nullptr;
  PFNEGLGETERRORPROC get_error = nullptr;
};

bool hasWord(const char* list, std::string_view word) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const auto end = rest.find(' ');
    if (rest.substr(0, end) == word) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

class EglContext final : public GlContext {
 public:
  static Result<std::unique_ptr<GlContext>> create(GlLibrary copy) {
    if (copy != GlLibrary::kShared) {
      // Debian's libEGL is glvnd's dispatcher, which crashed (SIGSEGV in eglInitialize) when
      // loaded with dlmopen(); only OSMesa gets private copies.
      return Error{"EGL has no private library copies (only OSMesa does)"};
    }
    const auto opening = std::chrono::steady_clock::now();
    auto library = openLibrary({"libEGL.so.1", "libEGL.so"}, copy, -1);
    const double library_s = secondsSince(opening);
    if (!library) return Error{"libEGL could not be opened (" + library.error().message + ")"};
    EglFunctions f;
    if (auto found = symbol(*library, "libEGL", "eglGetProcAddress", f.get_proc_address); !found) {
      return found.error();
    }
    const auto load = [&](auto& slot, const char* name) {
      slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(dlsym(*library, name));
      return slot != nullptr;
    };
    if (!load(f.get_display, "eglGetDisplay") || !load(f.initialize, "eglInitialize") ||
        !load(f.query_string, "eglQueryString") || !load(f.bind_api, "eglBindAPI") ||
        !load(f.choose_config, "eglChooseConfig") || !load(f.create_context, "eglCreateContext") ||
        !load(f.destroy_context, "eglDestroyContext") ||
        !load(f.create_pbuffer, "eglCreatePbufferSurface") ||
        !load(f.destroy_surface, "eglDestroySurface") || !load(f.make_current, "eglMakeCurrent") ||
        !load(f.get_error, "eglGetError")) {
      return Error{"libEGL lacks an EGL 1.4 entry point"};
    }
    const auto failed = [&](const char* what) {
      return Error{std::string(what) + " failed (EGL error " + hex(f.get_error()) + ")"};
    };

    // Surfaceless Mesa platform when the client offers it; else the default display + pbuffer.
    EGLDisplay display = EGL_NO_DISPLAY;
    bool surfaceless = false;
    const char* client_extensions = f.query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (hasWord(client_extensions, "EGL_MESA_platform_surfaceless")) {
      auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
          f.get_proc_address("eglGetPlatformDisplayEXT"));
      if (get_platform_display != nullptr) {
        display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      }
      EGLint major = 0, minor = 0;
      if (display != EGL_NO_DISPLAY && f.initialize(display, &major, &minor)) {
        surfaceless = true;
      } else {
        display = EGL_NO_DISPLAY;
      }
    }
    if (display == EGL_NO_DISPLAY) {
      display = f.get_display(EGL_DEFAULT_DISPLAY);
      EGLint major = 0, minor = 0;
      if (display == EGL_NO_DISPLAY || !f.initialize(display, &major, &minor)) {
        return failed("eglInitialize() on the default display (no surfaceless platform either)");
      }
    }
    if (surfaceless &&
        !hasWord(f.query_string(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
      surfaceless = false;  // a platform without surfaceless contexts: fall back to a pbuffer
    }
    if (!f.bind_api(EGL_OPENGL_API)) return failed("eglBindAPI(EGL_OPENGL_API)");

    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                        surfaceless ? 0 : EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint config_count = 0;
    if (!f.choose_config(display, config_attributes, &config, 1, &config_count) ||
        config_count < 1) {
      return failed("eglChooseConfig() for desktop OpenGL");
    }
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         3,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
    EGLContext handle = f.create_context(display, config, EGL_NO_CONTEXT, context_attributes);
    if (handle == EGL_NO_CONTEXT) return failed("eglCreateContext() for OpenGL 3.3 core");
    EGLSurface surface = EGL_NO_SURFACE;
    if (!surfaceless) {
      const EGLint pbuffer_attributes[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
      surface = f.create_pbuffer(display, config, pbuffer_attributes);
      if (surface == EGL_NO_SURFACE) {
        f.destroy_context(display, handle);
        return failed("eglCreatePbufferSurface()");
      }
    }
    std::unique_ptr<EglContext> context(new EglContext(f, display, handle, surface, surfaceless));
    context->setLibraryLoadSeconds(library_s);
    if (auto made = context->makeCurrent(); !made) return made.error();
    if (auto loaded = context->loadFunctions(GlBackend::kEgl, &EglContext::load,
                                             reinterpret_cast<void*>(f.get_proc_address));
        !loaded) {
      return loaded.error();
    }
    return std::unique_ptr<GlContext>(std::move(context));
  }

  ~EglContext() override {
    f_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_ != EGL_NO_SURFACE) f_.destroy_surface(display_, surface_);
    f_.destroy_context(display_, handle_);
    // No eglTerminate(): the display is shared by every context of the process.
  }

  Result<void> makeCurrent() override {
    if (!f_.make_current(display_, surface_, surface_, handle_)) {
      return Error{"eglMakeCurrent() failed (EGL error " + hex(f_.get_error()) + ")"};
    }
    return {};
  }

  bool surfaceless() const { return surfaceless_; }

 private:
  EglContext(const EglFunctions& f, EGLDisplay display, EGLContext handle, EGLSurface surface,
             bool surfaceless)
      : f_(f), display_(display), handle_(handle), surface_(surface), surfaceless_(surfaceless) {}

  static GLADapiproc load(void* user, const char* name) {
    return reinterpret_cast<GLADapiproc>(reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(user)(name));
  }

  EglFunctions f_;
  EGLDisplay display_;
  EGLContext handle_;
  EGLSurface surface_;
  bool surfaceless_;
};

}  // namespace

Result<void> GlContext::loadFunctions(GlBackend backend, GLADuserptrloadfunc load, void* user) {
  backend_ = backend;
  const int version = gladLoadGLContextUserPtr(&gl_, load, user);
  const char* name = backend == GlBackend::kOsmesa ? "OSMesa" : "EGL";
  if (version == 0 || gl_.GetString == nullptr) {
    return Error{std::string(name) + ": the OpenGL entry points could not be loaded"};
  }
  const auto text = [&](GLenum what) {
    const auto* s = reinterpret_cast<const char*>(gl_.GetString(what));
    return std::string(s != nullptr ? s : "?");
  };
  description_ = std::string(name) + ": OpenGL " + text(GL_VERSION) + ", " + text(GL_RENDERER);
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
    return Error{description_ + " offers less than OpenGL 3.3 core"};
  }
  return {};
}

bool GlContext::privateLibrariesSupported() {
#if defined(__SANITIZE_ADDRESS__)
  return false;
#else
  return true;
#endif
}

Result<std::unique_ptr<GlContext>> GlContext::create(GlBackend requested, GlLibrary copy,
                                                     int rasterizer_threads) {
  if (copy == GlLibrary::kPrivate && !privateLibrariesSupported()) {
    return Error{"private GL library copies are not available in this build (AddressSanitizer)"};
  }
  constexpr const char* kInstall =
      "Install Debian's libosmesa6 (OSMesa), or libegl1, libegl-mesa0 and libgl1-mesa-dri (EGL "
      "with Mesa's llvmpipe software renderer), or choose the other backend with --gl.";
  if (requested == GlBackend::kOsmesa) {
    auto context = OsmesaContext::create(copy, rasterizer_threads);
    if (!context) {
      return Error{"No OpenGL context: OSMesa: " + context.error().message + ". " + kInstall};
    }
    return context;
  }
  if (requested == GlBackend::kEgl) {
    auto context = EglContext::create(copy);
    if (!context) {
      return Error{"No OpenGL context: EGL: " + context.error().message + ". " + kInstall};
    }
    return context;
  }
  auto osmesa = OsmesaContext::create(copy, rasterizer_threads);
  if (osmesa) return osmesa;
  auto egl = EglContext::create(copy);
  if (egl) return egl;
  return Error{"No OpenGL context could be created; tried OSMesa (" + osmesa.error().message +
               ") and EGL (" + egl.error().message + "). " + kInstall};
}

}  // namespace dqanim::renderer
