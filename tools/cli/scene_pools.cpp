// Render pools shared by a command's scenes (see scene_pools.hpp).
#include "cli/scene_pools.hpp"

namespace dqanim::cli {

Result<std::shared_ptr<renderer::RenderPool>> ScenePools::poolFor(
    const scene::OutputSettings& out) {
  const Key k = key(out);
  if (auto it = pools_.find(k); it != pools_.end()) return it->second;
  renderer::RenderPoolOptions options;
  options.width = out.width;
  options.height = out.height;
  options.samples = out.samples;
  options.backend = backend_;
  options.antialiasing = antialiasing_;
  options.renderers = jobs_;
  options.frames = frames_[k];
  auto pool = renderer::RenderPool::create(options);
  if (!pool) return Error{pool.error().message, ErrorKind::kFailure};
  auto shared = std::make_shared<renderer::RenderPool>(std::move(*pool));
  pools_.emplace(k, shared);
  return shared;
}

}  // namespace dqanim::cli
