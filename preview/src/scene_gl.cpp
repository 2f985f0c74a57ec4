// The GL side of a scene: renderer or pool, and the bodies' meshes (see scene_gl.hpp).
#include "dqanim/preview/scene_gl.hpp"

#include <chrono>
#include <utility>

namespace dqanim::preview {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// A mesh error as the caller's input error (see the file comment of scene_gl.hpp).
Error badMesh(const Error& error) { return Error{error.message, ErrorKind::kBadInput}; }

/// A renderer error as a failure while running.
Error noGl(const Error& error) { return Error{error.message, ErrorKind::kFailure}; }

}  // namespace

Result<SceneGl> createSceneGl(const scene::Scene& scene, renderer::GlBackend backend,
                              const renderer::MeshImportOptions& import) {
  auto built = buildSceneMeshes(scene, import);
  if (!built) return badMesh(built.error());
  const scene::OutputSettings& out = scene.output;
  auto renderer = renderer::Renderer::create(out.width, out.height, out.samples, backend);
  if (!renderer) return noGl(renderer.error());
  auto meshes = uploadSceneMeshes(
      [&](const renderer::Mesh& mesh) { return renderer->addMesh(mesh); }, *built);
  if (!meshes) return badMesh(meshes.error());
  return SceneGl{std::move(*renderer), std::move(*meshes)};
}

/// options.pool, or a new pool for the scene; errors are a failure to run (noGl()).
Result<std::shared_ptr<renderer::RenderPool>> poolFor(const scene::Scene& scene,
                                                      ScenePoolOptions& options) {
  const scene::OutputSettings& out = scene.output;
  if (options.pool) {
    const renderer::RenderPool& given = *options.pool;
    if (given.width() != out.width || given.height() != out.height ||
        given.samples() != out.samples) {
      return noGl(Error{"the given render pool draws " + std::to_string(given.width()) + "x" +
                        std::to_string(given.height()) + " at " + std::to_string(given.samples()) +
                        " samples, the scene " + std::to_string(out.width) + "x" +
                        std::to_string(out.height) + " at " + std::to_string(out.samples)});
    }
    return options.pool;
  }
  renderer::RenderPoolOptions pool_options;
  pool_options.width = out.width;
  pool_options.height = out.height;
  pool_options.samples = out.samples;
  pool_options.backend = options.backend;
  pool_options.antialiasing = options.antialiasing;
  pool_options.renderers = options.renderers;
  pool_options.after_render = std::move(options.after_render);
  pool_options.frames = options.frames;
  auto pool = renderer::RenderPool::create(pool_options);
  if (!pool) return noGl(pool.error());
  return std::make_shared<renderer::RenderPool>(std::move(*pool));
}

Result<ScenePool> createScenePool(const scene::Scene& scene, ScenePoolOptions options) {
  ScenePoolTimings timings;
  auto step = Clock::now();
  std::shared_ptr<const SceneMeshes> built = options.meshes;
  if (!built) {
    auto made = buildSceneMeshes(scene, options.mesh_import);
    if (!made) return badMesh(made.error());
    built = std::make_shared<const SceneMeshes>(std::move(*made));
  }
  timings.meshes_s = secondsSince(step);
  step = Clock::now();
  auto pool = poolFor(scene, options);
  if (!pool) return pool.error();
  timings.pool_s = secondsSince(step);
  step = Clock::now();
  auto meshes =
      uploadSceneMeshes([&](const renderer::Mesh& mesh) { return (*pool)->addMesh(mesh); }, *built);
  if (!meshes) return badMesh(meshes.error());
  timings.upload_s = secondsSince(step);
  return ScenePool{std::move(*pool), std::move(*meshes), timings};
}

}  // namespace dqanim::preview
