#pragma once
/// \file
/// Triangle meshes in memory (the renderer's input) and built-in primitives generated in code.
///
/// Spaces: a mesh lives in its body frame (right-handed, units of the scene, typically metres or
/// the thesis's unit cube). Front faces wind counter-clockwise seen from outside. Hard edges (the
/// cube's faces) are made by *not sharing* vertices between faces: each face has its own vertices
/// with the face normal, so lighting is flat there; smooth surfaces share vertices with averaged
/// normals. The renderer derives its outline edges (creases, boundaries, silhouettes) from the
/// positions, so both layouts outline correctly.
///
/// Primitives are centred and oriented as their docs say; `z` is the long axis of cylinders,
/// cones and arrows (a z-up scene stands them upright).
///
/// Example:
///
///     const renderer::Mesh cube = renderer::makeCube(1.0f);  // centred, edges along the axes
///     auto handle = renderer.addMesh(cube);

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace dqanim::renderer {

/// An axis-aligned box [min, max]; empty when min > max in any coordinate.
struct Bounds {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};

  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  /// Grows the box to contain `p`.
  void add(const glm::vec3& p);
  /// Grows the box to contain `other`.
  void add(const Bounds& other);
  glm::vec3 centre() const { return 0.5f * (min + max); }
  /// The eight corners; corner c takes max.x when bit 0 of c is set (else min.x), max.y for bit 1
  /// and max.z for bit 2, so corners()[0] is min and corners()[7] is max.
  std::array<glm::vec3, 8> corners() const;
};

/// An indexed triangle mesh in its body frame (see the file comment).
struct Mesh {
  std::string name;                    ///< for messages: the file path or the primitive's name
  std::vector<glm::vec3> positions;    ///< body frame
  std::vector<glm::vec3> normals;      ///< unit vertex normals, one per position
  std::vector<glm::vec3> colours;      ///< per-vertex diffuse RGB in [0, 1] (sRGB); empty = white
  std::vector<std::uint32_t> indices;  ///< three per triangle, counter-clockwise from outside

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t triangleCount() const { return indices.size() / 3; }
  /// The bounding box of the positions (empty for an empty mesh).
  Bounds bounds() const;
  /// Appends `other` (its vertices, normals, colours and re-based indices). When exactly one of the
  /// two has colours, the other's vertices get white.
  void append(const Mesh& other);
};

/// The largest magnitude a position coordinate may have, in the units of the mesh (body frame).
///
/// Why 1e18: the renderer works in float and squares differences of positions (edge lengths,
/// face normals of the outline edges, the camera's framing). With |x| ≤ 1e18 such a square stays
/// below 3 · (2e18)² = 1.2e37, well inside FLT_MAX ≈ 3.4e38; a tetrahedron scaled to 1e20 rendered
/// a blank frame and blanked the other bodies with it (measured). No real mesh comes near it.
inline constexpr float kMaxMeshCoordinate = 1e18f;

/// Whether the mesh is well formed: indices a multiple of three and in range, one normal per
/// position, colours empty or one per position, every position, normal and colour finite and every
/// position coordinate within ±kMaxMeshCoordinate. Returns the first problem found, or "", e.g.
/// "vertex 0 (nan, 0, 0) is not finite" or "vertex 2 (1e+20, 0, 0) is out of range: coordinates
/// must lie within ±1e+18".
std::string validateMesh(const Mesh& mesh);

/// The cube [−size/2, size/2]³ (the thesis's cube [−1, 1]³ is makeCube(2)): 24 vertices, flat
/// faces, 12 triangles. Precondition: size > 0.
Mesh makeCube(float size);

/// The box [−x/2, x/2] × [−y/2, y/2] × [−z/2, z/2], flat faces. Precondition: sizes > 0.
Mesh makeBox(const glm::vec3& size);

/// A UV sphere of the given radius about the origin, smooth, with `segments` around z (≥ 3) and
/// `rings` from pole to pole (≥ 2).
Mesh makeSphere(float radius, int segments = 32, int rings = 16);

/// An icosphere: the icosahedron with each triangle split into four `subdivisions` times, pushed
/// onto the sphere of the given radius; 20·4^subdivisions triangles (6 → 81,920), smooth.
/// Precondition: 0 ≤ subdivisions ≤ 8.
Mesh makeIcosphere(float radius, int subdivisions);

/// A closed cylinder of the given radius along z from z = 0 to z = height: smooth side, flat caps.
/// Precondition: radius > 0, height > 0, segments ≥ 3.
Mesh makeCylinder(float radius, float height, int segments = 32);

/// A closed cone along z with its base disc (radius) at z = 0 and its apex at z = height; smooth
/// side, flat base. Precondition: radius > 0, height > 0, segments ≥ 3.
Mesh makeCone(float radius, float height, int segments = 32);

/// An arrow along z from the origin to z = length: a cylinder shaft of `shaft_radius` and a cone
/// head of `head_radius` and `head_length` (clamped to the length). Precondition: all > 0.
Mesh makeArrow(float length, float shaft_radius, float head_radius, float head_length,
               int segments = 24);

/// The square [−size/2, size/2]² in the plane z = 0, normal +z, two triangles (one-sided for
/// culling purposes; the renderer lights both sides).
Mesh makePlane(float size);

}  // namespace dqanim::renderer
