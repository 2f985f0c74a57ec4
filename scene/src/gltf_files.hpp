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

namespace dqanim::scene::detail {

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
/// read whole within `max_bytes`. The first refusal is kept for the loader's message, in the mesh
/// import's words: "it references \"fifo.bin\" (DIR/fifo.bin), which is not a regular file (it
/// is a FIFO)".
class GltfFileAccess {
 public:
  GltfFileAccess(std::filesystem::path base_dir, std::uintmax_t max_bytes)
      : base_dir_(std::move(base_dir)), max_bytes_(max_bytes) {}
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
  std::uintmax_t max_bytes_;
  std::optional<std::string> problem_;
};

}  // namespace dqanim::scene::detail
