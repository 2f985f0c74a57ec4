// The GL side of a scene: renderer or pool, and the bodies' meshes (see scene_gl.hpp).
#include "dqanim/preview/scene_gl.hpp"

#include <utility>

namespace dqanim::preview {
namespace {

/// A mesh error as the caller's input error (see the file comment of scene_gl.hpp).
Error badMesh(const Error& error) { return Error{error.message, ErrorKind::kBadInput}; }

/// A renderer error as a failure while running.
Error noGl(const Error& error) { return Error{error.message, ErrorKind::kFailure}; }

}  // namespace

Result<SceneGl> createSceneGl(const scene::Scene& scene, renderer::GlBackend backend,
                              const renderer::MeshImportOptions& import) {
  auto built = buildBodyMeshes(scene, import);
  if (!built) return badMesh(built.error());
  const scene::OutputSettings& out = scene.output;
  auto renderer = renderer::Renderer::create(out.width, out.height, out.samples, backend);
  if (!renderer) return noGl(renderer.error());
  auto meshes = uploadSceneMeshes(
      [&](const renderer::Mesh& mesh) { return renderer->addMesh(mesh); }, *built);
  if (!meshes) return badMesh(meshes.error());
  return SceneGl{std::move(*renderer), std::move(*meshes)};
}

Result<ScenePool> createScenePool(const scene::Scene& scene, ScenePoolOptions options) {
  auto built = buildBodyMeshes(scene, options.mesh_import);
  if (!built) return badMesh(built.error());
  const scene::OutputSettings& out = scene.output;
  renderer::RenderPoolOptions pool_options;
  pool_options.width = out.width;
  pool_options.height = out.height;
  pool_options.samples = out.samples;
  pool_options.backend = options.backend;
  pool_options.antialiasing = options.antialiasing;
  pool_options.renderers = options.renderers;
  pool_options.after_render = std::move(options.after_render);
  auto pool = renderer::RenderPool::create(pool_options);
  if (!pool) return noGl(pool.error());
  auto meshes =
      uploadSceneMeshes([&](const renderer::Mesh& mesh) { return pool->addMesh(mesh); }, *built);
  if (!meshes) return badMesh(meshes.error());
  return ScenePool{std::move(*pool), std::move(*meshes)};
}

}  // namespace dqanim::preview
