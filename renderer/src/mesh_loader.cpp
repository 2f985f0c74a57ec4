// Mesh files through assimp (see mesh_loader.hpp).
#include "dqanim/renderer/mesh_loader.hpp"

#include <assimp/DefaultIOSystem.h>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/material.h>
#include <assimp/mesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdint>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <string>
#include <utility>

#include "dqanim/common/read_file.hpp"

namespace dqanim::renderer {
namespace {

/// The largest angle between face normals that is still smoothed when normals are generated.
constexpr float kSmoothingAngleDeg = 45.0f;

/// The largest mesh file read, and the largest file it refers to (an OBJ's MTL, a glTF's
/// buffers), in bytes: far above the meshes a scene shows, far below what fills the memory.
constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{1} << 30;

/// assimp's file access through readFileBounded(): every file a loader opens is read whole, with
/// the size limit, and served from memory; the mesh file itself, already read by loadMesh(), is
/// served from that copy. Writing is refused (loaders only read).
class BoundedFileSystem final : public Assimp::DefaultIOSystem {
 public:
  BoundedFileSystem(std::string main_name, std::string main_bytes)
      : main_name_(std::move(main_name)), main_bytes_(std::move(main_bytes)) {}

  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override {
    if (std::strchr(mode, 'w') != nullptr || std::strchr(mode, 'a') != nullptr) return nullptr;
    if (file == main_name_) return memoryStream(main_bytes_);
    const Result<std::string> bytes = readFileBounded(file, kMaxMeshFileBytes, "a mesh file");
    return bytes ? memoryStream(*bytes) : nullptr;
  }

 private:
  static Assimp::IOStream* memoryStream(const std::string& bytes) {
    auto* copy = new std::uint8_t[bytes.size()];
    std::memcpy(copy, bytes.data(), bytes.size());
    return new Assimp::MemoryIOStream(copy, bytes.size(), /*own=*/true);
  }

  std::string main_name_;
  std::string main_bytes_;
};

glm::mat4 toGlm(const aiMatrix4x4& m) {
  // assimp's matrices are row-major (a1 a2 a3 a4 is the first row); glm is column-major.
  return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                   m.b4, m.c4, m.d4);
}

glm::vec3 diffuseColour(const aiScene& scene, const aiMesh& mesh) {
  if (mesh.mMaterialIndex >= scene.mNumMaterials) return glm::vec3(1.0f);
  const aiMaterial* material = scene.mMaterials[mesh.mMaterialIndex];
  // assimp invents a grey "DefaultMaterial" for files without materials: keep those white.
  aiString name;
  if (material->Get(AI_MATKEY_NAME, name) == aiReturn_SUCCESS &&
      std::string(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME) {
    return glm::vec3(1.0f);
  }
  aiColor4D c(1.0f, 1.0f, 1.0f, 1.0f);
  if (material->Get(AI_MATKEY_BASE_COLOR, c) == aiReturn_SUCCESS ||
      material->Get(AI_MATKEY_COLOR_DIFFUSE, c) == aiReturn_SUCCESS) {
    return glm::clamp(glm::vec3(c.r, c.g, c.b), 0.0f, 1.0f);
  }
  return glm::vec3(1.0f);
}

void flatten(const aiScene& scene, const aiNode& node, const glm::mat4& parent_from_file, Mesh& out,
             bool& any_colour) {
  const glm::mat4 file_from_node = parent_from_file * toGlm(node.mTransformation);
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(file_from_node)));
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0 || !mesh.HasNormals()) continue;
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    const glm::vec3 material_colour = diffuseColour(scene, mesh);
    const bool vertex_colours = mesh.HasVertexColors(0);
    if (vertex_colours || material_colour != glm::vec3(1.0f)) any_colour = true;
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
      const aiVector3D& p = mesh.mVertices[i];
      const aiVector3D& n = mesh.mNormals[i];
      out.positions.push_back(glm::vec3(file_from_node * glm::vec4(p.x, p.y, p.z, 1.0f)));
      const glm::vec3 normal = normal_matrix * glm::vec3(n.x, n.y, n.z);
      const float length = glm::length(normal);
      out.normals.push_back(length > 0.0f ? normal / length : glm::vec3(0.0f, 0.0f, 1.0f));
      if (vertex_colours) {
        const aiColor4D& c = mesh.mColors[0][i];
        out.colours.push_back(material_colour * glm::clamp(glm::vec3(c.r, c.g, c.b), 0.0f, 1.0f));
      } else {
        out.colours.push_back(material_colour);
      }
    }
    const bool mirrored = glm::determinant(glm::mat3(file_from_node)) < 0.0f;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      // A mirroring node transform flips the winding; swap two corners to keep faces outward.
      out.indices.push_back(base + face.mIndices[0]);
      out.indices.push_back(base + face.mIndices[mirrored ? 2 : 1]);
      out.indices.push_back(base + face.mIndices[mirrored ? 1 : 2]);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    flatten(scene, *node.mChildren[c], file_from_node, out, any_colour);
  }
}

}  // namespace

Result<Mesh> loadMesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  // Read here first, so that a missing, unreadable or oversized file gets a message of ours
  // rather than assimp's "Unable to open file".
  Result<std::string> bytes = readFileBounded(path, kMaxMeshFileBytes, "a mesh file");
  if (!bytes) return bytes.error();
  if (bytes->empty()) return Error{name + ": cannot load the mesh: the file is empty"};

  Assimp::Importer importer;
  importer.SetIOHandler(new BoundedFileSystem(name, std::move(bytes).value()));  // owned by it
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, kSmoothingAngleDeg);
  // Drop points and lines after triangulation; keep only triangles.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_GenSmoothNormals | aiProcess_SortByPType |
                         aiProcess_FindDegenerates | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(name, flags);
  if (scene == nullptr) {
    return Error{name + ": cannot load the mesh: " + importer.GetErrorString()};
  }
  if (scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    return Error{name + ": cannot load the mesh: the file holds no complete scene"};
  }
  Mesh mesh;
  mesh.name = name;
  bool any_colour = false;
  flatten(*scene, *scene->mRootNode, glm::mat4(1.0f), mesh, any_colour);
  if (mesh.indices.empty()) {
    return Error{name + ": cannot load the mesh: it holds no triangles"};
  }
  if (!any_colour) mesh.colours.clear();
  if (const std::string problem = validateMesh(mesh); !problem.empty()) {
    return Error{name + ": cannot load the mesh: " + problem};
  }
  return mesh;
}

}  // namespace dqanim::renderer
