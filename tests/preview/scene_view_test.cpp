// The scene view without GL (preview/scene_view.hpp): what a frame holds, checked against the
// scene's motion evaluated directly.
#include "dqanim/preview/scene_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/kinematics/motions.hpp"
#include "dqanim/preview/pose_conversion.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace dqanim::test {
namespace {

using preview::kTrailSamples;
using preview::SceneView;
using preview::toGlm;

/// A chain of three helical bodies, each the parent of the next, all with trails and ghosts (the
/// last with a different ghost count).
constexpr const char* kChain = R"({
  "time": {"start": 0, "end": 2},
  "bodies": [
    {"name": "a", "mesh": {"primitive": "cube"}, "trail": true, "ghosts": 3,
     "motion": {"type": "helix", "alpha": 0.7, "beta": 0.2}},
    {"name": "b", "parent": "a", "mesh": {"primitive": "cube"}, "trail": true, "ghosts": 3,
     "motion": {"type": "helix", "alpha": -0.4, "beta": 0.5}},
    {"name": "c", "parent": "b", "mesh": {"primitive": "cube"}, "trail": true, "ghosts": 5,
     "motion": {"type": "helix", "alpha": 1.1, "beta": -0.3}}
  ]
})";

struct ChainView {
  scene::Scene scene;
  scene::SceneMotion motion;
};

ChainView chain() {
  auto loaded = scene::parseScene(kChain, "chain.json", ".");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  auto motion = scene::SceneMotion::build(loaded->scene);
  EXPECT_TRUE(motion.ok()) << motion.error().message;
  return {loaded->scene, std::move(*motion)};
}

std::vector<renderer::MeshHandle> handles(std::size_t n) {
  std::vector<renderer::MeshHandle> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back({static_cast<std::uint32_t>(i + 1)});
  return out;
}

std::vector<renderer::Bounds> unitBounds(std::size_t n) {
  return std::vector<renderer::Bounds>(n, renderer::Bounds{glm::vec3(-0.5f), glm::vec3(0.5f)});
}

// The ghosts and trails are computed from worldPoses() for all bodies at once (linear in the
// length of a parent chain); each must be exactly the body's own composed motion at its time.
TEST(SceneView, GhostsOfAParentChainAreTheBodiesWorldPosesAtTheGhostTimes) {
  const ChainView c = chain();
  const SceneView view(c.scene, c.motion, handles(3), unitBounds(3), 4.0 / 3.0);
  const double t = 1.5;
  const renderer::DrawList f = view.frameAt(t);
  std::size_t next = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const int ghosts = c.scene.bodies[i].ghosts;
    for (int k = 0; k < ghosts; ++k, ++next) {
      ASSERT_LT(next, f.meshes.size());
      const double tk = t * k / ghosts;  // start + (t − start) k / N with start = 0
      EXPECT_EQ(f.meshes[next].world_from_body, toGlm(c.motion.worldMotion(i).poseAt(tk)))
          << "body " << i << " ghost " << k;
      EXPECT_EQ(f.meshes[next].mesh, (renderer::MeshHandle{static_cast<std::uint32_t>(i + 1)}));
    }
    ASSERT_LT(next, f.meshes.size());
    EXPECT_EQ(f.meshes[next].world_from_body, toGlm(c.motion.worldMotion(i).poseAt(t)));
    ++next;  // the body itself, after its ghosts
  }
  EXPECT_EQ(next, f.meshes.size());
}

TEST(SceneView, TrailsOfAParentChainFollowTheBodiesOrigins) {
  const ChainView c = chain();
  const SceneView view(c.scene, c.motion, handles(3), unitBounds(3), 4.0 / 3.0);
  const renderer::DrawList f = view.strobe(1);
  ASSERT_EQ(f.polylines.size(), 3u);
  const std::vector<double> times = sampleTimes(0.0, 2.0, kTrailSamples);
  for (std::size_t i = 0; i < 3; ++i) {
    const std::vector<glm::vec3>& points = f.polylines[i].points;
    ASSERT_EQ(points.size(), times.size()) << "body " << i;
    for (std::size_t k = 0; k < times.size(); k += 97) {
      const Eigen::Vector3d p = c.motion.worldMotion(i).poseAt(times[k]).translation();
      EXPECT_EQ(points[k], glm::vec3(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                     static_cast<float>(p.z())))
          << "body " << i << " sample " << k;
    }
  }
}

/// Where `p` appears in the view of `camera` (a perspective camera), as normalised device
/// coordinates: inside the picture when both lie in [−1, 1].
glm::vec2 ndc(const renderer::Camera& camera, double aspect, const glm::vec3& p) {
  const glm::mat4 view = glm::lookAt(camera.position, camera.target, camera.up);
  const glm::mat4 projection =
      glm::perspective(glm::radians(camera.fov_deg), static_cast<float>(aspect), 0.01f, 1e4f);
  const glm::vec4 clip = projection * view * glm::vec4(p, 1.0f);
  return glm::vec2(clip) / clip.w;
}

// The world axes are drawn at the origin; a motion far from it used to be framed alone, with the
// world axes outside the picture.
TEST(SceneView, FramingTakesInTheWorldAxesAndTheScrewAxes) {
  auto loaded = scene::parseScene(R"({"world_axes": true, "bodies": [{"name": "b",
      "mesh": {"primitive": "cube", "size": 1}, "screw_axis": true,
      "motion": {"type": "keyframes", "keys": [
        {"time": 0, "translation": [10, 10, 0]},
        {"time": 1, "translation": [12, 10, 0], "rotation": {"axis": [0, 0, 1], "angle_deg": 90}}]}}]})",
                                  "far.json", ".");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  auto motion = scene::SceneMotion::build(loaded->scene);
  ASSERT_TRUE(motion.ok());
  const double aspect = 4.0 / 3.0;
  const SceneView view(loaded->scene, *motion, handles(1), unitBounds(1), aspect);
  const glm::vec2 origin = ndc(view.camera(), aspect, glm::vec3(0.0f));
  EXPECT_LT(std::abs(origin.x), 1.0f);
  EXPECT_LT(std::abs(origin.y), 1.0f);
  // Both ends of the screw axis of the segment (0.3 of the scene's size each way).
  const renderer::DrawList f = view.frameAt(0.5);
  ASSERT_EQ(f.axis_lines.size(), 1u);
  const renderer::AxisLine& axis = f.axis_lines[0];
  for (const float side : {-1.0f, 1.0f}) {
    const glm::vec2 end =
        ndc(view.camera(), aspect,
            axis.point + side * axis.half_length * glm::normalize(axis.direction));
    EXPECT_LT(std::abs(end.x), 1.0f) << side;
    EXPECT_LT(std::abs(end.y), 1.0f) << side;
  }
}

/// The lengths of a frame's triads at t = 0: the world axes first when drawn, then each body's.
std::vector<float> triadLengths(const std::string& text, const std::vector<renderer::Bounds>& b) {
  auto loaded = scene::parseScene(text, "axes.json", ".");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  if (!loaded) return {};
  auto motion = scene::SceneMotion::build(loaded->scene);
  EXPECT_TRUE(motion.ok());
  const SceneView view(loaded->scene, *motion, handles(b.size()), b, 4.0 / 3.0);
  std::vector<float> out;
  for (const renderer::AxisTriad& t : view.frameAt(0.0).triads) out.push_back(t.length);
  return out;
}

// A small body moving far: its arrows are sized to the scene (a tenth of the motion's size), not
// to its mesh, which would make them as small as the body. A large body's arrows come out of it.
TEST(SceneView, FrameArrowsAreSizedToTheSceneAndComeOutOfTheirMesh) {
  const std::string bodies = R"("bodies": [
      {"name": "small", "mesh": {"primitive": "sphere", "radius": 0.05}, "axes": true,
       "motion": {"type": "keyframes", "keys": [{"time": 0, "translation": [0, 0, 0]},
                                                {"time": 1, "translation": [20, 0, 0]}]}},
      {"name": "large", "mesh": {"primitive": "box", "size": [3, 1, 1]}, "axes": true}]})";
  const std::vector<renderer::Bounds> b = {
      {glm::vec3(-0.05f), glm::vec3(0.05f)},
      {glm::vec3(-1.5f, -0.5f, -0.5f), glm::vec3(1.5f, 0.5f, 0.5f)}};
  const std::vector<float> lengths = triadLengths("{" + bodies, b);
  ASSERT_EQ(lengths.size(), 2u);
  // The motion spans x from −1.5 (the large box) to 20.05 (the small sphere at the end).
  EXPECT_NEAR(lengths[0], preview::kAxesShareOfExtent * 21.55f, 1e-3f);
  EXPECT_NEAR(lengths[1], preview::kAxesOverMeshHalfSize * 1.5f, 1e-5f);
  // A link of length 4 moved along x so that its origin is its joint: the arrows come out of its
  // far end by a fifth of its length (1.2 × 4), not twice its length; its half size (2) is less.
  const std::vector<renderer::Bounds> link = {
      {glm::vec3(-0.05f), glm::vec3(0.05f)},
      {glm::vec3(0.0f, -0.2f, -0.2f), glm::vec3(4.0f, 0.2f, 0.2f)}};
  const std::vector<float> offset = triadLengths("{" + bodies, link);
  ASSERT_EQ(offset.size(), 2u);
  EXPECT_NEAR(offset[1], preview::kAxesOverMeshReach * 4.0f, 1e-5f);
  // The scene's length applies to every arrow, the world axes too; a body's own wins.
  std::string own = bodies;
  own.replace(own.find(R"("axes": true})"), 13, R"("axes": true, "axes_length": 0.5})");
  const std::vector<float> set =
      triadLengths(R"({"world_axes": true, "axes_length": 2.5, )" + own, b);
  ASSERT_EQ(set.size(), 3u);
  EXPECT_EQ(set[0], 2.5f);
  EXPECT_EQ(set[1], 2.5f);
  EXPECT_EQ(set[2], 0.5f);
}

/// A Bennett linkage through three poses (as scenes/design_three_poses.json), swept once over the
/// whole closed motion, and a translucent static box at one of the poses.
constexpr const char* kLinkage = R"({
  "time": {"start": 0, "end": 1},
  "bodies": [
    {"name": "end_effector", "mesh": {"primitive": "box", "size": [0.4, 0.25, 0.12]},
     "axes": true, "trail": true,
     "motion": {"type": "through_poses",
                "poses": [{"translation": [0, 0, 0]},
                          {"translation": [1, 0, 0.5],
                           "rotation": {"axis": [0, 0, 1], "angle_deg": 90}},
                          {"translation": [1, 1, 1],
                           "rotation": {"axis": [1, 0, 0], "angle_deg": 180}}],
                "linkage": true}},
    {"name": "pose_0", "mesh": {"primitive": "box", "size": [0.4, 0.25, 0.12]},
     "opacity": 0.35, "motion": {"type": "static", "translation": [0, 0, 0]}}
  ]
})";

/// The scene kLinkage, its motion and its view.
class SceneViewLinkage : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loaded = scene::parseScene(kLinkage, "linkage.json", ".");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    scene_ = loaded->scene;
    auto built = scene::SceneMotion::build(scene_);
    ASSERT_TRUE(built.ok()) << built.error().message;
    motion_.emplace(std::move(*built));
    view_.emplace(scene_, *motion_, handles(2), unitBounds(2), 4.0 / 3.0);
  }
  scene::Scene scene_;
  std::optional<scene::SceneMotion> motion_;
  std::optional<SceneView> view_;
};

// The end effector's origin need not lie on the coupler's rod: a connector rod joins them, from a
// point of the coupler's rod (link 1 of the loop, axis line 2) to the body origin.
TEST_F(SceneViewLinkage, AConnectorJoinsTheEndEffectorToItsCoupler) {
  const SceneView& view = *view_;
  const scene::SceneMotion& motion = *motion_;
  const double t = 0.3;
  const renderer::DrawList f = view.frameAt(t);
  ASSERT_EQ(f.axis_lines.size(), 9u);  // four links, four pins and the connector
  const auto ends = [](const renderer::AxisLine& l) {
    const glm::vec3 d = glm::normalize(l.direction) * l.half_length;
    return std::pair<glm::vec3, glm::vec3>{l.point - d, l.point + d};
  };
  const auto [from, to] = ends(f.axis_lines[8]);
  const Eigen::Vector3d body = motion.worldMotion(0).poseAt(t).translation();
  EXPECT_LT(glm::length(to - glm::vec3(body.x(), body.y(), body.z())), 1e-5f);
  // `from` lies on the coupler's rod segment.
  const auto [a, b] = ends(f.axis_lines[2]);
  const glm::vec3 ab = b - a;
  const float s = glm::dot(from - a, ab) / glm::dot(ab, ab);
  EXPECT_GE(s, -1e-5f);
  EXPECT_LE(s, 1.0f + 1e-5f);
  EXPECT_LT(glm::length(a + s * ab - from), 1e-5f);
  EXPECT_GT(glm::length(to - from), 0.05f) << "at t = 0.3 the origin is off the rod";
}

// A strobe used to draw the whole linkage at every pose (a thicket of rods) and every static body
// once per pose (translucent copies stacking up to an opaque box). The linkage is drawn once, as
// in the frame at the start; the moving body at every pose; the static one once.
TEST_F(SceneViewLinkage, StrobeDrawsALinkageOnceAndAStaticBodyOnce) {
  const SceneView& view = *view_;
  const scene::SceneMotion& motion = *motion_;
  const renderer::DrawList start = view.frameAt(0.0);
  // Four links and four pins of the Bennett loop, and the end effector's connector.
  ASSERT_EQ(start.axis_lines.size(), 9u);
  const int count = 5;
  const renderer::DrawList f = view.strobe(count);
  ASSERT_EQ(f.axis_lines.size(), start.axis_lines.size());
  for (std::size_t k = 0; k < f.axis_lines.size(); ++k) {
    EXPECT_EQ(f.axis_lines[k].point, start.axis_lines[k].point) << "rod " << k;
    EXPECT_EQ(f.axis_lines[k].direction, start.axis_lines[k].direction) << "rod " << k;
  }
  const std::vector<double> times = sampleTimes(0.0, 1.0, count);
  std::size_t end_effector = 0, box = 0;
  for (const renderer::MeshInstance& m : f.meshes) {
    if (m.mesh.id == 1) {
      ASSERT_LT(end_effector, times.size());
      EXPECT_EQ(m.world_from_body, toGlm(motion.worldMotion(0).poseAt(times[end_effector])))
          << "pose " << end_effector;
      ++end_effector;
    } else {
      ++box;
    }
  }
  EXPECT_EQ(end_effector, times.size());
  EXPECT_EQ(box, 1u);
  EXPECT_EQ(f.triads.size(), times.size());  // the end effector's frame at every pose
}

}  // namespace
}  // namespace dqanim::test
