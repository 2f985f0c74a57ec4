#pragma once
/// \file
/// Loading meshes from files with assimp: OBJ (with MTL colours), STL, PLY, glTF 2 (.gltf with
/// embedded or side buffers, and binary .glb), and whatever else assimp reads — without letting a
/// hostile or broken file take the process down.
///
/// The node hierarchy is flattened: every mesh of every node is transformed by the node's
/// accumulated transform into the file's root frame (normals by the inverse transpose), so the
/// result is one Mesh in the file's frame. Each assimp mesh keeps its material's diffuse colour (or
/// glTF base colour) as per-vertex colour, or its own vertex colours where it has them. Normals are
/// generated where the file has none: smooth across edges whose faces meet at less than 45°, hard
/// (duplicated vertices) across sharper edges. Polygons are triangulated; points and lines are
/// dropped. Units and axes are the file's own (no scaling, no axis swap).
///
/// Robustness (docs/robustness.md, "Mesh import"), in three layers:
/// 1. Checks in this process before any importer opens the file, cheap and with exact messages:
///    the file and every file it references that can be found cheaply (OBJ material libraries and
///    their textures, glTF buffers and images) must be regular files, opened without blocking (a
///    FIFO hung assimp); the file must not be empty nor larger than kMaxMeshFileBytes; a PLY or
///    OFF file must hold what its header declares, at most kMaxDeclaredMeshElements of each
///    element (assimp allocates for the declared counts first, loops on a PLY header without
///    `end_header`, aborts on a PLY face without indices).
/// 2. With MeshImportOptions::helper_executable set, assimp runs in a child process under an
///    address-space limit, a CPU-time limit and a wall-clock deadline, and sends back the flattened
///    mesh; a crash (a stack overflow on 10,000 nested glTF nodes, a segfault, an assertion), a
///    hang or running out of memory in the importer becomes an error naming the file. Without it
///    (the default, for library users with trusted files) assimp runs in this process: layers 1
///    and 3 still apply, but a crash inside assimp crashes the process.
/// 3. The mesh is validated whichever way it came (validateMesh(): indices in range, every value
///    finite, coordinates within ±kMaxMeshCoordinate) and must hold a triangle.
///
/// Every error reads "FILE: could not be imported: REASON", FILE being `path` as given.
///
/// Example:
///
///     auto mesh = renderer::loadMesh("assets/tetrahedron.obj");  // Result<Mesh>, never a crash
///     if (!mesh) return mesh.error();
///     auto handle = renderer.addMesh(*mesh);

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/policy/policy.hpp"
#include "dqanim/renderer/mesh.hpp"

namespace dqanim::renderer {

/// The largest mesh file opened (1 GiB): the resource policy's `mesh_file_bytes`
/// (dqanim/policy/policy.hpp, with its reason). A binary STL of that size has 21 million
/// triangles; assimp needed about 25 bytes of address space per byte of a binary STL (measured),
/// so a larger file cannot import within the default memory limit anyway, and the checks' pass
/// over the file stays under a few seconds.
inline constexpr std::uint64_t kMaxMeshFileBytes =
    policy::defaultLimit(policy::Limit::kMeshFileBytes);

/// The most elements (vertices, faces, …) one element of a PLY header, or one count of an OFF
/// header, may declare: 50 million. assimp allocates for the declared count before reading, at
/// dozens of bytes per vertex, so 50 million vertices already exceed the default 4 GiB memory
/// limit; a file declaring more cannot be imported and is refused before anything is allocated.
/// The resource policy's `mesh_elements`.
inline constexpr std::uint64_t kMaxDeclaredMeshElements =
    policy::defaultLimit(policy::Limit::kMeshElements);

/// The default address-space limit (RLIMIT_AS) of an isolated import: 4 GiB, or less when the
/// process already has a lower hard limit (`ulimit -v`), which the child inherits. A
/// 2-million-triangle binary STL (100 MB, shared vertices) peaked at 2.5 GB of address space in
/// assimp (1.2 GB resident; measured), so 2 GiB was too little for it; the same triangle count
/// without shared vertices needs more than 4 GB and is refused with this limit in the message.
/// Files that only declare huge counts never get this far (kMaxDeclaredMeshElements). The limit
/// is per process: the render pool's memory is not counted against it.
inline constexpr std::uint64_t kDefaultImportMemoryLimitBytes = std::uint64_t{4} << 30;

/// The default wall-clock limit of an isolated import for a file of `file_bytes` bytes:
/// 20 s + 1 s per MiB. assimp imported the 100 MB STL above in 19 s on two shared cores
/// (about 5 MiB/s, the slowest format measured), so a file gets at least 5× its expected time;
/// a small file still importing after 20 s is hanging (the example meshes take milliseconds).
double defaultImportTimeLimitSeconds(std::uint64_t file_bytes);

/// How loadMesh() runs the importer.
struct MeshImportOptions {
  /// The program that imports in a child process, started as `helper_executable helper_args…
  /// FILE` with stdin and stderr on /dev/null and stdout a pipe; it must answer as
  /// serveMeshImport() does (the `dqanim` binary does so for `dqanim __import-mesh FILE`). Empty:
  /// assimp runs in this process.
  std::filesystem::path helper_executable;
  std::vector<std::string> helper_args;
  /// The child's address-space limit (not applied in AddressSanitizer builds, whose shadow memory
  /// needs terabytes of address space).
  std::uint64_t memory_limit_bytes = kDefaultImportMemoryLimitBytes;
  /// The child's wall-clock limit in seconds (its CPU-time limit is one second more);
  /// 0: defaultImportTimeLimitSeconds() of the file's size.
  double time_limit_s = 0;
};

/// Loads the mesh file at `path` (see the file comment).
///
/// Errors, "PATH: could not be imported: REASON": the file does not exist, is a symbolic link loop,
/// is not a regular file, cannot be opened, is empty or too large; a file it references is not a
/// regular file; its PLY/OFF structure contradicts its header; assimp cannot parse it (assimp's
/// reason); the importer crashed (with the signal), ran out of its memory limit or took longer
/// than its time limit (isolated import only); a value is not finite or out of range; it holds no
/// triangles.
Result<Mesh> loadMesh(const std::filesystem::path& path, const MeshImportOptions& options = {});

/// The exit status of serveMeshImport() when an allocation failed (the memory limit was reached).
inline constexpr int kMeshImportOutOfMemoryExit = 3;

/// The child's side of an isolated import: imports `path` in this process (the checks and assimp,
/// as loadMesh() without a helper) and writes the answer — the mesh, or the reason it was refused —
/// to standard output in the format of renderer/src/mesh_transfer.hpp. Nothing else reaches
/// standard output meanwhile (it points at /dev/null while assimp runs). Returns the exit status:
/// 0 once the answer is written, 1 when it cannot be; kMeshImportOutOfMemoryExit (without an
/// answer) as soon as an allocation fails. For a program's main(): `dqanim __import-mesh FILE`.
int serveMeshImport(const std::filesystem::path& path);

}  // namespace dqanim::renderer
