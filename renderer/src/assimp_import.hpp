#pragma once
/// \file
/// assimp in this process: the file read with the post-processing loadMesh() documents
/// (mesh_loader.hpp's file comment) and its node hierarchy flattened into one Mesh.
///
/// The flattening walks the hierarchy with an explicit stack in the order a recursive walk would
/// (each node's meshes, then its children in order), so a file with 10,000 or more nested nodes
/// cannot overflow the stack here. (assimp's own importers and post-processing steps recurse: in
/// this process such a file can still crash inside assimp; the isolated import turns that into
/// an error.)

#include <filesystem>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/mesh.hpp"

namespace dqanim::renderer {

/// Imports `path` with assimp and flattens it (the mesh's name left empty), through the assimp
/// module (assimp_module.hpp), loaded on the first call; "dqanim's mesh importer … could not be
/// loaded: …" when it is not found. Errors are the reason
/// alone: assimp's error text, "the file holds no complete scene", "there was not enough memory".
/// No checks of the file nor of the values (mesh_file_check.hpp, validateMesh()).
Result<Mesh> importWithAssimp(const std::filesystem::path& path);

/// The same in this very process: the module's own implementation (assimp_import.cpp).
Result<Mesh> importWithAssimpHere(const std::filesystem::path& path);

}  // namespace dqanim::renderer
