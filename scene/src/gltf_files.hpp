#pragma once
// What the glTF loader (loadGltfModel(), gltf_reader.cpp) checks before and around tinygltf, so
// that a hostile file is refused instead of crashing or hanging the process: the JSON's nesting
// depth, and every file a URI names. Private to the scene library.
//
// Why checks in front of tinygltf, and not tinygltf in a child process as assimp runs for meshes:
// the glTF reader runs while a scene is parsed (every "gltf" motion) and in the libraries'
// in-process paths, where a child would cost about 20–30 ms a file (what the isolated mesh import
// measures) against the check's ~1 ms per MB of JSON; and tinygltf's hazards are few and known,
// unlike assimp's dozens of importers: its only recursion is the conversion of JSON values
// (bounded here by the depth), it opens a file a URI names with fopen() and std::ifstream (here:
// through openRegularFile() and a bounded read), and its accessors are checked by
// gltfAccessorView() before any byte is read.
#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "dqanim/common/result.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::scene::detail {

/// The JSON chunk of a GLB file (`bytes` starting with "glTF"), after checking the container's
/// lengths before tinygltf sees them: the 12-byte header's length at most the file's size (the
/// bytes beyond it are not part of the GLB), and the JSON chunk and the BIN chunk after it (the
/// two chunks tinygltf reads) each with its 8-byte header and data within that length.
/// tinygltf's own check of the BIN chunk leaves out its 8-byte header, so a BIN chunk claiming 8
/// bytes past the end was read from beyond the file. Errors: "the GLB header says 92 bytes, the
/// file has 84", "the GLB's BIN chunk (at byte 60, 32 bytes of data) ends at byte 100, after the
/// GLB's end at byte 92", "the GLB file is shorter than its 20-byte header".
Result<std::string_view> glbJsonChunk(std::string_view bytes);

/// Deepest nesting of JSON arrays and objects in a glTF file. glTF's own schema nests at most
/// about 8 levels (/meshes/0/primitives/0/targets/0/POSITION is 6; an extension adds a few), so
/// 128 leaves room for "extras" and "extensions" while tinygltf's recursive conversion of such a
/// value stays a few tens of KB of stack; 10^5 levels overflowed the 8 MiB main stack.
inline constexpr std::size_t kMaxGltfJsonDepth = 128;

/// Refuses a glTF file (its bytes, .gltf or .glb) whose JSON nests deeper than
/// kMaxGltfJsonDepth: "the JSON nests deeper than 128 levels (line L, column C)", or for a GLB
/// "(byte N of the JSON chunk)". A GLB's JSON chunk is the first chunk after the 12-byte header;
/// a malformed header is left for tinygltf to refuse, and a chunk claiming more bytes than the
/// file has is scanned to the file's end.
Result<void> checkGltfJsonDepth(std::string_view bytes);

/// tinygltf's file access for the files a glTF file's URIs name (external buffers and images):
/// a file is found with lstat() (tinygltf's own test fopen()s it, which blocks on a FIFO), opened
/// with openRegularFile() (never blocking; only regular files, as the mesh import's check) and
/// read whole when it fits the budget: the policy's `gltf_bytes` less `used_bytes` (the glTF
/// file's own size) and the files read before it — one budget for the file and all its buffers,
/// judged by each file's size before it is read. The first refusal is kept for the loader's
/// message, in the mesh import's words: "it references \"fifo.bin\" (DIR/fifo.bin), which is not
/// a regular file (it is a FIFO)", "…, which is 2684354560 bytes: with the glTF file and the
/// buffers before it that is 2684355000 bytes, above the limit of 1073741824 (gltf_bytes); …".
class GltfFileAccess {
 public:
  GltfFileAccess(std::filesystem::path base_dir, const policy::Policy& policy,
                 std::uint64_t used_bytes)
      : base_dir_(std::move(base_dir)),
        max_bytes_(policy.get(policy::Limit::kGltfBytes)),
        used_bytes_(used_bytes) {}
  GltfFileAccess(const GltfFileAccess&) = delete;
  GltfFileAccess& operator=(const GltfFileAccess&) = delete;

  /// The callbacks to give tinygltf::TinyGLTF::SetFsCallbacks(); they point at this object.
  tinygltf::FsCallbacks callbacks();
  /// The first file refused, as a sentence ("it references …"), if any.
  const std::optional<std::string>& problem() const { return problem_; }

 private:
  static bool exists(const std::string& path, void* self);
  static std::string expand(const std::string& path, void* self);
  static bool read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* self);
  static bool write(std::string* err, const std::string& path,
                    const std::vector<unsigned char>& contents, void* self);
  void refuse(const std::string& path, const std::string& reason);

  std::filesystem::path base_dir_;
  std::uint64_t max_bytes_;
  std::uint64_t used_bytes_;
  std::optional<std::string> problem_;
};

}  // namespace dqanim::scene::detail
