// The offscreen renderer (see renderer.hpp).
#include "dqanim/renderer/renderer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <numeric>
#include <thread>
#include <unordered_map>
#include <vector>

#include "sample_average.hpp"
#include "shaders.hpp"

namespace dqanim::renderer {

std::vector<DirectionalLight> defaultLights() {
  // Camera space: x right, y up, −z into the picture; `direction` is the way the light travels.
  DirectionalLight key;  // from the upper left, slightly behind the camera
  key.direction = {0.55f, -0.70f, -0.45f};
  key.intensity = 0.85f;
  DirectionalLight fill;  // from the right, weaker, a little cooler
  fill.direction = {-0.80f, -0.15f, -0.55f};
  fill.intensity = 0.30f;
  fill.colour = {0.9f, 0.95f, 1.0f};
  DirectionalLight rim;  // from behind and above, to separate the silhouette from the background
  rim.direction = {0.0f, -0.55f, 0.85f};
  rim.intensity = 0.25f;
  return {key, fill, rim};
}

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The reference height for pixel widths (Polyline::width_px, Frame::outline_width_px).
constexpr float kReferenceHeightPx = 480.0f;
/// Edges whose face normals differ by more than this are creases (outlined from every side).
constexpr float kCreaseAngleDeg = 30.0f;
/// Arrow proportions relative to the shaft radius.
constexpr float kArrowHeadRadius = 2.6f;
constexpr float kArrowHeadLength = 7.0f;
constexpr float kDefaultShaftFraction = 0.025f;

struct Vertex {
  float position[3];
  float normal[3];
  float colour[3];
};

/// A mesh edge for outlines, in the body frame. `always` edges (creases, boundaries, edges of
/// more than two faces) are drawn from every side; the others only where they are silhouettes:
/// one adjacent face towards the eye, the other away.
struct Edge {
  glm::vec3 p0, p1;
  glm::vec3 n0, n1;  // the adjacent faces' normals (n1 unused when `always`)
  bool always = false;
};

struct LineInstance {
  float p0[3];
  float p1[3];
  float colour[4];
  float width;
};

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei index_count = 0;
  std::vector<Edge> edges;  // CPU side: the silhouette test runs per frame on the CPU
  bool closed = false;      // every edge has exactly two faces: back faces can be culled
  Bounds bounds;
};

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

void put(float* out, const glm::vec3& v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

/// The mesh's edges with the normals of the (up to) two faces that meet there; `closed` tells
/// whether every edge has exactly two faces.
std::vector<Edge> extractEdges(const Mesh& mesh, bool& closed) {
  std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> welded;
  std::vector<std::uint32_t> weld_of(mesh.positions.size());
  std::vector<glm::vec3> welded_positions;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    auto [it, inserted] =
        welded.try_emplace(keyOf(mesh.positions[i]), static_cast<std::uint32_t>(welded.size()));
    if (inserted) welded_positions.push_back(mesh.positions[i]);
    weld_of[i] = it->second;
  }
  struct Record {
    std::uint32_t a, b;
    glm::vec3 n0, n1;
    int faces;
  };
  std::unordered_map<std::uint64_t, std::uint32_t> edge_index;
  std::vector<Record> records;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t w[3] = {weld_of[mesh.indices[t]], weld_of[mesh.indices[t + 1]],
                                weld_of[mesh.indices[t + 2]]};
    const glm::vec3 cross = glm::cross(welded_positions[w[1]] - welded_positions[w[0]],
                                       welded_positions[w[2]] - welded_positions[w[0]]);
    const float length = glm::length(cross);
    if (!(length > 0.0f)) continue;  // degenerate triangle: no face normal, no edges
    const glm::vec3 n = cross / length;
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = std::min(w[e], w[(e + 1) % 3]);
      const std::uint32_t b = std::max(w[e], w[(e + 1) % 3]);
      if (a == b) continue;
      const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | b;
      auto [it, inserted] = edge_index.try_emplace(key, static_cast<std::uint32_t>(records.size()));
      if (inserted) {
        records.push_back({a, b, n, glm::vec3(0.0f), 1});
      } else {
        Record& r = records[it->second];
        if (r.faces == 1) {
          r.n1 = n;
        } else {
          r.n1 = -r.n0;  // non-manifold: always drawn
        }
        ++r.faces;
      }
    }
  }
  const float crease_cos = std::cos(glm::radians(kCreaseAngleDeg));
  closed = !records.empty();
  std::vector<Edge> edges(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    const Record& r = records[i];
    Edge& e = edges[i];
    e.p0 = welded_positions[r.a];
    e.p1 = welded_positions[r.b];
    e.n0 = r.n0;
    e.n1 = r.n1;
    e.always = r.faces != 2 || glm::dot(r.n0, r.n1) < crease_cos;
    closed = closed && r.faces == 2;
  }
  return edges;
}

/// Framebuffer rows (GL rows, bottom first) that a draw can touch: a band of rows skips the draws
/// that lie wholly outside it.
struct RowRange {
  float lo = -std::numeric_limits<float>::infinity();
  float hi = std::numeric_limits<float>::infinity();
  bool overlaps(int first, int rows) const {
    return hi >= static_cast<float>(first) && lo <= static_cast<float>(first + rows);
  }
};

/// The rows of `total` that the images of `points` span, widened by `margin` rows; all rows
/// when a point is at or behind the eye (its image is unbounded; the near plane clips it).
template <class Points>
RowRange rowsOf(const glm::mat4& clip_from_world, const Points& points, int total, float margin) {
  RowRange r{std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
  for (const glm::vec3& p : points) {
    const glm::vec4 c = clip_from_world * glm::vec4(p, 1.0f);
    if (!(c.w > 1e-6f)) return RowRange{};
    const float row = (c.y / c.w + 1.0f) * 0.5f * static_cast<float>(total);
    r.lo = std::min(r.lo, row - margin);
    r.hi = std::max(r.hi, row + margin);
  }
  return r;
}

/// A draw of one uploaded mesh with everything the mesh shader needs.
struct DrawItem {
  const GpuMesh* mesh = nullptr;
  glm::mat4 world_from_body{1.0f};
  glm::vec3 colour{1.0f};
  float opacity = 1.0f;
  bool outline = false;
  float specular = 0.25f;
  float shininess = 48.0f;
  float depth = 0.0f;  // view depth of the bounds centre, for sorting translucent items
  std::size_t order = 0;
  RowRange rows;  // framebuffer rows its bounds can cover
};

/// Maps the clip space of the whole framebuffer to that of its rows [first, first + rows) of
/// `total` (GL rows, bottom first): y′ = (y − c·w)/h, with h the band's share of the height and c
/// its centre in normalized device coordinates. The identity for the whole framebuffer.
glm::mat4 bandFromImage(int first, int rows, int total) {
  const float h = static_cast<float>(rows) / static_cast<float>(total);
  const float c = static_cast<float>(2 * first + rows) / static_cast<float>(total) - 1.0f;
  glm::mat4 m(1.0f);
  m[1][1] = 1.0f / h;  // glm: m[column][row]
  m[3][1] = -c / h;
  return m;
}

/// A rotation taking +z to the unit vector d (any one; used for arrows and axis lines).
glm::mat4 rotationFromZ(const glm::vec3& d) {
  const glm::vec3 z(0.0f, 0.0f, 1.0f);
  const float c = glm::dot(z, d);
  if (c > 0.999999f) return glm::mat4(1.0f);
  if (c < -0.999999f) return glm::rotate(glm::mat4(1.0f), glm::pi<float>(), glm::vec3(1, 0, 0));
  const glm::vec3 axis = glm::normalize(glm::cross(z, d));
  return glm::rotate(glm::mat4(1.0f), std::acos(std::clamp(c, -1.0f, 1.0f)), axis);
}

/// Output rows from this height on are converted on two threads.
constexpr int kParallelConvertRows = 128;
/// Single-sample frames are drawn in bands of rows whose colour and depth fit in this many bytes,
/// each band cleared, drawn, read back and averaged before the next: the band stays in the
/// processor's caches, where a whole 2 × 2-supersampled 640×480 frame (9.8 MB) does not. Clear,
/// readback and averaging were memory-bound. Measured on the 640×480 reference frame (CPU per
/// frame, one thread): whole frame 7.2 ms, 4 MiB bands 7.4, 2 MiB 6.5, 1 MiB 7.0, 0.5 MiB 7.8
/// (before each band skipped the draws outside it); docs/performance.md.
constexpr std::size_t kBandBytes = std::size_t{2} << 20;
/// Frames with more primitives (triangles, and two per line segment) than this are drawn in one
/// band: each band processes the geometry it overlaps again. Measured (CPU per frame, one
/// thread, 640×480, 2 × 2 supersampling, an icosphere with grid and axes): 5,120 triangles 7.6 ms
/// in bands against 8.5 whole, 20,480: 12.0 against 12.3, 81,920: 23.8 against 21.4.
constexpr std::size_t kBandedPrimitives = 30000;
/// The largest supersampling factor per axis (16 samples per pixel).
constexpr int kMaxSupersampleFactor = 4;

struct MeshUniforms {
  GLint world_from_body, normal_matrix, clip_from_world, colour, opacity, light_direction,
      light_colour, ambient, eye, view_direction, orthographic, specular, shininess;
};
/// One variant of the mesh program (shaders::meshFragmentSource()).
struct MeshProgram {
  GLuint id = 0;
  MeshUniforms u{};
  bool frame_uniforms_set = false;  // this frame's camera and lights are loaded
};
struct LineUniforms {
  GLint clip_from_world, viewport, colour, use_vertex_colour;
};

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<GlContext> context;
  int width = 0, height = 0, samples = 1;
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_colour = 0, resolve_depth = 0;
  // Single-sample drawing (supersampled or not): factor × the width, `band` rows, 1 sample.
  GLuint ss_fbo = 0, ss_colour = 0, ss_depth = 0;
  // The same for the whole image at once, made on first use: frames with much geometry
  // (kBandedPrimitives) are drawn in one band.
  GLuint whole_fbo = 0, whole_colour = 0, whole_depth = 0;
  int factor = 1;  // supersampling factor per axis (1 = none)
  int band = 0;    // framebuffer rows drawn at a time (a multiple of factor; see kBandBytes)
  Antialiasing antialiasing = Antialiasing::kSupersample;
  // Mesh programs by light count and exact specular (index 2·count + exact), built on first use.
  std::array<MeshProgram, 2 * (shaders::kMaxLights + 1)> mesh_programs{};
  GLuint line_program = 0;
  LineUniforms line_u{};
  GLuint line_vao = 0, line_vbo = 0;
  std::size_t line_capacity = 0;
  std::unordered_map<std::uint32_t, GpuMesh> meshes;
  std::uint32_t next_id = 1;
  MeshHandle cylinder, cone;  // built-in, for arrows and axis lines
  RenderTimings timings;
  std::vector<std::uint8_t> readback;
  int readback_threads = 2;

  const GladGLContext& gl() const { return context->gl(); }

  ~Impl() {
    if (!context || !context->makeCurrent()) return;
    const GladGLContext& g = gl();
    for (auto& [id, m] : meshes) freeMesh(m);
    g.DeleteVertexArrays(1, &line_vao);
    g.DeleteBuffers(1, &line_vbo);
    for (const MeshProgram& p : mesh_programs) g.DeleteProgram(p.id);
    g.DeleteProgram(line_program);
    GLuint fbos[] = {msaa_fbo, resolve_fbo, ss_fbo, whole_fbo};
    g.DeleteFramebuffers(4, fbos);
    GLuint rbs[] = {msaa_colour, msaa_depth, resolve_colour, resolve_depth,
                    ss_colour,   ss_depth,   whole_colour,   whole_depth};
    g.DeleteRenderbuffers(8, rbs);
  }

  void freeMesh(GpuMesh& m) const {
    const GladGLContext& g = gl();
    g.DeleteVertexArrays(1, &m.vao);
    GLuint buffers[] = {m.vbo, m.ebo};
    g.DeleteBuffers(2, buffers);
  }

  Result<void> checkGl(const char* where) const {
    const GLenum error = gl().GetError();
    if (error != GL_NO_ERROR) {
      char code[16];
      std::snprintf(code, sizeof code, "0x%04X", error);
      return Error{std::string("OpenGL error ") + code + " in " + where + " (" +
                   context->description() + ")"};
    }
    return {};
  }

  /// A framebuffer of w × h (0: the image size) with n samples (0: single-sampled), RGBA8 and
  /// 24-bit depth.
  Result<void> makeFramebuffer(GLuint& fbo, GLuint& colour, GLuint& depth, int n, int w = 0,
                               int h = 0) const {
    const GladGLContext& g = gl();
    if (w == 0) w = width, h = height;
    g.GenFramebuffers(1, &fbo);
    g.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    g.GenRenderbuffers(1, &colour);
    g.BindRenderbuffer(GL_RENDERBUFFER, colour);
    g.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_RGBA8, w, h);
    g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    g.GenRenderbuffers(1, &depth);
    g.BindRenderbuffer(GL_RENDERBUFFER, depth);
    g.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_DEPTH_COMPONENT24, w, h);
    g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    const GLenum status = g.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      char code[16];
      std::snprintf(code, sizeof code, "0x%04X", status);
      return Error{std::string("the framebuffer with ") + std::to_string(n) +
                   " samples is incomplete (status " + code + ")"};
    }
    return {};
  }

  Result<void> createFramebuffers(int requested_samples, Antialiasing requested) {
    const GladGLContext& g = gl();
    GLint max_size = 0, max_samples = 0;
    g.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    g.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (width < 1 || height < 1 || width > max_size || height > max_size) {
      return Error{"the image size " + std::to_string(width) + "x" + std::to_string(height) +
                   " is outside 1.." + std::to_string(max_size) + " pixels per side"};
    }
    const auto make = [&](GLuint& fbo, GLuint& colour, GLuint& depth, int n, int w = 0, int h = 0) {
      return makeFramebuffer(fbo, colour, depth, n, w, h);
    };
    // Supersampling needs a square sample count and factor × the size within GL's limit.
    int n = 1;
    while ((n + 1) * (n + 1) <= requested_samples) ++n;
    const bool square = n > 1 && n <= kMaxSupersampleFactor && n * n == requested_samples;
    // Single-sample framebuffers hold one band of rows (kBandBytes); multisampled ones the
    // whole image (llvmpipe resolves them with a blit).
    const auto band_rows = [&](int f) {
      const std::size_t row_bytes = static_cast<std::size_t>(f) * width * 8;  // RGBA8 + depth
      const auto fit = static_cast<int>(std::max<std::size_t>(1, kBandBytes / row_bytes));
      return std::min(f * height, std::max(f, fit / f * f));
    };
    if (requested == Antialiasing::kSupersample && square && n * width <= max_size &&
        n * height <= max_size) {
      factor = n;
      antialiasing = Antialiasing::kSupersample;
      band = band_rows(n);
      if (auto made = make(ss_fbo, ss_colour, ss_depth, 0, n * width, band); !made) {
        return made;
      }
      samples = requested_samples;
    } else if (requested_samples < 1 || requested_samples > std::max(1, max_samples)) {
      return Error{"the sample count " + std::to_string(requested_samples) + " is outside 1.." +
                   std::to_string(std::max(1, max_samples)) + " (GL_MAX_SAMPLES of " +
                   context->description() + ") and is not 4, 9 or 16 for supersampling"};
    } else if (requested_samples > 1) {
      if (auto made = make(msaa_fbo, msaa_colour, msaa_depth, requested_samples); !made) {
        return made;
      }
      GLint actual = 0;
      g.BindRenderbuffer(GL_RENDERBUFFER, msaa_colour);
      g.GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &actual);
      samples = std::max(1, static_cast<int>(actual));
      antialiasing = Antialiasing::kMultisample;
      band = height;
      if (auto made = make(resolve_fbo, resolve_colour, resolve_depth, 0); !made) return made;
    } else {
      samples = 1;
      antialiasing = Antialiasing::kMultisample;
      band = band_rows(1);
      if (auto made = make(ss_fbo, ss_colour, ss_depth, 0, width, band); !made) return made;
    }
    return checkGl("creating the framebuffers");
  }

  /// The mesh program for `light_count` lights with the exact or the fast specular term,
  /// compiled the first time it is asked for.
  Result<MeshProgram*> meshProgram(int light_count, bool exact_specular) {
    MeshProgram& p =
        mesh_programs[static_cast<std::size_t>(2 * light_count + (exact_specular ? 1 : 0))];
    if (p.id != 0) return &p;
    const GladGLContext& g = gl();
    const std::string fragment = shaders::meshFragmentSource(light_count, exact_specular);
    auto built = shaders::buildProgram(g, "mesh", shaders::kMeshVertex, fragment.c_str());
    if (!built) return built.error();
    p.id = *built;
    const auto at = [&](const char* name) { return g.GetUniformLocation(p.id, name); };
    p.u = {at("u_world_from_body"), at("u_normal_matrix"), at("u_clip_from_world"),
           at("u_colour"),          at("u_opacity"),       at("u_light_direction"),
           at("u_light_colour"),    at("u_ambient"),       at("u_eye"),
           at("u_view_direction"),  at("u_orthographic"),  at("u_specular"),
           at("u_shininess")};
    return &p;
  }

  Result<void> createPrograms() {
    const GladGLContext& g = gl();
    // The default lighting's program, so that a shader that does not compile fails create().
    if (auto mesh = meshProgram(static_cast<int>(defaultLights().size()), false); !mesh) {
      return mesh.error();
    }
    auto line = shaders::buildProgram(g, "line", shaders::kLineVertex, shaders::kFlatFragment);
    if (!line) return line.error();
    line_program = *line;
    const auto at = [&](GLuint p, const char* name) { return g.GetUniformLocation(p, name); };
    line_u = {at(line_program, "u_clip_from_world"), at(line_program, "u_viewport"),
              at(line_program, "u_colour"), at(line_program, "u_use_vertex_colour")};

    g.GenVertexArrays(1, &line_vao);
    g.GenBuffers(1, &line_vbo);
    g.BindVertexArray(line_vao);
    g.BindBuffer(GL_ARRAY_BUFFER, line_vbo);
    for (GLuint a = 0; a < 4; ++a) {
      g.EnableVertexAttribArray(a);
      g.VertexAttribDivisor(a, 1);
    }
    pointLineAttributes(0);
    g.BindVertexArray(0);
    return checkGl("creating the shaders");
  }

  /// Points the line VAO's per-instance attributes at instance `first` of the line buffer
  /// (GL 3.3 has no base-instance draws). Precondition: line_vao and line_vbo are bound.
  void pointLineAttributes(std::size_t first) const {
    const GladGLContext& g = gl();
    const auto stride = static_cast<GLsizei>(sizeof(LineInstance));
    const std::size_t base = first * sizeof(LineInstance);
    g.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(base + offsetof(LineInstance, p0)));
    g.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(base + offsetof(LineInstance, p1)));
    g.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(base + offsetof(LineInstance, colour)));
    g.VertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(base + offsetof(LineInstance, width)));
  }

  Result<MeshHandle> upload(const Mesh& mesh) {
    if (const std::string problem = validateMesh(mesh); !problem.empty()) {
      return Error{"mesh \"" + mesh.name + "\" cannot be uploaded: " + problem};
    }
    if (mesh.indices.empty()) {
      return Error{"mesh \"" + mesh.name + "\" cannot be uploaded: it has no triangles"};
    }
    if (auto made = context->makeCurrent(); !made) return made.error();
    const GladGLContext& g = gl();
    std::vector<Vertex> vertices(mesh.positions.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      put(vertices[i].position, mesh.positions[i]);
      put(vertices[i].normal, mesh.normals[i]);
      put(vertices[i].colour, mesh.colours.empty() ? glm::vec3(1.0f) : mesh.colours[i]);
    }
    GpuMesh m;
    m.edges = extractEdges(mesh, m.closed);
    m.bounds = mesh.bounds();
    m.index_count = static_cast<GLsizei>(mesh.indices.size());

    g.GenVertexArrays(1, &m.vao);
    g.BindVertexArray(m.vao);
    g.GenBuffers(1, &m.vbo);
    g.BindBuffer(GL_ARRAY_BUFFER, m.vbo);
    g.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), GL_STATIC_DRAW);
    g.GenBuffers(1, &m.ebo);
    g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
    g.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    g.EnableVertexAttribArray(0);
    g.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, position)));
    g.EnableVertexAttribArray(1);
    g.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, normal)));
    g.EnableVertexAttribArray(2);
    g.VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, colour)));

    g.BindVertexArray(0);
    if (auto ok = checkGl("uploading a mesh"); !ok) {
      freeMesh(m);
      return Error{"mesh \"" + mesh.name + "\": " + ok.error().message};
    }
    const std::uint32_t id = next_id++;
    meshes.emplace(id, m);
    return MeshHandle{id};
  }

  Result<void> render(const Frame& frame, image::Image& image, PixelFormat format);
  /// Output rows [first, last) of `image` from `readback`, which holds the band of framebuffer
  /// rows from `band_first` on (see averageRow()).
  void convertRows(image::Image& image, int first, int last, int band_first) const;
};

Result<Renderer> Renderer::create(int width, int height, int samples, GlBackend backend,
                                  Antialiasing antialiasing, GlLibrary library,
                                  int rasterizer_threads) {
  auto context = GlContext::create(backend, library, rasterizer_threads);
  if (!context) return context.error();
  auto impl = std::make_unique<Impl>();
  impl->context = std::move(*context);
  impl->width = width;
  impl->height = height;
  const auto fail = [&](const Error& e) {
    return Error{"cannot create the renderer: " + e.message};
  };
  if (auto made = impl->createFramebuffers(samples, antialiasing); !made) return fail(made.error());
  if (auto made = impl->createPrograms(); !made) return fail(made.error());
  auto cylinder = impl->upload(makeCylinder(1.0f, 1.0f, 24));
  if (!cylinder) return fail(cylinder.error());
  impl->cylinder = *cylinder;
  auto cone = impl->upload(makeCone(1.0f, 1.0f, 24));
  if (!cone) return fail(cone.error());
  impl->cone = *cone;
  return Renderer(std::move(impl));
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Result<MeshHandle> Renderer::addMesh(const Mesh& mesh) { return impl_->upload(mesh); }

void Renderer::removeMesh(MeshHandle handle) {
  if (handle == impl_->cylinder || handle == impl_->cone) return;
  auto it = impl_->meshes.find(handle.id);
  if (it == impl_->meshes.end() || !impl_->context->makeCurrent()) return;
  impl_->freeMesh(it->second);
  impl_->meshes.erase(it);
}

Bounds Renderer::meshBounds(MeshHandle handle) const {
  auto it = impl_->meshes.find(handle.id);
  return it == impl_->meshes.end() ? Bounds{} : it->second.bounds;
}

Result<image::Image> Renderer::render(const Frame& frame, PixelFormat format) {
  image::Image image;
  if (auto ok = impl_->render(frame, image, format); !ok) return ok.error();
  return image;
}

Result<void> Renderer::renderInto(const Frame& frame, image::Image& image, PixelFormat format) {
  return impl_->render(frame, image, format);
}

int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }
int Renderer::samples() const { return impl_->samples; }
Antialiasing Renderer::antialiasing() const { return impl_->antialiasing; }
GlBackend Renderer::backend() const { return impl_->context->backend(); }
const std::string& Renderer::glDescription() const { return impl_->context->description(); }
const RenderTimings& Renderer::lastTimings() const { return impl_->timings; }
void Renderer::setReadbackThreads(int threads) { impl_->readback_threads = threads; }

Result<void> Renderer::Impl::render(const Frame& frame, image::Image& image, PixelFormat format) {
  const Clock::time_point start = Clock::now();
  if (auto made = context->makeCurrent(); !made) return made.error();
  const GladGLContext& g = gl();
  // Pixel widths are in pixels of the framebuffer drawn into (factor × the image's); no line is
  // thinner than one image pixel.
  const float pixel_scale = static_cast<float>(factor * height) / kReferenceHeightPx;
  const auto min_width = static_cast<float>(factor);

  // --- Camera: view from the look-at; projection after the bounds are known.
  const Camera& camera = frame.camera;
  const glm::vec3 eye = camera.position;
  glm::vec3 forward = camera.target - eye;
  if (glm::length(forward) <= 0.0f) forward = glm::vec3(0.0f, 1.0f, 0.0f);
  forward = glm::normalize(forward);
  glm::vec3 up = camera.up;
  if (glm::length(glm::cross(forward, up)) < 1e-6f * glm::length(up) || glm::length(up) == 0.0f) {
    // Up parallel to the view: any perpendicular does.
    up = std::abs(forward.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  }
  const glm::mat4 view = glm::lookAt(eye, eye + forward, up);
  const bool orthographic = camera.projection == Camera::Projection::kOrthographic;
  const auto view_depth = [&](const glm::vec3& p) { return glm::dot(p - eye, forward); };

  // --- Items: the frame's meshes, then arrows, triads and axis lines as cylinders and cones.
  std::vector<DrawItem> items;
  items.reserve(frame.meshes.size() + 2 * frame.arrows.size() + 6 * frame.triads.size() +
                frame.axis_lines.size());
  for (std::size_t i = 0; i < frame.meshes.size(); ++i) {
    const MeshInstance& instance = frame.meshes[i];
    auto it = meshes.find(instance.mesh.id);
    if (it == meshes.end()) {
      return Error{"frame mesh " + std::to_string(i) + " refers to mesh handle " +
                   std::to_string(instance.mesh.id) + ", which this renderer does not hold"};
    }
    DrawItem item;
    item.mesh = &it->second;
    item.world_from_body = instance.world_from_body;
    item.colour = instance.colour;
    item.opacity = std::clamp(instance.opacity, 0.0f, 1.0f);
    item.outline = instance.outline;
    item.specular = instance.specular;
    item.shininess = instance.shininess;
    items.push_back(item);
  }
  const GpuMesh& cylinder_mesh = meshes.at(cylinder.id);
  const GpuMesh& cone_mesh = meshes.at(cone.id);
  const auto add_arrow = [&](const glm::vec3& origin, const glm::vec3& vector, glm::vec3 colour,
                             float opacity, float shaft_radius) {
    const float length = glm::length(vector);
    if (!(length > 0.0f)) return;
    const float r = shaft_radius > 0.0f ? shaft_radius : kDefaultShaftFraction * length;
    const float head = std::min(kArrowHeadLength * r, 0.5f * length);
    const glm::vec3 d = vector / length;
    const glm::mat4 orient = rotationFromZ(d);
    DrawItem shaft;
    shaft.mesh = &cylinder_mesh;
    shaft.world_from_body = glm::translate(glm::mat4(1.0f), origin) * orient *
                            glm::scale(glm::mat4(1.0f), glm::vec3(r, r, length - head));
    shaft.colour = colour;
    shaft.opacity = std::clamp(opacity, 0.0f, 1.0f);
    items.push_back(shaft);
    DrawItem tip = shaft;
    tip.mesh = &cone_mesh;
    tip.world_from_body =
        glm::translate(glm::mat4(1.0f), origin + (length - head) * d) * orient *
        glm::scale(glm::mat4(1.0f), glm::vec3(kArrowHeadRadius * r, kArrowHeadRadius * r, head));
    items.push_back(tip);
  };
  for (const Arrow& a : frame.arrows) {
    add_arrow(a.origin, a.vector, a.colour, a.opacity, a.shaft_radius);
  }
  const glm::vec3 axis_colours[3] = {
      {0.85f, 0.12f, 0.10f}, {0.10f, 0.62f, 0.15f}, {0.12f, 0.25f, 0.85f}};
  for (const AxisTriad& t : frame.triads) {
    const glm::vec3 origin(t.world_from_frame[3]);
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 basis(t.world_from_frame[k]);
      const float n = glm::length(basis);
      if (n > 0.0f)
        add_arrow(origin, basis * (t.length / n), axis_colours[k], t.opacity, t.shaft_radius);
    }
  }
  for (const AxisLine& line : frame.axis_lines) {
    const float n = glm::length(line.direction);
    if (!(n > 0.0f) || !(line.half_length > 0.0f) || !(line.radius > 0.0f)) continue;
    const glm::vec3 d = line.direction / n;
    DrawItem item;
    item.mesh = &cylinder_mesh;
    item.world_from_body =
        glm::translate(glm::mat4(1.0f), line.point - line.half_length * d) * rotationFromZ(d) *
        glm::scale(glm::mat4(1.0f), glm::vec3(line.radius, line.radius, 2.0f * line.half_length));
    item.colour = line.colour;
    item.opacity = std::clamp(line.opacity, 0.0f, 1.0f);
    items.push_back(item);
  }

  // --- Lines: polylines and grids as segments.
  std::vector<LineInstance> lines;
  const auto add_segment = [&](const glm::vec3& a, const glm::vec3& b, const glm::vec3& colour,
                               float opacity, float width_px) {
    LineInstance s{};
    put(s.p0, a);
    put(s.p1, b);
    s.colour[0] = colour.r;
    s.colour[1] = colour.g;
    s.colour[2] = colour.b;
    s.colour[3] = std::clamp(opacity, 0.0f, 1.0f);
    s.width = std::max(min_width, width_px * pixel_scale);
    lines.push_back(s);
  };
  const auto add_segment_px = [&](const glm::vec3& a, const glm::vec3& b, const glm::vec3& colour,
                                  float opacity, float width_px) {
    add_segment(a, b, colour, opacity, width_px / pixel_scale);
  };
  for (const Grid& grid : frame.grids) {
    const float extent = static_cast<float>(grid.half_count) * grid.spacing;
    for (int k = -grid.half_count; k <= grid.half_count; ++k) {
      const float offset = static_cast<float>(k) * grid.spacing;
      add_segment(grid.origin + offset * grid.u - extent * grid.v,
                  grid.origin + offset * grid.u + extent * grid.v, grid.colour, grid.opacity,
                  grid.width_px);
      add_segment(grid.origin + offset * grid.v - extent * grid.u,
                  grid.origin + offset * grid.v + extent * grid.u, grid.colour, grid.opacity,
                  grid.width_px);
    }
  }
  for (const Polyline& p : frame.polylines) {
    for (std::size_t k = 0; k + 1 < p.points.size(); ++k) {
      add_segment(p.points[k], p.points[k + 1], p.colour, p.opacity, p.width_px);
    }
    if (p.closed && p.points.size() > 2) {
      add_segment(p.points.back(), p.points.front(), p.colour, p.opacity, p.width_px);
    }
  }

  // --- Depth range from the bounds of everything drawn.
  float min_depth = std::numeric_limits<float>::max();
  float max_depth = -std::numeric_limits<float>::max();
  const auto include = [&](const glm::vec3& p) {
    const float d = view_depth(p);
    min_depth = std::min(min_depth, d);
    max_depth = std::max(max_depth, d);
  };
  for (std::size_t i = 0; i < items.size(); ++i) {
    DrawItem& item = items[i];
    item.order = i;
    const Bounds& b = item.mesh->bounds;
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 corner((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y,
                             (c & 4) ? b.max.z : b.min.z);
      include(glm::vec3(item.world_from_body * glm::vec4(corner, 1.0f)));
    }
    item.depth = view_depth(glm::vec3(item.world_from_body * glm::vec4(b.centre(), 1.0f)));
  }
  for (const LineInstance& s : lines) {
    include(glm::vec3(s.p0[0], s.p0[1], s.p0[2]));
    include(glm::vec3(s.p1[0], s.p1[1], s.p1[2]));
  }
  if (min_depth > max_depth) {  // nothing to draw
    min_depth = 0.1f;
    max_depth = 100.0f;
  }
  const float margin = 0.01f * std::max(max_depth - min_depth, 1e-3f);
  float near_plane = camera.near_plane;
  float far_plane = camera.far_plane;
  if (!(far_plane > 0.0f)) far_plane = max_depth + margin;
  if (!(near_plane > 0.0f) && !orthographic) {
    // Perspective: in front of the eye; never closer than far/10⁴ (24-bit depth precision).
    near_plane = std::max(min_depth - margin, far_plane * 1e-4f);
  } else if (camera.near_plane == 0.0f && orthographic) {
    near_plane = min_depth - margin;  // an orthographic camera may see behind its position
  }
  if (!(far_plane > near_plane)) far_plane = near_plane + 1.0f;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  glm::mat4 projection;
  if (orthographic) {
    const float h = 0.5f * camera.ortho_height;
    projection = glm::ortho(-h * aspect, h * aspect, -h, h, near_plane, far_plane);
  } else {
    const float fov = glm::radians(std::clamp(camera.fov_deg, 1e-3f, 179.0f));
    projection = glm::perspective(fov, aspect, near_plane, far_plane);
  }
  const glm::mat4 clip_from_world = projection * view;

  // --- Lights to world space.
  int light_count = 0;
  float light_direction[shaders::kMaxLights * 3] = {};
  float light_colour[shaders::kMaxLights * 3] = {};
  const glm::mat3 world_from_camera = glm::transpose(glm::mat3(view));
  for (const DirectionalLight& light : frame.lights) {
    if (light_count == shaders::kMaxLights) break;
    if (!(glm::length(light.direction) > 0.0f)) continue;
    const glm::vec3 d =
        glm::normalize(light.camera_space ? world_from_camera * light.direction : light.direction);
    put(light_direction + 3 * light_count, d);
    put(light_colour + 3 * light_count, light.colour * light.intensity);
    ++light_count;
  }

  // --- Draw, a band of framebuffer rows at a time (kBandBytes): each band is cleared, drawn
  // with the projection narrowed to its rows, finished, read back and averaged into its image
  // rows. Multisampled framebuffers are drawn whole (one band).
  const int full_rows = factor * height;
  glm::mat4 band_clip_from_world = clip_from_world;
  for (MeshProgram& p : mesh_programs) p.frame_uniforms_set = false;
  // The item's program variant with this frame's camera and lights loaded.
  const auto program_for = [&](const DrawItem& item) -> Result<MeshProgram*> {
    auto program = meshProgram(light_count, item.shininess < shaders::kMinFastShininess);
    if (!program) return program.error();
    MeshProgram& p = **program;
    g.UseProgram(p.id);
    if (!p.frame_uniforms_set) {
      g.UniformMatrix4fv(p.u.clip_from_world, 1, GL_FALSE, glm::value_ptr(band_clip_from_world));
      g.Uniform3fv(p.u.light_direction, shaders::kMaxLights, light_direction);
      g.Uniform3fv(p.u.light_colour, shaders::kMaxLights, light_colour);
      g.Uniform3fv(p.u.ambient, 1, glm::value_ptr(frame.ambient));
      g.Uniform3fv(p.u.eye, 1, glm::value_ptr(eye));
      g.Uniform3fv(p.u.view_direction, 1, glm::value_ptr(forward));
      g.Uniform1i(p.u.orthographic, orthographic ? 1 : 0);
      p.frame_uniforms_set = true;
    }
    return &p;
  };

  const auto draw_surface = [&](const DrawItem& item) -> Result<void> {
    auto program = program_for(item);
    if (!program) return program.error();
    const MeshUniforms& mesh_u = (*program)->u;
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(item.world_from_body)));
    g.UniformMatrix4fv(mesh_u.world_from_body, 1, GL_FALSE, glm::value_ptr(item.world_from_body));
    g.UniformMatrix3fv(mesh_u.normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
    g.Uniform3fv(mesh_u.colour, 1, glm::value_ptr(item.colour));
    g.Uniform1f(mesh_u.opacity, item.opacity);
    g.Uniform1f(mesh_u.specular, item.specular);
    g.Uniform1f(mesh_u.shininess, item.shininess);
    g.BindVertexArray(item.mesh->vao);
    g.DrawElements(GL_TRIANGLES, item.mesh->index_count, GL_UNSIGNED_INT, nullptr);
    return {};
  };
  // Outlines: the edges each outlined item shows this frame, selected on the CPU (cheaper on a
  // software rasterizer than one GPU instance per edge), appended to `lines` as segments.
  const float outline_width = std::max(min_width, frame.outline_width_px * pixel_scale);
  const auto collect_outline = [&](const DrawItem& item) {
    if (!item.outline) return;
    const glm::mat4& m = item.world_from_body;
    // The silhouette test runs in the body frame: for an affine map A with normals mapped by
    // A⁻ᵀ, the sign of n·(p − eye) is the same in both frames.
    const glm::mat4 body_from_world = glm::inverse(m);
    const glm::vec3 eye_body(body_from_world * glm::vec4(eye, 1.0f));
    const glm::vec3 forward_body(body_from_world * glm::vec4(forward, 0.0f));
    for (const Edge& e : item.mesh->edges) {
      if (!e.always) {
        const glm::vec3 to_edge = orthographic ? forward_body : 0.5f * (e.p0 + e.p1) - eye_body;
        if ((glm::dot(e.n0, to_edge) < 0.0f) == (glm::dot(e.n1, to_edge) < 0.0f)) continue;
      }
      add_segment_px(glm::vec3(m * glm::vec4(e.p0, 1.0f)), glm::vec3(m * glm::vec4(e.p1, 1.0f)),
                     frame.outline_colour, item.opacity, outline_width);
    }
  };
  const auto draw_lines = [&](std::size_t first, std::size_t count) {
    if (count == 0) return;
    g.UseProgram(line_program);
    g.BindVertexArray(line_vao);
    g.BindBuffer(GL_ARRAY_BUFFER, line_vbo);
    pointLineAttributes(first);
    g.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(count));
  };

  // Closed meshes cull their back faces (half the triangles); a mirroring transform flips the
  // winding, hence the front face per item.
  const auto set_culling = [&](const DrawItem& item) {
    if (item.mesh->closed) {
      g.Enable(GL_CULL_FACE);
      g.FrontFace(glm::determinant(glm::mat3(item.world_from_body)) < 0.0f ? GL_CW : GL_CCW);
    } else {
      g.Disable(GL_CULL_FACE);
    }
  };

  // Segments: grids and polylines, then the outlines of opaque items, then one range per
  // translucent item. All are uploaded at once.
  std::vector<const DrawItem*> translucent;
  for (const DrawItem& item : items) {
    if (item.opacity >= 1.0f) {
      collect_outline(item);
    } else if (item.opacity > 0.0f) {
      translucent.push_back(&item);
    }
  }
  std::stable_sort(translucent.begin(), translucent.end(),
                   [](const DrawItem* a, const DrawItem* b) { return a->depth > b->depth; });
  const std::size_t opaque_lines = lines.size();
  // The segments drawn after the opaque surfaces, in runs of solid and translucent ones (in
  // their order): solid runs are drawn without blending, which gives the same pixels (alpha 1
  // blends to the source exactly) for less work.
  std::vector<std::pair<std::size_t, std::size_t>> line_runs;
  std::vector<bool> run_blends;
  for (std::size_t i = 0; i < opaque_lines; ++i) {
    const bool blend = lines[i].colour[3] < 1.0f;
    if (line_runs.empty() || run_blends.back() != blend) {
      line_runs.emplace_back(i, 0);
      run_blends.push_back(blend);
    }
    ++line_runs.back().second;
  }
  std::vector<std::pair<std::size_t, std::size_t>> translucent_lines;
  for (const DrawItem* item : translucent) {
    const std::size_t first = lines.size();
    collect_outline(*item);
    translucent_lines.emplace_back(first, lines.size() - first);
  }
  // Much geometry: one band (every band processes the geometry it overlaps again).
  std::size_t primitives = 2 * lines.size();
  for (const DrawItem& item : items)
    primitives += static_cast<std::size_t>(item.mesh->index_count) / 3;
  const bool whole = band < full_rows && primitives > kBandedPrimitives;
  if (whole && whole_fbo == 0) {
    if (auto made = makeFramebuffer(whole_fbo, whole_colour, whole_depth, 0, factor * width,
                                    factor * height);
        !made) {
      return made;
    }
  }
  const GLuint target_fbo = samples > 1 && factor == 1 ? msaa_fbo : whole ? whole_fbo : ss_fbo;
  const int band_rows = target_fbo == ss_fbo ? band : full_rows;
  const int band_count = (full_rows + band_rows - 1) / band_rows;

  // Segment groups: the runs drawn after the opaque surfaces (grids, polylines, opaque outlines),
  // then each translucent item's outlines. With several bands, each band gets its own copy of
  // the segments that can reach it (in their order), so that no band processes the whole
  // frame's lines again.
  std::vector<std::pair<std::size_t, std::size_t>> groups = line_runs;
  const std::size_t first_item_group = groups.size();
  groups.insert(groups.end(), translucent_lines.begin(), translucent_lines.end());
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> band_groups(
      static_cast<std::size_t>(band_count), groups);
  std::vector<LineInstance> banded;
  if (band_count > 1) {
    for (DrawItem& item : items) {
      const Bounds& b = item.mesh->bounds;
      std::array<glm::vec3, 8> corners;
      for (int c = 0; c < 8; ++c) {
        corners[static_cast<std::size_t>(c)] =
            glm::vec3(item.world_from_body * glm::vec4((c & 1) ? b.max.x : b.min.x,
                                                       (c & 2) ? b.max.y : b.min.y,
                                                       (c & 4) ? b.max.z : b.min.z, 1.0f));
      }
      item.rows = rowsOf(clip_from_world, corners, full_rows, 2.0f);
    }
    std::vector<RowRange> segment_rows(lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const LineInstance& l = lines[i];
      const std::array<glm::vec3, 2> ends{glm::vec3(l.p0[0], l.p0[1], l.p0[2]),
                                          glm::vec3(l.p1[0], l.p1[1], l.p1[2])};
      segment_rows[i] = rowsOf(clip_from_world, ends, full_rows, 0.5f * l.width + 2.0f);
    }
    for (int b = 0; b < band_count; ++b) {
      const int band_first = b * band_rows;
      const int rows = std::min(band_rows, full_rows - band_first);
      for (std::size_t k = 0; k < groups.size(); ++k) {
        const std::size_t start_index = banded.size();
        for (std::size_t i = groups[k].first; i < groups[k].first + groups[k].second; ++i) {
          if (segment_rows[i].overlaps(band_first, rows)) banded.push_back(lines[i]);
        }
        band_groups[static_cast<std::size_t>(b)][k] = {start_index, banded.size() - start_index};
      }
    }
  }
  const std::vector<LineInstance>& uploaded = band_count > 1 ? banded : lines;
  if (!uploaded.empty()) {
    g.BindBuffer(GL_ARRAY_BUFFER, line_vbo);
    const auto bytes = static_cast<GLsizeiptr>(uploaded.size() * sizeof(LineInstance));
    if (uploaded.size() > line_capacity) {
      line_capacity = uploaded.size();
      g.BufferData(GL_ARRAY_BUFFER, bytes, uploaded.data(), GL_STREAM_DRAW);
    } else {
      g.BufferSubData(GL_ARRAY_BUFFER, 0, bytes, uploaded.data());
    }
  }

  const int channels = format == PixelFormat::kRgba ? 4 : 3;
  if (image.width != width || image.height != height || image.channels != channels) {
    image = image::Image(width, height, channels);
  }
  const int read_width = factor * width;
  readback.resize(static_cast<std::size_t>(read_width) * static_cast<std::size_t>(band_rows) * 4);
  timings.draw_s = secondsSince(start);  // the frame's preparation, then each band's drawing
  timings.readback_s = 0.0;
  for (int first = 0; first < full_rows; first += band_rows) {
    const Clock::time_point band_start = Clock::now();
    const int rows = std::min(band_rows, full_rows - first);
    const auto& band_lines = band_groups[static_cast<std::size_t>(first / band_rows)];
    band_clip_from_world = bandFromImage(first, rows, full_rows) * clip_from_world;
    for (MeshProgram& p : mesh_programs) p.frame_uniforms_set = false;
    g.BindFramebuffer(GL_FRAMEBUFFER, target_fbo);
    g.Viewport(0, 0, read_width, rows);
    g.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    g.DepthMask(GL_TRUE);
    g.ClearColor(frame.background.r, frame.background.g, frame.background.b, frame.background.a);
    g.ClearDepth(1.0);
    g.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    g.Enable(GL_DEPTH_TEST);
    g.DepthFunc(GL_LEQUAL);
    g.Disable(GL_CULL_FACE);
    if (samples > 1) g.Enable(GL_MULTISAMPLE);
    // Straight alpha for colour; alpha itself accumulates coverage ("over").
    g.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    g.UseProgram(line_program);
    g.UniformMatrix4fv(line_u.clip_from_world, 1, GL_FALSE, glm::value_ptr(band_clip_from_world));
    g.Uniform2f(line_u.viewport, static_cast<float>(read_width), static_cast<float>(rows));
    g.Uniform1i(line_u.use_vertex_colour, 1);

    // Opaque surfaces, pushed back slightly so that outlines on them win the depth test.
    g.Disable(GL_BLEND);
    g.PolygonOffset(1.0f, 1.0f);
    g.Enable(GL_POLYGON_OFFSET_FILL);
    for (const DrawItem& item : items) {
      if (item.opacity < 1.0f || !item.rows.overlaps(first, rows)) continue;
      set_culling(item);
      if (auto ok = draw_surface(item); !ok) return ok;
    }
    g.Disable(GL_POLYGON_OFFSET_FILL);
    g.Disable(GL_CULL_FACE);

    // Lines and opaque outlines (depth tested), each run blended or not.
    for (std::size_t r = 0; r < line_runs.size(); ++r) {
      if (run_blends[r]) {
        g.Enable(GL_BLEND);
      } else {
        g.Disable(GL_BLEND);
      }
      draw_lines(band_lines[r].first, band_lines[r].second);
    }
    g.Enable(GL_BLEND);

    // Translucent surfaces, farthest first; each one's depth first so only its front surface shows.
    for (std::size_t k = 0; k < translucent.size(); ++k) {
      const DrawItem& item = *translucent[k];
      if (!item.rows.overlaps(first, rows)) {
        draw_lines(band_lines[first_item_group + k].first, band_lines[first_item_group + k].second);
        continue;
      }
      set_culling(item);
      g.Enable(GL_POLYGON_OFFSET_FILL);
      g.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      g.DepthMask(GL_TRUE);
      if (auto ok = draw_surface(item); !ok) return ok;
      g.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      g.DepthMask(GL_FALSE);
      if (auto ok = draw_surface(item); !ok) return ok;
      g.Disable(GL_POLYGON_OFFSET_FILL);
      g.Disable(GL_CULL_FACE);
      draw_lines(band_lines[first_item_group + k].first, band_lines[first_item_group + k].second);
      g.DepthMask(GL_TRUE);
    }
    g.BindVertexArray(0);

    // Resolve the samples (multisampling; supersamples are averaged on the CPU below) and finish,
    // so that the draw time includes rasterization.
    GLuint read_fbo = target_fbo;
    if (target_fbo == msaa_fbo) {
      g.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
      g.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
      g.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      read_fbo = resolve_fbo;
    }
    g.Finish();
    if (auto ok = checkGl("drawing the frame"); !ok) return ok;
    const Clock::time_point drawn = Clock::now();
    timings.draw_s += std::chrono::duration<double>(drawn - band_start).count();

    // Read back as RGBA (Mesa's memcpy path; GL_RGB goes through a generic conversion), then
    // average the supersamples, drop alpha and flip rows (GL's row 0 is the bottom) in one pass.
    g.BindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
    g.PixelStorei(GL_PACK_ALIGNMENT, 4);
    g.ReadPixels(0, 0, read_width, rows, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
    if (auto ok = checkGl("reading the frame back"); !ok) return ok;
    // Image rows [top, bottom) come from this band (GL rows [first, first + rows)).
    const int top = height - (first + rows) / factor, bottom = height - first / factor;
    // Two halves on two threads for tall bands (llvmpipe's threads are idle by now).
    const int split = readback_threads > 1 && bottom - top >= kParallelConvertRows &&
                              std::thread::hardware_concurrency() > 1
                          ? (top + bottom) / 2
                          : top;
    if (split > top) {
      std::thread upper([&] { convertRows(image, top, split, first); });
      convertRows(image, split, bottom, first);
      upper.join();
    } else {
      convertRows(image, top, bottom, first);
    }
    timings.readback_s += secondsSince(drawn);
  }
  return {};
}

void Renderer::Impl::convertRows(image::Image& image, int first, int last, int band_first) const {
  const int channels = image.channels;
  const std::size_t read_row = static_cast<std::size_t>(factor * width) * 4;
  for (int y = first; y < last; ++y) {
    // Output row y (top first) comes from the factor rows starting at GL row factor·(height−1−y),
    // row factor·(height−1−y) − band_first of the band in `readback`.
    const int gl_row = factor * (height - 1 - y) - band_first;
    const std::uint8_t* in = readback.data() + static_cast<std::size_t>(gl_row) * read_row;
    std::uint8_t* out = image.pixels.data() + static_cast<std::size_t>(y) * width * channels;
    averageRow(in, read_row, factor, width, out, channels);
  }
}

}  // namespace dqanim::renderer
