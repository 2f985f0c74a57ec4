// Scene mesh specs → renderer meshes (see scene_meshes.hpp).
#include "dqanim/preview/scene_meshes.hpp"

#include <algorithm>
#include <glm/geometric.hpp>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>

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
    return "robot link '" + scene.bodies[body].name + "': ";
  }
  return "/bodies/" + std::to_string(body) + "/mesh: ";
}

/// The name of the mesh of a URDF link's visuals.
constexpr const char* kUrdfVisualsName = "URDF visuals";

std::string bodyMeshPointer(std::size_t body) {
  return "/bodies/" + std::to_string(body) + "/mesh: ";
}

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

/// The own mesh of a glTF file's node (scene/gltf_mesh.hpp), as loadMesh() would give it, checked
/// by validateMesh(). Errors read "FILE: could not be imported: REASON" like loadMesh()'s.
Result<renderer::Mesh> loadNodeMesh(const scene::FileMesh& spec) {
  const std::string name = spec.path.string();
  auto read = scene::readGltfNodeMesh(spec.path, spec.node, renderer::kMaxMeshFileBytes);
  if (!read) return Error{name + ": could not be imported: " + read.error().message};
  renderer::Mesh m;
  m.name = name + " (node \"" + spec.node + "\")";
  const auto vec = [](const Eigen::Vector3f& v) { return glm::vec3(v.x(), v.y(), v.z()); };
  for (const Eigen::Vector3f& p : read->positions) m.positions.push_back(vec(p));
  for (const Eigen::Vector3f& n : read->normals) m.normals.push_back(vec(n));
  for (const Eigen::Vector3f& c : read->colours) m.colours.push_back(vec(c));
  m.indices = std::move(read->indices);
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

}  // namespace

/// The visuals of a URDF link as one mesh in the link frame: each shape built like a body's,
/// scaled, coloured (its file's own colours, else the material's, else the default grey) and
/// moved to its origin.
Result<renderer::Mesh> buildUrdfVisuals(const scene::UrdfVisualsMesh& spec,
                                        const renderer::MeshImportOptions& import) {
  renderer::Mesh out;
  out.name = kUrdfVisualsName;
  for (const scene::UrdfVisual& visual : spec.visuals) {
    auto part = buildMesh(
        std::visit([](const auto& shape) -> scene::MeshSpec { return shape; }, visual.shape),
        import);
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

Result<renderer::Mesh> buildMesh(const scene::MeshSpec& spec,
                                 const renderer::MeshImportOptions& import) {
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
          return buildUrdfVisuals(s, import);
        } else {
          auto loaded = s.node.empty() ? renderer::loadMesh(s.path, import) : loadNodeMesh(s);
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

Result<BodyMeshHandles> uploadBodyMeshes(renderer::Renderer& renderer, const scene::Scene& scene,
                                         const renderer::MeshImportOptions& import) {
  return uploadBodyMeshes([&](const renderer::Mesh& mesh) { return renderer.addMesh(mesh); }, scene,
                          import);
}

Result<SceneMeshes> buildSceneMeshes(const scene::Scene& scene,
                                     const renderer::MeshImportOptions& import) {
  SceneMeshes out;
  std::map<std::string, std::size_t> built;  // key → index in out.meshes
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
    auto mesh = buildMesh(body.mesh, import);
    if (!mesh) return Error{bodyMeshPointer(scene, i) + mesh.error().message};
    if (offset) placeInBody(*mesh, body.mesh_offset);
    built.emplace(key, out.meshes.size());
    out.of_body.push_back(out.meshes.size());
    out.meshes.push_back(std::move(*mesh));
  }
  return out;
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
  auto meshes = buildSceneMeshes(scene, import);
  if (!meshes) return meshes.error();
  return uploadSceneMeshes(upload, *meshes);
}

}  // namespace dqanim::preview
