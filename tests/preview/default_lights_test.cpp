// The default lights (GL): a scene without `lights` is lit from the camera's side, so whatever the
// camera looks at is brighter than the ambient light alone, from any direction.
#include <gtest/gtest.h>

#include <string>

#include "preview/scene_render_support.hpp"

namespace dqanim::preview {
namespace {

/// A cube seen from `position` on a black background; `lights` is the JSON member (or nothing).
std::string cubeScene(const std::string& position, const std::string& lights) {
  return R"({"output": {"width": 200, "height": 150, "frames": 1, "samples": 1,
                        "background": [0, 0, 0]},
            "camera": {"position": )" +
         position + R"(, "target": [0, 0, 0]},)" + lights +
         R"("bodies": [{"name": "cube", "mesh": {"primitive": "cube"}, "color": [0.8, 0.8, 0.8]}]})";
}

/// The scene's first frame; nothing, and the test has failed, where it cannot be drawn.
std::optional<image::Image> render(const std::string& text) {
  auto frames = renderFrames(parseSceneText(text), {0.0});
  if (!frames) return std::nullopt;
  return std::move(frames->front());
}

int luminance(const image::Image& image, std::size_t pixel) {
  const std::uint8_t* p = image.pixels.data() + pixel * static_cast<std::size_t>(image.channels);
  return p[0] + p[1] + p[2];
}

// Six views, one from each side of the cube (slightly off the axes, so that the camera's up
// vector stays valid). With the former default — one world light from above — the views from
// below saw their faces in ambient light only.
TEST(DefaultLights, EveryFaceTheCameraSeesIsBrighterThanAmbientFromSixSides) {
  DQANIM_SKIP_WITHOUT_GL();
  for (const std::string position : {"[8, 1.5, 1]", "[-8, -1, 1.5]", "[1, 8, -1.5]",
                                     "[-1.5, -8, 1]", "[1, 1.5, 8]", "[1.5, -1, -8]"}) {
    const std::optional<image::Image> lit = render(cubeScene(position, ""));
    const std::optional<image::Image> ambient = render(cubeScene(position, R"("lights": [],)"));
    ASSERT_TRUE(lit && ambient);
    std::size_t cube = 0, brighter = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(lit->width * lit->height); ++i) {
      if (luminance(*ambient, i) == 0) continue;  // the background
      ++cube;
      // At least a tenth of the ambient brightness more: lit by some light, not rounding.
      if (luminance(*lit, i) > luminance(*ambient, i) + 24) ++brighter;
    }
    ASSERT_GT(cube, 2000u) << position << ": the cube should fill part of the view";
    // The dark outlines are the same in both; everything else must be lit.
    EXPECT_GT(static_cast<double>(brighter), 0.9 * static_cast<double>(cube))
        << "camera at " << position << ": " << brighter << " of " << cube
        << " cube pixels brighter than ambient";
  }
}

}  // namespace
}  // namespace dqanim::preview
