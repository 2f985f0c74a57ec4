// Automatic framing takes in everything drawn (GL): bodies over the whole time range, trails,
// body and world axes, screw axes and linkages, for perspective and orthographic cameras. The
// test renders sampled frames of scenes whose overlays reach far out, and of every example scene,
// and requires the image border to be background. The ground grid is left out: it is meant to
// reach past the picture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "preview/scene_render_support.hpp"

namespace dqanim::preview {
namespace {

constexpr int kWidth = 160, kHeight = 120;

/// Pixels of the image border that differ from the background by more than 24 in a channel.
int drawnBorderPixels(const image::Image& image, const glm::vec3& background) {
  int drawn = 0;
  const auto differs = [&](int x, int y) {
    const std::uint8_t* p = image.pixels.data() + (static_cast<std::size_t>(y) * image.width + x) *
                                                      static_cast<std::size_t>(image.channels);
    for (int c = 0; c < 3; ++c) {
      if (std::abs(p[c] - static_cast<int>(background[c] * 255.0f + 0.5f)) > 24) return true;
    }
    return false;
  };
  for (int x = 0; x < image.width; ++x) drawn += differs(x, 0) + differs(x, image.height - 1);
  for (int y = 1; y + 1 < image.height; ++y) drawn += differs(0, y) + differs(image.width - 1, y);
  return drawn;
}

/// Renders frames 0, 1/4, 1/2, 3/4 and the last of `s` (without its ground) and expects no drawn
/// border pixel. The caller has skipped where no GL context can be made at all.
void expectFramed(scene::Scene s, const std::string& what) {
  s.ground = false;
  s.output.width = kWidth;
  s.output.height = kHeight;
  s.output.samples = 1;
  const glm::vec3 background(s.output.background.x(), s.output.background.y(),
                             s.output.background.z());
  const int last = s.output.frames - 1;
  const std::vector<int> indices = {0, last / 4, last / 2, 3 * last / 4, last};
  std::vector<double> times;
  for (const int i : indices) times.push_back(scene::frameTime(s, i));
  const auto frames = renderFrames(s, times);
  ASSERT_TRUE(frames) << what;
  for (std::size_t k = 0; k < frames->size(); ++k) {
    EXPECT_EQ(drawnBorderPixels((*frames)[k], background), 0) << what << ", frame " << indices[k];
  }
}

// A keyframed body far from the world origin: the world axes (at the origin) and the screw axes
// (0.3 of the scene's size each way) reached out of the picture before.
constexpr const char* kFarFromTheOrigin = R"({
  "output": {"frames": 9}, "world_axes": true,
  "bodies": [{"name": "b", "mesh": {"primitive": "cube", "size": 1}, "axes": true,
    "screw_axis": true, "trail": true,
    "motion": {"type": "keyframes", "keys": [
      {"time": 0, "translation": [10, 10, 0]},
      {"time": 1, "translation": [12, 10, 0], "rotation": {"axis": [0, 0, 1], "angle_deg": 90}},
      {"time": 2, "translation": [12, 13, 1], "rotation": {"axis": [1, 0, 0], "angle_deg": 60}}]}}]})";

TEST(Framing, OverlaysFarFromTheMotionStayInThePicture) {
  DQANIM_SKIP_WITHOUT_GL();
  expectFramed(parseSceneText(kFarFromTheOrigin), "far from the origin");
}

// An orthographic camera without ortho_height is fitted: a motion 40 units wide was cut by the
// default height of 10.
TEST(Framing, AnOrthographicViewWithoutItsHeightIsFitted) {
  DQANIM_SKIP_WITHOUT_GL();
  const scene::Scene s = parseSceneText(R"({
    "output": {"frames": 5}, "camera": {"projection": "orthographic"},
    "bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "trail": true,
      "motion": {"type": "keyframes", "keys": [{"time": 0, "translation": [-20, 0, 0]},
                                               {"time": 1, "translation": [20, 5, 3]}]}}]})");
  expectFramed(s, "orthographic");
}

// A camera that looks at a body or moves on a motion, its distance fitted: everything each frame
// draws (bodies, arrows, trails, world axes) stays in the picture while the camera turns.
TEST(Framing, AMovingCameraKeepsEverythingDrawnInThePicture) {
  DQANIM_SKIP_WITHOUT_GL();
  for (const std::string camera :
       {R"({"look_at": "cube"})", R"({"motion": {"type": "helix", "alpha": 0, "beta": 0}})",
        R"({"look_at": "cube", "motion": {"type": "helix", "alpha": 2, "beta": 0.2}})",
        R"({"look_at": "cube", "projection": "orthographic"})"}) {
    const std::string text =
        R"({"output": {"frames": 9}, "time": {"start": 0, "end": 6.283185307179586},
          "world_axes": true, "camera": )" +
        camera + R"(, "bodies": [
          {"name": "cube", "mesh": {"primitive": "cube"}, "axes": true, "trail": true,
           "motion": {"type": "helix", "alpha": 3, "beta": 0.8}},
          {"name": "post", "mesh": {"primitive": "cylinder", "radius": 0.5, "height": 6}}]})";
    expectFramed(parseSceneText(text), camera);
  }
}

// A following camera frames its body's chain in its frame: the bodies hanging from it and, when
// it follows a child ("mast"), the parent it hangs from — not the followed link alone.
TEST(Framing, AFollowingCameraKeepsItsBodyInThePicture) {
  DQANIM_SKIP_WITHOUT_GL();
  for (const std::string camera :
       {R"({"follow": "cube"})", R"({"follow": "cube", "follow_rotation": true})",
        R"({"follow": "cube", "projection": "orthographic"})", R"({"follow": "mast"})",
        R"({"follow": "mast", "follow_rotation": true})"}) {
    const std::string text =
        R"({"output": {"frames": 9}, "time": {"start": 0, "end": 6.283185307179586},
          "camera": )" +
        camera + R"(, "bodies": [
          {"name": "cube", "mesh": {"primitive": "cube"}, "axes": true,
           "motion": {"type": "helix", "alpha": 3, "beta": 0.8}},
          {"name": "mast", "parent": "cube", "mesh": {"primitive": "arrow", "length": 3},
           "motion": {"type": "static", "translation": [0, 0, 1],
                      "rotation": {"axis": [1, 0, 0], "angle_deg": 30}}}]})";
    expectFramed(parseSceneText(text), camera);
  }
}

class ExampleFraming : public ::testing::TestWithParam<const char*> {};

TEST_P(ExampleFraming, NothingDrawnTouchesTheBorder) {
  DQANIM_SKIP_WITHOUT_GL();
  const std::filesystem::path file =
      std::filesystem::path(DQANIM_SOURCE_DIR) / "scenes" / (std::string(GetParam()) + ".json");
  auto loaded = scene::loadSceneFile(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  expectFramed(loaded->scene, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExampleFraming,
                         ::testing::Values("helix_cube", "sclerp_keyframes",
                                           "interpolation_compare", "mesh_keyframes",
                                           "parent_child", "motion_polynomial_6_24", "bennett_6_24",
                                           "follow_helix"),
                         [](const ::testing::TestParamInfo<const char*>& param_info) {
                           return std::string(param_info.param);  // the scene's name
                         });

}  // namespace
}  // namespace dqanim::preview
