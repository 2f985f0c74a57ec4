#pragma once
/// \file
/// Loading meshes from files with assimp: OBJ (with MTL colours), STL, PLY, glTF 2 (.gltf with
/// embedded or side buffers, and binary .glb), and whatever else assimp reads.
///
/// The node hierarchy is flattened: every mesh of every node is transformed by the node's
/// accumulated transform into the file's root frame (normals by the inverse transpose), so the
/// result is one Mesh in the file's frame. Each assimp mesh keeps its material's diffuse colour (or
/// glTF base colour) as per-vertex colour, or its own vertex colours where it has them. Normals are
/// generated where the file has none: smooth across edges whose faces meet at less than 45°, hard
/// (duplicated vertices) across sharper edges. Polygons are triangulated; points and lines are
/// dropped. Units and axes are the file's own (no scaling, no axis swap).

#include <filesystem>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/mesh.hpp"

namespace dqanim::renderer {

/// Loads the mesh file at `path` (see the file comment).
///
/// The file, and every file it refers to (an OBJ's MTL, a glTF's buffers), is read with
/// readFileBounded() (at most 1 GiB each). Errors, each naming the file: readFileBounded()'s (it
/// cannot be opened, it is a directory or not a regular file, it is too large), it is empty,
/// assimp cannot parse it (with assimp's reason), or it holds no triangles.
Result<Mesh> loadMesh(const std::filesystem::path& path);

}  // namespace dqanim::renderer
