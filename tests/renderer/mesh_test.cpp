// Built-in primitives: well formed, closed, outward-facing, with the volumes and counts they claim.
#include "dqanim/renderer/mesh.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>

namespace dqanim::renderer {
namespace {

/// Signed volume Σ a·(b × c)/6 over the triangles: positive when they wind outward.
double signedVolume(const Mesh& m) {
  double v = 0.0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]),
        c(m.positions[m.indices[t + 2]]);
    v += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return v;
}

/// Whether every edge (positions welded exactly) is shared by exactly two triangles that run along
/// it in opposite directions: a closed, consistently oriented surface.
bool isClosedAndOriented(const Mesh& m) {
  using P = std::tuple<float, float, float>;
  std::map<std::pair<P, P>, int> directed;
  const auto key = [&](std::uint32_t i) {
    const glm::vec3& p = m.positions[i];
    return P(p.x + 0.0f, p.y + 0.0f, p.z + 0.0f);
  };
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      ++directed[{key(m.indices[t + e]), key(m.indices[t + (e + 1) % 3])}];
    }
  }
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) return false;
  }
  return true;
}

void expectWellFormed(const Mesh& m) {
  EXPECT_EQ(validateMesh(m), "") << m.name;
  for (const glm::vec3& n : m.normals) {
    ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << m.name;
  }
}

TEST(Primitives, CubeHasFlatFacesAndVolume) {
  const Mesh m = makeCube(2.0f);
  expectWellFormed(m);
  EXPECT_EQ(m.vertexCount(), 24u);  // four own vertices per face: hard edges
  EXPECT_EQ(m.triangleCount(), 12u);
  EXPECT_TRUE(isClosedAndOriented(m));
  EXPECT_NEAR(signedVolume(m), 8.0, 1e-5);
  EXPECT_EQ(m.bounds().min, glm::vec3(-1.0f));
  EXPECT_EQ(m.bounds().max, glm::vec3(1.0f));
  // Flat: every vertex normal is the axis of its face, pointing away from the centre.
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    const glm::vec3 n = m.normals[i];
    EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f, 1e-6f);
    EXPECT_GT(glm::dot(n, m.positions[i]), 0.0f);
  }
}

TEST(Primitives, BoxHasItsSizes) {
  const Mesh m = makeBox({1.0f, 2.0f, 3.0f});
  expectWellFormed(m);
  EXPECT_TRUE(isClosedAndOriented(m));
  EXPECT_NEAR(signedVolume(m), 6.0, 1e-5);
  EXPECT_EQ(m.bounds().max, glm::vec3(0.5f, 1.0f, 1.5f));
}

TEST(Primitives, SphereIsSmoothClosedAndNearTheTrueVolume) {
  const Mesh m = makeSphere(1.5f, 48, 24);
  expectWellFormed(m);
  EXPECT_TRUE(isClosedAndOriented(m));
  // An inscribed polyhedron: slightly less than 4/3 π r³ (1% at this resolution).
  const double exact = 4.0 / 3.0 * std::numbers::pi * 1.5 * 1.5 * 1.5;
  EXPECT_LT(signedVolume(m), exact);
  EXPECT_GT(signedVolume(m), 0.98 * exact);
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    EXPECT_NEAR(glm::length(m.positions[i]), 1.5f, 1e-5f);
    EXPECT_GT(glm::dot(m.normals[i], glm::normalize(m.positions[i])), 0.9999f);
  }
}

TEST(Primitives, IcosphereHas20Times4ToTheNTriangles) {
  for (int s = 0; s <= 3; ++s) {
    const Mesh m = makeIcosphere(1.0f, s);
    expectWellFormed(m);
    EXPECT_EQ(m.triangleCount(), 20u << (2 * s)) << "subdivisions " << s;
    EXPECT_TRUE(isClosedAndOriented(m)) << "subdivisions " << s;
    EXPECT_GT(signedVolume(m), 0.0);
  }
  const Mesh big = makeIcosphere(1.0f, 6);
  EXPECT_EQ(big.triangleCount(), 81920u);
  EXPECT_EQ(big.vertexCount(), 40962u);  // 10·4⁶ + 2, shared (smooth)
}

TEST(Primitives, CylinderConeArrowAreClosedWithTheirVolumes) {
  const int n = 64;
  // Inscribed regular n-gon area: (n/2) r² sin(2π/n).
  const double polygon = n / 2.0 * std::sin(2.0 * std::numbers::pi / n);
  const Mesh cylinder = makeCylinder(0.5f, 2.0f, n);
  expectWellFormed(cylinder);
  EXPECT_TRUE(isClosedAndOriented(cylinder));
  EXPECT_NEAR(signedVolume(cylinder), polygon * 0.25 * 2.0, 1e-4);
  EXPECT_EQ(cylinder.bounds().min.z, 0.0f);
  EXPECT_EQ(cylinder.bounds().max.z, 2.0f);

  const Mesh cone = makeCone(1.0f, 3.0f, n);
  expectWellFormed(cone);
  EXPECT_TRUE(isClosedAndOriented(cone));
  EXPECT_NEAR(signedVolume(cone), polygon * 3.0 / 3.0, 1e-4);

  const Mesh arrow = makeArrow(2.0f, 0.05f, 0.12f, 0.4f, n);
  expectWellFormed(arrow);
  EXPECT_NEAR(arrow.bounds().max.z, 2.0f, 1e-6f);
  EXPECT_NEAR(arrow.bounds().max.x, 0.12f, 1e-6f);
  EXPECT_GT(signedVolume(arrow), 0.0);
}

TEST(Primitives, PlaneFacesUp) {
  const Mesh m = makePlane(4.0f);
  expectWellFormed(m);
  EXPECT_EQ(m.triangleCount(), 2u);
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(m.bounds().max, glm::vec3(2.0f, 2.0f, 0.0f));
}

TEST(MeshHelpers, AppendRebasesIndicesAndFillsColours) {
  Mesh a = makePlane(1.0f);
  Mesh b = makePlane(1.0f);
  b.colours.assign(b.vertexCount(), glm::vec3(1.0f, 0.0f, 0.0f));
  a.append(b);
  EXPECT_EQ(validateMesh(a), "");
  EXPECT_EQ(a.vertexCount(), 8u);
  EXPECT_EQ(a.indices.back(), 4u + b.indices.back());
  ASSERT_EQ(a.colours.size(), 8u);
  EXPECT_EQ(a.colours.front(), glm::vec3(1.0f));             // a had none: white
  EXPECT_EQ(a.colours.back(), glm::vec3(1.0f, 0.0f, 0.0f));  // b's own
}

TEST(MeshHelpers, ValidateNamesTheProblem) {
  Mesh m = makePlane(1.0f);
  m.indices.push_back(0);
  EXPECT_EQ(validateMesh(m), "the index count is not a multiple of 3");
  m = makePlane(1.0f);
  m.indices[0] = 99;
  EXPECT_EQ(validateMesh(m), "an index is out of range");
  m = makePlane(1.0f);
  m.normals.pop_back();
  EXPECT_EQ(validateMesh(m), "there is not one normal per vertex");
}

TEST(MeshHelpers, BoundsCornersRunFromMinToMaxWithXInBitZero) {
  const Bounds b{glm::vec3(-1.0f, -2.0f, -3.0f), glm::vec3(4.0f, 5.0f, 6.0f)};
  const std::array<glm::vec3, 8> c = b.corners();
  EXPECT_EQ(c[0], b.min);
  EXPECT_EQ(c[7], b.max);
  EXPECT_EQ(c[1], glm::vec3(4.0f, -2.0f, -3.0f));  // bit 0: x
  EXPECT_EQ(c[2], glm::vec3(-1.0f, 5.0f, -3.0f));  // bit 1: y
  EXPECT_EQ(c[4], glm::vec3(-1.0f, -2.0f, 6.0f));  // bit 2: z
  Bounds around;
  for (const glm::vec3& p : c) around.add(p);
  EXPECT_EQ(around.min, b.min);
  EXPECT_EQ(around.max, b.max);
}

TEST(MeshHelpers, ValidateRefusesNonFiniteAndOutOfRangeValues) {
  Mesh m = makePlane(1.0f);
  m.positions[1].y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(validateMesh(m), "vertex 1 (0.5, nan, 0) is not finite");
  m = makePlane(1.0f);
  m.positions[2].z = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(validateMesh(m), "vertex 2 (0.5, 0.5, -inf) is not finite");
  m = makePlane(1.0f);
  m.positions[0].x = 2e18f;
  EXPECT_EQ(validateMesh(m),
            "vertex 0 (2e+18, -0.5, 0) is out of range: coordinates must lie within ±1e+18");
  m.positions[0].x = kMaxMeshCoordinate;  // the limit itself is in range
  EXPECT_EQ(validateMesh(m), "");
  m = makePlane(1.0f);
  m.normals[3].x = std::numeric_limits<float>::infinity();
  EXPECT_EQ(validateMesh(m), "the normal of vertex 3 (inf, 0, 1) is not finite");
  m = makePlane(1.0f);
  m.colours.assign(m.positions.size(), glm::vec3(1.0f));
  m.colours[0].g = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(validateMesh(m), "the colour of vertex 0 (1, nan, 1) is not finite");
}

}  // namespace
}  // namespace dqanim::renderer
