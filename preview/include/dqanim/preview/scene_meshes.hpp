#pragma once
/// \file
/// The bodies' meshes: scene MeshSpecs (scene_file.hpp) as renderer Meshes, placed as
/// docs/scene-format.md says (every primitive centred on the body's origin, axial ones along z),
/// and uploaded to a Renderer once per distinct spec.

#include <functional>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/frame.hpp"
#include "dqanim/renderer/mesh.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::preview {

/// The mesh of a MeshSpec in body coordinates.
///
/// Primitives come from renderer/mesh.hpp and are moved to the scene's placement: cylinders and
/// cones run from z = −height/2 to +height/2 (the renderer's start at z = 0), planes are scaled to
/// their two sizes, arrows get a head of 2.5 × the shaft radius and at most 30% of the length.
/// Files are read with loadMesh() and scaled by FileMesh::scale. Errors: a file assimp cannot
/// read or without triangles (loadMesh()'s message).
Result<renderer::Mesh> buildMesh(const scene::MeshSpec& spec);

/// The uploaded mesh of every body, in scene order, and its body-frame bounds.
struct BodyMeshes {
  std::vector<renderer::MeshHandle> handles;
  std::vector<renderer::Bounds> bounds;
};

/// Builds and uploads the mesh of every body of `scene` (buildMesh()); bodies with equal specs
/// (the same primitive and sizes, or the same file and scale) share one upload. Errors name the
/// body: "/bodies/3/mesh: …".
Result<BodyMeshes> uploadBodyMeshes(renderer::Renderer& renderer, const scene::Scene& scene);
/// As above, uploading with `upload` (e.g. RenderPool::addMesh()).
Result<BodyMeshes> uploadBodyMeshes(
    const std::function<Result<renderer::MeshHandle>(const renderer::Mesh&)>& upload,
    const scene::Scene& scene);

}  // namespace dqanim::preview
