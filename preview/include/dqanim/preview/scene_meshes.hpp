#pragma once
/// \file
/// The bodies' meshes: scene MeshSpecs (scene_file.hpp) as renderer Meshes, placed as
/// docs/scene-format.md says (every primitive centred on the body's origin, axial ones along z),
/// and uploaded to a Renderer once per distinct spec.
///
/// Example:
///
///     auto meshes = preview::uploadBodyMeshes(renderer, scene);
///     if (!meshes) return meshes.error();
///     const preview::SceneView view(scene, motion, meshes->handles, meshes->bounds, aspect);

#include <functional>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/draw_list.hpp"
#include "dqanim/renderer/mesh.hpp"
#include "dqanim/renderer/mesh_loader.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::preview {

/// The mesh of a MeshSpec in body coordinates.
///
/// Primitives come from renderer/mesh.hpp and are moved to the scene's placement: cylinders and
/// cones run from z = −height/2 to +height/2 (the renderer's start at z = 0), planes are scaled to
/// their two sizes, arrows get a head of 2.5 × the shaft radius and at most 30% of the length.
/// Files are read with loadMesh() (with `import`: in this process by default, isolated in a child
/// when it names a helper) and scaled by FileMesh::scale. Errors: loadMesh()'s ("FILE: could not
/// be imported: …"), or a mesh that the scale puts out of range ("FILE: scaled by 1e+20, vertex 0
/// (1e+20, 1e+20, 1e+20) is out of range: coordinates must lie within ±1e+18"; validateMesh()).
/// A glTF node's own mesh ("node") is read in this process within `policy` (scene/gltf_mesh.hpp:
/// `gltf_bytes`, `gltf_json_bytes`, `gltf_mesh_elements`).
Result<renderer::Mesh> buildMesh(const scene::MeshSpec& spec,
                                 const renderer::MeshImportOptions& import = {},
                                 const policy::Policy& policy = {});

/// The distinct meshes of a scene's bodies, built but not uploaded.
struct SceneMeshes {
  std::vector<renderer::Mesh> meshes;  ///< one per distinct spec, in order of first use
  std::vector<std::size_t> of_body;    ///< of_body[i]: the index in `meshes` of body i's mesh
};

/// Builds the mesh of every body of `scene` (buildMesh() with `import`); bodies with equal specs
/// (the same primitive and sizes, or the same file and scale) share one mesh. Errors name the
/// body: "/bodies/3/mesh: …". The first body whose mesh fails ends it: no mesh is silently left
/// out (a mesh with a NaN vertex used to blank the whole frame). Needs no GL, so that a bad mesh
/// is refused before any renderer starts. The node meshes bodies draw from one glTF file are read
/// with one read of the file.
Result<SceneMeshes> buildSceneMeshes(const scene::Scene& scene,
                                     const renderer::MeshImportOptions& import = {},
                                     const policy::Policy& policy = {});

/// What uploadBodyMeshes() gives: the renderer's handle of every body's mesh, in scene order, and
/// the mesh's body-frame bounds (SceneMeshes is the meshes themselves, before the upload).
struct BodyMeshHandles {
  std::vector<renderer::MeshHandle> handles;
  std::vector<renderer::Bounds> bounds;
};

/// Uploads every mesh of `meshes` once with `upload` (e.g. Renderer::addMesh() or
/// RenderPool::addMesh()). Errors name the first body of the mesh that fails: "/bodies/3/mesh: …".
Result<BodyMeshHandles> uploadSceneMeshes(
    const std::function<Result<renderer::MeshHandle>(const renderer::Mesh&)>& upload,
    const SceneMeshes& meshes);

/// buildSceneMeshes() and uploadSceneMeshes() in one.
Result<BodyMeshHandles> uploadBodyMeshes(renderer::Renderer& renderer, const scene::Scene& scene,
                                         const renderer::MeshImportOptions& import = {});
/// As above, uploading with `upload` (e.g. RenderPool::addMesh()).
Result<BodyMeshHandles> uploadBodyMeshes(
    const std::function<Result<renderer::MeshHandle>(const renderer::Mesh&)>& upload,
    const scene::Scene& scene, const renderer::MeshImportOptions& import = {});

}  // namespace dqanim::preview
