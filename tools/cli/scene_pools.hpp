#pragma once
/// \file
/// Render pools shared by the scenes of one command (`dqanim render A.json B.json`, `dqanim golden
/// check`): one pool per image size and sample count, made on first use and kept, so that the GL
/// library, the contexts and the compiled programs are made once for all the scenes.

#include <map>
#include <memory>
#include <tuple>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/gl_backend.hpp"
#include "dqanim/renderer/render_pool.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::cli {

class ScenePools {
 public:
  /// `jobs` as `dqanim render -j` (0: as many as the frames can use).
  ScenePools(int jobs, renderer::GlBackend backend,
             renderer::Antialiasing antialiasing = renderer::Antialiasing::kSupersample)
      : jobs_(jobs), backend_(backend), antialiasing_(antialiasing) {}
  /// Announces `frames` more frames of this size (before its pool is made: the renderer count).
  void expectFrames(const scene::OutputSettings& out, int frames) { frames_[key(out)] += frames; }
  /// The pool for this size and sample count. Errors (ErrorKind::kFailure): no GL.
  Result<std::shared_ptr<renderer::RenderPool>> poolFor(const scene::OutputSettings& out);

 private:
  using Key = std::tuple<int, int, int>;  // width, height, samples
  static Key key(const scene::OutputSettings& out) { return {out.width, out.height, out.samples}; }
  std::map<Key, int> frames_;
  std::map<Key, std::shared_ptr<renderer::RenderPool>> pools_;
  int jobs_;
  renderer::GlBackend backend_;
  renderer::Antialiasing antialiasing_;
};

}  // namespace dqanim::cli
