// The checks around tinygltf: JSON depth and the files URIs name (gltf_files.hpp).
#include "gltf_files.hpp"

#include <sys/stat.h>

#include <cstring>

#include "dqanim/common/message_text.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/common/regular_file.hpp"
#include "dqanim/scene/json_document.hpp"

namespace dqanim::scene::detail {

namespace {

/// GLB 2.0: a 12-byte header (magic "glTF", version, length), then chunks of (length, type,
/// data); the first is the JSON chunk.
constexpr std::size_t kGlbHeaderBytes = 12;
constexpr std::size_t kGlbChunkHeaderBytes = 8;

std::uint32_t littleEndian32(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + k])) << (8 * k);
  }
  return v;
}

std::string tooDeep(std::string_view where) {
  return "the JSON nests deeper than " + std::to_string(kMaxGltfJsonDepth) + " levels (" +
         std::string(where) + ")";
}

}  // namespace

Result<std::string_view> glbJsonChunk(std::string_view bytes) {
  if (bytes.size() < kGlbHeaderBytes + kGlbChunkHeaderBytes) {
    return Error{"the GLB file is shorter than its " +
                 std::to_string(kGlbHeaderBytes + kGlbChunkHeaderBytes) + "-byte header"};
  }
  const std::uint64_t length = littleEndian32(bytes, 8);
  if (length > bytes.size()) {
    return Error{"the GLB header says " + std::to_string(length) + " bytes, the file has " +
                 std::to_string(bytes.size())};
  }
  // The JSON chunk, then the BIN chunk if there is one: each an 8-byte header (data length,
  // type) and its data, within the GLB's length. Sums in 64 bits: a length is up to 2^32 − 1.
  std::uint64_t at = kGlbHeaderBytes;
  std::string_view json;
  for (const char* chunk : {"JSON", "BIN"}) {
    if (at == length && json.data() != nullptr) break;  // no BIN chunk
    if (at + kGlbChunkHeaderBytes > length) {
      return Error{"the GLB's " + std::string(chunk) + " chunk header at byte " +
                   std::to_string(at) + " runs past the GLB's end at byte " +
                   std::to_string(length)};
    }
    const std::uint64_t data = littleEndian32(bytes, static_cast<std::size_t>(at));
    const std::uint64_t end = at + kGlbChunkHeaderBytes + data;
    if (end > length) {
      return Error{"the GLB's " + std::string(chunk) + " chunk (at byte " + std::to_string(at) +
                   ", " + std::to_string(data) + " bytes of data) ends at byte " +
                   std::to_string(end) + ", after the GLB's end at byte " + std::to_string(length)};
    }
    if (json.data() == nullptr) {
      json = bytes.substr(static_cast<std::size_t>(at + kGlbChunkHeaderBytes),
                          static_cast<std::size_t>(data));
    }
    at = end;
  }
  return json;
}

Result<void> checkGltfJsonDepth(std::string_view bytes) {
  const bool glb = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  if (!glb) {
    const std::size_t at = findJsonNestingBeyond(bytes, kMaxGltfJsonDepth);
    if (at == std::string_view::npos) return {};
    const TextPosition position = textPosition(bytes, at);
    return Error{tooDeep("line " + std::to_string(position.line) + ", column " +
                         std::to_string(position.column))};
  }
  if (bytes.size() < kGlbHeaderBytes + kGlbChunkHeaderBytes) return {};  // tinygltf refuses it
  const std::size_t length = littleEndian32(bytes, kGlbHeaderBytes);
  const std::string_view json =
      bytes.substr(kGlbHeaderBytes + kGlbChunkHeaderBytes).substr(0, length);
  const std::size_t at = findJsonNestingBeyond(json, kMaxGltfJsonDepth);
  if (at == std::string_view::npos) return {};
  return Error{tooDeep("byte " + std::to_string(at) + " of the JSON chunk")};
}

tinygltf::FsCallbacks GltfFileAccess::callbacks() {
  tinygltf::FsCallbacks fs{};
  fs.FileExists = &GltfFileAccess::exists;
  fs.ExpandFilePath = &GltfFileAccess::expand;
  fs.ReadWholeFile = &GltfFileAccess::read;
  fs.WriteWholeFile = &GltfFileAccess::write;
  fs.user_data = this;
  return fs;
}

bool GltfFileAccess::exists(const std::string& path, void*) {
  // lstat(): finds a FIFO, a device or a link loop without opening it; read() then says what it
  // is instead of tinygltf's "file not found".
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0;
}

std::string GltfFileAccess::expand(const std::string& path, void*) {
  return path;  // a URI is a relative path, never a shell word (no ~ nor $VARIABLES)
}

void GltfFileAccess::refuse(const std::string& path, const std::string& reason) {
  if (problem_) return;
  const std::filesystem::path full(path);
  std::string uri = full.lexically_relative(base_dir_).string();
  if (uri.empty() || uri.rfind("..", 0) == 0) uri = full.filename().string();
  problem_ =
      "it references " + quotedName(uri) + " (" + sanitizeForMessage(path) + "), which " + reason;
}

bool GltfFileAccess::read(std::vector<unsigned char>* out, std::string* err,
                          const std::string& path, void* self) {
  auto& access = *static_cast<GltfFileAccess*>(self);
  const auto fail = [&](const std::string& reason) {
    access.refuse(path, reason);
    if (err != nullptr) *err += reason;
    return false;
  };
  Result<RegularFile> file = openRegularFile(path);
  if (!file) return fail(file.error().message);
  const std::uint64_t total = access.used_bytes_ + file->size;
  if (total > access.max_bytes_) {
    return fail("is " + std::to_string(file->size) + " bytes: " +
                policy::limitExceeded(policy::Limit::kGltfBytes, total, access.max_bytes_,
                                      "with the glTF file and the files before it "
                                      "that"));
  }
  Result<std::string> bytes = readDescriptorBounded(
      file->fd.get(), access.max_bytes_ - access.used_bytes_, path, "a glTF file's buffers");
  if (!bytes) {
    // Its messages start with "PATH: ", which the sentence already names.
    const std::string& message = bytes.error().message;
    return fail(message.rfind(path + ": ", 0) == 0 ? message.substr(path.size() + 2) : message);
  }
  access.used_bytes_ += bytes->size();
  out->assign(bytes->begin(), bytes->end());
  return true;
}

bool GltfFileAccess::write(std::string* err, const std::string&, const std::vector<unsigned char>&,
                           void*) {
  if (err != nullptr) *err += "the glTF reader writes no files";
  return false;
}

}  // namespace dqanim::scene::detail
