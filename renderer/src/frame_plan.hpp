#pragma once
/// \file
/// Planning a frame without GL: from a DrawList and the framebuffer's size, everything the band
/// drawer (band_drawer.hpp) needs — the camera's matrices with near and far planes fitted to what
/// is drawn, the lights in world space, the draw items (meshes, and arrows and axis lines made of
/// the built-in cylinder and cone), the line segments (grids, polylines, outlines) and, per band of
/// framebuffer rows, which items and segments can reach it. Plain data in, plain data out; private
/// to the renderer and tested without a GL context (tests/renderer/frame_plan_test.cpp).
///
/// Drawing order: opaque surfaces in frame order (meshes, arrows, triad arrows, axis lines), then
/// the segments (grids, polylines, opaque items' outlines) in runs with and without blending, then
/// the translucent items back to front, each with its outline.
///
/// Rows are framebuffer rows counted GL's way, bottom first: factor × the image's rows when
/// supersampling. Widths of segments are in framebuffer pixels.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/draw_list.hpp"
#include "dqanim/renderer/mesh.hpp"
#include "outline_edges.hpp"
#include "shader_limits.hpp"

namespace dqanim::renderer {

/// Writes v as three floats at out (vertex and uniform buffers).
inline void storeVec3(float* out, const glm::vec3& v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

/// The reference height for pixel widths (Polyline::width_px, DrawList::outline_width_px).
inline constexpr float kReferenceHeightPx = 480.0f;
/// Frames with more primitives (triangles, and two per line segment) than this are drawn in one
/// band: each band processes the geometry it overlaps again. Measured (CPU per frame, one
/// thread, 640×480, 2 × 2 supersampling, an icosphere with grid and axes): 5,120 triangles 7.6 ms
/// in bands against 8.5 whole, 20,480: 12.0 against 12.3, 81,920: 23.8 against 21.4.
inline constexpr std::size_t kBandedPrimitives = 30000;

/// What planning knows of an uploaded mesh (its GL buffers are a GpuMesh, gl_resources.hpp).
struct MeshShape {
  Bounds bounds;                   ///< body frame
  std::vector<Edge> edges;         ///< outline candidates, body frame (outline_edges.hpp)
  bool closed = false;             ///< every edge has two faces: back faces can be culled
  std::size_t triangle_count = 0;  ///< the triangles GL draws
};

/// The shape of `mesh` (its outline edges are found here). Precondition: validateMesh(mesh) is "".
MeshShape makeMeshShape(const Mesh& mesh);

/// The meshes a frame may use: the uploaded ones by handle id, and the ids of the built-in unit
/// cylinder (radius 1, z from 0 to 1) and unit cone (base radius 1 at z = 0, apex at z = 1) that
/// arrows and axis lines are made of (those must be in `shapes` when a frame has any).
struct PlanMeshes {
  const std::unordered_map<std::uint32_t, MeshShape>& shapes;
  std::uint32_t cylinder = 0;
  std::uint32_t cone = 0;
};

/// The framebuffer a frame is planned for.
struct PlanTarget {
  int width = 0;      ///< image pixels
  int height = 0;     ///< image pixels
  int factor = 1;     ///< supersampling factor per axis: the framebuffer is factor × the image
  int band_rows = 0;  ///< rows the banded framebuffer holds (≤ factor · height; a multiple of
                      ///< factor); a multisampled framebuffer holds all of them
};

/// Framebuffer rows that a draw can touch: a band of rows skips the draws that lie wholly outside
/// it. The default is every row.
struct RowRange {
  float lo = -std::numeric_limits<float>::infinity();
  float hi = std::numeric_limits<float>::infinity();
  /// Whether the range meets rows [first, first + rows].
  bool overlaps(int first, int rows) const {
    return hi >= static_cast<float>(first) && lo <= static_cast<float>(first + rows);
  }
};

/// The rows of `total` that the images of `points` (world) span, widened by `margin` rows; all
/// rows when a point is at or behind the eye (its image is unbounded; the near plane clips it).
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

/// Maps the clip space of the whole framebuffer to that of its rows [first, first + rows) of
/// `total`: y′ = (y − c·w)/h, with h the band's share of the height and c its centre in normalized
/// device coordinates. The identity for the whole framebuffer.
glm::mat4 bandFromImage(int first, int rows, int total);

/// A rotation taking +z to the unit vector d (any one; used for arrows and axis lines).
glm::mat4 rotationFromZ(const glm::vec3& d);

/// A draw of one uploaded mesh with everything the mesh shader needs.
struct DrawItem {
  std::uint32_t mesh = 0;            ///< the handle id (the drawer finds its GL buffers by it)
  const MeshShape* shape = nullptr;  ///< the mesh's shape, from PlanMeshes::shapes
  glm::mat4 world_from_body{1.0f};
  glm::vec3 colour{1.0f};
  float opacity = 1.0f;  ///< clamped to [0, 1]
  bool outline = false;
  std::optional<glm::vec3> outline_colour;  ///< empty: the frame's
  float specular = 0.25f;
  float shininess = 48.0f;
  bool lit = true;     ///< false: the unlit program (MeshInstance::lit)
  float depth = 0.0f;  ///< view depth of the bounds' centre, for sorting translucent items
  RowRange rows;       ///< framebuffer rows its bounds can cover (every row with one band)
};

/// One segment as the line shader takes it, one instance each (the layout of the line buffer).
struct LineInstance {
  float p0[3];      ///< world
  float p1[3];      ///< world
  float colour[4];  ///< sRGB and opacity
  float width;      ///< framebuffer pixels
};

/// The camera of one frame.
struct CameraPlan {
  glm::vec3 eye{0.0f};                  ///< world
  glm::vec3 forward{0.0f, 1.0f, 0.0f};  ///< unit view direction, world
  bool orthographic = false;            ///< orthographic projection, else perspective
  glm::mat4 view{1.0f};                 ///< camera_from_world, a look-at
  float near_plane = 0.0f;              ///< distance along `forward`
  float far_plane = 0.0f;               ///< distance along `forward`
  glm::mat4 clip_from_world{1.0f};      ///< projection · view, for the whole framebuffer
};

/// The look-at of `camera`: eye, unit forward (+y when the target is the eye), view matrix (an up
/// parallel to the view is replaced by a perpendicular one) and projection kind. The planes and
/// clip_from_world are left to fitClipPlanes().
CameraPlan lookAt(const Camera& camera);

/// Near and far planes and the projection: the camera's own planes where it sets them, else
/// fitted to [min_depth, max_depth] (view depths of everything drawn; min > max when nothing is)
/// with a 1% margin. A perspective near plane stays in front of the eye and no closer than
/// far/10⁴ (24-bit depth precision); an orthographic one may lie behind the eye.
void fitClipPlanes(CameraPlan& plan, const Camera& camera, float min_depth, float max_depth,
                   float aspect);

/// The frame's first kMaxLights lights with nonzero directions, as the mesh shader takes them.
struct WorldLights {
  int count = 0;
  std::array<float, 3 * shaders::kMaxLights> direction{};  ///< unit, world, the way light travels
  std::array<float, 3 * shaders::kMaxLights> colour{};     ///< colour × intensity
};

/// The lights in world space (camera-space ones turned by the inverse of `view`).
WorldLights worldLights(const std::vector<DirectionalLight>& lights, const glm::mat4& view);

/// Line widths in pixels of a 480-high image → framebuffer pixels, never under one image pixel.
struct LineScale {
  float pixel_scale = 1.0f;  ///< framebuffer pixels per reference pixel
  float min_width = 1.0f;    ///< framebuffer pixels of one image pixel
  float widthOf(float width_px) const { return std::max(min_width, width_px * pixel_scale); }
};
/// The scale of `target`: factor · height / kReferenceHeightPx, at least `factor` pixels.
LineScale lineScaleOf(const PlanTarget& target);

/// The frame's meshes, then its arrows, triad arrows (red, green, blue) and axis lines as draw
/// items (depth and rows not yet set). Errors: a MeshInstance whose handle is not in `meshes`.
Result<std::vector<DrawItem>> drawItems(const DrawList& frame, const PlanMeshes& meshes);

/// The frame's grids and polylines as segments.
std::vector<LineInstance> frameSegments(const DrawList& frame, const LineScale& scale);

/// Appends the outline segments `item` shows from `camera`: its always-edges and silhouettes
/// (showsAsOutline()), `width` framebuffer pixels wide, in the item's opacity. Nothing when the
/// item is not outlined.
void appendOutline(const DrawItem& item, const CameraPlan& camera, const glm::vec3& colour,
                   float width, std::vector<LineInstance>& lines);

/// A range of segments in the uploaded line buffer.
struct LineRange {
  std::size_t first = 0;
  std::size_t count = 0;
  bool operator==(const LineRange&) const = default;
};

/// Consecutive segments drawn with blending or without. Solid runs are drawn without: the same
/// pixels (alpha 1 blends to the source exactly) for less work.
struct LineRun {
  LineRange range;
  bool blend = false;
};

/// The first `count` segments of `lines` in runs of solid and translucent ones, in their order.
std::vector<LineRun> lineRuns(const std::vector<LineInstance>& lines, std::size_t count);

/// One translucent item in a band.
struct TranslucentDraw {
  std::size_t item = 0;  ///< index into FramePlan::items
  bool surface = false;  ///< its bounds reach the band (else only its outline is drawn)
  LineRange outline;     ///< its outline segments for the band
};

/// What one band of framebuffer rows draws, in order.
struct BandPlan {
  int first_row = 0;                         ///< GL rows, bottom first
  int rows = 0;                              ///< framebuffer rows in the band
  glm::mat4 clip_from_world{1.0f};           ///< the projection narrowed to the band
  std::vector<std::size_t> opaque;           ///< items drawn as opaque surfaces, in frame order
  std::vector<LineRun> line_runs;            ///< after the opaque surfaces (every run, maybe empty)
  std::vector<TranslucentDraw> translucent;  ///< back to front
};

/// Everything one frame draws (see the file comment).
struct FramePlan {
  CameraPlan camera;
  WorldLights lights;
  glm::vec3 ambient{0.0f};
  glm::vec4 background{1.0f};
  std::vector<DrawItem> items;
  /// Indices of the items with 0 < opacity < 1, farthest first (a stable sort by depth).
  std::vector<std::size_t> translucent;
  /// Every segment in drawing order: grids, polylines, opaque items' outlines, then each
  /// translucent item's outline in the order of `translucent`.
  std::vector<LineInstance> lines;
  /// With several bands, each band's copy of the segments that can reach it (in their order), so
  /// that no band processes the whole frame's lines again; empty with one band.
  std::vector<LineInstance> banded_lines;
  std::size_t primitives = 0;  ///< triangles, and two per segment
  int full_rows = 0;           ///< factor · height
  /// Drawn in one band although the banded framebuffer holds fewer rows (kBandedPrimitives).
  bool whole_frame = false;
  int band_rows = 0;  ///< rows per band (the last one may have fewer)
  std::vector<BandPlan> bands;

  /// The segments the band ranges index: banded_lines with several bands, else lines.
  const std::vector<LineInstance>& uploadedLines() const {
    return bands.size() > 1 ? banded_lines : lines;
  }
};

/// Plans `frame` for `target` (see the file comment). Errors: as drawItems().
Result<FramePlan> planFrame(const DrawList& frame, const PlanTarget& target,
                            const PlanMeshes& meshes);

}  // namespace dqanim::renderer
