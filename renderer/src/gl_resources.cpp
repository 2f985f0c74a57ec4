// The renderer's GL objects (see gl_resources.hpp).
#include "gl_resources.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>

#include "dqanim/common/message_text.hpp"
#include "shaders.hpp"

namespace dqanim::renderer {
namespace {

/// One vertex of the mesh buffer, the layout of the mesh program's attributes 0–2.
struct Vertex {
  float position[3];
  float normal[3];
  float colour[3];
};

std::string hexCode(GLenum code) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", code);
  return text;
}

/// Single-sample framebuffer rows of factor × `width` pixels that fit in kBandBytes: a multiple
/// of `factor`, at least one image row and at most the whole image.
int bandRowsFor(int factor, int width, int height) {
  const std::size_t row_bytes = static_cast<std::size_t>(factor) * width * 8;  // RGBA8 + depth
  const auto fit = static_cast<int>(std::max<std::size_t>(1, kBandBytes / row_bytes));
  return std::min(factor * height, std::max(factor, fit / factor * factor));
}

/// The supersampling factor n for n² samples (2, 3 or 4), or 0 when `samples` is no such square.
int supersampleFactor(int samples) {
  int n = 1;
  while ((n + 1) * (n + 1) <= samples) ++n;
  return n > 1 && n <= kMaxSupersampleFactor && n * n == samples ? n : 0;
}

/// A multisampled image-sized framebuffer and its resolve target; `out.samples` is what GL gave.
Result<void> makeMultisampled(const GladGLContext& g, Framebuffers& out, int width, int height,
                              int samples) {
  if (auto made = makeFramebuffer(g, out.multisampled, samples, width, height); !made) return made;
  GLint actual = 0;
  g.BindRenderbuffer(GL_RENDERBUFFER, out.multisampled.colour);
  g.GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &actual);
  out.samples = std::max(1, static_cast<int>(actual));
  out.antialiasing = Antialiasing::kMultisample;
  out.band_rows = height;
  return makeFramebuffer(g, out.resolved, 0, width, height);
}

}  // namespace

Result<void> checkGl(const GladGLContext& g, const char* where, const std::string& description) {
  const GLenum error = g.GetError();
  if (error != GL_NO_ERROR) {
    return Error{"OpenGL error " + hexCode(error) + " in " + where + " (" + description + ")"};
  }
  return {};
}

Result<void> makeFramebuffer(const GladGLContext& g, Framebuffer& out, int samples, int w, int h) {
  g.GenFramebuffers(1, &out.fbo);
  g.BindFramebuffer(GL_FRAMEBUFFER, out.fbo);
  g.GenRenderbuffers(1, &out.colour);
  g.BindRenderbuffer(GL_RENDERBUFFER, out.colour);
  g.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
  g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, out.colour);
  g.GenRenderbuffers(1, &out.depth);
  g.BindRenderbuffer(GL_RENDERBUFFER, out.depth);
  g.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
  g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, out.depth);
  const GLenum status = g.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return Error{"the framebuffer with " + std::to_string(samples) +
                 " samples is incomplete (status " + hexCode(status) + ")"};
  }
  return {};
}

void releaseFramebuffer(const GladGLContext& g, Framebuffer& fb) {
  g.DeleteFramebuffers(1, &fb.fbo);
  GLuint renderbuffers[] = {fb.colour, fb.depth};
  g.DeleteRenderbuffers(2, renderbuffers);
  fb = {};
}

Result<void> createFramebuffers(const GladGLContext& g, Framebuffers& out, int width, int height,
                                int requested_samples, Antialiasing requested,
                                const std::string& description) {
  GLint max_size = 0, max_samples = 0;
  g.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  g.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (width < 1 || height < 1 || width > max_size || height > max_size) {
    return Error{"the image size " + std::to_string(width) + "x" + std::to_string(height) +
                 " is outside 1.." + std::to_string(max_size) + " pixels per side"};
  }
  // Supersampling needs a square sample count and factor × the size within GL's limit.
  // Single-sample framebuffers hold one band of rows (kBandBytes); multisampled ones the whole
  // image (llvmpipe resolves them with a blit).
  const int n = supersampleFactor(requested_samples);
  if (requested == Antialiasing::kSupersample && n > 0 && n * width <= max_size &&
      n * height <= max_size) {
    out.factor = n;
    out.antialiasing = Antialiasing::kSupersample;
    out.band_rows = bandRowsFor(n, width, height);
    if (auto made = makeFramebuffer(g, out.banded, 0, n * width, out.band_rows); !made) {
      return made;
    }
    out.samples = requested_samples;
  } else if (requested_samples < 1 || requested_samples > std::max(1, max_samples)) {
    return Error{"the sample count " + std::to_string(requested_samples) + " is outside 1.." +
                 std::to_string(std::max(1, max_samples)) + " (GL_MAX_SAMPLES of " + description +
                 ") and is not 4, 9 or 16 for supersampling"};
  } else if (requested_samples > 1) {
    if (auto made = makeMultisampled(g, out, width, height, requested_samples); !made) {
      return made;
    }
  } else {
    out.samples = 1;
    out.antialiasing = Antialiasing::kMultisample;
    out.band_rows = bandRowsFor(1, width, height);
    if (auto made = makeFramebuffer(g, out.banded, 0, width, out.band_rows); !made) return made;
  }
  return checkGl(g, "creating the framebuffers", description);
}

void releaseFramebuffers(const GladGLContext& g, Framebuffers& fbs) {
  for (Framebuffer* fb : {&fbs.multisampled, &fbs.resolved, &fbs.banded, &fbs.whole}) {
    releaseFramebuffer(g, *fb);
  }
}

Result<MeshProgram*> MeshPrograms::get(const GladGLContext& g, int light_count,
                                       bool exact_specular) {
  MeshProgram& p = variants_[static_cast<std::size_t>(2 * light_count + (exact_specular ? 1 : 0))];
  return build(g, p, light_count, exact_specular);
}

Result<MeshProgram*> MeshPrograms::getUnlit(const GladGLContext& g) {
  return build(g, unlit_, 0, false);
}

Result<MeshProgram*> MeshPrograms::build(const GladGLContext& g, MeshProgram& p, int light_count,
                                         bool exact_specular) {
  if (p.id != 0) return &p;
  const auto start = std::chrono::steady_clock::now();
  const std::string fragment = shaders::meshFragmentSource(light_count, exact_specular);
  auto built = shaders::buildProgram(g, "mesh", shaders::kMeshVertex, fragment.c_str());
  compile_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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

void MeshPrograms::forgetFrameUniforms() {
  for (MeshProgram& p : variants_) p.frame_uniforms_set = false;
  unlit_.frame_uniforms_set = false;
}

void MeshPrograms::release(const GladGLContext& g) {
  for (MeshProgram& p : variants_) {
    g.DeleteProgram(p.id);
    p = {};
  }
  g.DeleteProgram(unlit_.id);
  unlit_ = {};
}

Result<void> createLinePipeline(const GladGLContext& g, LinePipeline& out,
                                const std::string& description) {
  auto line = shaders::buildProgram(g, "line", shaders::kLineVertex, shaders::kFlatFragment);
  if (!line) return line.error();
  out.program = *line;
  const auto at = [&](const char* name) { return g.GetUniformLocation(out.program, name); };
  out.u = {at("u_clip_from_world"), at("u_viewport"), at("u_colour"), at("u_use_vertex_colour")};
  g.GenVertexArrays(1, &out.vao);
  g.GenBuffers(1, &out.vbo);
  g.BindVertexArray(out.vao);
  g.BindBuffer(GL_ARRAY_BUFFER, out.vbo);
  for (GLuint a = 0; a < 4; ++a) {
    g.EnableVertexAttribArray(a);
    g.VertexAttribDivisor(a, 1);
  }
  pointLineAttributes(g, 0);
  g.BindVertexArray(0);
  return checkGl(g, "creating the shaders", description);
}

void pointLineAttributes(const GladGLContext& g, std::size_t first) {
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

void uploadLines(const GladGLContext& g, LinePipeline& pipeline,
                 const std::vector<LineInstance>& lines) {
  if (lines.empty()) return;
  g.BindBuffer(GL_ARRAY_BUFFER, pipeline.vbo);
  const auto bytes = static_cast<GLsizeiptr>(lines.size() * sizeof(LineInstance));
  if (lines.size() > pipeline.capacity) {
    pipeline.capacity = lines.size();
    g.BufferData(GL_ARRAY_BUFFER, bytes, lines.data(), GL_STREAM_DRAW);
  } else {
    g.BufferSubData(GL_ARRAY_BUFFER, 0, bytes, lines.data());
  }
}

void releaseLinePipeline(const GladGLContext& g, LinePipeline& pipeline) {
  g.DeleteVertexArrays(1, &pipeline.vao);
  g.DeleteBuffers(1, &pipeline.vbo);
  g.DeleteProgram(pipeline.program);
  pipeline = {};
}

Result<GpuMesh> uploadMesh(const GladGLContext& g, const Mesh& mesh,
                           const std::string& description) {
  std::vector<Vertex> vertices(mesh.positions.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    storeVec3(vertices[i].position, mesh.positions[i]);
    storeVec3(vertices[i].normal, mesh.normals[i]);
    storeVec3(vertices[i].colour, mesh.colours.empty() ? glm::vec3(1.0f) : mesh.colours[i]);
  }
  GpuMesh m;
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
  if (auto ok = checkGl(g, "uploading a mesh", description); !ok) {
    releaseMesh(g, m);
    return Error{"mesh \"" + sanitizeForMessage(mesh.name) + "\": " + ok.error().message};
  }
  return m;
}

void releaseMesh(const GladGLContext& g, GpuMesh& m) {
  g.DeleteVertexArrays(1, &m.vao);
  GLuint buffers[] = {m.vbo, m.ebo};
  g.DeleteBuffers(2, buffers);
  m = {};
}

}  // namespace dqanim::renderer
