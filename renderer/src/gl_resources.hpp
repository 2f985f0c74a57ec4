#pragma once
/// \file
/// The GL objects a renderer owns: its framebuffers, the mesh and line programs with their uniform
/// locations, the line buffer, and the vertex arrays of uploaded meshes. Private to the renderer;
/// every function takes the context's function table and expects that context to be current.
/// Objects are released explicitly (release functions), because GL calls need the context current
/// and a destructor cannot report that it is not.

#include <glad/gl.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/mesh.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "frame_plan.hpp"
#include "gl_context.hpp"
#include "shader_limits.hpp"

namespace dqanim::renderer {

/// Single-sample frames are drawn in bands of rows whose colour and depth fit in this many bytes,
/// each band cleared, drawn, read back and averaged before the next: the band stays in the
/// processor's caches, where a whole 2 × 2-supersampled 640×480 frame (9.8 MB) does not. Clear,
/// readback and averaging were memory-bound. Measured on the 640×480 reference frame (CPU per
/// frame, one thread): whole frame 7.2 ms, 4 MiB bands 7.4, 2 MiB 6.5, 1 MiB 7.0, 0.5 MiB 7.8
/// (before each band skipped the draws outside it); docs/performance.md.
inline constexpr std::size_t kBandBytes = std::size_t{2} << 20;
/// The largest supersampling factor per axis (16 samples per pixel).
inline constexpr int kMaxSupersampleFactor = 4;

/// An error naming `where` and the GL implementation (`description`) when GL reports one.
Result<void> checkGl(const GladGLContext& g, const char* where, const std::string& description);

/// A framebuffer object with an RGBA8 colour and a 24-bit depth renderbuffer.
struct Framebuffer {
  GLuint fbo = 0, colour = 0, depth = 0;
};

/// Makes `out` w × h with `samples` samples (0: single-sampled). Errors: an incomplete
/// framebuffer (its status); the objects made stay in `out` for releaseFramebuffer().
Result<void> makeFramebuffer(const GladGLContext& g, Framebuffer& out, int samples, int w, int h);
void releaseFramebuffer(const GladGLContext& g, Framebuffer& fb);

/// A renderer's framebuffers and how it takes its samples.
struct Framebuffers {
  Framebuffer multisampled;  ///< GL multisampling: the whole image
  Framebuffer resolved;      ///< the multisampled one's blit target
  Framebuffer banded;        ///< single-sampled: factor × the width, band_rows rows
  Framebuffer whole;         ///< single-sampled, factor × the whole image; made on first use
  int factor = 1;            ///< supersampling factor per axis (1 = none)
  int band_rows = 0;         ///< framebuffer rows drawn at a time (a multiple of factor)
  int samples = 1;           ///< samples per pixel actually taken
  Antialiasing antialiasing = Antialiasing::kSupersample;
};

/// Makes the framebuffers for width × height images with `requested_samples` samples taken as
/// `requested` says (see Antialiasing): supersampling for 4, 9 or 16 samples within GL's size
/// limit, else multisampling. Errors: a size outside [1, GL_MAX_RENDERBUFFER_SIZE], a sample
/// count outside [1, GL_MAX_SAMPLES], an incomplete framebuffer, a GL error.
Result<void> createFramebuffers(const GladGLContext& g, Framebuffers& out, int width, int height,
                                int requested_samples, Antialiasing requested,
                                const std::string& description);
void releaseFramebuffers(const GladGLContext& g, Framebuffers& fbs);

struct MeshUniforms {
  GLint world_from_body, normal_matrix, clip_from_world, colour, opacity, light_direction,
      light_colour, ambient, eye, view_direction, orthographic, specular, shininess;
};
/// One variant of the mesh program (shaders::meshFragmentSource()).
struct MeshProgram {
  GLuint id = 0;
  MeshUniforms u{};
  bool frame_uniforms_set = false;  ///< the current band's camera and lights are loaded
};

/// The mesh program variants by light count and exact specular, compiled on first use.
class MeshPrograms {
 public:
  /// The program for `light_count` (0 … kMaxLights) lights with the exact or the fast specular
  /// term. Errors: the shader does not compile or link (the driver's log).
  Result<MeshProgram*> get(const GladGLContext& g, int light_count, bool exact_specular);
  /// The program for unlit items (MeshInstance::lit false): the variant without lights, kept
  /// apart because its ambient is 1 (the item's colour as it is) where the frame's is not.
  Result<MeshProgram*> getUnlit(const GladGLContext& g);
  /// Marks every variant's camera and lights as stale (a new band or frame).
  void forgetFrameUniforms();
  void release(const GladGLContext& g);
  /// The wall time spent compiling and linking variants so far, seconds.
  double compileSeconds() const { return compile_s_; }

 private:
  Result<MeshProgram*> build(const GladGLContext& g, MeshProgram& p, int light_count,
                             bool exact_specular);

  std::array<MeshProgram, 2 * (shaders::kMaxLights + 1)> variants_{};  // index 2·count + exact
  MeshProgram unlit_;
  double compile_s_ = 0.0;
};

struct LineUniforms {
  GLint clip_from_world, viewport, colour, use_vertex_colour;
};

/// The line program and the instance buffer its segments (LineInstance) are drawn from.
struct LinePipeline {
  GLuint program = 0;
  LineUniforms u{};
  GLuint vao = 0, vbo = 0;
  std::size_t capacity = 0;  ///< instances the buffer holds
};

/// Compiles the line program and makes its vertex array. Errors: as MeshPrograms::get(), a GL
/// error.
Result<void> createLinePipeline(const GladGLContext& g, LinePipeline& out,
                                const std::string& description);
/// Points the line vertex array's per-instance attributes at instance `first` of the buffer (GL
/// 3.3 has no base-instance draws). Precondition: the pipeline's vao and vbo are bound.
void pointLineAttributes(const GladGLContext& g, std::size_t first);
/// Copies `lines` into the instance buffer, growing it when they do not fit.
void uploadLines(const GladGLContext& g, LinePipeline& pipeline,
                 const std::vector<LineInstance>& lines);
void releaseLinePipeline(const GladGLContext& g, LinePipeline& pipeline);

/// An uploaded mesh's GL objects (its shape for planning is a MeshShape).
struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei index_count = 0;
};

/// Uploads the positions, normals, colours (white when it has none) and indices of `mesh`.
/// Errors: a GL error (naming the mesh). Precondition: validateMesh(mesh) is "".
Result<GpuMesh> uploadMesh(const GladGLContext& g, const Mesh& mesh,
                           const std::string& description);
void releaseMesh(const GladGLContext& g, GpuMesh& m);

}  // namespace dqanim::renderer
