#pragma once
/// \file
/// The GL calls that draw a planned frame (frame_plan.hpp) one band of framebuffer rows at a
/// time. Per band: clear to the background; opaque surfaces with depth test, pushed back slightly
/// so that outlines on them win the depth test; the segment runs (grids, polylines, opaque
/// outlines), blended or not; the translucent items back to front, each one's depth first so that
/// only its front surface blends, then its outline; for a multisampled framebuffer, the resolve
/// blit. Which items and segments a band draws was decided by the plan. Private to the renderer.

#include <glad/gl.h>

#include <unordered_map>
#include <vector>

#include "dqanim/common/result.hpp"
#include "frame_plan.hpp"
#include "gl_context.hpp"
#include "gl_resources.hpp"

namespace dqanim::renderer {

/// Where a frame is drawn.
struct BandTarget {
  GLuint fbo = 0;            ///< drawn into
  GLuint resolve_fbo = 0;    ///< blit target of a multisampled `fbo`; 0 for a single-sampled one
  int width = 0;             ///< framebuffer pixels per row
  int resolve_width = 0;     ///< the resolve blit's size (the image's), when resolve_fbo is set
  int resolve_height = 0;    ///< as resolve_width
  bool multisample = false;  ///< enable GL_MULTISAMPLE (more than one sample per pixel)
};

/// Draws the bands of one frame plan. Holds references to its arguments: they must outlive it.
class BandDrawer {
 public:
  /// Precondition: the plan's segments (FramePlan::uploadedLines()) are in the line buffer and
  /// every item's mesh is in `meshes`.
  BandDrawer(const GladGLContext& g, const FramePlan& plan, MeshPrograms& programs,
             const LinePipeline& lines, const std::unordered_map<std::uint32_t, GpuMesh>& meshes,
             const BandTarget& target);

  /// Clears the band and draws it (see the file comment); the framebuffer to read it from is
  /// readFramebuffer(). Errors: a mesh program variant that does not compile.
  Result<void> draw(const BandPlan& band);
  /// The framebuffer holding the drawn band: the resolve target when multisampled.
  GLuint readFramebuffer() const;

 private:
  void begin(const BandPlan& band) const;
  Result<void> drawOpaque(const BandPlan& band);
  void drawLineRuns(const BandPlan& band) const;
  Result<void> drawTranslucent(const BandPlan& band);
  void resolve() const;

  /// The item's program variant with this band's camera and lights loaded, in use.
  Result<MeshProgram*> programFor(const DrawItem& item, const BandPlan& band);
  Result<void> drawSurface(std::size_t item, const BandPlan& band);
  void drawLines(const LineRange& range) const;
  /// Closed meshes cull their back faces; a mirroring transform flips the winding.
  void setCulling(const DrawItem& item) const;

  const GladGLContext& g_;
  const FramePlan& plan_;
  MeshPrograms& programs_;
  const LinePipeline& lines_;
  BandTarget target_;
  std::vector<const GpuMesh*> gpu_meshes_;  // per plan item
};

}  // namespace dqanim::renderer
