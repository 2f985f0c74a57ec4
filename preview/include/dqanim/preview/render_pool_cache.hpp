#pragma once
/// \file
/// Render pools shared by several scenes drawn in turn (`dqanim render a.json b.json`, the golden
/// suite of golden_suite.hpp): one pool per image size and sample count, made on first use and
/// kept, so that the GL library, the contexts and the compiled programs are made once for all
/// the scenes. A SceneRenderer draws on one through FrameFilesOptions::pool.
///
///   RenderPoolCache pools(0, renderer::GlBackend::kAuto);
///   for (auto& r : renderers) pools.expectFrames(r.scene().output, r.frameCount());
///   for (auto& r : renderers) {
///     auto pool = pools.poolFor(r.scene().output);   // made by the first scene of its size
///     r.render({.directory = …, .pool = *pool});
///   }

#include <map>
#include <memory>
#include <tuple>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/gl_backend.hpp"
#include "dqanim/renderer/render_pool.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::preview {

class RenderPoolCache {
 public:
  /// `renderers` per pool, as `dqanim render -j` (0: as many as the announced frames can use,
  /// renderer::usefulRenderers()).
  RenderPoolCache(int renderers, renderer::GlBackend backend,
                  renderer::Antialiasing antialiasing = renderer::Antialiasing::kSupersample)
      : renderers_(renderers), backend_(backend), antialiasing_(antialiasing) {}
  /// Announces `frames` more frames of this size (before its pool is made: the renderer count).
  void expectFrames(const scene::OutputSettings& out, int frames) { frames_[key(out)] += frames; }
  /// The pool for this size and sample count, made on the first call. Errors
  /// (ErrorKind::kFailure): no GL.
  Result<std::shared_ptr<renderer::RenderPool>> poolFor(const scene::OutputSettings& out);

 private:
  using Key = std::tuple<int, int, int>;  // width, height, samples
  static Key key(const scene::OutputSettings& out) { return {out.width, out.height, out.samples}; }
  std::map<Key, int> frames_;
  std::map<Key, std::shared_ptr<renderer::RenderPool>> pools_;
  int renderers_;
  renderer::GlBackend backend_;
  renderer::Antialiasing antialiasing_;
};

}  // namespace dqanim::preview
