// Render pools shared by scenes drawn in turn (see render_pool_cache.hpp).
#include "dqanim/preview/render_pool_cache.hpp"

namespace dqanim::preview {

Result<std::shared_ptr<renderer::RenderPool>> RenderPoolCache::poolFor(
    const scene::OutputSettings& out) {
  const Key k = key(out);
  if (auto it = pools_.find(k); it != pools_.end()) return it->second;
  renderer::RenderPoolOptions options;
  options.width = out.width;
  options.height = out.height;
  options.samples = out.samples;
  options.backend = backend_;
  options.antialiasing = antialiasing_;
  options.renderers = renderers_;
  options.frames = frames_[k];
  auto pool = renderer::RenderPool::create(options);
  if (!pool) return Error{pool.error().message, ErrorKind::kFailure};
  auto shared = std::make_shared<renderer::RenderPool>(std::move(*pool));
  pools_.emplace(k, shared);
  return shared;
}

}  // namespace dqanim::preview
