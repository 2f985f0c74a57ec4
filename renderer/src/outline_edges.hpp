#pragma once
/// \file
/// The edges a mesh may show as outlines, found once when the mesh is uploaded, and the per-frame
/// test of which of them are silhouettes. Private to the renderer; GL-free.
///
/// Vertices are welded by their exact position bits first, so that the duplicated vertices of flat
/// faces (a cube's 24) share edges. An edge is drawn from every side (`always`) when it is a crease
/// (its faces' normals differ by more than kCreaseAngleDeg), a boundary (one face) or non-manifold
/// (more than two faces); otherwise only where it is a silhouette: one of its two faces towards the
/// eye, the other away.

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "dqanim/renderer/mesh.hpp"

namespace dqanim::renderer {

/// Edges whose face normals differ by more than this are creases (outlined from every side).
inline constexpr float kCreaseAngleDeg = 30.0f;

/// A mesh edge for outlines, in the body frame (see the file comment).
struct Edge {
  glm::vec3 p0, p1;  ///< its ends, body frame
  glm::vec3 n0, n1;  ///< the adjacent faces' unit normals (n1 unused when `always`)
  bool always = false;
};

/// A mesh's outline edges and whether the mesh is closed.
struct OutlineEdges {
  std::vector<Edge> edges;  ///< one per welded edge of a non-degenerate triangle
  bool closed = false;      ///< every edge has exactly two faces (and there is at least one edge)
};

/// The edges of `mesh` with the normals of the (up to) two faces that meet at each. Degenerate
/// triangles (zero area after welding) contribute no edges. Precondition: validateMesh(mesh) is "".
OutlineEdges extractEdges(const Mesh& mesh);

/// Whether `edge` is outlined when seen from `eye_body` (perspective) or along `forward_body`
/// (orthographic), both in the edge's body frame: always-edges are, the others where exactly one
/// face looks towards the eye. Testing in the body frame gives the world's answer for any affine
/// pose A, since normals map by A⁻ᵀ and the sign of n·(p − eye) is kept.
inline bool showsAsOutline(const Edge& edge, const glm::vec3& eye_body,
                           const glm::vec3& forward_body, bool orthographic) {
  if (edge.always) return true;
  const glm::vec3 to_edge = orthographic ? forward_body : 0.5f * (edge.p0 + edge.p1) - eye_body;
  return (glm::dot(edge.n0, to_edge) < 0.0f) != (glm::dot(edge.n1, to_edge) < 0.0f);
}

}  // namespace dqanim::renderer
