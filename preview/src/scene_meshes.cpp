// Scene mesh specs → renderer meshes (see scene_meshes.hpp).
#include "dqanim/preview/scene_meshes.hpp"

#include <algorithm>
#include <glm/geometric.hpp>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>

#include "dqanim/common/message_text.hpp"
#include "dqanim/preview/pose_conversion.hpp"
#include "dqanim/renderer/mesh_loader.hpp"
#include "dqanim/scene/gltf_mesh.hpp"

namespace dqanim::preview {
namespace {

/// Moves `mesh` by body_T_mesh (its vertices and normals into the body frame).
void placeInBody(renderer::Mesh& mesh, const DualQuaterniond& body_T_mesh) {
  const glm::mat4 m = toGlm(body_T_mesh);
  const glm::mat3 rotation(m);
  for (glm::vec3& p : mesh.positions) p = glm::vec3(m * glm::vec4(p, 1.0f));
  for (glm::vec3& n : mesh.normals) n = rotation * n;
}

/// "/bodies/3/mesh: ", the start of a message about body 3's mesh; a robot's link, which has no
/// place in the file's "bodies", is named: "robot link 'panda/panda_link3': ".
std::string bodyMeshPointer(const scene::Scene& scene, std::size_t body) {
  if (std::holds_alternative<scene::UrdfVisualsMesh>(scene.bodies[body].mesh)) {
    return "robot link '" + nameForMessage(scene.bodies[body].name) + "': ";
  }
  return "/bodies/" + std::to_string(body) + "/mesh: ";
}

/// "/bodies/3/mesh: " where only the body's index is at hand (the upload, after the build named
/// what a file or a robot link got wrong).
std::string bodyMeshPointer(std::size_t body) {
  return "/bodies/" + std::to_string(body) + "/mesh: ";
}

/// The name of the mesh of a URDF link's visuals.
constexpr const char* kUrdfVisualsName = "URDF visuals";

/// The default colour of a URDF visual without a material (nor colours of its mesh file's own):
/// the light grey of a scene body.
constexpr glm::vec3 kUrdfDefaultColour(0.8f, 0.8f, 0.8f);

/// Scales a mesh by a per-axis factor (URDF's scale="x y z", each > 0): positions by s, normals
/// by the inverse transpose 1/s, normalized.
void scaleAxes(renderer::Mesh& mesh, const Eigen::Vector3d& scale) {
  const glm::vec3 s(static_cast<float>(scale.x()), static_cast<float>(scale.y()),
                    static_cast<float>(scale.z()));
  if (s == glm::vec3(1.0f)) return;
  for (glm::vec3& p : mesh.positions) p *= s;
  for (glm::vec3& n : mesh.normals) {
    const glm::vec3 m = n / s;
    const float length = glm::length(m);
    if (length > 0) n = m / length;
  }
}

void translateZ(renderer::Mesh& mesh, float dz) {
  for (glm::vec3& p : mesh.positions) p.z += dz;
}

/// A key that is equal for specs that give the same mesh (the numbers written exactly).
std::string meshKey(const scene::MeshSpec& spec) {
  std::ostringstream key;
  key.precision(17);
  key << spec.index();
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, scene::CubeMesh>) {
          key << ' ' << s.size;
        } else if constexpr (std::is_same_v<S, scene::BoxMesh>) {
          key << ' ' << s.size.x() << ' ' << s.size.y() << ' ' << s.size.z();
        } else if constexpr (std::is_same_v<S, scene::SphereMesh>) {
          key << ' ' << s.radius;
        } else if constexpr (std::is_same_v<S, scene::CylinderMesh> ||
                             std::is_same_v<S, scene::ConeMesh>) {
          key << ' ' << s.radius << ' ' << s.height;
        } else if constexpr (std::is_same_v<S, scene::ArrowMesh>) {
          key << ' ' << s.length << ' ' << s.radius;
        } else if constexpr (std::is_same_v<S, scene::PlaneMesh>) {
          key << ' ' << s.size.x() << ' ' << s.size.y();
        } else if constexpr (std::is_same_v<S, scene::FileMesh>) {
          key << ' ' << s.scale << ' ' << s.y_up << ' ' << s.path.string() << " node " << s.node;
        } else {
          for (const scene::UrdfVisual& v : s.visuals) {
            key << " ["
                << meshKey(std::visit([](const auto& shape) -> scene::MeshSpec { return shape; },
                                      v.shape));
            for (int k = 0; k < 8; ++k) key << ' ' << v.link_T_visual.coefficients()[k];
            key << ' ' << v.scale.x() << ' ' << v.scale.y() << ' ' << v.scale.z();
            if (v.color)
              key << " rgb " << v.color->x() << ' ' << v.color->y() << ' ' << v.color->z();
            key << ']';
          }
        }
      },
      spec);
  return key.str();
}

/// "FILE: could not be imported: REASON", as loadMesh() words its errors.
Error notImported(const scene::FileMesh& spec, const Error& error) {
  return Error{spec.path.string() + ": could not be imported: " + error.message,
               ErrorKind::kBadInput};
}

/// The own mesh of a glTF file's node (scene/gltf_mesh.hpp) as a renderer mesh, checked by
/// validateMesh(); `read` is the node's mesh, read already.
Result<renderer::Mesh> nodeMesh(const scene::FileMesh& spec, scene::GltfNodeMesh read) {
  const std::string name = spec.path.string();
  renderer::Mesh m;
  m.name = name + " (node \"" + spec.node + "\")";
  const auto vec = [](const Eigen::Vector3f& v) { return glm::vec3(v.x(), v.y(), v.z()); };
  const auto convert = [&](std::vector<Eigen::Vector3f>& from, std::vector<glm::vec3>& to) {
    to.reserve(from.size());
    for (const Eigen::Vector3f& v : from) to.push_back(vec(v));
    std::vector<Eigen::Vector3f>().swap(from);  // freed before the next one grows
  };
  convert(read.positions, m.positions);
  convert(read.normals, m.normals);
  convert(read.colours, m.colours);
  m.indices = std::move(read.indices);
  if (const std::string problem = renderer::validateMesh(m); !problem.empty()) {
    return Error{name + ": could not be imported: " + problem};
  }
  return m;
}

/// The scale as written in messages ("2", "1e+20").
std::string formatScale(double scale) {
  std::ostringstream text;
  text << scale;
  return text.str();
}

/// The node meshes of glTF files read already, by file and node name.
using ReadNodeMeshes = std::map<std::pair<std::filesystem::path, std::string>, scene::GltfNodeMesh>;

Result<renderer::Mesh> buildMeshFrom(const scene::MeshSpec& spec,
                                     const renderer::MeshImportOptions& import,
                                     const policy::Policy& policy, ReadNodeMeshes* read_nodes);

/// The visuals of a URDF link as one mesh in the link frame: each shape built like a body's,
/// scaled, coloured (its file's own colours, else the material's, else the default grey) and
/// moved to its origin.
Result<renderer::Mesh> buildUrdfVisuals(const scene::UrdfVisualsMesh& spec,
                                        const renderer::MeshImportOptions& import,
                                        const policy::Policy& policy) {
  renderer::Mesh out;
  out.name = kUrdfVisualsName;
  for (const scene::UrdfVisual& visual : spec.visuals) {
    auto part = buildMeshFrom(
        std::visit([](const auto& shape) -> scene::MeshSpec { return shape; }, visual.shape),
        import, policy, nullptr);
    if (!part) return part.error();
    scaleAxes(*part, visual.scale);
    if (const std::string problem = renderer::validateMesh(*part); !problem.empty()) {
      return Error{part->name + ": scaled, " + problem};
    }
    if (part->colours.empty()) {
      const glm::vec3 colour = visual.color ? glm::vec3(static_cast<float>(visual.color->x()),
                                                        static_cast<float>(visual.color->y()),
                                                        static_cast<float>(visual.color->z()))
                                            : kUrdfDefaultColour;
      part->colours.assign(part->positions.size(), colour);
    }
    placeInBody(*part, visual.link_T_visual);
    out.append(*part);
  }
  return out;
}

/// buildMesh(); a node's mesh is taken from `read_nodes` when it holds it (the meshes of a file's
/// nodes read at once, readNodeMeshesOfFile()).
Result<renderer::Mesh> buildMeshFrom(const scene::MeshSpec& spec,
                                     const renderer::MeshImportOptions& import,
                                     const policy::Policy& policy, ReadNodeMeshes* read_nodes) {
  return std::visit(
      [&](const auto& s) -> Result<renderer::Mesh> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, scene::CubeMesh>) {
          return renderer::makeCube(static_cast<float>(s.size));
        } else if constexpr (std::is_same_v<S, scene::BoxMesh>) {
          return renderer::makeBox(glm::vec3(s.size.x(), s.size.y(), s.size.z()));
        } else if constexpr (std::is_same_v<S, scene::SphereMesh>) {
          return renderer::makeSphere(static_cast<float>(s.radius), 48, 24);
        } else if constexpr (std::is_same_v<S, scene::CylinderMesh>) {
          // The renderer's cylinder spans z ∈ [0, h]; the scene's is centred.
          renderer::Mesh m = renderer::makeCylinder(static_cast<float>(s.radius),
                                                    static_cast<float>(s.height), 48);
          translateZ(m, -0.5f * static_cast<float>(s.height));
          return m;
        } else if constexpr (std::is_same_v<S, scene::ConeMesh>) {
          renderer::Mesh m =
              renderer::makeCone(static_cast<float>(s.radius), static_cast<float>(s.height), 48);
          translateZ(m, -0.5f * static_cast<float>(s.height));
          return m;
        } else if constexpr (std::is_same_v<S, scene::ArrowMesh>) {
          const float length = static_cast<float>(s.length);
          const float radius = static_cast<float>(s.radius);
          return renderer::makeArrow(length, radius, 2.5f * radius,
                                     std::min(0.3f * length, 6.0f * radius));
        } else if constexpr (std::is_same_v<S, scene::PlaneMesh>) {
          renderer::Mesh m = renderer::makePlane(1.0f);
          for (glm::vec3& p : m.positions) {
            p.x *= static_cast<float>(s.size.x());
            p.y *= static_cast<float>(s.size.y());
          }
          return m;
        } else if constexpr (std::is_same_v<S, scene::UrdfVisualsMesh>) {
          return buildUrdfVisuals(s, import, policy);
        } else {
          Result<renderer::Mesh> loaded = Error{};
          if (s.node.empty()) {
            loaded = renderer::loadMesh(s.path, import);
          } else if (read_nodes != nullptr && read_nodes->count({s.path, s.node})) {
            // Taken out, not copied: a second body drawing it at another scale reads it again.
            auto node = read_nodes->extract({s.path, s.node});
            loaded = nodeMesh(s, std::move(node.mapped()));
          } else {
            auto read = scene::readGltfNodeMesh(s.path, s.node, policy);
            loaded = read ? nodeMesh(s, std::move(*read)) : notImported(s, read.error());
          }
          if (!loaded) return loaded.error();
          renderer::Mesh m = std::move(*loaded);
          if (s.y_up) {
            // +90° about x: the file's up (y) becomes z, its z becomes −y.
            for (glm::vec3& p : m.positions) p = glm::vec3(p.x, -p.z, p.y);
            for (glm::vec3& n : m.normals) n = glm::vec3(n.x, -n.z, n.y);
          }
          const float scale = static_cast<float>(s.scale);
          if (scale != 1.0f) {
            for (glm::vec3& p : m.positions) p *= scale;
            // A mesh within range can leave it scaled (or the scale itself overflow a float).
            if (const std::string problem = renderer::validateMesh(m); !problem.empty()) {
              return Error{m.name + ": scaled by " + formatScale(s.scale) + ", " + problem};
            }
          }
          return m;
        }
      },
      spec);
}

}  // namespace

Result<renderer::Mesh> buildMesh(const scene::MeshSpec& spec,
                                 const renderer::MeshImportOptions& import,
                                 const policy::Policy& policy) {
  return buildMeshFrom(spec, import, policy, nullptr);
}

namespace {

/// Reads, once, the node meshes that bodies first..end draw from body `first`'s glTF file into
/// `read_nodes`. Errors name the first body whose node fails (or that names the file, for the
/// file's own error).
Result<void> readNodeMeshesOfFile(const scene::Scene& scene, std::size_t first,
                                  const policy::Policy& policy, ReadNodeMeshes& read_nodes) {
  const auto& file = std::get<scene::FileMesh>(scene.bodies[first].mesh);
  std::vector<std::string> nodes;
  std::vector<std::size_t> body_of_node;
  for (std::size_t i = first; i < scene.bodies.size(); ++i) {
    const auto* other = std::get_if<scene::FileMesh>(&scene.bodies[i].mesh);
    if (other == nullptr || other->node.empty() || other->path != file.path) continue;
    if (std::find(nodes.begin(), nodes.end(), other->node) != nodes.end()) continue;
    nodes.push_back(other->node);
    body_of_node.push_back(i);
  }
  auto read = scene::readGltfNodeMeshes(file.path, nodes, policy);
  if (!read) return Error{bodyMeshPointer(scene, first) + notImported(file, read.error()).message};
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    Result<scene::GltfNodeMesh>& mesh = (*read)[k];
    if (!mesh) {
      return Error{bodyMeshPointer(scene, body_of_node[k]) +
                   notImported(file, mesh.error()).message};
    }
    read_nodes.emplace(std::pair{file.path, nodes[k]}, std::move(*mesh));
  }
  return {};
}

}  // namespace

Result<SceneMeshes> buildSceneMeshes(const scene::Scene& scene,
                                     const renderer::MeshImportOptions& import,
                                     const policy::Policy& policy) {
  SceneMeshes out;
  std::map<std::string, std::size_t> built;  // key → index in out.meshes
  // The node meshes of each glTF file, read with the file's first node (one read per file).
  ReadNodeMeshes read_nodes;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const scene::BodySpec& body = scene.bodies[i];
    const bool offset = body.mesh_offset.coefficients() != DualQuaterniond().coefficients();
    std::string key = meshKey(body.mesh);
    if (offset) {
      std::ostringstream text;
      text.precision(17);
      for (int k = 0; k < 8; ++k) text << ' ' << body.mesh_offset.coefficients()[k];
      key += " offset" + text.str();
    }
    if (const auto it = built.find(key); it != built.end()) {
      out.of_body.push_back(it->second);
      continue;
    }
    if (const auto* file = std::get_if<scene::FileMesh>(&body.mesh);
        file != nullptr && !file->node.empty() && !read_nodes.count({file->path, file->node})) {
      if (auto ok = readNodeMeshesOfFile(scene, i, policy, read_nodes); !ok) return ok.error();
    }
    auto mesh = buildMeshFrom(body.mesh, import, policy, &read_nodes);
    if (!mesh) return Error{bodyMeshPointer(scene, i) + mesh.error().message};
    if (offset) placeInBody(*mesh, body.mesh_offset);
    built.emplace(key, out.meshes.size());
    out.of_body.push_back(out.meshes.size());
    out.meshes.push_back(std::move(*mesh));
  }
  return out;
}

Result<BodyMeshHandles> uploadBodyMeshes(renderer::Renderer& renderer, const scene::Scene& scene,
                                         const renderer::MeshImportOptions& import) {
  return uploadBodyMeshes([&](const renderer::Mesh& mesh) { return renderer.addMesh(mesh); }, scene,
                          import);
}

Result<BodyMeshHandles> uploadSceneMeshes(
    const std::function<Result<renderer::MeshHandle>(const renderer::Mesh&)>& upload,
    const SceneMeshes& meshes) {
  std::vector<renderer::MeshHandle> handles;
  for (std::size_t m = 0; m < meshes.meshes.size(); ++m) {
    // A URDF link without visuals draws nothing: no upload, the invalid handle.
    if (meshes.meshes[m].indices.empty() && meshes.meshes[m].name == kUrdfVisualsName) {
      handles.push_back(renderer::MeshHandle{});
      continue;
    }
    auto handle = upload(meshes.meshes[m]);
    if (!handle) {
      const auto first = std::find(meshes.of_body.begin(), meshes.of_body.end(), m);
      const auto body = static_cast<std::size_t>(first - meshes.of_body.begin());
      return Error{bodyMeshPointer(body) + handle.error().message};
    }
    handles.push_back(*handle);
  }
  BodyMeshHandles out;
  for (const std::size_t m : meshes.of_body) {
    out.handles.push_back(handles[m]);
    out.bounds.push_back(meshes.meshes[m].bounds());
  }
  return out;
}

Result<BodyMeshHandles> uploadBodyMeshes(
    const std::function<Result<renderer::MeshHandle>(const renderer::Mesh&)>& upload,
    const scene::Scene& scene, const renderer::MeshImportOptions& import) {
  auto meshes = buildSceneMeshes(scene, import, policy::Policy{});
  if (!meshes) return meshes.error();
  return uploadSceneMeshes(upload, *meshes);
}

}  // namespace dqanim::preview
