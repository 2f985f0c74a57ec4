// Contact shadows (scene key "ground_shadow"): the GL-free projection, and what a frame shows —
// one grey, lying under the body, unchanged where shadows overlap, and nothing else touched.
#include "ground_shadow.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <glm/vec4.hpp>
#include <optional>
#include <string>

#include "preview/scene_render_support.hpp"

namespace dqanim::preview {
namespace {

TEST(GroundShadow, SquashesTheBodyOntoTheGroundBelowIt) {
  renderer::MeshInstance body;
  body.world_from_body = glm::mat4(1.0f);
  body.world_from_body[3] = glm::vec4(2.0f, -1.0f, 3.0f, 1.0f);  // a body 3 above z = 0
  body.colour = {0.9f, 0.1f, 0.1f};
  const renderer::MeshInstance shadow = groundShadow(body, 0.5f, 0.01f, {1.0f, 1.0f, 0.8f});
  for (const glm::vec4 p :
       {glm::vec4(0, 0, 0, 1), glm::vec4(1, 1, 1, 1), glm::vec4(-1, 1, -1, 1)}) {
    const glm::vec4 world = body.world_from_body * p;
    const glm::vec4 flat = shadow.world_from_body * p;
    EXPECT_FLOAT_EQ(flat.x, world.x);
    EXPECT_FLOAT_EQ(flat.y, world.y);
    // On the plane 0.01 below z = 0.5, up to the flattening of the body's height above it.
    EXPECT_NEAR(flat.z, 0.5f - 0.01f, 1e-3f);
    EXPECT_LT(flat.z, 0.5f);
  }
  EXPECT_FALSE(shadow.lit);
  EXPECT_FALSE(shadow.outline);
  EXPECT_EQ(shadow.mesh, body.mesh);
  EXPECT_FLOAT_EQ(shadow.colour.z, (1.0f - kShadowDarkening) * 0.8f);
}

/// Two cubes stacked above one spot, so that their shadows fall on each other, on a white
/// background without a grid (shadows are drawn on the ground plane with or without it). The
/// camera is given: automatic framing takes the shadows in, which would move it.
std::string stackedCubes(bool shadow) {
  return std::string(R"({"output": {"width": 240, "height": 180, "frames": 1, "samples": 1},
            "camera": {"position": [5, -6.5, 5], "target": [0, 0, 1.8]},
            "ground_shadow": )") +
         (shadow ? "true" : "false") + R"(,
            "bodies": [
              {"name": "low", "mesh": {"primitive": "cube", "size": 1},
               "motion": {"type": "static", "translation": [0, 0, 1.5]}},
              {"name": "high", "mesh": {"primitive": "cube", "size": 1},
               "motion": {"type": "static", "translation": [0, 0, 3.5]}}]})";
}

TEST(GroundShadow, IsOneGreyUnderTheBodiesAndChangesNothingElse) {
  DQANIM_SKIP_WITHOUT_GL();
  const auto with = renderFrames(parseSceneText(stackedCubes(true)), {0.0});
  const auto without = renderFrames(parseSceneText(stackedCubes(false)), {0.0});
  ASSERT_TRUE(with && without);
  ASSERT_TRUE(with->size() == 1 && without->size() == 1);
  const image::Image& a = with->front();
  const image::Image& b = without->front();
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  const int grey = static_cast<int>(255.0f * (1.0f - kShadowDarkening) + 0.5f);
  long shadow_pixels = 0, shadow_rows = 0, body_pixels = 0, body_rows = 0, changed = 0, off = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * a.channels;
      const bool background =
          b.pixels[i] == 255 && b.pixels[i + 1] == 255 && b.pixels[i + 2] == 255;
      if (!background) {
        ++body_pixels;
        body_rows += y;
        // Everything drawn without shadows is drawn the same with them (bodies are in front).
        for (int c = 0; c < 3; ++c) changed += a.pixels[i + c] != b.pixels[i + c] ? 1 : 0;
        continue;
      }
      if (a.pixels[i] == 255) continue;
      ++shadow_pixels;
      shadow_rows += y;
      // Where the two shadows overlap they merge: one grey, never darker.
      for (int c = 0; c < 3; ++c) off += std::abs(a.pixels[i + c] - grey) > 2 ? 1 : 0;
    }
  }
  EXPECT_EQ(changed, 0) << "components of the bodies changed by their shadows";
  EXPECT_EQ(off, 0) << "shadow components not the one grey " << grey;
  EXPECT_GT(shadow_pixels, 300);
  // The shadow lies on the ground below the cubes: lower in the image (rows count downwards).
  EXPECT_GT(shadow_rows / shadow_pixels, body_rows / body_pixels);
}

}  // namespace
}  // namespace dqanim::preview
