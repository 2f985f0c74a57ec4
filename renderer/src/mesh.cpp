// Built-in primitives and mesh helpers (see mesh.hpp).
#include "dqanim/renderer/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include "dqanim/common/assert.hpp"

namespace dqanim::renderer {
namespace {

/// cos and sin of 2π i / n with i taken modulo n, so that the seam vertex (i = n) has exactly the
/// coordinates of the first one and the edges weld there.
glm::vec2 circlePoint(int i, int n) {
  const float a =
      2.0f * std::numbers::pi_v<float> * static_cast<float>(i % n) / static_cast<float>(n);
  return {std::cos(a), std::sin(a)};
}

bool isFinite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// A float as printf's %g writes it (6 significant digits: "1e+20", "inf", "0.5"); any NaN as
/// "nan" (printf writes the sign bit, which 0 · inf sets on some machines and not on others).
std::string formatNumber(float x) {
  if (std::isnan(x)) return "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(x));
  return text;
}

/// "WHAT I (x, y, z)TAIL", the coordinates as formatNumber() writes them.
std::string vertexProblem(const char* what, std::size_t i, const glm::vec3& v,
                          const std::string& tail) {
  std::string text = what;
  text.append(std::to_string(i)).append(" (").append(formatNumber(v.x)).append(", ");
  text.append(formatNumber(v.y)).append(", ").append(formatNumber(v.z)).append(")").append(tail);
  return text;
}

/// Appends one flat quad (a, b, c, d counter-clockwise seen from outside) with its own vertices.
void addFlatQuad(Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (const glm::vec3& p : {a, b, c, d}) {
    m.positions.push_back(p);
    m.normals.push_back(n);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

/// A flat disc at height z facing +z (up) or −z, as a triangle fan around its own centre vertex.
void addDisc(Mesh& m, float radius, float z, bool up, int segments) {
  const glm::vec3 n(0.0f, 0.0f, up ? 1.0f : -1.0f);
  const auto centre = static_cast<std::uint32_t>(m.positions.size());
  m.positions.emplace_back(0.0f, 0.0f, z);
  m.normals.push_back(n);
  for (int i = 0; i < segments; ++i) {
    const glm::vec2 c = circlePoint(i, segments);
    m.positions.emplace_back(radius * c.x, radius * c.y, z);
    m.normals.push_back(n);
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t p = centre + 1 + static_cast<std::uint32_t>(i);
    const std::uint32_t q = centre + 1 + static_cast<std::uint32_t>((i + 1) % segments);
    if (up) {
      m.indices.insert(m.indices.end(), {centre, p, q});
    } else {
      m.indices.insert(m.indices.end(), {centre, q, p});
    }
  }
}

/// The smooth side of a frustum between radius r0 at z0 and r1 at z1 (r1 may be 0: a cone).
void addFrustumSide(Mesh& m, float r0, float z0, float r1, float z1, int segments) {
  // The side's normal leans by the slope: n ∝ (cos a, sin a, (r0 − r1)/(z1 − z0)).
  const float slope = (r0 - r1) / (z1 - z0);
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (int i = 0; i <= segments; ++i) {
    const glm::vec2 c = circlePoint(i, segments);
    m.positions.emplace_back(r0 * c.x, r0 * c.y, z0);
    m.normals.push_back(glm::normalize(glm::vec3(c, slope)));
    if (r1 > 0.0f) {
      m.positions.emplace_back(r1 * c.x, r1 * c.y, z1);
      m.normals.push_back(glm::normalize(glm::vec3(c, slope)));
    } else {
      // The apex: its normal points along the middle of the segment so the shading does not twist.
      const float a = 2.0f * std::numbers::pi_v<float> * (static_cast<float>(i) + 0.5f) /
                      static_cast<float>(segments);
      m.positions.emplace_back(0.0f, 0.0f, z1);
      m.normals.push_back(glm::normalize(glm::vec3(std::cos(a), std::sin(a), slope)));
    }
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t b0 = base + 2 * static_cast<std::uint32_t>(i);
    const std::uint32_t t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
    m.indices.insert(m.indices.end(), {b0, b1, t1});
    if (r1 > 0.0f) m.indices.insert(m.indices.end(), {b0, t1, t0});
  }
}

}  // namespace

void Bounds::add(const glm::vec3& p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void Bounds::add(const Bounds& other) {
  if (other.empty()) return;
  add(other.min);
  add(other.max);
}

std::array<glm::vec3, 8> Bounds::corners() const {
  std::array<glm::vec3, 8> out;
  for (int c = 0; c < 8; ++c) {
    out[static_cast<std::size_t>(c)] =
        glm::vec3((c & 1) ? max.x : min.x, (c & 2) ? max.y : min.y, (c & 4) ? max.z : min.z);
  }
  return out;
}

Bounds Mesh::bounds() const {
  Bounds b;
  for (const glm::vec3& p : positions) b.add(p);
  return b;
}

void Mesh::append(const Mesh& other) {
  const auto base = static_cast<std::uint32_t>(positions.size());
  if (colours.empty() != other.colours.empty()) {
    if (colours.empty()) colours.assign(positions.size(), glm::vec3(1.0f));
  }
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  if (!other.colours.empty()) {
    colours.insert(colours.end(), other.colours.begin(), other.colours.end());
  } else if (!colours.empty()) {
    colours.resize(positions.size(), glm::vec3(1.0f));
  }
  for (std::uint32_t i : other.indices) indices.push_back(base + i);
}

std::string validateMesh(const Mesh& mesh) {
  if (mesh.indices.size() % 3 != 0) return "the index count is not a multiple of 3";
  if (mesh.normals.size() != mesh.positions.size()) return "there is not one normal per vertex";
  if (!mesh.colours.empty() && mesh.colours.size() != mesh.positions.size()) {
    return "there is not one colour per vertex";
  }
  for (std::uint32_t i : mesh.indices) {
    if (i >= mesh.positions.size()) return "an index is out of range";
  }
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    if (!isFinite(p)) return vertexProblem("vertex ", i, p, " is not finite");
    if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) > kMaxMeshCoordinate) {
      return vertexProblem(
          "vertex ", i, p,
          " is out of range: coordinates must lie within ±" + formatNumber(kMaxMeshCoordinate));
    }
    if (!isFinite(mesh.normals[i])) {
      return vertexProblem("the normal of vertex ", i, mesh.normals[i], " is not finite");
    }
    if (!mesh.colours.empty() && !isFinite(mesh.colours[i])) {
      return vertexProblem("the colour of vertex ", i, mesh.colours[i], " is not finite");
    }
  }
  return "";
}

Mesh makeCube(float size) {
  DQANIM_ASSERT(size > 0.0f, "dqanim::renderer::makeCube(): the size must be positive");
  Mesh m = makeBox(glm::vec3(size));
  m.name = "cube";
  return m;
}

Mesh makeBox(const glm::vec3& size) {
  DQANIM_ASSERT(size.x > 0.0f && size.y > 0.0f && size.z > 0.0f,
                "dqanim::renderer::makeBox(): the sizes must be positive");
  const glm::vec3 h = 0.5f * size;
  Mesh m;
  m.name = "box";
  const auto p = [&](float x, float y, float z) { return glm::vec3(x * h.x, y * h.y, z * h.z); };
  addFlatQuad(m, p(1, -1, -1), p(1, 1, -1), p(1, 1, 1), p(1, -1, 1));      // +x
  addFlatQuad(m, p(-1, 1, -1), p(-1, -1, -1), p(-1, -1, 1), p(-1, 1, 1));  // −x
  addFlatQuad(m, p(1, 1, -1), p(-1, 1, -1), p(-1, 1, 1), p(1, 1, 1));      // +y
  addFlatQuad(m, p(-1, -1, -1), p(1, -1, -1), p(1, -1, 1), p(-1, -1, 1));  // −y
  addFlatQuad(m, p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1));      // +z
  addFlatQuad(m, p(-1, 1, -1), p(1, 1, -1), p(1, -1, -1), p(-1, -1, -1));  // −z
  return m;
}

Mesh makeSphere(float radius, int segments, int rings) {
  DQANIM_ASSERT(radius > 0.0f && segments >= 3 && rings >= 2,
                "dqanim::renderer::makeSphere(): needs radius > 0, segments >= 3 and rings >= 2");
  Mesh m;
  m.name = "sphere";
  for (int r = 0; r <= rings; ++r) {
    const float theta =
        std::numbers::pi_v<float> * static_cast<float>(r) / static_cast<float>(rings);  // from +z
    // Exact poles (sin π is not 0 in floats), so that the pole vertices weld.
    const float sin_theta = (r == 0 || r == rings) ? 0.0f : std::sin(theta);
    const float cos_theta = r == 0 ? 1.0f : (r == rings ? -1.0f : std::cos(theta));
    for (int s = 0; s <= segments; ++s) {
      const glm::vec2 c = circlePoint(s, segments);
      const glm::vec3 n(sin_theta * c.x, sin_theta * c.y, cos_theta);
      m.positions.push_back(radius * n);
      m.normals.push_back(n);
    }
  }
  const auto at = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      if (r != 0) m.indices.insert(m.indices.end(), {at(r, s), at(r + 1, s), at(r, s + 1)});
      if (r != rings - 1) {
        m.indices.insert(m.indices.end(), {at(r, s + 1), at(r + 1, s), at(r + 1, s + 1)});
      }
    }
  }
  return m;
}

Mesh makeIcosphere(float radius, int subdivisions) {
  DQANIM_ASSERT(radius > 0.0f && subdivisions >= 0 && subdivisions <= 8,
                "dqanim::renderer::makeIcosphere(): needs radius > 0 and 0 <= subdivisions <= 8");
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<glm::vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                              {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                              {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (glm::vec3& p : v) p = glm::normalize(p);
  std::vector<std::uint32_t> f = {0, 11, 5, 0, 5,  1,  0,  1,  7,  0,  7, 10, 0, 10, 11,
                                  1, 5,  9, 5, 11, 4,  11, 10, 2,  10, 7, 6,  7, 1,  8,
                                  3, 9,  4, 3, 4,  2,  3,  2,  6,  3,  6, 8,  3, 8,  9,
                                  4, 9,  5, 2, 4,  11, 6,  2,  10, 8,  6, 7,  9, 8,  1};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto [it, inserted] = midpoints.try_emplace({key.first, key.second}, 0u);
      if (inserted) {
        it->second = static_cast<std::uint32_t>(v.size());
        v.push_back(glm::normalize(v[a] + v[b]));
      }
      return it->second;
    };
    std::vector<std::uint32_t> next;
    next.reserve(f.size() * 4);
    for (std::size_t i = 0; i < f.size(); i += 3) {
      const std::uint32_t a = f[i], b = f[i + 1], c = f[i + 2];
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    f = std::move(next);
  }
  Mesh m;
  m.name = "icosphere";
  m.normals = v;
  m.positions.reserve(v.size());
  for (const glm::vec3& n : v) m.positions.push_back(radius * n);
  m.indices = std::move(f);
  return m;
}

Mesh makeCylinder(float radius, float height, int segments) {
  DQANIM_ASSERT(radius > 0.0f && height > 0.0f && segments >= 3,
                "dqanim::renderer::makeCylinder(): needs radius > 0, height > 0 and segments >= 3");
  Mesh m;
  m.name = "cylinder";
  addFrustumSide(m, radius, 0.0f, radius, height, segments);
  addDisc(m, radius, 0.0f, false, segments);
  addDisc(m, radius, height, true, segments);
  return m;
}

Mesh makeCone(float radius, float height, int segments) {
  DQANIM_ASSERT(radius > 0.0f && height > 0.0f && segments >= 3,
                "dqanim::renderer::makeCone(): needs radius > 0, height > 0 and segments >= 3");
  Mesh m;
  m.name = "cone";
  addFrustumSide(m, radius, 0.0f, 0.0f, height, segments);
  addDisc(m, radius, 0.0f, false, segments);
  return m;
}

Mesh makeArrow(float length, float shaft_radius, float head_radius, float head_length,
               int segments) {
  DQANIM_ASSERT(length > 0.0f && shaft_radius > 0.0f && head_radius > 0.0f && head_length > 0.0f,
                "dqanim::renderer::makeArrow(): the length and radii must be positive");
  const float head = std::min(head_length, length);
  const float shaft = length - head;
  Mesh m;
  if (shaft > 0.0f) {
    addFrustumSide(m, shaft_radius, 0.0f, shaft_radius, shaft, segments);
    addDisc(m, shaft_radius, 0.0f, false, segments);
  }
  Mesh cone = makeCone(head_radius, head, segments);
  for (glm::vec3& p : cone.positions) p.z += shaft;
  m.append(cone);
  m.name = "arrow";
  return m;
}

Mesh makePlane(float size) {
  DQANIM_ASSERT(size > 0.0f, "dqanim::renderer::makePlane(): the size must be positive");
  Mesh m;
  m.name = "plane";
  const float h = 0.5f * size;
  addFlatQuad(m, {-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0});
  return m;
}

}  // namespace dqanim::renderer
