// Drawing a planned frame band by band (see band_drawer.hpp).
#include "band_drawer.hpp"

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "shaders.hpp"

namespace dqanim::renderer {

BandDrawer::BandDrawer(const GladGLContext& g, const FramePlan& plan, MeshPrograms& programs,
                       const LinePipeline& lines,
                       const std::unordered_map<std::uint32_t, GpuMesh>& meshes,
                       const BandTarget& target)
    : g_(g), plan_(plan), programs_(programs), lines_(lines), target_(target) {
  gpu_meshes_.reserve(plan.items.size());
  for (const DrawItem& item : plan.items) gpu_meshes_.push_back(&meshes.at(item.mesh));
}

Result<void> BandDrawer::draw(const BandPlan& band) {
  begin(band);
  if (auto ok = drawOpaque(band); !ok) return ok;
  drawLineRuns(band);
  if (auto ok = drawTranslucent(band); !ok) return ok;
  g_.BindVertexArray(0);
  resolve();
  return {};
}

GLuint BandDrawer::readFramebuffer() const {
  return target_.resolve_fbo != 0 ? target_.resolve_fbo : target_.fbo;
}

void BandDrawer::begin(const BandPlan& band) const {
  programs_.forgetFrameUniforms();
  g_.BindFramebuffer(GL_FRAMEBUFFER, target_.fbo);
  g_.Viewport(0, 0, target_.width, band.rows);
  g_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  g_.DepthMask(GL_TRUE);
  const glm::vec4& background = plan_.background;
  g_.ClearColor(background.r, background.g, background.b, background.a);
  g_.ClearDepth(1.0);
  g_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  g_.Enable(GL_DEPTH_TEST);
  g_.DepthFunc(GL_LEQUAL);
  g_.Disable(GL_CULL_FACE);
  if (target_.multisample) g_.Enable(GL_MULTISAMPLE);
  // Straight alpha for colour; alpha itself accumulates coverage ("over").
  g_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (lines_.program == 0) return;  // a frame without lines: the program is not compiled
  g_.UseProgram(lines_.program);
  g_.UniformMatrix4fv(lines_.u.clip_from_world, 1, GL_FALSE, glm::value_ptr(band.clip_from_world));
  g_.Uniform2f(lines_.u.viewport, static_cast<float>(target_.width), static_cast<float>(band.rows));
  g_.Uniform1i(lines_.u.use_vertex_colour, 1);
}

Result<void> BandDrawer::drawOpaque(const BandPlan& band) {
  // Pushed back slightly so that outlines on them win the depth test.
  g_.Disable(GL_BLEND);
  g_.PolygonOffset(1.0f, 1.0f);
  g_.Enable(GL_POLYGON_OFFSET_FILL);
  for (const std::size_t i : band.opaque) {
    setCulling(plan_.items[i]);
    if (auto ok = drawSurface(i, band); !ok) return ok;
  }
  g_.Disable(GL_POLYGON_OFFSET_FILL);
  g_.Disable(GL_CULL_FACE);
  return {};
}

void BandDrawer::drawLineRuns(const BandPlan& band) const {
  // Depth tested against the opaque surfaces.
  for (const LineRun& run : band.line_runs) {
    if (run.blend) {
      g_.Enable(GL_BLEND);
    } else {
      g_.Disable(GL_BLEND);
    }
    drawLines(run.range);
  }
  g_.Enable(GL_BLEND);
}

Result<void> BandDrawer::drawTranslucent(const BandPlan& band) {
  for (const TranslucentDraw& t : band.translucent) {
    if (!t.surface) {
      drawLines(t.outline);
      continue;
    }
    setCulling(plan_.items[t.item]);
    // Depth first, so that only the front surface blends below.
    g_.Enable(GL_POLYGON_OFFSET_FILL);
    g_.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    g_.DepthMask(GL_TRUE);
    if (auto ok = drawSurface(t.item, band); !ok) return ok;
    g_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    g_.DepthMask(GL_FALSE);
    if (auto ok = drawSurface(t.item, band); !ok) return ok;
    g_.Disable(GL_POLYGON_OFFSET_FILL);
    g_.Disable(GL_CULL_FACE);
    drawLines(t.outline);
    g_.DepthMask(GL_TRUE);
  }
  return {};
}

void BandDrawer::resolve() const {
  // Multisampling resolves here; supersamples are averaged on the CPU after readback.
  if (target_.resolve_fbo == 0) return;
  g_.BindFramebuffer(GL_READ_FRAMEBUFFER, target_.fbo);
  g_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target_.resolve_fbo);
  g_.BlitFramebuffer(0, 0, target_.resolve_width, target_.resolve_height, 0, 0,
                     target_.resolve_width, target_.resolve_height, GL_COLOR_BUFFER_BIT,
                     GL_NEAREST);
}

Result<MeshProgram*> BandDrawer::programFor(const DrawItem& item, const BandPlan& band) {
  auto program =
      item.lit ? programs_.get(g_, plan_.lights.count, item.shininess < shaders::kMinFastShininess)
               : programs_.getUnlit(g_);
  if (!program) return program.error();
  MeshProgram& p = **program;
  g_.UseProgram(p.id);
  if (!p.frame_uniforms_set) {
    const CameraPlan& camera = plan_.camera;
    // Unlit: no lights and an ambient of one give the item's colour as it is.
    const glm::vec3 ambient = item.lit ? plan_.ambient : glm::vec3(1.0f);
    g_.UniformMatrix4fv(p.u.clip_from_world, 1, GL_FALSE, glm::value_ptr(band.clip_from_world));
    g_.Uniform3fv(p.u.light_direction, shaders::kMaxLights, plan_.lights.direction.data());
    g_.Uniform3fv(p.u.light_colour, shaders::kMaxLights, plan_.lights.colour.data());
    g_.Uniform3fv(p.u.ambient, 1, glm::value_ptr(ambient));
    g_.Uniform3fv(p.u.eye, 1, glm::value_ptr(camera.eye));
    g_.Uniform3fv(p.u.view_direction, 1, glm::value_ptr(camera.forward));
    g_.Uniform1i(p.u.orthographic, camera.orthographic ? 1 : 0);
    p.frame_uniforms_set = true;
  }
  return &p;
}

Result<void> BandDrawer::drawSurface(std::size_t i, const BandPlan& band) {
  const DrawItem& item = plan_.items[i];
  auto program = programFor(item, band);
  if (!program) return program.error();
  const MeshUniforms& u = (*program)->u;
  // Normals map by the inverse transpose of the linear part.
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(item.world_from_body)));
  g_.UniformMatrix4fv(u.world_from_body, 1, GL_FALSE, glm::value_ptr(item.world_from_body));
  g_.UniformMatrix3fv(u.normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
  g_.Uniform3fv(u.colour, 1, glm::value_ptr(item.colour));
  g_.Uniform1f(u.opacity, item.opacity);
  g_.Uniform1f(u.specular, item.specular);
  g_.Uniform1f(u.shininess, item.shininess);
  const GpuMesh& mesh = *gpu_meshes_[i];
  g_.BindVertexArray(mesh.vao);
  g_.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  return {};
}

void BandDrawer::drawLines(const LineRange& range) const {
  if (range.count == 0) return;
  g_.UseProgram(lines_.program);
  g_.BindVertexArray(lines_.vao);
  g_.BindBuffer(GL_ARRAY_BUFFER, lines_.vbo);
  pointLineAttributes(g_, range.first);
  g_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(range.count));
}

void BandDrawer::setCulling(const DrawItem& item) const {
  if (item.shape->closed) {
    g_.Enable(GL_CULL_FACE);
    g_.FrontFace(glm::determinant(glm::mat3(item.world_from_body)) < 0.0f ? GL_CW : GL_CCW);
  } else {
    g_.Disable(GL_CULL_FACE);
  }
}

}  // namespace dqanim::renderer
