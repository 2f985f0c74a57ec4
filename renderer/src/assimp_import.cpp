// assimp in this process (see assimp_import.hpp).
#include "assimp_import.hpp"

#include <assimp/DefaultIOSystem.h>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/material.h>
#include <assimp/mesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdint>
#include <cstring>
#include <exception>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <new>
#include <string>
#include <vector>

#include "assimp_module.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/renderer/mesh_loader.hpp"

namespace dqanim::renderer {
namespace {

/// The largest angle between face normals that is still smoothed when normals are generated.
constexpr float kSmoothingAngleDeg = 45.0f;

/// assimp's file access through readFileBounded(): every file a loader opens (the mesh file, an
/// OBJ's MTL, a glTF's buffers and images) must be a regular file of at most kMaxMeshFileBytes,
/// opened without blocking, and is served from memory. mesh_references.hpp checks the references
/// it finds before assimp starts; this catches every other file an importer opens. Writing is
/// refused (loaders only read).
class BoundedFileSystem final : public Assimp::DefaultIOSystem {
 public:
  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override {
    if (std::strchr(mode, 'w') != nullptr || std::strchr(mode, 'a') != nullptr) return nullptr;
    const Result<std::string> bytes = readFileBounded(file, kMaxMeshFileBytes, "a mesh file");
    if (!bytes) return nullptr;
    auto* copy = new std::uint8_t[bytes->size()];
    std::memcpy(copy, bytes->data(), bytes->size());
    return new Assimp::MemoryIOStream(copy, bytes->size(), /*own=*/true);
  }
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

/// Appends the meshes of one node, transformed by file_from_node, to `out`.
void appendNodeMeshes(const aiScene& scene, const aiNode& node, const glm::mat4& file_from_node,
                      Mesh& out, bool& any_colour) {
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
}

/// Every node's meshes in the root frame, in depth-first pre-order (a node, then its children in
/// order), walked with an explicit stack: no recursion, whatever the depth.
void flatten(const aiScene& scene, Mesh& out, bool& any_colour) {
  struct Pending {
    const aiNode* node;
    glm::mat4 file_from_parent;
  };
  std::vector<Pending> stack{{scene.mRootNode, glm::mat4(1.0f)}};
  while (!stack.empty()) {
    const Pending next = stack.back();
    stack.pop_back();
    const glm::mat4 file_from_node = next.file_from_parent * toGlm(next.node->mTransformation);
    appendNodeMeshes(scene, *next.node, file_from_node, out, any_colour);
    // Pushed last to first, so that the first child is walked next.
    for (unsigned c = next.node->mNumChildren; c-- > 0;) {
      stack.push_back({next.node->mChildren[c], file_from_node});
    }
  }
}

}  // namespace

Result<Mesh> importWithAssimpHere(const std::filesystem::path& path) {
  try {
    Assimp::Importer importer;
    importer.SetIOHandler(new BoundedFileSystem());  // owned by the importer
    importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, kSmoothingAngleDeg);
    // COLLADA: the coordinates as written. assimp otherwise turns a Z_UP file to its own y-up
    // convention, which in dqanim's z-up world tips every mesh over (a URDF's DAE visuals, written
    // Z_UP in their link frames, came apart); the mesh's "up" key says how to turn a y-up file.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    // Drop points and lines after triangulation; keep only triangles.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                           aiProcess_GenSmoothNormals | aiProcess_SortByPType |
                           aiProcess_FindDegenerates | aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(path.string(), flags);
    if (scene == nullptr) return Error{importer.GetErrorString()};
    if (scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
      return Error{"the file holds no complete scene"};
    }
    Mesh mesh;
    bool any_colour = false;
    flatten(*scene, mesh, any_colour);
    if (!any_colour) mesh.colours.clear();
    return mesh;
  } catch (const std::bad_alloc&) {
    return Error{"there was not enough memory"};
  } catch (const std::exception& e) {
    return Error{std::string("the importer failed: ") + e.what()};
  }
}

}  // namespace dqanim::renderer

// The module's entry point (assimp_module.hpp): the importer in this process, its result moved
// into `out`.
extern "C" __attribute__((visibility("default"))) void DQANIM_ASSIMP_MODULE_ENTRY(
    const char* path, dqanim::Result<dqanim::renderer::Mesh>* out) {
  *out = dqanim::renderer::importWithAssimpHere(path);
}
