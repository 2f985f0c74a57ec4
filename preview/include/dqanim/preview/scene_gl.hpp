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
///
/// Example:
///
///     auto gl = preview::createSceneGl(scene);  // the renderer, with every body's mesh uploaded
///     if (!gl) return gl.error();                // ErrorKind: a bad mesh, or no GL context

#include <functional>
#include <memory>

#include "dqanim/common/result.hpp"
#include "dqanim/preview/scene_meshes.hpp"
#include "dqanim/renderer/render_pool.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::preview {

/// A renderer of the scene's size, samples and `backend`, with every body's mesh uploaded.
struct SceneGl {
  renderer::Renderer renderer;
  BodyMeshHandles meshes;
};

/// Builds the bodies' meshes (buildSceneMeshes() with `import`), then creates the renderer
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
  /// The frames the pool will draw (renderer::RenderPoolOptions::frames; 0: not known).
  int frames = 0;
  /// A pool to upload to instead of making one (several scenes drawn by one pool: `dqanim golden
  /// check`); it must draw the scene's size and samples. backend, antialiasing, renderers,
  /// after_render and frames are then unused.
  std::shared_ptr<renderer::RenderPool> pool;
  /// The bodies' meshes built already (buildSceneMeshes() of this scene), so that mesh files are
  /// imported once for several pools (SceneRenderer); empty: built here with mesh_import.
  std::shared_ptr<const SceneMeshes> meshes;
};

/// Where createScenePool() spent its time (seconds, wall clock).
struct ScenePoolTimings {
  double meshes_s = 0.0;  ///< building the bodies' meshes (importing mesh files)
  double pool_s = 0.0;    ///< renderer::RenderPool::create(): until its first renderer was ready
  double upload_s = 0.0;  ///< uploading the meshes
};

/// A pool of renderers (renderer/render_pool.hpp) with every body's mesh uploaded to each.
struct ScenePool {
  std::shared_ptr<renderer::RenderPool> pool;  ///< made for the scene, or the one it was given
  BodyMeshHandles meshes;
  ScenePoolTimings timings;
};

/// As createSceneGl(), with a renderer::RenderPool made by `options` (or options.pool). Errors:
/// see the file comment; a given pool of another size or sample count is ErrorKind::kFailure.
Result<ScenePool> createScenePool(const scene::Scene& scene, ScenePoolOptions options = {});

}  // namespace dqanim::preview
