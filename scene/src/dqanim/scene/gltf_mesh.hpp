#pragma once
/// \file
/// The mesh of one node of a glTF 2.0 file, in the node's own frame: what a body whose motion is
/// the node's ("type": "gltf") draws, `"mesh": {"file": "robot.glb", "node": "arm"}`
/// (docs/gltf.md). The whole-file import of renderer/mesh_loader.hpp flattens every node into the
/// file's root frame instead, which a node's world pose would then move a second time.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::scene {

/// Triangles in the node's frame (the node's own T·R·S not applied: the motion carries it).
struct GltfNodeMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  ///< unit, one per position
  /// One per position, sRGB in [0, 1]: the primitive's material baseColorFactor (glTF's linear
  /// RGB turned into sRGB, the renderer's colours); empty when no primitive has a material.
  std::vector<Eigen::Vector3f> colours;
  std::vector<std::uint32_t> indices;  ///< three per triangle
};

/// Reads the meshes of the node named `node` of the glTF file at `path` (within `policy`:
/// loadGltfModel()'s `gltf_bytes` and `gltf_json_bytes`, and at most `gltf_mesh_elements`
/// vertices and indices, judged from the accessors' counts before any is read):
/// every TRIANGLES primitive of its mesh (other modes are skipped), POSITION and NORMAL (normals
/// computed from the faces, area-weighted, where the file has none), indices of unsigned bytes,
/// shorts or ints (or none: consecutive vertices). Errors: the file's (see loadGltfModel()), no
/// such node or several of that name, "node 3 \"arm\" has no mesh", an accessor out of its
/// buffer, an index beyond the vertices, no triangles.
Result<GltfNodeMesh> readGltfNodeMesh(const std::filesystem::path& path, const std::string& node,
                                      const policy::Policy& policy = {});

/// The meshes of several nodes of one file, the file read once (the bodies of a scene that draw
/// nodes of one file): the file's error, or one result per name of `nodes`, in their order.
Result<std::vector<Result<GltfNodeMesh>>> readGltfNodeMeshes(const std::filesystem::path& path,
                                                             const std::vector<std::string>& nodes,
                                                             const policy::Policy& policy = {});

}  // namespace dqanim::scene
