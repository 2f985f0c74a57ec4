// Planning a frame without GL (see frame_plan.hpp).
#include "frame_plan.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <string>
#include <tuple>
#include <utility>

#include "dqanim/common/assert.hpp"

namespace dqanim::renderer {
namespace {

/// Arrow proportions relative to the shaft radius.
constexpr float kArrowHeadRadius = 2.6f;
constexpr float kArrowHeadLength = 7.0f;
constexpr float kDefaultShaftFraction = 0.025f;
/// The triad arrows' colours for the basis vectors e′₁, e′₂, e′₃.
constexpr glm::vec3 kAxisColours[3] = {
    {0.85f, 0.12f, 0.10f}, {0.10f, 0.62f, 0.15f}, {0.12f, 0.25f, 0.85f}};

glm::vec3 transformPoint(const glm::mat4& m, const glm::vec3& p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

/// The built-in mesh `id` (PlanMeshes::cylinder or cone) as a draw item's mesh.
DrawItem builtinItem(const PlanMeshes& meshes, std::uint32_t id) {
  auto it = meshes.shapes.find(id);
  DQANIM_ASSERT(it != meshes.shapes.end(),
                "dqanim::renderer::drawItems(): a built-in mesh is not among the shapes");
  DrawItem item;
  item.mesh = id;
  item.shape = &it->second;
  return item;
}

/// Appends an arrow from `origin` to `origin + vector` as a cylinder shaft and a cone head;
/// nothing for a zero vector.
void addArrow(const PlanMeshes& meshes, const glm::vec3& origin, const glm::vec3& vector,
              const glm::vec3& colour, float opacity, float shaft_radius,
              std::vector<DrawItem>& items) {
  const float length = glm::length(vector);
  if (!(length > 0.0f)) return;
  const float r = shaft_radius > 0.0f ? shaft_radius : kDefaultShaftFraction * length;
  const float head = std::min(kArrowHeadLength * r, 0.5f * length);
  const glm::vec3 d = vector / length;
  const glm::mat4 orient = rotationFromZ(d);
  DrawItem shaft = builtinItem(meshes, meshes.cylinder);
  shaft.world_from_body = glm::translate(glm::mat4(1.0f), origin) * orient *
                          glm::scale(glm::mat4(1.0f), glm::vec3(r, r, length - head));
  shaft.colour = colour;
  shaft.opacity = std::clamp(opacity, 0.0f, 1.0f);
  items.push_back(shaft);
  DrawItem tip = builtinItem(meshes, meshes.cone);
  tip.colour = shaft.colour;
  tip.opacity = shaft.opacity;
  tip.world_from_body =
      glm::translate(glm::mat4(1.0f), origin + (length - head) * d) * orient *
      glm::scale(glm::mat4(1.0f), glm::vec3(kArrowHeadRadius * r, kArrowHeadRadius * r, head));
  items.push_back(tip);
}

/// Appends the axis line as a long thin cylinder; nothing when it has no extent.
void addAxisLine(const PlanMeshes& meshes, const AxisLine& line, std::vector<DrawItem>& items) {
  const float n = glm::length(line.direction);
  if (!(n > 0.0f) || !(line.half_length > 0.0f) || !(line.radius > 0.0f)) return;
  const glm::vec3 d = line.direction / n;
  DrawItem item = builtinItem(meshes, meshes.cylinder);
  item.world_from_body =
      glm::translate(glm::mat4(1.0f), line.point - line.half_length * d) * rotationFromZ(d) *
      glm::scale(glm::mat4(1.0f), glm::vec3(line.radius, line.radius, 2.0f * line.half_length));
  item.colour = line.colour;
  item.opacity = std::clamp(line.opacity, 0.0f, 1.0f);
  items.push_back(item);
}

/// A segment from a to b; `width` in framebuffer pixels.
LineInstance segment(const glm::vec3& a, const glm::vec3& b, const glm::vec3& colour, float opacity,
                     float width) {
  LineInstance s{};
  storeVec3(s.p0, a);
  storeVec3(s.p1, b);
  s.colour[0] = colour.r;
  s.colour[1] = colour.g;
  s.colour[2] = colour.b;
  s.colour[3] = std::clamp(opacity, 0.0f, 1.0f);
  s.width = width;
  return s;
}

/// Sets each item's depth (of its bounds' centre) and returns the view depths [min, max] of
/// everything drawn: the corners of the items' bounds and the segments' ends (min > max when
/// there is nothing).
std::pair<float, float> depthRange(std::vector<DrawItem>& items,
                                   const std::vector<LineInstance>& lines,
                                   const CameraPlan& camera) {
  const auto view_depth = [&](const glm::vec3& p) {
    return glm::dot(p - camera.eye, camera.forward);
  };
  float min_depth = std::numeric_limits<float>::max();
  float max_depth = -std::numeric_limits<float>::max();
  const auto include = [&](const glm::vec3& p) {
    const float d = view_depth(p);
    min_depth = std::min(min_depth, d);
    max_depth = std::max(max_depth, d);
  };
  for (DrawItem& item : items) {
    const Bounds& b = item.shape->bounds;
    for (const glm::vec3& corner : b.corners())
      include(transformPoint(item.world_from_body, corner));
    item.depth = view_depth(transformPoint(item.world_from_body, b.centre()));
  }
  for (const LineInstance& s : lines) {
    include(glm::vec3(s.p0[0], s.p0[1], s.p0[2]));
    include(glm::vec3(s.p1[0], s.p1[1], s.p1[2]));
  }
  return {min_depth, max_depth};
}

/// Outlines and translucency: appends the opaque items' outlines to plan.lines, orders the
/// translucent items back to front and appends their outlines after. Returns the line runs of
/// everything before the translucent outlines and the translucent items' outline ranges.
std::pair<std::vector<LineRun>, std::vector<LineRange>> planOutlines(FramePlan& plan,
                                                                     const DrawList& frame,
                                                                     const LineScale& scale) {
  // The outline width in framebuffer pixels, taken back to reference pixels and scaled again:
  // the round trip can change the last bit, and the images have always been drawn with it.
  const float outline_width =
      scale.widthOf(scale.widthOf(frame.outline_width_px) / scale.pixel_scale);
  for (std::size_t i = 0; i < plan.items.size(); ++i) {
    const DrawItem& item = plan.items[i];
    if (item.opacity >= 1.0f) {
      appendOutline(item, plan.camera, frame.outline_colour, outline_width, plan.lines);
    } else if (item.opacity > 0.0f) {
      plan.translucent.push_back(i);
    }
  }
  // Back to front by the depth of each item's centre; items at the same depth (two bodies
  // centred at one point) by what they look like, so that the order of the bodies in the scene
  // never decides the picture. Only items alike in depth, colour, opacity and pose keep their
  // order, and those draw alike.
  const auto looks = [](const DrawItem& item) {
    const glm::mat4& m = item.world_from_body;
    return std::tuple(item.colour.r, item.colour.g, item.colour.b, item.opacity, m[0][0], m[0][1],
                      m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);
  };
  std::stable_sort(plan.translucent.begin(), plan.translucent.end(),
                   [&](std::size_t a, std::size_t b) {
                     const DrawItem& x = plan.items[a];
                     const DrawItem& y = plan.items[b];
                     if (x.depth != y.depth) return x.depth > y.depth;
                     return looks(x) < looks(y);
                   });
  std::vector<LineRun> runs = lineRuns(plan.lines, plan.lines.size());
  std::vector<LineRange> translucent_lines;
  for (const std::size_t i : plan.translucent) {
    const std::size_t first = plan.lines.size();
    appendOutline(plan.items[i], plan.camera, frame.outline_colour, outline_width, plan.lines);
    translucent_lines.push_back({first, plan.lines.size() - first});
  }
  return {std::move(runs), std::move(translucent_lines)};
}

/// Rows per band and whether the frame is drawn whole: much geometry is drawn in one band, since
/// every band processes the geometry it overlaps again.
void chooseBanding(FramePlan& plan, const PlanTarget& target) {
  plan.primitives = 2 * plan.lines.size();
  for (const DrawItem& item : plan.items) plan.primitives += item.shape->triangle_count;
  plan.full_rows = target.factor * target.height;
  plan.whole_frame = target.band_rows < plan.full_rows && plan.primitives > kBandedPrimitives;
  plan.band_rows = plan.whole_frame ? plan.full_rows : target.band_rows;
}

/// Each band's copy of the segments of `groups` that can reach it, into plan.banded_lines;
/// returns per band the groups' ranges there. Sets the items' rows.
std::vector<std::vector<LineRange>> bandSegments(FramePlan& plan,
                                                 const std::vector<LineRange>& groups,
                                                 int band_count) {
  const glm::mat4& clip_from_world = plan.camera.clip_from_world;
  for (DrawItem& item : plan.items) {
    std::array<glm::vec3, 8> corners = item.shape->bounds.corners();
    for (glm::vec3& c : corners) c = transformPoint(item.world_from_body, c);
    item.rows = rowsOf(clip_from_world, corners, plan.full_rows, 2.0f);
  }
  std::vector<RowRange> segment_rows(plan.lines.size());
  for (std::size_t i = 0; i < plan.lines.size(); ++i) {
    const LineInstance& l = plan.lines[i];
    const std::array<glm::vec3, 2> ends{glm::vec3(l.p0[0], l.p0[1], l.p0[2]),
                                        glm::vec3(l.p1[0], l.p1[1], l.p1[2])};
    segment_rows[i] = rowsOf(clip_from_world, ends, plan.full_rows, 0.5f * l.width + 2.0f);
  }
  std::vector<std::vector<LineRange>> band_groups(static_cast<std::size_t>(band_count), groups);
  for (int b = 0; b < band_count; ++b) {
    const int first_row = b * plan.band_rows;
    const int rows = std::min(plan.band_rows, plan.full_rows - first_row);
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const std::size_t start = plan.banded_lines.size();
      for (std::size_t i = groups[k].first; i < groups[k].first + groups[k].count; ++i) {
        if (segment_rows[i].overlaps(first_row, rows)) plan.banded_lines.push_back(plan.lines[i]);
      }
      band_groups[static_cast<std::size_t>(b)][k] = {start, plan.banded_lines.size() - start};
    }
  }
  return band_groups;
}

/// The bands' draws: `runs` and `translucent_lines` are ranges into plan.lines, as
/// planOutlines() made them.
void planBands(FramePlan& plan, const std::vector<LineRun>& runs,
               const std::vector<LineRange>& translucent_lines) {
  const int band_count = (plan.full_rows + plan.band_rows - 1) / plan.band_rows;
  // Segment groups: the runs drawn after the opaque surfaces, then each translucent item's
  // outlines.
  std::vector<LineRange> groups;
  for (const LineRun& run : runs) groups.push_back(run.range);
  groups.insert(groups.end(), translucent_lines.begin(), translucent_lines.end());
  const std::vector<std::vector<LineRange>> band_groups =
      band_count > 1 ? bandSegments(plan, groups, band_count)
                     : std::vector<std::vector<LineRange>>{groups};
  plan.bands.resize(static_cast<std::size_t>(band_count));
  for (int b = 0; b < band_count; ++b) {
    BandPlan& band = plan.bands[static_cast<std::size_t>(b)];
    const std::vector<LineRange>& band_lines = band_groups[static_cast<std::size_t>(b)];
    band.first_row = b * plan.band_rows;
    band.rows = std::min(plan.band_rows, plan.full_rows - band.first_row);
    band.clip_from_world =
        bandFromImage(band.first_row, band.rows, plan.full_rows) * plan.camera.clip_from_world;
    for (std::size_t i = 0; i < plan.items.size(); ++i) {
      // Not `opacity >= 1`: a NaN opacity draws as opaque (without an outline), as it always has.
      const DrawItem& item = plan.items[i];
      if (!(item.opacity < 1.0f) && item.rows.overlaps(band.first_row, band.rows)) {
        band.opaque.push_back(i);
      }
    }
    for (std::size_t r = 0; r < runs.size(); ++r) {
      band.line_runs.push_back({band_lines[r], runs[r].blend});
    }
    for (std::size_t k = 0; k < plan.translucent.size(); ++k) {
      const DrawItem& item = plan.items[plan.translucent[k]];
      band.translucent.push_back({plan.translucent[k],
                                  item.rows.overlaps(band.first_row, band.rows),
                                  band_lines[runs.size() + k]});
    }
  }
}

}  // namespace

MeshShape makeMeshShape(const Mesh& mesh) {
  OutlineEdges outline = extractEdges(mesh);
  MeshShape shape;
  shape.bounds = mesh.bounds();
  shape.edges = std::move(outline.edges);
  shape.closed = outline.closed;
  shape.triangle_count = mesh.indices.size() / 3;
  return shape;
}

glm::mat4 bandFromImage(int first, int rows, int total) {
  // h = rows/total, c = (2·first + rows)/total − 1
  const float h = static_cast<float>(rows) / static_cast<float>(total);
  const float c = static_cast<float>(2 * first + rows) / static_cast<float>(total) - 1.0f;
  glm::mat4 m(1.0f);
  m[1][1] = 1.0f / h;  // glm: m[column][row]
  m[3][1] = -c / h;
  return m;
}

glm::mat4 rotationFromZ(const glm::vec3& d) {
  const glm::vec3 z(0.0f, 0.0f, 1.0f);
  const float c = glm::dot(z, d);
  if (c > 0.999999f) return glm::mat4(1.0f);
  if (c < -0.999999f) return glm::rotate(glm::mat4(1.0f), glm::pi<float>(), glm::vec3(1, 0, 0));
  const glm::vec3 axis = glm::normalize(glm::cross(z, d));
  return glm::rotate(glm::mat4(1.0f), std::acos(std::clamp(c, -1.0f, 1.0f)), axis);
}

CameraPlan lookAt(const Camera& camera) {
  CameraPlan plan;
  plan.eye = camera.position;
  glm::vec3 forward = camera.target - plan.eye;
  if (glm::length(forward) <= 0.0f) forward = glm::vec3(0.0f, 1.0f, 0.0f);
  plan.forward = glm::normalize(forward);
  glm::vec3 up = camera.up;
  if (glm::length(glm::cross(plan.forward, up)) < 1e-6f * glm::length(up) ||
      glm::length(up) == 0.0f) {
    // Up parallel to the view: any perpendicular does.
    up = std::abs(plan.forward.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  }
  plan.view = glm::lookAt(plan.eye, plan.eye + plan.forward, up);
  plan.orthographic = camera.projection == Camera::Projection::kOrthographic;
  return plan;
}

void fitClipPlanes(CameraPlan& plan, const Camera& camera, float min_depth, float max_depth,
                   float aspect) {
  if (min_depth > max_depth) {  // nothing to draw
    min_depth = 0.1f;
    max_depth = 100.0f;
  }
  const float margin = 0.01f * std::max(max_depth - min_depth, 1e-3f);
  float near_plane = camera.near_plane;
  float far_plane = camera.far_plane;
  if (!(far_plane > 0.0f)) far_plane = max_depth + margin;
  if (!(near_plane > 0.0f) && !plan.orthographic) {
    // Perspective: in front of the eye; never closer than far/10⁴ (24-bit depth precision).
    near_plane = std::max(min_depth - margin, far_plane * 1e-4f);
  } else if (camera.near_plane == 0.0f && plan.orthographic) {
    near_plane = min_depth - margin;  // an orthographic camera may see behind its position
  }
  if (!(far_plane > near_plane)) far_plane = near_plane + 1.0f;
  glm::mat4 projection;
  if (plan.orthographic) {
    const float h = 0.5f * camera.ortho_height;
    projection = glm::ortho(-h * aspect, h * aspect, -h, h, near_plane, far_plane);
  } else {
    const float fov = glm::radians(std::clamp(camera.fov_deg, 1e-3f, 179.0f));
    projection = glm::perspective(fov, aspect, near_plane, far_plane);
  }
  plan.near_plane = near_plane;
  plan.far_plane = far_plane;
  plan.clip_from_world = projection * plan.view;
}

WorldLights worldLights(const std::vector<DirectionalLight>& lights, const glm::mat4& view) {
  WorldLights out;
  const glm::mat3 world_from_camera = glm::transpose(glm::mat3(view));
  for (const DirectionalLight& light : lights) {
    if (out.count == shaders::kMaxLights) break;
    if (!(glm::length(light.direction) > 0.0f)) continue;
    const glm::vec3 d =
        glm::normalize(light.camera_space ? world_from_camera * light.direction : light.direction);
    storeVec3(out.direction.data() + 3 * out.count, d);
    storeVec3(out.colour.data() + 3 * out.count, light.colour * light.intensity);
    ++out.count;
  }
  return out;
}

LineScale lineScaleOf(const PlanTarget& target) {
  // Pixel widths are in pixels of the framebuffer drawn into (factor × the image's); no line is
  // thinner than one image pixel.
  return {static_cast<float>(target.factor * target.height) / kReferenceHeightPx,
          static_cast<float>(target.factor)};
}

Result<std::vector<DrawItem>> drawItems(const DrawList& frame, const PlanMeshes& meshes) {
  std::vector<DrawItem> items;
  items.reserve(frame.meshes.size() + 2 * frame.arrows.size() + 6 * frame.triads.size() +
                frame.axis_lines.size());
  for (std::size_t i = 0; i < frame.meshes.size(); ++i) {
    const MeshInstance& instance = frame.meshes[i];
    auto it = meshes.shapes.find(instance.mesh.id);
    if (it == meshes.shapes.end()) {
      return Error{"frame mesh " + std::to_string(i) + " refers to mesh handle " +
                   std::to_string(instance.mesh.id) + ", which this renderer does not hold"};
    }
    DrawItem item;
    item.mesh = instance.mesh.id;
    item.shape = &it->second;
    item.world_from_body = instance.world_from_body;
    item.colour = instance.colour;
    item.opacity = std::clamp(instance.opacity, 0.0f, 1.0f);
    item.outline = instance.outline;
    item.outline_colour = instance.outline_colour;
    item.specular = instance.specular;
    item.shininess = instance.shininess;
    item.lit = instance.lit;
    items.push_back(item);
  }
  for (const Arrow& a : frame.arrows) {
    addArrow(meshes, a.origin, a.vector, a.colour, a.opacity, a.shaft_radius, items);
  }
  for (const AxisTriad& t : frame.triads) {
    const glm::vec3 origin(t.world_from_frame[3]);
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 basis(t.world_from_frame[k]);
      const float n = glm::length(basis);
      if (n > 0.0f) {
        addArrow(meshes, origin, basis * (t.length / n), kAxisColours[k], t.opacity, t.shaft_radius,
                 items);
      }
    }
  }
  for (const AxisLine& line : frame.axis_lines) addAxisLine(meshes, line, items);
  return items;
}

std::vector<LineInstance> frameSegments(const DrawList& frame, const LineScale& scale) {
  std::vector<LineInstance> lines;
  for (const Grid& grid : frame.grids) {
    const float width = scale.widthOf(grid.width_px);
    const float extent = static_cast<float>(grid.half_count) * grid.spacing;
    for (int k = -grid.half_count; k <= grid.half_count; ++k) {
      const float offset = static_cast<float>(k) * grid.spacing;
      lines.push_back(segment(grid.origin + offset * grid.u - extent * grid.v,
                              grid.origin + offset * grid.u + extent * grid.v, grid.colour,
                              grid.opacity, width));
      lines.push_back(segment(grid.origin + offset * grid.v - extent * grid.u,
                              grid.origin + offset * grid.v + extent * grid.u, grid.colour,
                              grid.opacity, width));
    }
  }
  for (const Polyline& p : frame.polylines) {
    const float width = scale.widthOf(p.width_px);
    for (std::size_t k = 0; k + 1 < p.points.size(); ++k) {
      lines.push_back(segment(p.points[k], p.points[k + 1], p.colour, p.opacity, width));
    }
    if (p.closed && p.points.size() > 2) {
      lines.push_back(segment(p.points.back(), p.points.front(), p.colour, p.opacity, width));
    }
  }
  return lines;
}

void appendOutline(const DrawItem& item, const CameraPlan& camera, const glm::vec3& colour,
                   float width, std::vector<LineInstance>& lines) {
  if (!item.outline) return;
  const glm::mat4& m = item.world_from_body;
  // The silhouette test runs in the body frame (showsAsOutline()).
  const glm::mat4 body_from_world = glm::inverse(m);
  const glm::vec3 eye_body = transformPoint(body_from_world, camera.eye);
  const glm::vec3 forward_body(body_from_world * glm::vec4(camera.forward, 0.0f));
  for (const Edge& e : item.shape->edges) {
    if (!showsAsOutline(e, eye_body, forward_body, camera.orthographic)) continue;
    lines.push_back(segment(transformPoint(m, e.p0), transformPoint(m, e.p1),
                            item.outline_colour.value_or(colour), item.opacity, width));
  }
}

std::vector<LineRun> lineRuns(const std::vector<LineInstance>& lines, std::size_t count) {
  std::vector<LineRun> runs;
  for (std::size_t i = 0; i < count; ++i) {
    const bool blend = lines[i].colour[3] < 1.0f;
    if (runs.empty() || runs.back().blend != blend) runs.push_back({{i, 0}, blend});
    ++runs.back().range.count;
  }
  return runs;
}

Result<FramePlan> planFrame(const DrawList& frame, const PlanTarget& target,
                            const PlanMeshes& meshes) {
  FramePlan plan;
  plan.camera = lookAt(frame.camera);
  auto items = drawItems(frame, meshes);
  if (!items) return items.error();
  plan.items = std::move(*items);
  const LineScale scale = lineScaleOf(target);
  plan.lines = frameSegments(frame, scale);
  const auto [min_depth, max_depth] = depthRange(plan.items, plan.lines, plan.camera);
  const float aspect = static_cast<float>(target.width) / static_cast<float>(target.height);
  fitClipPlanes(plan.camera, frame.camera, min_depth, max_depth, aspect);
  plan.lights = worldLights(frame.lights, plan.camera.view);
  plan.ambient = frame.ambient;
  plan.background = frame.background;
  const auto [runs, translucent_lines] = planOutlines(plan, frame, scale);
  chooseBanding(plan, target);
  planBands(plan, runs, translucent_lines);
  return plan;
}

}  // namespace dqanim::renderer
