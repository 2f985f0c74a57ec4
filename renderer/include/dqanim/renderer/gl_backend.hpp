#pragma once
/// \file
/// The choice of offscreen GL implementation, as a renderer's user makes it: the backend (OSMesa
/// or EGL, `--gl`) and whether a context runs on the process's shared copy of the GL library or
/// on a private one. The contexts themselves are private to the renderer (renderer/src/
/// gl_context.hpp, which explains both backends).
///
/// Example:
///
///     auto backend = renderer::parseGlBackend("egl");  // "auto", "osmesa" or "egl"
///     auto r = renderer::Renderer::create(640, 480, 4, *backend);

#include <string_view>

#include "dqanim/common/result.hpp"

namespace dqanim::renderer {

/// Which offscreen GL implementation to use (`--gl osmesa|egl`; auto when not given).
enum class GlBackend {
  kAuto,    ///< OSMesa if it can be created, else EGL
  kOsmesa,  ///< libOSMesa, core profile 3.3
  kEgl,     ///< libEGL, surfaceless or pbuffer
};

/// Which copy of the GL library a context runs on.
enum class GlLibrary {
  /// The process's one copy, shared by every context (the usual dlopen()).
  kShared,
  /// A private copy loaded into a new link namespace (glibc's dlmopen()). llvmpipe rasterizes
  /// the frames of all contexts of one library copy one after the other (a lock around its
  /// rasterizer); contexts on private copies rasterize at the same time. Costs one more copy of
  /// Mesa and LLVM in memory (their code pages are shared with the other copies). Every private
  /// context takes a new link namespace that stays loaded (glibc has 16 per process); creation
  /// fails when they are used up. OSMesa only: glvnd's libEGL crashed under dlmopen(), so an EGL
  /// context on a private copy is refused with an error.
  kPrivate,
};

/// "auto", "osmesa" or "egl".
std::string_view toString(GlBackend backend);

/// Parses "auto", "osmesa" or "egl" (as given to `--gl`); any other text is an error naming the
/// accepted values.
Result<GlBackend> parseGlBackend(std::string_view text);

}  // namespace dqanim::renderer
