// Scene mesh specs → renderer meshes (see scene_meshes.hpp).
#include "dqanim/preview/scene_meshes.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>

#include "dqanim/renderer/mesh_loader.hpp"

namespace dqanim::scene {
namespace {

void translateZ(Mesh& mesh, float dz) {
  for (glm::vec3& p : mesh.positions) p.z += dz;
}

/// A key that is equal for specs that give the same mesh (the numbers written exactly).
std::string meshKey(const MeshSpec& spec) {
  std::ostringstream key;
  key.precision(17);
  key << spec.index();
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, CubeMesh>) {
          key << ' ' << s.size;
        } else if constexpr (std::is_same_v<S, BoxMesh>) {
          key << ' ' << s.size.x() << ' ' << s.size.y() << ' ' << s.size.z();
        } else if constexpr (std::is_same_v<S, SphereMesh>) {
          key << ' ' << s.radius;
        } else if constexpr (std::is_same_v<S, CylinderMesh> || std::is_same_v<S, ConeMesh>) {
          key << ' ' << s.radius << ' ' << s.height;
        } else if constexpr (std::is_same_v<S, ArrowMesh>) {
          key << ' ' << s.length << ' ' << s.radius;
        } else if constexpr (std::is_same_v<S, PlaneMesh>) {
          key << ' ' << s.size.x() << ' ' << s.size.y();
        } else {
          key << ' ' << s.scale << ' ' << s.path.string();
        }
      },
      spec);
  return key.str();
}

}  // namespace

Result<Mesh> buildMesh(const MeshSpec& spec) {
  return std::visit(
      [](const auto& s) -> Result<Mesh> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, CubeMesh>) {
          return makeCube(static_cast<float>(s.size));
        } else if constexpr (std::is_same_v<S, BoxMesh>) {
          return makeBox(glm::vec3(s.size.x(), s.size.y(), s.size.z()));
        } else if constexpr (std::is_same_v<S, SphereMesh>) {
          return makeSphere(static_cast<float>(s.radius), 48, 24);
        } else if constexpr (std::is_same_v<S, CylinderMesh>) {
          // The renderer's cylinder spans z ∈ [0, h]; the scene's is centred.
          Mesh m = makeCylinder(static_cast<float>(s.radius), static_cast<float>(s.height), 48);
          translateZ(m, -0.5f * static_cast<float>(s.height));
          return m;
        } else if constexpr (std::is_same_v<S, ConeMesh>) {
          Mesh m = makeCone(static_cast<float>(s.radius), static_cast<float>(s.height), 48);
          translateZ(m, -0.5f * static_cast<float>(s.height));
          return m;
        } else if constexpr (std::is_same_v<S, ArrowMesh>) {
          const float length = static_cast<float>(s.length);
          const float radius = static_cast<float>(s.radius);
          return makeArrow(length, radius, 2.5f * radius, std::min(0.3f * length, 6.0f * radius));
        } else if constexpr (std::is_same_v<S, PlaneMesh>) {
          Mesh m = makePlane(1.0f);
          for (glm::vec3& p : m.positions) {
            p.x *= static_cast<float>(s.size.x());
            p.y *= static_cast<float>(s.size.y());
          }
          return m;
        } else {
          auto loaded = loadMesh(s.path);
          if (!loaded) return loaded.error();
          Mesh m = std::move(*loaded);
          const float scale = static_cast<float>(s.scale);
          if (scale != 1.0f) {
            for (glm::vec3& p : m.positions) p *= scale;
          }
          return m;
        }
      },
      spec);
}

Result<BodyMeshes> uploadBodyMeshes(Renderer& renderer, const Scene& scene) {
  return uploadBodyMeshes([&](const Mesh& mesh) { return renderer.addMesh(mesh); }, scene);
}

Result<BodyMeshes> uploadBodyMeshes(const std::function<Result<MeshHandle>(const Mesh&)>& upload,
                                    const Scene& scene) {
  BodyMeshes out;
  std::map<std::string, std::size_t> uploaded;  // key → first body with it
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const std::string key = meshKey(scene.bodies[i].mesh);
    if (const auto it = uploaded.find(key); it != uploaded.end()) {
      out.handles.push_back(out.handles[it->second]);
      out.bounds.push_back(out.bounds[it->second]);
      continue;
    }
    const std::string where = "/bodies/" + std::to_string(i) + "/mesh: ";
    auto mesh = buildMesh(scene.bodies[i].mesh);
    if (!mesh) return Error{where + mesh.error().message};
    auto handle = upload(*mesh);
    if (!handle) return Error{where + handle.error().message};
    uploaded.emplace(key, i);
    out.handles.push_back(*handle);
    out.bounds.push_back(mesh->bounds());
  }
  return out;
}

}  // namespace dqanim::scene
