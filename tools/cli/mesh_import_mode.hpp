#pragma once
/// \file
/// Mesh files are imported in a child process: `dqanim __import-mesh FILE`, a hidden mode of the
/// binary itself (not a subcommand: it is handled before the command line is parsed and appears
/// in no help text). The renderer runs it under memory and time limits and reads the mesh back
/// (renderer/mesh_loader.hpp), so that no mesh file can crash, hang or exhaust `dqanim`.

#include "dqanim/renderer/mesh_loader.hpp"

namespace dqanim::cli {

/// argv[1] of the hidden import mode.
inline constexpr const char* kMeshImportMode = "__import-mesh";

/// The import options of every command that loads meshes: isolated, the helper being this very
/// executable (/proc/self/exe) in kMeshImportMode, with the renderer's default limits. Only for a
/// program whose main() is cli::run(), which answers that mode.
renderer::MeshImportOptions isolatedMeshImport();

}  // namespace dqanim::cli
