#include "dqanim/scene/scene_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

namespace dqanim::scene {
namespace {

Scene sceneWith(double start, double end, int frames) {
  Scene scene;
  scene.time = {start, end};
  scene.output.frames = frames;
  return scene;
}

TEST(FrameTime, SingleFrameIsAtStart) { EXPECT_EQ(frameTime(sceneWith(1.5, 9, 1), 0), 1.5); }

TEST(FrameTime, EvenlySpacedFromStartToEnd) {
  const Scene scene = sceneWith(-1, 3, 5);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(frameTime(scene, i), -1 + i * 4.0 / 4);
}

TEST(FrameTime, EndpointsAreExactAndTimesIncrease) {
  const double end = 2 * std::numbers::pi;
  for (const int n : {2, 3, 7, 120, 1001}) {
    const Scene scene = sceneWith(0.1, end, n);
    EXPECT_EQ(frameTime(scene, 0), 0.1);
    EXPECT_EQ(frameTime(scene, n - 1), end) << n;
    for (int i = 1; i < n; ++i) {
      EXPECT_GT(frameTime(scene, i), frameTime(scene, i - 1));
      EXPECT_NEAR(frameTime(scene, i), 0.1 + i * (end - 0.1) / (n - 1), 1e-15 * end);
    }
  }
}

TEST(FrameTime, EmptyIntervalRepeatsTheTime) {
  const Scene scene = sceneWith(2, 2, 4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(frameTime(scene, i), 2);
}

TEST(FrameTimeDeathTest, IndexOutOfRangeAborts) {
  const Scene scene = sceneWith(0, 1, 3);
  EXPECT_DEATH((void)frameTime(scene, 3),
               "dqanim::scene::frameTime\\(\\): frame index out of range");
  EXPECT_DEATH((void)frameTime(scene, -1),
               "dqanim::scene::frameTime\\(\\): frame index out of range");
}

TEST(ParentsFirstOrder, PutsEveryParentBeforeItsChildren) {
  Scene scene;
  // 0 ← 2 ← 1, 3 alone, 4 ← 0 (children listed before parents on purpose).
  scene.bodies.resize(5);
  scene.bodies[1].parent_index = 2;
  scene.bodies[2].parent_index = 0;
  scene.bodies[4].parent_index = 0;
  const std::vector<std::size_t> order = parentsFirstOrder(scene);
  ASSERT_EQ(order.size(), 5u);
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  const auto position = [&](std::size_t body) {
    return std::find(order.begin(), order.end(), body) - order.begin();
  };
  for (std::size_t i = 0; i < 5; ++i) {
    if (scene.bodies[i].parent_index) {
      EXPECT_LT(position(*scene.bodies[i].parent_index), position(i)) << i;
    }
  }
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 2, 1, 3, 4}));
}

TEST(SceneDefaults, AreTheDocumentedOnes) {
  const Scene scene;
  EXPECT_EQ(scene.output.width, 640);
  EXPECT_EQ(scene.output.height, 480);
  EXPECT_EQ(scene.output.frames, 120);
  EXPECT_EQ(scene.output.samples, 4);
  // No lights: the renderer's camera-relative rig (renderer::defaultLights()).
  EXPECT_TRUE(scene.lights.empty());
  EXPECT_TRUE(scene.default_lights);
  EXPECT_NEAR(Light{}.direction.norm(), 1, 1e-15);
  EXPECT_FALSE(Light{}.camera_space);
  EXPECT_EQ(scene.ambient, 0.3);
  const BodySpec body;
  EXPECT_TRUE(std::holds_alternative<CubeMesh>(body.mesh));
  ASSERT_TRUE(std::holds_alternative<StaticSpec>(body.motion));
  EXPECT_EQ(std::get<StaticSpec>(body.motion).pose, DualQuaterniond::identity());
}

}  // namespace
}  // namespace dqanim::scene
