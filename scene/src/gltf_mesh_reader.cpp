// One node's mesh from a glTF file (gltf_mesh.hpp).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>

#include "dqanim/common/message_text.hpp"
#include "dqanim/scene/gltf_mesh.hpp"
#include "gltf_accessor_view.hpp"
#include "gltf_model.hpp"

namespace dqanim::scene {

namespace {

/// Linear → sRGB (IEC 61966-2-1), for glTF's baseColorFactor.
float srgbFromLinear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return static_cast<float>(c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055);
}

/// The indices of a primitive (unsigned byte, short or int scalars), or 0 … count − 1.
Result<std::vector<std::uint32_t>> readIndices(const tinygltf::Model& model, int index,
                                               std::size_t vertex_count, const std::string& what) {
  std::vector<std::uint32_t> out;
  if (index < 0) {
    for (std::size_t i = 0; i < vertex_count; ++i) out.push_back(static_cast<std::uint32_t>(i));
    return out;
  }
  auto view = detail::gltfAccessorView(model, index, what);
  if (!view) return view.error();
  const int component = view->component_type;
  const bool unsigned_integer = component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                                component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  if (view->type != TINYGLTF_TYPE_SCALAR || !unsigned_integer) {
    return Error{what + ": expected indices of unsigned bytes, shorts or ints"};
  }
  const std::size_t size = view->component_size;
  for (std::size_t i = 0; i < view->count; ++i) {
    const unsigned char* p = view->element(i);
    std::uint32_t v = 0;
    if (size == 1) v = *p;
    if (size == 2) {
      std::uint16_t s;
      std::memcpy(&s, p, 2);
      v = s;
    }
    if (size == 4) std::memcpy(&v, p, 4);
    if (v >= vertex_count) {
      return Error{what + ": index " + std::to_string(v) + " is beyond the " +
                   std::to_string(vertex_count) + " vertices"};
    }
    out.push_back(v);
  }
  return out;
}

/// Area-weighted vertex normals of the triangles (a vertex in no triangle gets +z).
std::vector<Eigen::Vector3f> faceNormals(const std::vector<Eigen::Vector3f>& positions,
                                         const std::vector<std::uint32_t>& indices) {
  std::vector<Eigen::Vector3f> normals(positions.size(), Eigen::Vector3f::Zero());
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Eigen::Vector3f& a = positions[indices[t]];
    const Eigen::Vector3f n = (positions[indices[t + 1]] - a).cross(positions[indices[t + 2]] - a);
    for (int k = 0; k < 3; ++k) normals[indices[t + static_cast<std::size_t>(k)]] += n;
  }
  for (Eigen::Vector3f& n : normals) n = n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitZ();
  return normals;
}

/// Appends one TRIANGLES primitive to `out`.
Result<void> appendPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                             const std::string& what, GltfNodeMesh& out) {
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) return Error{what + ": has no POSITION"};
  auto positions =
      detail::readGltfAccessor(model, position->second, 3, false, what + "'s POSITION");
  if (!positions) return positions.error();
  const std::size_t n = positions->size() / 3;
  auto indices = readIndices(model, primitive.indices, n, what + "'s indices");
  if (!indices) return indices.error();
  std::vector<Eigen::Vector3f> p;
  for (std::size_t i = 0; i < n; ++i) {
    p.emplace_back(static_cast<float>((*positions)[3 * i]),
                   static_cast<float>((*positions)[3 * i + 1]),
                   static_cast<float>((*positions)[3 * i + 2]));
  }
  std::vector<Eigen::Vector3f> normals;
  if (const auto normal = primitive.attributes.find("NORMAL");
      normal != primitive.attributes.end()) {
    auto read = detail::readGltfAccessor(model, normal->second, 3, false, what + "'s NORMAL");
    if (!read) return read.error();
    if (read->size() != positions->size())
      return Error{what + ": NORMAL and POSITION differ in count"};
    for (std::size_t i = 0; i < n; ++i) {
      normals.emplace_back(static_cast<float>((*read)[3 * i]),
                           static_cast<float>((*read)[3 * i + 1]),
                           static_cast<float>((*read)[3 * i + 2]));
    }
  } else {
    normals = faceNormals(p, *indices);
  }
  const auto base = static_cast<std::uint32_t>(out.positions.size());
  if (primitive.material >= 0 &&
      static_cast<std::size_t>(primitive.material) < model.materials.size()) {
    const std::vector<double>& c = model.materials[static_cast<std::size_t>(primitive.material)]
                                       .pbrMetallicRoughness.baseColorFactor;
    if (c.size() < 3) {
      return Error{what + ": material " + std::to_string(primitive.material) +
                   "'s baseColorFactor has " + std::to_string(c.size()) + " numbers, not 4 (RGBA)"};
    }
    // Vertices before the first coloured primitive are white (the body's colour alone).
    out.colours.resize(out.positions.size(), Eigen::Vector3f::Ones());
    const Eigen::Vector3f rgb(srgbFromLinear(c[0]), srgbFromLinear(c[1]), srgbFromLinear(c[2]));
    out.colours.insert(out.colours.end(), n, rgb);
  } else if (!out.colours.empty()) {
    out.colours.insert(out.colours.end(), n, Eigen::Vector3f::Ones());
  }
  if (out.positions.empty()) {
    out.positions = std::move(p);  // the usual one primitive: no copy
    out.normals = std::move(normals);
  } else {
    out.positions.insert(out.positions.end(), p.begin(), p.end());
    out.normals.insert(out.normals.end(), normals.begin(), normals.end());
  }
  for (std::size_t i = 0; i + 2 < indices->size(); i += 3) {
    for (int k = 0; k < 3; ++k)
      out.indices.push_back(base + (*indices)[i + static_cast<std::size_t>(k)]);
  }
  return {};
}

/// The primitives glTF draws as triangles (other modes are skipped).
bool isTriangles(const tinygltf::Primitive& primitive) {
  return primitive.mode == TINYGLTF_MODE_TRIANGLES || primitive.mode == -1;
}

/// The count of accessor `index`, 0 when it does not exist (its reading names that).
std::uint64_t accessorCount(const tinygltf::Model& model, int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) return 0;
  return model.accessors[static_cast<std::size_t>(index)].count;
}

/// Refuses a mesh of more elements than the policy's `gltf_mesh_elements`, from the accessors'
/// counts before any is read: vertices of every triangle primitive, and its indices (as many as
/// its vertices when it has none, which are made).
Result<void> checkMeshElements(const tinygltf::Model& model, const tinygltf::Mesh& mesh,
                               const std::string& label, const policy::Policy& policy) {
  std::uint64_t vertices = 0, indices = 0;
  for (const tinygltf::Primitive& primitive : mesh.primitives) {
    if (!isTriangles(primitive)) continue;
    const auto position = primitive.attributes.find("POSITION");
    const std::uint64_t n =
        position == primitive.attributes.end() ? 0 : accessorCount(model, position->second);
    vertices += n;
    indices += primitive.indices < 0 ? n : accessorCount(model, primitive.indices);
  }
  return policy.check(policy::Limit::kGltfMeshElements, vertices + indices,
                      label + "'s mesh of " + std::to_string(vertices) + " vertices and " +
                          std::to_string(indices) + " indices");
}

/// The mesh of node `node` of a loaded model (see readGltfNodeMesh()).
Result<GltfNodeMesh> nodeMesh(const tinygltf::Model& model, const std::string& node,
                              const policy::Policy& policy) {
  auto index = detail::findGltfNode(model, node);
  if (!index) return index.error();
  const tinygltf::Node& n = model.nodes[static_cast<std::size_t>(*index)];
  const std::string label = "node " + std::to_string(*index) + " " + quotedName(node);
  if (n.mesh < 0 || static_cast<std::size_t>(n.mesh) >= model.meshes.size()) {
    return Error{label + " has no mesh"};
  }
  const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(n.mesh)];
  if (auto ok = checkMeshElements(model, mesh, label, policy); !ok) return ok.error();
  GltfNodeMesh out;
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    const tinygltf::Primitive& primitive = mesh.primitives[p];
    if (!isTriangles(primitive)) continue;
    const std::string what = label + "'s mesh primitive " + std::to_string(p);
    if (auto ok = appendPrimitive(model, primitive, what, out); !ok) return ok.error();
  }
  if (out.indices.empty()) return Error{label + "'s mesh has no triangles"};
  return out;
}

}  // namespace

Result<std::vector<Result<GltfNodeMesh>>> readGltfNodeMeshes(const std::filesystem::path& path,
                                                             const std::vector<std::string>& nodes,
                                                             const policy::Policy& policy) {
  auto model = detail::loadGltfModel(path, policy);
  if (!model) return model.error();
  std::vector<Result<GltfNodeMesh>> out;
  for (const std::string& node : nodes) out.push_back(nodeMesh(*model, node, policy));
  return out;
}

Result<GltfNodeMesh> readGltfNodeMesh(const std::filesystem::path& path, const std::string& node,
                                      const policy::Policy& policy) {
  auto meshes = readGltfNodeMeshes(path, {node}, policy);
  if (!meshes) return meshes.error();
  return std::move(meshes->front());
}

}  // namespace dqanim::scene
