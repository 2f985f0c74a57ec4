#pragma once
/// \file
/// The checks on a mesh file before any importer opens it (layer 1 of mesh_loader.hpp): a regular
/// file of a usable size, every file it references that can be found cheaply a regular file, and
/// for PLY and OFF a structure that matches the header (mesh_format_check.hpp).

#include <cstdint>
#include <filesystem>

#include "dqanim/common/result.hpp"

namespace dqanim::renderer {

/// Checks the mesh file at `path`; returns its size in bytes. Errors are the reason alone (the
/// caller names the file), e.g. "the file is a symbolic link loop (its path cannot be resolved)",
/// "it references \"fifo.bin\" (/tmp/fifo.bin), which is not a regular file (it is a FIFO)".
///
/// The format is recognised by content where it has a signature (PLY's `ply`, glb's `glTF`) and
/// otherwise by the extension, as assimp does (.off, .obj, .gltf; case-insensitive). References
/// that do not exist are not an error here: assimp decides (a missing MTL is only a warning).
Result<std::uint64_t> checkMeshFile(const std::filesystem::path& path);

}  // namespace dqanim::renderer
