// Frame planning without GL: camera planes from the bounds, projections, the order of translucent
// items, row ranges, which items and segments each band draws, lights, segment widths.
#include "frame_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numeric>

namespace dqanim::renderer {
namespace {

constexpr std::uint32_t kCube = 1, kCylinder = 2, kCone = 3, kHeavy = 4;

/// The shapes a renderer would hold: a cube of side 2, the built-in cylinder and cone, and a
/// shape that only claims many triangles.
std::unordered_map<std::uint32_t, MeshShape> testShapes() {
  std::unordered_map<std::uint32_t, MeshShape> shapes;
  shapes.emplace(kCube, makeMeshShape(makeCube(2.0f)));
  shapes.emplace(kCylinder, makeMeshShape(makeCylinder(1.0f, 1.0f, 24)));
  shapes.emplace(kCone, makeMeshShape(makeCone(1.0f, 1.0f, 24)));
  MeshShape heavy = makeMeshShape(makeCube(2.0f));
  heavy.triangle_count = kBandedPrimitives + 1;
  shapes.emplace(kHeavy, heavy);
  return shapes;
}

const std::unordered_map<std::uint32_t, MeshShape>& shapes() {
  static const auto s = testShapes();
  return s;
}

/// 640×480 supersampled 2 × 2 in bands of 204 framebuffer rows (the renderer's 2 MiB bands):
/// 960 rows in 5 bands.
constexpr PlanTarget kBanded{640, 480, 2, 204};
/// The same in one band.
constexpr PlanTarget kOneBand{640, 480, 2, 960};

FramePlan plan(const DrawList& frame, const PlanTarget& target = kBanded) {
  auto planned = planFrame(frame, target, {shapes(), kCylinder, kCone});
  EXPECT_TRUE(planned) << planned.error().message;
  return planned ? *planned : FramePlan{};
}

/// A frame looking along +y from (0, −10, 0) at the origin, z up, nothing in it.
DrawList lookingAlongY() {
  DrawList f;
  f.camera.position = {0.0f, -10.0f, 0.0f};
  f.camera.target = {0.0f, 0.0f, 0.0f};
  f.camera.up = {0.0f, 0.0f, 1.0f};
  return f;
}

MeshInstance cubeAt(const glm::vec3& p, float opacity = 1.0f) {
  MeshInstance m;
  m.mesh = MeshHandle{kCube};
  m.world_from_body = glm::translate(glm::mat4(1.0f), p);
  m.opacity = opacity;
  return m;
}

bool contains(const std::vector<std::size_t>& v, std::size_t x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

TEST(FramePlan, NearAndFarPlanesHugTheBoundsWithAOnePercentMargin) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 0.0f}));  // view depths 9 … 11
  const FramePlan p = plan(f);
  const float margin = 0.01f * 2.0f;
  EXPECT_NEAR(p.camera.near_plane, 9.0f - margin, 1e-5f);
  EXPECT_NEAR(p.camera.far_plane, 11.0f + margin, 1e-5f);
}

TEST(FramePlan, SegmentsWidenTheDepthRangeToo) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 0.0f}));
  Polyline far_line;
  far_line.points = {{0.0f, 20.0f, 0.0f}, {1.0f, 20.0f, 0.0f}};  // depth 30
  f.polylines.push_back(far_line);
  const FramePlan p = plan(f);
  const float margin = 0.01f * (30.0f - 9.0f);
  EXPECT_NEAR(p.camera.far_plane, 30.0f + margin, 1e-4f);
  EXPECT_NEAR(p.camera.near_plane, 9.0f - margin, 1e-4f);
}

TEST(FramePlan, PlanesTheCameraSetsAreKept) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 0.0f}));
  f.camera.near_plane = 2.0f;
  f.camera.far_plane = 50.0f;
  const FramePlan p = plan(f);
  EXPECT_EQ(p.camera.near_plane, 2.0f);
  EXPECT_EQ(p.camera.far_plane, 50.0f);
}

TEST(FramePlan, EmptyFrameGetsPlanesFromPointOneToAHundred) {
  const FramePlan p = plan(lookingAlongY());
  const float margin = 0.01f * (100.0f - 0.1f);
  EXPECT_NEAR(p.camera.far_plane, 100.0f + margin, 1e-4f);
  // 0.1 − margin would be behind the eye: the near plane stops at far/10⁴.
  EXPECT_NEAR(p.camera.near_plane, p.camera.far_plane * 1e-4f, 1e-7f);
  EXPECT_TRUE(p.items.empty());
  EXPECT_TRUE(p.lines.empty());
  EXPECT_EQ(p.primitives, 0u);
  EXPECT_EQ(p.bands.size(), 5u);  // every band is still cleared to the background
  for (const BandPlan& band : p.bands) EXPECT_TRUE(band.opaque.empty());
}

TEST(FramePlan, CameraInsideTheBoundsKeepsAPerspectiveNearPlaneInFront) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, -10.0f, 0.0f}));  // around the eye: depths −1 … 1
  const FramePlan p = plan(f);
  EXPECT_NEAR(p.camera.far_plane, 1.0f + 0.02f, 1e-5f);
  EXPECT_GT(p.camera.near_plane, 0.0f);
  EXPECT_NEAR(p.camera.near_plane, p.camera.far_plane * 1e-4f, 1e-7f);
}

TEST(FramePlan, OrthographicNearPlaneMayLieBehindTheEye) {
  DrawList f = lookingAlongY();
  f.camera.projection = Camera::Projection::kOrthographic;
  f.meshes.push_back(cubeAt({0.0f, -10.0f, 0.0f}));  // depths −1 … 1
  const FramePlan p = plan(f);
  EXPECT_NEAR(p.camera.near_plane, -1.0f - 0.02f, 1e-5f);
  EXPECT_NEAR(p.camera.far_plane, 1.0f + 0.02f, 1e-5f);
}

TEST(FramePlan, OrthographicHeightIsTheSameAtEveryDepthAndPerspectiveShrinks) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 0.0f}));
  f.meshes.push_back(cubeAt({0.0f, 20.0f, 0.0f}));
  const auto ndc_y = [](const glm::mat4& clip_from_world, const glm::vec3& p) {
    const glm::vec4 c = clip_from_world * glm::vec4(p, 1.0f);
    return c.y / c.w;
  };
  f.camera.projection = Camera::Projection::kOrthographic;
  f.camera.ortho_height = 8.0f;
  const FramePlan ortho = plan(f);
  EXPECT_TRUE(ortho.camera.orthographic);
  EXPECT_NEAR(ndc_y(ortho.camera.clip_from_world, {0.0f, 0.0f, 4.0f}), 1.0f, 1e-5f);
  EXPECT_NEAR(ndc_y(ortho.camera.clip_from_world, {0.0f, 20.0f, 4.0f}), 1.0f, 1e-5f);

  f.camera.projection = Camera::Projection::kPerspective;
  f.camera.fov_deg = 90.0f;  // half height = depth
  const FramePlan perspective = plan(f);
  EXPECT_FALSE(perspective.camera.orthographic);
  EXPECT_NEAR(ndc_y(perspective.camera.clip_from_world, {0.0f, 0.0f, 10.0f}), 1.0f, 1e-5f);
  EXPECT_NEAR(ndc_y(perspective.camera.clip_from_world, {0.0f, 10.0f, 10.0f}), 0.5f, 1e-5f);
}

TEST(FramePlan, UpAlongTheViewIsReplaced) {
  DrawList f = lookingAlongY();
  f.camera.up = {0.0f, 1.0f, 0.0f};  // parallel to the view
  const CameraPlan camera = lookAt(f.camera);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(camera.view[c][r])) << c << r;
  }
  EXPECT_EQ(camera.forward, glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST(FramePlan, TranslucentItemsAreOrderedBackToFront) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, -5.0f, 0.0f}, 0.5f));  // depth 5
  f.meshes.push_back(cubeAt({0.0f, 5.0f, 0.0f}, 0.5f));   // 15
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 0.0f}));         // opaque
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 0.0f}, 0.5f));   // 10
  f.meshes.push_back(cubeAt({0.0f, 2.0f, 0.0f}, 0.0f));   // invisible: drawn nowhere
  const FramePlan p = plan(f);
  EXPECT_EQ(p.translucent, (std::vector<std::size_t>{1, 3, 0}));
  for (const BandPlan& band : p.bands) {
    EXPECT_FALSE(contains(band.opaque, 4));
    ASSERT_EQ(band.translucent.size(), 3u);
    EXPECT_EQ(band.translucent[0].item, 1u);
    EXPECT_EQ(band.translucent[2].item, 0u);
  }
}

// Two translucent bodies centred at one point: the order of the bodies in the frame must not
// decide which is drawn first (they are ordered by what they look like).
TEST(FramePlan, TranslucentItemsAtOneDepthAreOrderedTheSameWhateverTheirOrder) {
  DrawList f = lookingAlongY();
  MeshInstance red = cubeAt({0.0f, 0.0f, 0.0f}, 0.5f);
  red.colour = {0.9f, 0.2f, 0.2f};
  MeshInstance blue = cubeAt({0.0f, 0.0f, 0.0f}, 0.5f);
  blue.colour = {0.2f, 0.3f, 0.9f};
  f.meshes = {red, blue};
  const FramePlan forward = plan(f);
  f.meshes = {blue, red};
  const FramePlan backward = plan(f);
  ASSERT_EQ(forward.translucent.size(), 2u);
  ASSERT_EQ(backward.translucent.size(), 2u);
  // The same body first both times: item 1 (blue) of the first frame, item 0 of the second.
  EXPECT_EQ(forward.items[forward.translucent[0]].colour, blue.colour);
  EXPECT_EQ(backward.items[backward.translucent[0]].colour, blue.colour);
}

// A body's outline colour replaces the frame's for its edges only.
TEST(FramePlan, ABodysOutlineColourIsUsedForItsEdges) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({-2.0f, 0.0f, 0.0f}));
  MeshInstance blue_edges = cubeAt({2.0f, 0.0f, 0.0f});
  blue_edges.outline_colour = glm::vec3(0.1f, 0.3f, 0.9f);
  f.meshes.push_back(blue_edges);
  const FramePlan p = plan(f);
  ASSERT_EQ(p.lines.size(), 24u);  // 12 creases each, the first cube's first
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    const glm::vec3 c(p.lines[i].colour[0], p.lines[i].colour[1], p.lines[i].colour[2]);
    EXPECT_EQ(c, i < 12 ? f.outline_colour : glm::vec3(0.1f, 0.3f, 0.9f)) << "segment " << i;
  }
}

TEST(FramePlan, TranslucentOutlinesFollowTheOpaqueSegmentsInDrawingOrder) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, -5.0f, 0.0f}, 0.5f));  // nearer, drawn last
  f.meshes.push_back(cubeAt({0.0f, 5.0f, 0.0f}, 0.5f));
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 0.0f}));
  const FramePlan p = plan(f, kOneBand);
  // Each cube shows its 12 creases; the opaque cube's come first, then the farther translucent one.
  ASSERT_EQ(p.lines.size(), 36u);
  ASSERT_EQ(p.bands.size(), 1u);
  const BandPlan& band = p.bands[0];
  ASSERT_EQ(band.line_runs.size(), 1u);
  EXPECT_EQ(band.line_runs[0].range, (LineRange{0, 12}));
  EXPECT_FALSE(band.line_runs[0].blend);
  EXPECT_EQ(band.translucent[0].outline, (LineRange{12, 12}));
  EXPECT_EQ(band.translucent[1].outline, (LineRange{24, 12}));
  EXPECT_GE(p.lines[12].p0[1], 4.0f);   // the cube at y = 5 (far)
  EXPECT_LE(p.lines[24].p0[1], -4.0f);  // the cube at y = −5 (near)
}

TEST(FramePlan, ItemRowsCoverTheImageOfTheirBounds) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 0.0f}));
  const FramePlan p = plan(f);
  ASSERT_EQ(p.items.size(), 1u);
  const RowRange rows = p.items[0].rows;
  // The front face (depth 9, half height 1) spans 1/(9·tan 17.5°) = 0.352 of the half height of
  // 480 rows about the centre row 480, plus the 2-row margin.
  const float half = 480.0f / (9.0f * std::tan(glm::radians(17.5f))) + 2.0f;
  EXPECT_NEAR(rows.lo, 480.0f - half, 0.01f);
  EXPECT_NEAR(rows.hi, 480.0f + half, 0.01f);
}

TEST(FramePlan, BandsSkipItemsAndSegmentsOutsideThem) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 2.5f}));   // high: the top band, GL's last
  f.meshes.push_back(cubeAt({0.0f, 0.0f, -2.5f}));  // low: the bottom band, GL's first
  Polyline over;
  over.points = {{-0.5f, 0.0f, 2.8f}, {0.5f, 0.0f, 2.8f}};
  f.polylines.push_back(over);
  const FramePlan p = plan(f);
  ASSERT_EQ(p.bands.size(), 5u);
  const BandPlan& bottom = p.bands.front();
  const BandPlan& top = p.bands.back();
  EXPECT_EQ(bottom.opaque, (std::vector<std::size_t>{1}));
  EXPECT_EQ(top.opaque, (std::vector<std::size_t>{0}));
  EXPECT_TRUE(p.bands[2].opaque.empty());  // the middle band sees neither
  // Each band's segments are copied into its own part of the buffer: the polyline and the high
  // cube's outline edges reach only the upper bands, the low cube's only the lower ones.
  const auto segments_of = [&](const BandPlan& band) {
    const LineRange range = band.line_runs.at(0).range;
    return std::vector<LineInstance>(p.banded_lines.begin() + range.first,
                                     p.banded_lines.begin() + range.first + range.count);
  };
  const std::vector<LineInstance> low = segments_of(bottom);
  const std::vector<LineInstance> high = segments_of(top);
  ASSERT_FALSE(low.empty());
  ASSERT_FALSE(high.empty());
  for (const LineInstance& s : low) EXPECT_TRUE(s.p0[2] < 0.0f && s.p1[2] < 0.0f);
  for (const LineInstance& s : high) EXPECT_TRUE(s.p0[2] > 0.0f && s.p1[2] > 0.0f);
  EXPECT_EQ(high.front().p0[2], 2.8f);  // the polyline, first as in the frame's order
  EXPECT_LT(p.banded_lines.size(), 2 * p.lines.size());  // not every segment in every band
  EXPECT_EQ(&p.uploadedLines(), &p.banded_lines);
}

TEST(FramePlan, BandsPartitionTheRowsWithTheirOwnProjection) {
  const FramePlan p = plan(lookingAlongY());
  int next = 0;
  for (const BandPlan& band : p.bands) {
    EXPECT_EQ(band.first_row, next);
    next += band.rows;
    // The band's top and bottom rows map to y = ±1 of its own clip space.
    const glm::mat4 from_image = bandFromImage(band.first_row, band.rows, p.full_rows);
    const auto y_of_row = [&](float row) {
      const float ndc = 2.0f * row / static_cast<float>(p.full_rows) - 1.0f;
      return (from_image * glm::vec4(0.0f, ndc, 0.0f, 1.0f)).y;
    };
    EXPECT_NEAR(y_of_row(static_cast<float>(band.first_row)), -1.0f, 1e-5f);
    EXPECT_NEAR(y_of_row(static_cast<float>(band.first_row + band.rows)), 1.0f, 1e-5f);
  }
  EXPECT_EQ(next, 960);
  EXPECT_EQ(p.bands.back().rows, 960 - 4 * 204);
}

TEST(FramePlan, OneBandDrawsEverythingWithoutRowRanges) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 30.0f}));  // far above the image
  const FramePlan p = plan(f, kOneBand);
  ASSERT_EQ(p.bands.size(), 1u);
  EXPECT_EQ(p.bands[0].opaque, (std::vector<std::size_t>{0}));  // not culled: no bands to skip
  EXPECT_TRUE(p.banded_lines.empty());
  EXPECT_EQ(&p.uploadedLines(), &p.lines);
  EXPECT_FALSE(p.whole_frame);
}

TEST(FramePlan, MuchGeometryIsDrawnInOneBand) {
  DrawList f = lookingAlongY();
  MeshInstance heavy = cubeAt({0.0f, 0.0f, 0.0f});
  heavy.mesh = MeshHandle{kHeavy};
  f.meshes.push_back(heavy);
  const FramePlan p = plan(f);
  EXPECT_GT(p.primitives, kBandedPrimitives);
  EXPECT_TRUE(p.whole_frame);
  EXPECT_EQ(p.band_rows, 960);
  EXPECT_EQ(p.bands.size(), 1u);
}

TEST(FramePlan, UnknownMeshHandleIsAnErrorNamingIt) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 0.0f}));
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 0.0f}));
  f.meshes.back().mesh = MeshHandle{99};
  auto planned = planFrame(f, kBanded, {shapes(), kCylinder, kCone});
  ASSERT_FALSE(planned);
  EXPECT_EQ(planned.error().message,
            "frame mesh 1 refers to mesh handle 99, which this renderer does not hold");
}

TEST(FramePlan, ArrowsTriadsAndAxisLinesBecomeCylindersAndCones) {
  DrawList f = lookingAlongY();
  Arrow arrow;
  arrow.vector = {0.0f, 0.0f, 2.0f};
  f.arrows.push_back(arrow);
  f.arrows.push_back(Arrow{{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}});  // no length: nothing
  f.triads.push_back(AxisTriad{});
  f.axis_lines.push_back(AxisLine{});
  AxisLine zero;
  zero.direction = glm::vec3(0.0f);
  f.axis_lines.push_back(zero);
  const FramePlan p = plan(f);
  ASSERT_EQ(p.items.size(), 2u + 6u + 1u);
  EXPECT_EQ(p.items[0].mesh, kCylinder);
  EXPECT_EQ(p.items[1].mesh, kCone);
  EXPECT_EQ(p.items[2].colour, glm::vec3(0.85f, 0.12f, 0.10f));  // e′₁ red
  EXPECT_EQ(p.items[4].colour, glm::vec3(0.10f, 0.62f, 0.15f));  // e′₂ green
  EXPECT_EQ(p.items[6].colour, glm::vec3(0.12f, 0.25f, 0.85f));  // e′₃ blue
  EXPECT_EQ(p.items[8].mesh, kCylinder);
  // The arrow's head ends at its tip: the cone's apex (0, 0, 1) maps to origin + vector.
  const glm::vec4 apex = p.items[1].world_from_body * glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
  EXPECT_NEAR(apex.z, 2.0f, 1e-5f);
}

TEST(FramePlan, LightsGoToWorldSpaceUpToTheShadersLimit) {
  DrawList f = lookingAlongY();
  f.lights.clear();
  DirectionalLight along_view;  // camera space −z: into the picture
  along_view.direction = {0.0f, 0.0f, -1.0f};
  along_view.intensity = 0.5f;
  f.lights.push_back(along_view);
  DirectionalLight off;
  off.direction = glm::vec3(0.0f);  // no direction: skipped
  f.lights.push_back(off);
  for (int i = 0; i < 5; ++i) f.lights.push_back(DirectionalLight{{1.0f, 0.0f, 0.0f}, 1.0f});
  const FramePlan p = plan(f);
  EXPECT_EQ(p.lights.count, shaders::kMaxLights);
  EXPECT_NEAR(p.lights.direction[0], 0.0f, 1e-6f);
  EXPECT_NEAR(p.lights.direction[1], 1.0f, 1e-6f);  // the view direction, +y
  EXPECT_NEAR(p.lights.direction[2], 0.0f, 1e-6f);
  EXPECT_EQ(p.lights.colour[0], 0.5f);
}

TEST(FramePlan, SegmentWidthsScaleWithTheFramebufferHeightButStayAnImagePixelWide) {
  DrawList f = lookingAlongY();
  Polyline thick;
  thick.points = {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
  thick.width_px = 3.0f;
  f.polylines.push_back(thick);
  Polyline thin = thick;
  thin.width_px = 0.1f;
  f.polylines.push_back(thin);
  const FramePlan p = plan(f);  // 2 × 2 supersampled 480 rows: 2 framebuffer pixels per px
  ASSERT_EQ(p.lines.size(), 2u);
  EXPECT_EQ(p.lines[0].width, 6.0f);
  EXPECT_EQ(p.lines[1].width, 2.0f);  // one image pixel
  const FramePlan small = plan(f, PlanTarget{320, 240, 1, 240});
  EXPECT_EQ(small.lines[0].width, 1.5f);
  EXPECT_EQ(small.lines[1].width, 1.0f);
}

TEST(FramePlan, LineRunsSplitWhereBlendingChanges) {
  DrawList f = lookingAlongY();
  Polyline solid;
  solid.points = {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 1.0f}};
  Polyline faint = solid;
  faint.opacity = 0.5f;
  f.polylines = {solid, faint, solid};
  const FramePlan p = plan(f, kOneBand);
  const std::vector<LineRun>& runs = p.bands[0].line_runs;
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].range, (LineRange{0, 2}));
  EXPECT_FALSE(runs[0].blend);
  EXPECT_EQ(runs[1].range, (LineRange{2, 2}));
  EXPECT_TRUE(runs[1].blend);
  EXPECT_EQ(runs[2].range, (LineRange{4, 2}));
}

TEST(FramePlan, OutlinesAreOnlyForOutlinedItems) {
  DrawList f = lookingAlongY();
  f.meshes.push_back(cubeAt({0.0f, 0.0f, 0.0f}));
  f.meshes.back().outline = false;
  EXPECT_TRUE(plan(f).lines.empty());
  f.meshes.back().outline = true;
  EXPECT_EQ(plan(f, kOneBand).lines.size(), 12u);  // the creases; no face diagonal
}

}  // namespace
}  // namespace dqanim::renderer
