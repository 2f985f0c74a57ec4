// Outline edges: welding, creases, boundaries, non-manifold edges, closedness and the silhouette
// test (no GL).
#include "outline_edges.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace dqanim::renderer {
namespace {

long alwaysCount(const OutlineEdges& outline) {
  return std::count_if(outline.edges.begin(), outline.edges.end(),
                       [](const Edge& e) { return e.always; });
}

/// A mesh of the given triangles with one vertex per corner (nothing shared before welding).
Mesh triangles(const std::vector<std::array<glm::vec3, 3>>& corners) {
  Mesh m;
  for (const auto& t : corners) {
    for (const glm::vec3& p : t) {
      m.indices.push_back(static_cast<std::uint32_t>(m.positions.size()));
      m.positions.push_back(p);
      m.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  }
  return m;
}

TEST(OutlineEdges, CubeWeldsItsFacesIntoTwelveCreasesAndSixFlatDiagonals) {
  const OutlineEdges outline = extractEdges(makeCube(2.0f));
  EXPECT_EQ(outline.edges.size(), 18u);  // 24 unshared vertices weld into 8 corners
  EXPECT_EQ(alwaysCount(outline), 12);   // 90° creases; the diagonals join coplanar triangles
  EXPECT_TRUE(outline.closed);
}

TEST(OutlineEdges, PlaneHasFourBoundaryEdgesAndIsOpen) {
  const OutlineEdges outline = extractEdges(makePlane(1.0f));
  EXPECT_EQ(outline.edges.size(), 5u);
  EXPECT_EQ(alwaysCount(outline), 4);
  EXPECT_FALSE(outline.closed);
}

TEST(OutlineEdges, SmoothSphereHasNoCreases) {
  const OutlineEdges outline = extractEdges(makeIcosphere(1.0f, 2));
  EXPECT_EQ(alwaysCount(outline), 0);  // neighbouring faces differ by far less than 30°
  EXPECT_TRUE(outline.closed);
}

TEST(OutlineEdges, DegenerateTrianglesGiveNoEdges) {
  const Mesh m = triangles({{glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(2.0f, 0, 0)}});
  const OutlineEdges outline = extractEdges(m);
  EXPECT_TRUE(outline.edges.empty());
  EXPECT_FALSE(outline.closed);  // no edges: not a closed surface
}

TEST(OutlineEdges, NegativeZeroWeldsWithPositiveZero) {
  // Two triangles sharing the edge (0,0,0)–(1,0,0), written once with −0 coordinates.
  const Mesh m =
      triangles({{glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0, 1.0f, 0)},
                 {glm::vec3(1.0f, -0.0f, -0.0f), glm::vec3(-0.0f), glm::vec3(0, -1, 0)}});
  const OutlineEdges outline = extractEdges(m);
  EXPECT_EQ(outline.edges.size(), 5u);  // 6 without welding
  EXPECT_EQ(alwaysCount(outline), 4);   // the shared edge joins two coplanar faces
}

TEST(OutlineEdges, EdgesOfThreeFacesAreAlwaysDrawn) {
  const glm::vec3 a(0.0f), b(1.0f, 0.0f, 0.0f);
  const Mesh m = triangles(
      {{a, b, glm::vec3(0, 1, 0)}, {b, a, glm::vec3(0, -1, 0)}, {a, b, glm::vec3(0, 0, 1)}});
  const OutlineEdges outline = extractEdges(m);
  const auto shared = std::find_if(outline.edges.begin(), outline.edges.end(), [&](const Edge& e) {
    return (e.p0 == a && e.p1 == b) || (e.p0 == b && e.p1 == a);
  });
  ASSERT_NE(shared, outline.edges.end());
  EXPECT_TRUE(shared->always);
  EXPECT_EQ(shared->n1, -shared->n0);
  EXPECT_FALSE(outline.closed);
}

TEST(OutlineEdges, SilhouetteIsWhereOneFaceLooksTowardsTheEye) {
  // A ridge along x: faces tilted 45° to either side of +z.
  Edge ridge;
  ridge.p0 = glm::vec3(0.0f);
  ridge.p1 = glm::vec3(1.0f, 0.0f, 0.0f);
  ridge.n0 = glm::normalize(glm::vec3(0.0f, 1.0f, 1.0f));
  ridge.n1 = glm::normalize(glm::vec3(0.0f, -1.0f, 1.0f));
  const glm::vec3 unused(0.0f);
  // From above both faces look at the eye; from the side (beyond 45°) only one does.
  EXPECT_FALSE(showsAsOutline(ridge, glm::vec3(0.5f, 0.0f, 5.0f), unused, false));
  EXPECT_TRUE(showsAsOutline(ridge, glm::vec3(0.5f, 5.0f, 0.1f), unused, false));
  // Orthographic: the view direction decides, wherever the eye is.
  EXPECT_FALSE(showsAsOutline(ridge, unused, glm::vec3(0.0f, 0.0f, -1.0f), true));
  EXPECT_TRUE(showsAsOutline(ridge, unused, glm::vec3(0.0f, -1.0f, -0.1f), true));
  ridge.always = true;
  EXPECT_TRUE(showsAsOutline(ridge, glm::vec3(0.5f, 0.0f, 5.0f), unused, false));
}

}  // namespace
}  // namespace dqanim::renderer
