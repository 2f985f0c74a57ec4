// The checks before a mesh file is imported (see mesh_file_check.hpp).
#include "mesh_file_check.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <string>
#include <vector>

#include "dqanim/common/regular_file.hpp"
#include "dqanim/renderer/mesh_loader.hpp"
#include "mesh_format_check.hpp"
#include "mesh_references.hpp"

namespace dqanim::renderer {
namespace {

namespace fs = std::filesystem;

std::string lowercaseExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// Refuses a reference of the mesh file that exists but is not a regular file of a usable size.
/// `name` as written in the file, `what` e.g. "the material library".
Result<void> checkReference(const fs::path& base_dir, const std::string& name) {
  fs::path path = fs::path(name);
  if (path.is_relative()) path = base_dir / path;
  auto file = openRegularFile(path);
  if (!file && file.error().message == kMissingFileReason) {
    // A URI may be percent-encoded ("my%20buffer.bin"); the decoded name may be the file.
    const std::string decoded = percentDecoded(name);
    if (decoded == name) return {};
    return checkReference(base_dir, decoded);
  }
  const std::string shown =
      "it references \"" + name + "\" (" + path.lexically_normal().string() + "), which ";
  if (!file) return Error{shown + file.error().message};
  if (file->size > kMaxMeshFileBytes) {
    return Error{shown + "is " + std::to_string(file->size) + " bytes; at most " +
                 std::to_string(kMaxMeshFileBytes) + " are read"};
  }
  return {};
}

Result<void> checkReferences(const fs::path& base_dir, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    if (auto ok = checkReference(base_dir, name); !ok) return ok;
  }
  return {};
}

/// An OBJ's material libraries, and the textures they name.
Result<void> checkObjReferences(int fd, const fs::path& base_dir) {
  FileReader reader(fd);
  const std::vector<std::string> libraries = objMaterialLibraries(reader);
  if (auto ok = checkReferences(base_dir, libraries); !ok) return ok;
  for (const std::string& name : libraries) {
    fs::path path = fs::path(name);
    if (path.is_relative()) path = base_dir / path;
    auto library = openRegularFile(path);
    if (!library) continue;  // missing: assimp warns and goes on
    FileReader library_reader(library->fd.get());
    const fs::path library_dir = path.parent_path();
    if (auto ok = checkReferences(library_dir, mtlTextureNames(library_reader)); !ok) return ok;
  }
  return {};
}

}  // namespace

Result<std::uint64_t> checkMeshFile(const fs::path& path) {
  auto file = openRegularFile(path);
  if (!file) return Error{"the file " + file.error().message};
  if (file->size == 0) return Error{"the file is empty"};
  if (file->size > kMaxMeshFileBytes) {
    return Error{"the file is " + std::to_string(file->size) + " bytes; at most " +
                 std::to_string(kMaxMeshFileBytes) + " (1 GiB) are imported"};
  }
  std::array<char, 8> start{};
  const ssize_t got = ::pread(file->fd.get(), start.data(), start.size(), 0);
  if (got < 0) return Error{std::string("the file cannot be read (") + std::strerror(errno) + ")"};
  const std::string head(start.data(), static_cast<std::size_t>(got));
  const std::string ext = lowercaseExtension(path);
  const fs::path base_dir = path.parent_path();
  const int fd = file->fd.get();

  if (head.size() >= 4 && head.compare(0, 3, "ply") == 0 &&
      std::isspace(static_cast<unsigned char>(head[3]))) {
    FileReader reader(fd);
    if (auto ok = checkPlyStructure(reader, file->size); !ok) return ok.error();
  } else if (ext == ".off") {
    FileReader reader(fd);
    if (auto ok = checkOffStructure(reader); !ok) return ok.error();
  } else if (head.compare(0, 4, "glTF") == 0) {
    FileReader reader(fd);
    if (auto ok = checkReferences(base_dir, glbUris(reader, file->size)); !ok) return ok.error();
  } else if (ext == ".gltf") {
    FileReader reader(fd);
    if (auto ok = checkReferences(base_dir, gltfUris(reader)); !ok) return ok.error();
  } else if (ext == ".obj") {
    if (auto ok = checkObjReferences(fd, base_dir); !ok) return ok.error();
  }
  return file->size;
}

}  // namespace dqanim::renderer
