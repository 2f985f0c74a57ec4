// Drawing: exact background, silhouettes from the camera model, depth, multisampling, overlays,
// translucency order, determinism (also across LP_NUM_THREADS), both backends, errors.
#include "dqanim/renderer/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <iterator>
#include <set>

#include "gl_test_support.hpp"
#include "support/run_cli.hpp"
#include "test_scenes.hpp"

namespace dqanim::renderer {
namespace {

constexpr int kSize = test::kGlTestSize;
using test::makeRenderer;

std::array<std::uint8_t, 3> rgb(const image::Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2]};
}

/// A frame with a plain background, no lights, no outlines, nothing else.
DrawList plainFrame() {
  DrawList f;
  f.background = {0.2f, 0.4f, 0.6f, 1.0f};
  return f;
}

TEST(Renderer, EmptyFrameIsExactlyTheBackground) {
  DQANIM_RENDERER_OR_SKIP(renderer, 4);
  auto image = renderer.render(plainFrame());
  ASSERT_TRUE(image.ok()) << image.error().message;
  ASSERT_EQ(image->width, kSize);
  ASSERT_EQ(image->height, kSize);
  ASSERT_EQ(image->channels, 3);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      ASSERT_EQ(rgb(*image, x, y), (std::array<std::uint8_t, 3>{51, 102, 153})) << x << "," << y;
    }
  }
  auto rgba = renderer.render(plainFrame(), PixelFormat::kRgba);
  ASSERT_TRUE(rgba.ok());
  ASSERT_EQ(rgba->channels, 4);
  EXPECT_EQ(rgba->pixel(5, 7)[3], 255);
  EXPECT_EQ(rgba->pixel(5, 7)[2], 153);
}

/// Whether the ray from the camera through the centre of pixel (x, y) (top row first) hits the
/// box [−h, h]³ placed at world_from_body: the silhouette the camera model predicts.
bool rayHitsBox(const Camera& camera, int x, int y, int w, int h_px,
                const glm::mat4& world_from_body, float h) {
  const glm::vec3 forward = glm::normalize(camera.target - camera.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::vec3 up = glm::cross(right, forward);
  const float ndc_x = (static_cast<float>(x) + 0.5f) / static_cast<float>(w) * 2.0f - 1.0f;
  const float ndc_y = 1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(h_px) * 2.0f;
  const float t = std::tan(glm::radians(camera.fov_deg) / 2.0f);
  const float aspect = static_cast<float>(w) / static_cast<float>(h_px);
  const glm::vec3 dir_world = forward + ndc_x * t * aspect * right + ndc_y * t * up;
  const glm::mat4 body_from_world = glm::inverse(world_from_body);
  const glm::vec3 o = glm::vec3(body_from_world * glm::vec4(camera.position, 1.0f));
  const glm::vec3 d = glm::vec3(body_from_world * glm::vec4(dir_world, 0.0f));
  float t0 = -1e30f, t1 = 1e30f;  // slab test
  for (int k = 0; k < 3; ++k) {
    const float a = (-h - o[k]) / d[k], b = (h - o[k]) / d[k];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  return t1 >= t0 && t1 > 0.0f;
}

/// The cube test at w × h with one sample per pixel: GL covers exactly the pixels whose centre is
/// inside the projected faces, computed here by casting a ray per pixel from the camera model.
/// With `heavy`, an 81,920-triangle icosphere behind the camera (invisible) pushes the frame over
/// the renderer's geometry limit for banding, so it is drawn whole.
void expectCubeCoversItsSilhouette(int w, int h, bool heavy = false) {
  DQANIM_RENDERER_OR_SKIP(renderer, 1, GlBackend::kAuto, w, h);
  auto cube = renderer.addMesh(makeCube(2.0f));
  ASSERT_TRUE(cube.ok()) << cube.error().message;
  DrawList f = plainFrame();
  f.camera.position = {4.0f, -5.0f, 3.0f};
  f.camera.target = {0.0f, 0.0f, 0.0f};
  f.camera.fov_deg = 50.0f;
  MeshInstance m;
  m.mesh = *cube;
  m.outline = false;
  m.world_from_body = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, -0.2f, 0.1f)),
                                  0.5f, glm::vec3(0.2f, 0.3f, 1.0f));
  f.meshes.push_back(m);
  if (heavy) {
    auto sphere = renderer.addMesh(makeIcosphere(1.0f, 6));
    ASSERT_TRUE(sphere.ok());
    MeshInstance behind;
    behind.mesh = *sphere;
    behind.world_from_body = glm::translate(glm::mat4(1.0f), glm::vec3(8.0f, -10.0f, 6.0f));
    f.meshes.push_back(behind);
  }
  auto image = renderer.render(f);
  ASSERT_TRUE(image.ok()) << image.error().message;

  std::vector<bool> expected(static_cast<std::size_t>(w) * h);
  int expected_count = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      expected[y * w + x] = rayHitsBox(f.camera, x, y, w, h, m.world_from_body, 1.0f);
      expected_count += expected[y * w + x];
    }
  }
  ASSERT_GT(expected_count, w * h / 14);  // the cube fills a good part of the picture
  ASSERT_LT(expected_count, w * h - w * h / 14);
  // Ties on an edge can go either way (rasterizer fill rules vs. float ray tests), so a mismatch
  // is allowed only on the expected silhouette's boundary, and only a few of them.
  int mismatches = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool covered = rgb(*image, x, y) != std::array<std::uint8_t, 3>{51, 102, 153};
      if (covered == expected[y * w + x]) continue;
      ++mismatches;
      bool boundary = false;
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int u = std::clamp(x + dx, 0, w - 1), v = std::clamp(y + dy, 0, h - 1);
        boundary |= expected[v * w + u] != expected[y * w + x];
      }
      EXPECT_TRUE(boundary) << "pixel " << x << "," << y << " is off the silhouette's edge";
    }
  }
  EXPECT_LE(mismatches, 4 * w / kSize) << "of " << expected_count << " covered pixels";
}

TEST(Renderer, CubeCoversTheSilhouetteOfTheCameraModel) {
  expectCubeCoversItsSilhouette(kSize, kSize);
}

TEST(Renderer, CubeCoversTheSilhouetteAcrossTheBandsOfALargeFrame) {
  // 1600×1200 single-sampled is drawn in 8 bands of rows (2 MiB each: gl_resources.hpp kBandBytes),
  // each with its own narrowed projection; the silhouette must not notice.
  expectCubeCoversItsSilhouette(1600, 1200);
}

TEST(Renderer, CubeCoversTheSilhouetteOfALargeFrameDrawnWhole) {
  // The same frame with much geometry (behind the camera) is drawn in one band instead.
  expectCubeCoversItsSilhouette(1600, 1200, true);
}

TEST(Renderer, OrthographicCubeFromAboveIsAnExactSquare) {
  DQANIM_RENDERER_OR_SKIP(renderer, 1);
  auto cube = renderer.addMesh(makeCube(2.0f));
  ASSERT_TRUE(cube.ok());
  DrawList f = plainFrame();
  f.camera.projection = Camera::Projection::kOrthographic;
  f.camera.position = {0.0f, 0.0f, 10.0f};
  f.camera.target = {0.0f, 0.0f, 0.0f};
  f.camera.up = {0.0f, 1.0f, 0.0f};
  f.camera.ortho_height = 4.0f;  // the cube's 2 units are half the 64 pixels: columns 16..47
  MeshInstance m;
  m.mesh = *cube;
  m.outline = false;
  f.meshes.push_back(m);
  auto image = renderer.render(f);
  ASSERT_TRUE(image.ok());
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const bool inside = x >= 16 && x < 48 && y >= 16 && y < 48;
      const bool covered = rgb(*image, x, y) != std::array<std::uint8_t, 3>{51, 102, 153};
      ASSERT_EQ(covered, inside) << x << "," << y;
    }
  }
}

TEST(Renderer, NearerBodyHidesAFartherOneWhateverTheOrder) {
  DQANIM_RENDERER_OR_SKIP(renderer, 4);
  auto cube = renderer.addMesh(makeCube(2.0f));
  ASSERT_TRUE(cube.ok());
  DrawList f = plainFrame();
  f.camera.position = {0.0f, -10.0f, 0.0f};
  f.camera.target = {0.0f, 0.0f, 0.0f};
  MeshInstance near_red;
  near_red.mesh = *cube;
  near_red.colour = {1.0f, 0.0f, 0.0f};
  near_red.specular = 0.0f;  // a white highlight would add blue
  near_red.world_from_body = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -2.0f, 0.0f));
  MeshInstance far_blue = near_red;
  far_blue.colour = {0.0f, 0.0f, 1.0f};
  far_blue.world_from_body = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 3.0f, 0.5f));
  for (bool far_first : {true, false}) {
    f.meshes = far_first ? std::vector{far_blue, near_red} : std::vector{near_red, far_blue};
    auto image = renderer.render(f);
    ASSERT_TRUE(image.ok());
    const auto centre = rgb(*image, kSize / 2, kSize / 2);
    EXPECT_GT(centre[0], 100) << "far first: " << far_first;
    EXPECT_EQ(centre[2], 0) << "far first: " << far_first;
  }
}

/// A face-on square, lit by ambient light only, so that a fully covered pixel is one exact
/// colour and the background another.
DrawList faceOnSquare(MeshHandle plane) {
  DrawList f = test::ambientLitSquare(plane);
  f.background = plainFrame().background;
  f.meshes[0].world_from_body = glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(0.0f, 0.0f, 1.0f));
  return f;
}

std::set<std::array<std::uint8_t, 3>> distinctColours(const image::Image& image) {
  std::set<std::array<std::uint8_t, 3>> colours;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) colours.insert(rgb(image, x, y));
  }
  return colours;
}

TEST(Renderer, BandsLeaveNoSeam) {
  // A translucent square over the whole 640×480 frame, 2 × 2-supersampled (5 bands of 204
  // framebuffer rows): a row drawn twice or missed at a band boundary would differ from the rest.
  DQANIM_RENDERER_OR_SKIP(renderer, 4, GlBackend::kAuto, 640, 480);
  auto plane = renderer.addMesh(makePlane(40.0f));
  ASSERT_TRUE(plane.ok());
  DrawList f = faceOnSquare(*plane);
  f.meshes[0].opacity = 0.5f;
  f.meshes[0].world_from_body = glm::mat4(1.0f);
  Polyline line;  // and a diagonal line crossing every band
  line.points = {{-4.0f, -3.0f, 0.1f}, {4.0f, 3.0f, 0.1f}};
  line.width_px = 3.0f;
  f.polylines.push_back(line);
  auto image = renderer.render(f);
  ASSERT_TRUE(image.ok()) << image.error().message;
  const auto square = rgb(*image, 5, 5);
  EXPECT_NE(square, (std::array<std::uint8_t, 3>{51, 102, 153}));
  int line_pixels_per_row_min = 1 << 30, line_pixels_per_row_max = 0;
  for (int y = 0; y < 480; ++y) {
    int on_line = 0;
    for (int x = 0; x < 640; ++x) {
      const auto c = rgb(*image, x, y);
      if (c == square) continue;
      ++on_line;
      // Everything else is the line, whose image runs through the centre with slope 3/4.
      const double expected_x = 320.0 + (239.5 - y) * 4.0 / 3.0;
      EXPECT_LT(std::abs(x - expected_x), 8.0) << x << "," << y;
    }
    if (y > 20 && y < 460) {
      line_pixels_per_row_min = std::min(line_pixels_per_row_min, on_line);
      line_pixels_per_row_max = std::max(line_pixels_per_row_max, on_line);
    }
  }
  EXPECT_GE(line_pixels_per_row_min, 3) << "the line is unbroken";
  EXPECT_LE(line_pixels_per_row_max - line_pixels_per_row_min, 2) << "and equally wide everywhere";
}

TEST(Renderer, FourSamplesGivePartialCoverageOnEdgesWhereOneDoesNot) {
  DQANIM_RENDERER_OR_SKIP(single, 1);
  auto plane1 = single.addMesh(makePlane(3.0f));
  ASSERT_TRUE(plane1.ok());
  auto image1 = single.render(faceOnSquare(*plane1));
  ASSERT_TRUE(image1.ok());
  EXPECT_EQ(distinctColours(*image1).size(), 2u);  // background and square, nothing between

  for (const Antialiasing aa : {Antialiasing::kSupersample, Antialiasing::kMultisample}) {
    SCOPED_TRACE(aa == Antialiasing::kSupersample ? "supersampling" : "multisampling");
    DQANIM_RENDERER_OR_SKIP(multi, 4, GlBackend::kAuto, kSize, kSize, aa);
    EXPECT_EQ(multi.samples(), 4);
    EXPECT_EQ(multi.antialiasing(), aa);
    auto plane4 = multi.addMesh(makePlane(3.0f));
    ASSERT_TRUE(plane4.ok());
    auto image4 = multi.render(faceOnSquare(*plane4));
    ASSERT_TRUE(image4.ok());
    const auto colours = distinctColours(*image4);
    EXPECT_GE(colours.size(), 3u) << "edge pixels blend some of the 4 samples";
    EXPECT_TRUE(colours.count({51, 102, 153}));
    EXPECT_TRUE(colours.count({255, 255, 255}));
  }
}

/// Mean absolute difference per RGB channel (0–255) between two images of one size.
double meanAbsoluteDifference(const image::Image& a, const image::Image& b) {
  double sum = 0.0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      for (int c = 0; c < 3; ++c) sum += std::abs(int{a.pixel(x, y)[c]} - int{b.pixel(x, y)[c]});
    }
  }
  return sum / (3.0 * a.width * a.height);
}

TEST(Renderer, SupersamplingIsAsCloseToA16SampleReferenceAsMultisampling) {
  // The default 2 × 2 supersampling replaced 4× MSAA for speed; it must not cost quality. Both
  // are compared with 4 × 4 supersampling (16 samples) on the scene with every feature.
  constexpr int kW = 160, kH = 120;
  DQANIM_RENDERER_OR_SKIP(reference, 16, GlBackend::kAuto, kW, kH);
  DQANIM_RENDERER_OR_SKIP(ss, 4, GlBackend::kAuto, kW, kH, Antialiasing::kSupersample);
  DQANIM_RENDERER_OR_SKIP(msaa, 4, GlBackend::kAuto, kW, kH, Antialiasing::kMultisample);
  DQANIM_RENDERER_OR_SKIP(aliased, 1, GlBackend::kAuto, kW, kH);
  ASSERT_EQ(reference.antialiasing(), Antialiasing::kSupersample);
  ASSERT_EQ(reference.samples(), 16);
  const auto draw = [](Renderer& r) {
    auto cube = r.addMesh(makeCube(2.0f));
    EXPECT_TRUE(cube.ok());
    auto image = r.render(test::everythingFrame(*cube));
    EXPECT_TRUE(image.ok());
    return image.ok() ? *image : image::Image();
  };
  const image::Image ref = draw(reference), a = draw(ss), b = draw(msaa), c = draw(aliased);
  ASSERT_EQ(ref.pixels.size(), a.pixels.size());
  const double ss_error = meanAbsoluteDifference(a, ref);
  const double msaa_error = meanAbsoluteDifference(b, ref);
  const double aliased_error = meanAbsoluteDifference(c, ref);
  std::printf(
      "mean |difference| to 16 samples: 2x2 supersampling %.3f, 4x MSAA %.3f, 1 sample "
      "%.3f\n",
      ss_error, msaa_error, aliased_error);
  EXPECT_LT(ss_error, aliased_error * 0.7) << "supersampling must antialias";
  EXPECT_LE(ss_error, msaa_error * 1.1) << "supersampling must be about as good as MSAA or better";
}

TEST(Renderer, SampleCountsChooseTheAntialiasing) {
  DQANIM_RENDERER_OR_SKIP(nine, 9);
  EXPECT_EQ(nine.samples(), 9);
  EXPECT_EQ(nine.antialiasing(), Antialiasing::kSupersample);
  DQANIM_RENDERER_OR_SKIP(one, 1);
  EXPECT_EQ(one.antialiasing(), Antialiasing::kMultisample);
  // Not a square: GL multisampling (llvmpipe rounds 2 up to 4).
  DQANIM_RENDERER_OR_SKIP(two, 2);
  EXPECT_EQ(two.antialiasing(), Antialiasing::kMultisample);
  EXPECT_GE(two.samples(), 2);
  // 2 × the width over GL_MAX_RENDERBUFFER_SIZE (16384 on llvmpipe): falls back to multisampling.
  DQANIM_RENDERER_OR_SKIP(wide, 4, GlBackend::kAuto, 10000, 1);
  EXPECT_EQ(wide.antialiasing(), Antialiasing::kMultisample);
}

TEST(Renderer, OutlinesDarkenTheSilhouette) {
  DQANIM_RENDERER_OR_SKIP(renderer, 4);
  auto cube = renderer.addMesh(makeCube(2.0f));
  ASSERT_TRUE(cube.ok());
  DrawList f = plainFrame();
  f.background = {1.0f, 1.0f, 1.0f, 1.0f};
  f.camera.position = {4.0f, -5.0f, 3.0f};
  f.camera.target = {0.0f, 0.0f, 0.0f};
  MeshInstance m;
  m.mesh = *cube;
  m.colour = {0.9f, 0.9f, 0.9f};
  const auto darkPixels = [&](bool outline) {
    m.outline = outline;
    f.meshes = {m};
    auto image = renderer.render(f);
    EXPECT_TRUE(image.ok()) << image.error().message;
    int dark = 0;
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) dark += rgb(*image, x, y)[0] < 60;
    }
    return dark;
  };
  EXPECT_EQ(darkPixels(false), 0);
  EXPECT_GT(darkPixels(true), 60);  // the outline runs around the cube and along its 3 inner edges
}

TEST(Renderer, TriadArrowsAreRedGreenBlue) {
  DQANIM_RENDERER_OR_SKIP(renderer, 4, GlBackend::kAuto, 96, 96);
  DrawList f = plainFrame();
  f.background = {1.0f, 1.0f, 1.0f, 1.0f};
  f.camera.position = {6.0f, -8.0f, 5.0f};
  f.camera.target = {0.6f, 0.6f, 0.6f};
  AxisTriad triad;
  triad.length = 2.0f;
  triad.shaft_radius = 0.12f;
  f.triads.push_back(triad);
  auto image = renderer.render(f);
  ASSERT_TRUE(image.ok());
  int red = 0, green = 0, blue = 0;
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 96; ++x) {
      const auto c = rgb(*image, x, y);
      red += c[0] > 120 && c[1] < 60 && c[2] < 60;
      green += c[1] > 100 && c[0] < 60 && c[2] < 60;
      blue += c[2] > 120 && c[0] < 60 && c[1] < 90;
    }
  }
  EXPECT_GT(red, 20);
  EXPECT_GT(green, 20);
  EXPECT_GT(blue, 20);
}

TEST(Renderer, PolylinesAndGridsDraw) {
  DQANIM_RENDERER_OR_SKIP(renderer, 4);
  DrawList f = plainFrame();
  f.background = {1.0f, 1.0f, 1.0f, 1.0f};
  f.camera.position = {0.0f, 0.0f, 10.0f};
  f.camera.target = {0.0f, 0.0f, 0.0f};
  f.camera.up = {0.0f, 1.0f, 0.0f};
  Polyline line;
  line.points = {{-20.0f, 0.0f, 0.0f}, {20.0f, 0.0f, 0.0f}};  // across the whole picture
  line.colour = {0.0f, 0.0f, 0.0f};
  line.width_px = 7.5f;  // 1 px at 64 high
  f.polylines.push_back(line);
  auto image = renderer.render(f);
  ASSERT_TRUE(image.ok());
  int dark_in_middle_rows = 0;
  for (int x = 0; x < kSize; ++x) {
    dark_in_middle_rows +=
        rgb(*image, x, kSize / 2)[0] < 200 || rgb(*image, x, kSize / 2 - 1)[0] < 200;
  }
  EXPECT_EQ(dark_in_middle_rows, kSize);
  EXPECT_EQ(rgb(*image, 10, 5)[0], 255);  // far from the line: background

  f.polylines.clear();
  Grid grid;
  grid.u = {1.0f, 0.0f, 0.0f};
  grid.v = {0.0f, 1.0f, 0.0f};
  grid.colour = {0.0f, 0.0f, 0.0f};
  f.grids.push_back(grid);
  auto gridded = renderer.render(f);
  ASSERT_TRUE(gridded.ok());
  EXPECT_GT(distinctColours(*gridded).size(), 2u);
}

TEST(Renderer, TranslucentItemsBlendAndDoNotDependOnTheirOrder) {
  DQANIM_RENDERER_OR_SKIP(renderer, 4);
  auto cube = renderer.addMesh(makeCube(1.0f));
  ASSERT_TRUE(cube.ok());
  DrawList f = plainFrame();
  f.background = {1.0f, 1.0f, 1.0f, 1.0f};
  f.camera.position = {0.0f, -10.0f, 0.0f};
  f.camera.target = {0.0f, 0.0f, 0.0f};
  MeshInstance a;
  a.mesh = *cube;
  a.opacity = 0.5f;
  a.colour = {1.0f, 0.0f, 0.0f};
  a.world_from_body = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -1.5f, 0.0f));
  MeshInstance b = a;
  b.colour = {0.0f, 0.0f, 1.0f};
  b.world_from_body = glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 1.5f, 0.1f));
  f.meshes = {a, b};
  auto ab = renderer.render(f);
  f.meshes = {b, a};
  auto ba = renderer.render(f);
  ASSERT_TRUE(ab.ok() && ba.ok());
  EXPECT_EQ(*ab, *ba);
  const auto centre = rgb(*ab, kSize / 2, kSize / 2);
  EXPECT_GT(centre[0], 60);  // the near red ghost
  EXPECT_GT(centre[2], 30);  // the far blue one shows through it
  EXPECT_LT(centre[1], 200);
}

TEST(Renderer, RendersAreByteIdenticalAcrossCallsAndRenderers) {
  DQANIM_RENDERER_OR_SKIP(first, 4);
  auto cube = first.addMesh(makeCube(2.0f));
  ASSERT_TRUE(cube.ok());
  const DrawList f = test::everythingFrame(*cube);
  auto a = first.render(f);
  auto b = first.render(f);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(*a, *b);
  DQANIM_RENDERER_OR_SKIP(second, 4);
  auto cube2 = second.addMesh(makeCube(2.0f));
  ASSERT_TRUE(cube2.ok());
  auto c = second.render(test::everythingFrame(*cube2));
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(*a, *c);
}

std::vector<char> readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Renderer, LpNumThreadsDoesNotChangeThePixels) {
  // llvmpipe bins triangles into tiles and each tile is rasterized by one thread in a fixed order,
  // so the thread count (0 = rasterize on the calling thread) must not change a single byte; nor
  // may the two threads that average the supersamples.
  const auto dir = std::filesystem::temp_directory_path();
  const std::string probe = DQANIM_RENDER_PROBE;
  for (const std::string mode : {"supersample", "multisample"}) {
    SCOPED_TRACE(mode);
    const auto serial = dir / ("dqanim_probe_lp0_" + mode + ".rgb");
    const auto threaded = dir / ("dqanim_probe_default_" + mode + ".rgb");
    const auto four = dir / ("dqanim_probe_lp4_" + mode + ".rgb");
    const auto run = [&](const std::string& env, const std::filesystem::path& out) {
      return test::runProgram(probe, {out.string(), mode}, {.env = {env}}).exit_code;
    };
    ASSERT_EQ(run("LP_NUM_THREADS=0", serial), 0);
    ASSERT_EQ(run("LP_NUM_THREADS", threaded), 0);  // unset: llvmpipe's default
    ASSERT_EQ(run("LP_NUM_THREADS=4", four), 0);
    const auto a = readBytes(serial), b = readBytes(threaded), c = readBytes(four);
    ASSERT_EQ(a.size(), 160u * 120u * 3u);
    EXPECT_TRUE(a == b) << "LP_NUM_THREADS=0 differs from the default";
    EXPECT_TRUE(a == c) << "LP_NUM_THREADS=0 differs from LP_NUM_THREADS=4";
    for (const auto& p : {serial, threaded, four}) std::filesystem::remove(p);
  }
}

TEST(Renderer, OsmesaAndEglGiveTheSameImageOnLlvmpipe) {
  auto osmesa = Renderer::create(kSize, kSize, 4, GlBackend::kOsmesa);
  auto egl = Renderer::create(kSize, kSize, 4, GlBackend::kEgl);
  if (!osmesa) GTEST_SKIP() << "OSMesa not available: " << osmesa.error().message;
  if (!egl) GTEST_SKIP() << "EGL not available: " << egl.error().message;
  EXPECT_EQ(osmesa->backend(), GlBackend::kOsmesa);
  EXPECT_EQ(egl->backend(), GlBackend::kEgl);
  auto c1 = osmesa->addMesh(makeCube(2.0f));
  auto c2 = egl->addMesh(makeCube(2.0f));
  ASSERT_TRUE(c1.ok() && c2.ok());
  auto a = osmesa->render(test::everythingFrame(*c1));
  auto b = egl->render(test::everythingFrame(*c2));
  ASSERT_TRUE(a.ok() && b.ok());
  if (osmesa->glDescription().find("llvmpipe") == std::string::npos ||
      egl->glDescription().find("llvmpipe") == std::string::npos) {
    GTEST_SKIP() << "different drivers: " << osmesa->glDescription() << " / "
                 << egl->glDescription();
  }
  EXPECT_EQ(*a, *b);
}

TEST(Renderer, ErrorsNameTheProblem) {
  DQANIM_SKIP_WITHOUT_GL();
  auto zero = Renderer::create(0, 10, 1);
  if (!zero) {
    EXPECT_NE(zero.error().message.find("0x10"), std::string::npos) << zero.error().message;
  } else {
    ADD_FAILURE() << "a zero width was accepted";
  }
  auto many = Renderer::create(16, 16, 1024);
  ASSERT_FALSE(many.ok());
  EXPECT_NE(many.error().message.find("sample count 1024"), std::string::npos)
      << many.error().message;

  DQANIM_RENDERER_OR_SKIP(renderer, 1);
  DrawList f;
  MeshInstance m;
  m.mesh = MeshHandle{12345};
  f.meshes.push_back(m);
  auto image = renderer.render(f);
  ASSERT_FALSE(image.ok());
  EXPECT_NE(image.error().message.find("frame mesh 0"), std::string::npos) << image.error().message;

  Mesh broken = makeCube(1.0f);
  broken.indices.push_back(1000);
  auto handle = renderer.addMesh(broken);
  ASSERT_FALSE(handle.ok());
  EXPECT_NE(handle.error().message.find("cube"), std::string::npos) << handle.error().message;
  EXPECT_TRUE(renderer.meshBounds(MeshHandle{999}).empty());
}

TEST(Renderer, RemovedMeshIsNoLongerDrawable) {
  DQANIM_RENDERER_OR_SKIP(renderer, 1);
  auto cube = renderer.addMesh(makeCube(1.0f));
  ASSERT_TRUE(cube.ok());
  EXPECT_EQ(renderer.meshBounds(*cube).max, glm::vec3(0.5f));
  renderer.removeMesh(*cube);
  DrawList f;
  MeshInstance m;
  m.mesh = *cube;
  f.meshes.push_back(m);
  EXPECT_FALSE(renderer.render(f).ok());
}

}  // namespace
}  // namespace dqanim::renderer
