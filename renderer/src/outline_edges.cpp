// Outline edges of a mesh (see outline_edges.hpp).
#include "outline_edges.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/trigonometric.hpp>
#include <unordered_map>

namespace dqanim::renderer {
namespace {

/// Positions welded by their exact bits, so that duplicated (flat-shaded) vertices share edges.
struct PositionKey {
  std::uint32_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};
struct PositionKeyHash {
  std::size_t operator()(const PositionKey& k) const {
    return (static_cast<std::size_t>(k.x) * 73856093u) ^
           (static_cast<std::size_t>(k.y) * 19349663u) ^
           (static_cast<std::size_t>(k.z) * 83492791u);
  }
};

PositionKey keyOf(const glm::vec3& p) {
  PositionKey k{};
  // +0.0f folds −0 into +0 so that they weld.
  const float x = p.x + 0.0f, y = p.y + 0.0f, z = p.z + 0.0f;
  std::memcpy(&k.x, &x, 4);
  std::memcpy(&k.y, &y, 4);
  std::memcpy(&k.z, &z, 4);
  return k;
}

/// The mesh's positions welded: one index per distinct position, and the positions by index.
struct Welded {
  std::vector<std::uint32_t> index_of;  ///< per mesh vertex
  std::vector<glm::vec3> positions;     ///< per welded index
};

Welded weld(const std::vector<glm::vec3>& positions) {
  std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> welded;
  Welded out;
  out.index_of.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    auto [it, inserted] =
        welded.try_emplace(keyOf(positions[i]), static_cast<std::uint32_t>(welded.size()));
    if (inserted) out.positions.push_back(positions[i]);
    out.index_of[i] = it->second;
  }
  return out;
}

/// An edge between welded vertices a < b with the normals of its first two faces.
struct EdgeRecord {
  std::uint32_t a, b;
  glm::vec3 n0, n1;
  int faces;
};

/// Every edge of the non-degenerate triangles, in the order first met.
std::vector<EdgeRecord> collectEdges(const Mesh& mesh, const Welded& w) {
  std::unordered_map<std::uint64_t, std::uint32_t> edge_index;
  std::vector<EdgeRecord> records;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t v[3] = {w.index_of[mesh.indices[t]], w.index_of[mesh.indices[t + 1]],
                                w.index_of[mesh.indices[t + 2]]};
    const glm::vec3 cross =
        glm::cross(w.positions[v[1]] - w.positions[v[0]], w.positions[v[2]] - w.positions[v[0]]);
    const float length = glm::length(cross);
    if (!(length > 0.0f)) continue;  // degenerate triangle: no face normal, no edges
    const glm::vec3 n = cross / length;
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = std::min(v[e], v[(e + 1) % 3]);
      const std::uint32_t b = std::max(v[e], v[(e + 1) % 3]);
      if (a == b) continue;
      const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | b;
      auto [it, inserted] = edge_index.try_emplace(key, static_cast<std::uint32_t>(records.size()));
      if (inserted) {
        records.push_back({a, b, n, glm::vec3(0.0f), 1});
      } else {
        EdgeRecord& r = records[it->second];
        if (r.faces == 1) {
          r.n1 = n;
        } else {
          r.n1 = -r.n0;  // non-manifold: always drawn
        }
        ++r.faces;
      }
    }
  }
  return records;
}

}  // namespace

OutlineEdges extractEdges(const Mesh& mesh) {
  const Welded welded = weld(mesh.positions);
  const std::vector<EdgeRecord> records = collectEdges(mesh, welded);
  const float crease_cos = std::cos(glm::radians(kCreaseAngleDeg));
  OutlineEdges out;
  out.closed = !records.empty();
  out.edges.resize(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    const EdgeRecord& r = records[i];
    Edge& e = out.edges[i];
    e.p0 = welded.positions[r.a];
    e.p1 = welded.positions[r.b];
    e.n0 = r.n0;
    e.n1 = r.n1;
    e.always = r.faces != 2 || glm::dot(r.n0, r.n1) < crease_cos;
    out.closed = out.closed && r.faces == 2;
  }
  return out;
}

}  // namespace dqanim::renderer
