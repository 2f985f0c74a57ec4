// The mesh shader's fast approximations against what they replace: the gamma encoding (a fitted
// combination of square roots for pow(x, 1/2.2)) and the specular power (a series for log c
// instead of pow(c, s) from shininess kMinFastShininess up).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>

#include "dqanim/renderer/renderer.hpp"
#include "gl_test_support.hpp"
#include "shaders.hpp"

namespace dqanim::renderer {
namespace {

constexpr int kSize = test::kGlTestSize;

/// A square filling the view face-on, lit by ambient light alone.
DrawList ambientSquare(MeshHandle plane, float grey) {
  return test::ambientLitSquare(plane, glm::vec3(grey));
}

TEST(Shading, AmbientLightReturnsEverySrgbLevelWithinOne) {
  // Decoding (pow 2.2, per vertex) then encoding (the fitted approximation, per fragment) is the
  // identity up to the approximation's 0.11/255 and float rounding: never more than one level.
  DQANIM_RENDERER_OR_SKIP(renderer, 4);
  auto plane = renderer.addMesh(makePlane(20.0f));
  ASSERT_TRUE(plane.ok());
  int worst = 0, off_by_one = 0;
  for (int level = 0; level <= 255; ++level) {
    auto image = renderer.render(ambientSquare(*plane, static_cast<float>(level) / 255.0f));
    ASSERT_TRUE(image.ok()) << image.error().message;
    const int got = image->pixel(kSize / 2, kSize / 2)[0];
    worst = std::max(worst, std::abs(got - level));
    off_by_one += got != level;
  }
  EXPECT_LE(worst, 1);
  EXPECT_LT(off_by_one, 64) << "most levels come back exactly";
}

/// A sphere lit head-on by one light from the camera, so that its highlight is in the middle.
DrawList litSphere(MeshHandle sphere, float shininess) {
  DrawList f;
  f.background = {0.0f, 0.0f, 0.0f, 1.0f};
  DirectionalLight light;
  light.direction = {0.0f, 0.0f, -1.0f};  // camera space: into the picture
  f.lights = {light};
  f.ambient = {0.05f, 0.05f, 0.05f};
  f.camera.position = {0.0f, 0.0f, 6.0f};
  f.camera.target = {0.0f, 0.0f, 0.0f};
  f.camera.up = {0.0f, 1.0f, 0.0f};
  MeshInstance m;
  m.mesh = sphere;
  m.colour = {0.3f, 0.3f, 0.8f};
  m.specular = 1.0f;  // the largest weight makes the approximation's error largest
  m.shininess = shininess;
  m.outline = false;
  f.meshes.push_back(m);
  return f;
}

TEST(Shading, FastSpecularMatchesTheExactPowerAtTheThreshold) {
  // Just below kMinFastShininess the shader takes pow(); at it, the series. c^s hardly changes
  // between the two exponents, so any difference is the approximation's (bound: 0.2/255).
  DQANIM_RENDERER_OR_SKIP(renderer, 4);
  auto sphere = renderer.addMesh(makeIcosphere(1.0f, 4));
  ASSERT_TRUE(sphere.ok());
  const float s = shaders::kMinFastShininess;
  auto exact = renderer.render(litSphere(*sphere, std::nextafter(s, 0.0f)));
  auto fast = renderer.render(litSphere(*sphere, s));
  ASSERT_TRUE(exact.ok() && fast.ok());
  int worst = 0, brightest = 0;
  for (std::size_t i = 0; i < exact->pixels.size(); ++i) {
    worst = std::max(worst, std::abs(exact->pixels[i] - fast->pixels[i]));
    brightest = std::max<int>(brightest, fast->pixels[i]);
  }
  EXPECT_LE(worst, 1);
  EXPECT_GT(brightest, 240) << "the highlight is there";
}

TEST(Shading, HigherShininessGivesASmallerHighlight) {
  // The fast path keeps Blinn–Phong's behaviour: the highlight shrinks as the exponent grows.
  DQANIM_RENDERER_OR_SKIP(renderer, 4);
  auto sphere = renderer.addMesh(makeIcosphere(1.0f, 4));
  ASSERT_TRUE(sphere.ok());
  int previous = kSize * kSize;
  for (const float shininess : {8.0f, 48.0f, 200.0f}) {
    auto image = renderer.render(litSphere(*sphere, shininess));
    ASSERT_TRUE(image.ok());
    int bright = 0;  // pixels whose red channel the highlight lifts above the diffuse blue
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) bright += image->pixel(x, y)[0] > 200;
    }
    EXPECT_GT(bright, 0) << shininess;
    EXPECT_LT(bright, previous) << shininess;
    previous = bright;
  }
}

}  // namespace
}  // namespace dqanim::renderer
