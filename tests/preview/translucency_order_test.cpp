// Translucency does not depend on the order of the bodies in the file (GL): translucent draws are
// sorted back to front per frame (renderer/src/frame_plan.cpp), so a scene with its bodies listed
// in another order draws the same picture.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "preview/scene_render_support.hpp"

namespace dqanim::preview {
namespace {

/// Three overlapping translucent bodies and an opaque one, moving so that their depth order
/// changes over time; `order` lists the body indices in the order the file gives them.
std::string scene(const std::vector<int>& order) {
  const char* bodies[] = {
      R"({"name": "red", "mesh": {"primitive": "cube", "size": 1.5}, "color": [0.9, 0.2, 0.2],
          "opacity": 0.5, "motion": {"type": "helix", "alpha": 1, "beta": 0.3}})",
      R"({"name": "green", "mesh": {"primitive": "sphere", "radius": 0.9}, "color": [0.2, 0.8, 0.3],
          "opacity": 0.4, "motion": {"type": "static", "translation": [0.6, 0.4, 0.3]}})",
      R"({"name": "blue", "mesh": {"primitive": "box", "size": [2, 0.6, 0.6]},
          "color": [0.2, 0.3, 0.9], "opacity": 0.6,
          "motion": {"type": "helix", "alpha": -0.7, "beta": -0.2}})",
      R"({"name": "grey", "mesh": {"primitive": "cylinder", "radius": 0.3, "height": 3},
          "color": [0.6, 0.6, 0.6]})"};
  std::string text = R"({"output": {"width": 160, "height": 120, "frames": 5, "samples": 1},
                         "time": {"start": 0, "end": 3}, "bodies": [)";
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0) text += ',';
    text += bodies[order[k]];
  }
  return text + "]}";
}

/// The frames of the scene at its five frame times.
std::optional<std::vector<image::Image>> render(const std::string& text) {
  const scene::Scene s = parseSceneText(text);
  std::vector<double> times;
  for (int i = 0; i < s.output.frames; ++i) times.push_back(scene::frameTime(s, i));
  return renderFrames(s, times);
}

TEST(TranslucencyOrder, BodiesInAnotherOrderDrawTheSamePicture) {
  DQANIM_SKIP_WITHOUT_GL();
  const auto first = render(scene({0, 1, 2, 3}));
  ASSERT_TRUE(first);
  for (const std::vector<int>& order :
       std::vector<std::vector<int>>{{2, 1, 0, 3}, {3, 1, 2, 0}, {1, 3, 0, 2}}) {
    const auto other = render(scene(order));
    ASSERT_TRUE(other);
    for (std::size_t f = 0; f < first->size(); ++f) {
      const std::vector<std::uint8_t>& a = (*first)[f].pixels;
      const std::vector<std::uint8_t>& b = (*other)[f].pixels;
      ASSERT_EQ(a.size(), b.size());
      // Byte for byte: translucent draws are sorted by depth, so the same draws reach GL in the
      // same order whatever the file's order (Renderer.TranslucentItemsBlendAndDoNotDependOnTheir
      // Order pins it for two meshes); the golden bounds are for other drivers, not for this.
      std::size_t differing = 0;
      for (std::size_t i = 0; i < a.size(); ++i) differing += a[i] != b[i];
      EXPECT_EQ(differing, 0u) << "bytes differ in frame " << f << ", bodies in order " << order[0]
                               << order[1] << order[2] << order[3];
    }
  }
}

}  // namespace
}  // namespace dqanim::preview
