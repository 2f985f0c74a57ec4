// The files a scene reads (see scene_inputs.hpp).
#include "dqanim/scene/scene_inputs.hpp"

#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <nlohmann/json.hpp>
#include <optional>
#include <variant>

#include "dqanim/common/regular_file.hpp"
#include "dqanim/scene/json_document.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace dqanim::scene {

namespace fs = std::filesystem;

namespace {

/// The most bytes of glTF JSON read to find the URIs: a scene file's limit. A .gltf larger than
/// that embeds its buffers (data: URIs, which name no file) or is refused by its reader.
constexpr std::uint64_t kMaxGltfJsonBytes = kMaxSceneFileBytes;
/// The same nesting bound as the glTF reader's (gltf_files.hpp); nlohmann's parser does not
/// recurse, but a document nested this deep is no glTF its reader takes anyway.
constexpr std::size_t kMaxGltfJsonDepth = 128;

std::uint32_t littleEndian32(const unsigned char* bytes) {
  return static_cast<std::uint32_t>(bytes[0]) | static_cast<std::uint32_t>(bytes[1]) << 8 |
         static_cast<std::uint32_t>(bytes[2]) << 16 | static_cast<std::uint32_t>(bytes[3]) << 24;
}

/// `count` bytes of `file` from `offset`, or nothing when they are not all there.
std::optional<std::string> readAt(const RegularFile& file, std::uint64_t offset,
                                  std::uint64_t count) {
  if (offset > file.size || count > file.size - offset) return std::nullopt;
  std::string bytes(count, '\0');
  std::uint64_t done = 0;
  while (done < count) {
    const ssize_t got = ::pread(file.fd.get(), bytes.data() + done, count - done,
                                static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return std::nullopt;
    done += static_cast<std::uint64_t>(got);
  }
  return bytes;
}

/// The JSON of a glTF file: a .gltf's whole text, a GLB's first chunk (12-byte header, then the
/// chunk's length and type), without reading its binary chunk.
std::optional<std::string> gltfJson(const fs::path& path) {
  auto file = openRegularFile(path);
  if (!file) return std::nullopt;
  const std::optional<std::string> head = readAt(*file, 0, 20);
  if (head && head->compare(0, 4, "glTF") == 0) {
    const auto length = littleEndian32(reinterpret_cast<const unsigned char*>(head->data()) + 12);
    if (length > kMaxGltfJsonBytes) return std::nullopt;
    return readAt(*file, 20, length);
  }
  if (file->size > kMaxGltfJsonBytes) return std::nullopt;
  return readAt(*file, 0, file->size);
}

/// A URI's %XX escapes decoded (glTF URIs are RFC 3986 references: "my%20mesh.bin").
std::string percentDecoded(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    const auto hex = [](char c) {
      return std::isdigit(static_cast<unsigned char>(c)) ? c - '0'
             : (c >= 'a' && c <= 'f')                    ? c - 'a' + 10
             : (c >= 'A' && c <= 'F')                    ? c - 'A' + 10
                                                         : -1;
    };
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out += static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

/// The files the buffers' and images' URIs of the glTF file `path` name (resolved against its
/// folder), each as "a buffer of WHAT" / "an image of WHAT"; none when the file cannot be read.
void addGltfUriFiles(const fs::path& path, const std::string& what,
                     std::vector<InputFile>& inputs) {
  const std::optional<std::string> text = gltfJson(path);
  if (!text || findJsonNestingBeyond(*text, kMaxGltfJsonDepth) != std::string_view::npos) return;
  const nlohmann::json root = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (!root.is_object()) return;
  for (const auto& [key, noun] :
       {std::pair{"buffers", "a buffer of "}, {"images", "an image of "}}) {
    const auto list = root.find(key);
    if (list == root.end() || !list->is_array()) continue;
    for (const nlohmann::json& item : *list) {
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string& uri = item["uri"].get_ref<const std::string&>();
      if (uri.empty() || uri.rfind("data:", 0) == 0) continue;
      inputs.push_back({path.parent_path() / percentDecoded(uri), noun + what});
    }
  }
}

bool isGltf(const fs::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".gltf" || extension == ".glb";
}

/// The files of one motion: a trajectory file, or a glTF file and what its URIs name.
void addMotionFiles(const MotionSpec& motion, const std::string& where,
                    std::vector<InputFile>& inputs) {
  if (const auto* gltf = std::get_if<GltfSpec>(&motion)) {
    const std::string what = "the glTF file of " + where;
    inputs.push_back({gltf->file, what});
    addGltfUriFiles(gltf->file, what, inputs);
  } else if (const auto* keys = std::get_if<KeyframesSpec>(&motion); keys && !keys->file.empty()) {
    inputs.push_back({keys->file, "the trajectory file of " + where});
  }
}

}  // namespace

std::vector<InputFile> sceneInputFiles(const Scene& scene, const fs::path& scene_file) {
  std::vector<InputFile> inputs;
  if (!scene_file.empty()) inputs.push_back({scene_file, "the scene file"});
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const std::string body = "/bodies/" + std::to_string(i);
    if (const auto* file = std::get_if<FileMesh>(&scene.bodies[i].mesh)) {
      const std::string what = "the mesh file of " + body;
      inputs.push_back({file->path, what});
      if (isGltf(file->path)) addGltfUriFiles(file->path, what, inputs);
    }
    if (const auto* visuals = std::get_if<UrdfVisualsMesh>(&scene.bodies[i].mesh)) {
      for (const UrdfVisual& visual : visuals->visuals) {
        if (const auto* file = std::get_if<FileMesh>(&visual.shape)) {
          inputs.push_back(
              {file->path, "a visual mesh of robot link '" + scene.bodies[i].name + "'"});
        }
      }
    }
    addMotionFiles(scene.bodies[i].motion, body + "/motion", inputs);
  }
  for (const RobotSpec& robot : scene.robots) {
    inputs.push_back({robot.urdf, "the URDF file of robot '" + robot.name + "'"});
  }
  if (scene.camera.motion) addMotionFiles(*scene.camera.motion, "/camera/motion", inputs);
  return inputs;
}

}  // namespace dqanim::scene
