#pragma once
/// \file
/// The GL side of a scene: a renderer (or a pool of renderers) of the scene's output size with
/// the mesh of every body uploaded (scene_meshes.hpp), as the render job and the strobe still
/// need it.
///
/// Errors carry an ErrorKind, because the two ways this fails are answered differently (the CLI
/// exits 2 for one, 1 for the other):
/// - ErrorKind::kBadInput: a body's mesh cannot be built or uploaded. The message starts with the
///   body's JSON pointer ("/bodies/3/mesh: …"), for the caller to prefix with the scene file.
/// - ErrorKind::kFailure: no GL context (or renderer) can be made: Renderer::create()'s message.

#include <functional>

#include "dqanim/common/result.hpp"
#include "dqanim/preview/scene_meshes.hpp"
#include "dqanim/renderer/render_pool.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::preview {

/// A renderer of the scene's size, samples and `backend`, with every body's mesh uploaded.
struct SceneGl {
  renderer::Renderer renderer;
  BodyMeshes meshes;
};

/// Builds the bodies' meshes (buildBodyMeshes() with `import`), then creates the renderer
/// (renderer::Renderer::create() with scene.output's width, height and samples) and uploads them:
/// a bad mesh is refused before any GL starts. Errors: see the file comment.
Result<SceneGl> createSceneGl(const scene::Scene& scene,
                              renderer::GlBackend backend = renderer::GlBackend::kAuto,
                              const renderer::MeshImportOptions& import = {});

/// How createScenePool() sets up its pool (the size and samples are the scene's).
struct ScenePoolOptions {
  renderer::GlBackend backend = renderer::GlBackend::kAuto;
  renderer::Antialiasing antialiasing = renderer::Antialiasing::kSupersample;
  /// Renderers drawing at once; 0 = renderer::defaultRenderPoolSize().
  int renderers = 0;
  /// renderer::RenderPoolOptions::after_render (e.g. PNG encoding on the renderers' threads).
  std::function<Result<void>(renderer::RenderedFrame&)> after_render;
  /// How mesh files are imported (in this process by default; see renderer/mesh_loader.hpp).
  renderer::MeshImportOptions mesh_import;
};

/// A pool of renderers (renderer/render_pool.hpp) with every body's mesh uploaded to each.
struct ScenePool {
  renderer::RenderPool pool;
  BodyMeshes meshes;
};

/// As createSceneGl(), with a renderer::RenderPool made by `options`. Errors: see the file
/// comment.
Result<ScenePool> createScenePool(const scene::Scene& scene, ScenePoolOptions options = {});

}  // namespace dqanim::preview
