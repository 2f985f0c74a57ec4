// A moving camera without GL (preview/camera_fit.hpp, SceneView::cameraAt()): a following camera
// keeps its body at one place in the picture, a looking one keeps its body at the centre, a camera
// on a motion is that motion's point map of its rig, and the fitted distance keeps everything a
// frame draws in view.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "dqanim/preview/camera_fit.hpp"
#include "dqanim/preview/scene_view.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace dqanim::test {
namespace {

using preview::SceneView;

constexpr double kAspect = 4.0 / 3.0;

struct Viewed {
  scene::Scene scene;
  scene::SceneMotion motion;
};

Viewed viewed(const std::string& text) {
  auto loaded = scene::parseScene(text, "camera.json", ".");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  auto motion = scene::SceneMotion::build(loaded->scene);
  EXPECT_TRUE(motion.ok()) << motion.error().message;
  return {loaded->scene, std::move(*motion)};
}

SceneView viewOf(const Viewed& v) {
  const std::size_t n = v.scene.bodies.size();
  std::vector<renderer::MeshHandle> handles;
  for (std::size_t i = 0; i < n; ++i) handles.push_back({static_cast<std::uint32_t>(i + 1)});
  return SceneView(v.scene, v.motion, handles,
                   std::vector<renderer::Bounds>(n, {glm::vec3(-1.0f), glm::vec3(1.0f)}), kAspect);
}

/// Where `p` appears in the view of `camera`, as normalised device coordinates.
glm::dvec2 ndc(const renderer::Camera& camera, const glm::vec3& p) {
  const glm::dmat4 view =
      glm::lookAt(glm::dvec3(camera.position), glm::dvec3(camera.target), glm::dvec3(camera.up));
  const glm::dmat4 projection =
      glm::perspective(glm::radians(static_cast<double>(camera.fov_deg)), kAspect, 0.01, 1e4);
  const glm::dvec4 clip = projection * view * glm::dvec4(glm::dvec3(p), 1.0);
  return glm::dvec2(clip) / clip.w;
}

glm::vec3 origin(const DualQuaterniond& pose) {
  const Eigen::Vector3d t = pose.translation();
  return {static_cast<float>(t.x()), static_cast<float>(t.y()), static_cast<float>(t.z())};
}

std::vector<double> frameTimes(const scene::Scene& s) {
  std::vector<double> times;
  for (int i = 0; i < s.output.frames; ++i) times.push_back(scene::frameTime(s, i));
  return times;
}

// A cube on a helix (turning about z) with a child above it, and a fixed box at the origin.
std::string helixScene(const std::string& camera) {
  return R"({"output": {"frames": 25}, "time": {"start": 0, "end": 6.283185307179586},
    "camera": )" +
         camera + R"(,
    "bodies": [
      {"name": "cube", "mesh": {"primitive": "cube"}, "axes": true, "trail": true,
       "motion": {"type": "helix", "alpha": 3, "beta": 0.8}},
      {"name": "flag", "parent": "cube", "mesh": {"primitive": "cube"},
       "motion": {"type": "static", "translation": [0, 0, 2.5]}},
      {"name": "post", "mesh": {"primitive": "box"}}]})";
}

void expectFollowedOriginStays(const std::string& camera) {
  const Viewed v = viewed(helixScene(camera));
  const SceneView view = viewOf(v);
  const glm::dvec2 first = ndc(view.camera(), origin(v.motion.worldPoses(0.0)[0]));
  EXPECT_LT(std::abs(first.x), 1.0);
  EXPECT_LT(std::abs(first.y), 1.0);
  double distance = -1.0;
  for (const double t : frameTimes(v.scene)) {
    const std::vector<DualQuaterniond> poses = v.motion.worldPoses(t);
    const renderer::Camera c = view.cameraAt(t, poses);
    const glm::dvec2 here = ndc(c, origin(poses[0]));
    EXPECT_NEAR(here.x, first.x, 1e-5) << camera << " at t = " << t;
    EXPECT_NEAR(here.y, first.y, 1e-5) << camera << " at t = " << t;
    // Framed once: the same distance from the target in every frame (no zoom).
    const double d = glm::length(glm::dvec3(c.position) - glm::dvec3(c.target));
    if (distance < 0.0) distance = d;
    EXPECT_NEAR(d, distance, 1e-4 * distance) << camera << " at t = " << t;
  }
}

TEST(MovingCamera, AFollowedBodysOriginStaysAtOnePlaceInThePicture) {
  expectFollowedOriginStays(R"({"follow": "cube"})");
  expectFollowedOriginStays(R"({"follow": "cube", "follow_rotation": true})");
  expectFollowedOriginStays(R"({"follow": "flag", "position": [4, -6, 3]})");
}

// Translation only: the view direction never turns; with follow_rotation it turns with the body.
TEST(MovingCamera, FollowRotationTurnsTheViewWithTheBody) {
  for (const bool rotation : {false, true}) {
    const Viewed v = viewed(helixScene(std::string(R"({"follow": "cube", "follow_rotation": )") +
                                       (rotation ? "true}" : "false}")));
    const SceneView view = viewOf(v);
    const renderer::Camera a = view.cameraAt(0.0, v.motion.worldPoses(0.0));
    const renderer::Camera b = view.cameraAt(1.5, v.motion.worldPoses(1.5));
    const double turn =
        glm::length(glm::normalize(a.target - a.position) - glm::normalize(b.target - b.position));
    if (rotation) {
      EXPECT_GT(turn, 0.1);
    } else {
      EXPECT_LT(turn, 1e-5);
    }
  }
}

TEST(MovingCamera, ALookedAtBodyStaysAtTheCentre) {
  for (const std::string camera :
       {R"({"look_at": "flag"})", R"({"look_at": "cube", "position": [20, -20, 10]})",
        R"({"look_at": "cube", "motion": {"type": "helix", "alpha": 0, "beta": 0}})"}) {
    const Viewed v = viewed(helixScene(camera));
    const SceneView view = viewOf(v);
    const std::size_t body = *v.scene.camera.look_at_index;
    for (const double t : frameTimes(v.scene)) {
      const std::vector<DualQuaterniond> poses = v.motion.worldPoses(t);
      const glm::dvec2 here = ndc(view.cameraAt(t, poses), origin(poses[body]));
      EXPECT_NEAR(here.x, 0.0, 1e-5) << camera << " at t = " << t;
      EXPECT_NEAR(here.y, 0.0, 1e-5) << camera << " at t = " << t;
    }
  }
}

TEST(MovingCamera, ACameraOnAMotionIsItsPointMapOfTheGivenRig) {
  const Viewed v = viewed(helixScene(R"({"position": [2, -9, 4], "target": [0, 0, 1],
      "up": [0, 0.2, 1], "motion": {"type": "keyframes", "keys": [
        {"time": 0, "translation": [0, 0, 0]},
        {"time": 6, "translation": [1, 2, -1], "rotation": {"axis": [1, 1, 0], "angle_deg": 50}}]}})"));
  const SceneView view = viewOf(v);
  const auto expectClose = [](const glm::vec3& actual, const Eigen::Vector3d& expected,
                              const char* what, double t) {
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(actual[k], expected[k], 1e-6) << what << " at t = " << t;
  };
  for (const double t : frameTimes(v.scene)) {
    const DualQuaterniond q = v.motion.cameraMotion()->poseAt(t);
    const renderer::Camera c = view.cameraAt(t, v.motion.worldPoses(t));
    expectClose(c.position, q.transformPoint(Eigen::Vector3d(2, -9, 4)), "position", t);
    expectClose(c.target, q.transformPoint(Eigen::Vector3d(0, 0, 1)), "target", t);
    expectClose(c.up, q.transformVector(Eigen::Vector3d(0, 0.2, 1)), "up", t);
  }
}

/// The points a frame draws, its meshes being the cubes [−1, 1]³ of viewOf().
std::vector<glm::vec3> framePoints(const renderer::DrawList& f) {
  std::vector<glm::vec3> points;
  for (const renderer::MeshInstance& m : f.meshes) {
    for (const glm::vec3& c : renderer::Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)}.corners()) {
      points.push_back(glm::vec3(m.world_from_body * glm::vec4(c, 1.0f)));
    }
  }
  for (const renderer::Polyline& line : f.polylines) {
    points.insert(points.end(), line.points.begin(), line.points.end());
  }
  return points;
}

// Without a position the distance is fitted: every frame's meshes and trails in view, and the
// eye not farther than needed (a little closer, some frame leaves the view).
TEST(MovingCamera, AFittedDistanceKeepsEveryFrameInView) {
  for (const std::string camera :
       {R"({"look_at": "cube"})", R"({"motion": {"type": "helix", "alpha": 0, "beta": 0}})",
        R"({"look_at": "flag", "motion": {"type": "helix", "alpha": 1, "beta": 0.3}})"}) {
    const Viewed v = viewed(helixScene(camera));
    const SceneView view = viewOf(v);
    bool tight = false;
    for (const double t : frameTimes(v.scene)) {
      const std::vector<DualQuaterniond> poses = v.motion.worldPoses(t);
      const renderer::Camera c = view.cameraAt(t, poses);
      const std::vector<glm::vec3> points = framePoints(view.frameAt(t, poses));
      EXPECT_TRUE(preview::inView(c, points, kAspect)) << camera << " at t = " << t;
      // Without look_at the eye lies on the rig's line of sight: 0.98 of the fitted distance.
      renderer::Camera closer = c;
      closer.position = c.target + 0.98f * (c.position - c.target);
      tight = tight || !preview::inView(closer, points, kAspect);
    }
    if (!v.scene.camera.look_at_index) {
      EXPECT_TRUE(tight) << camera;
    }
  }
}

TEST(MovingCamera, AFixedCameraIsTheSameInEveryFrame) {
  const Viewed v = viewed(helixScene(R"({"fov_deg": 50})"));
  const SceneView view = viewOf(v);
  for (const double t : {0.0, 2.0, 6.0}) {
    const renderer::Camera c = view.cameraAt(t, v.motion.worldPoses(t));
    EXPECT_EQ(c.position, view.camera().position);
    EXPECT_EQ(c.target, view.camera().target);
    EXPECT_EQ(c.up, view.camera().up);
  }
}

// A strobe shows the whole motion: its camera does not move, framed as without the camera keys
// (rig coordinates left to the framing, a look_at camera's world position kept).
TEST(MovingCamera, AStrobeIsSeenByTheFixedFraming) {
  const Viewed fixed = viewed(helixScene(R"({"fov_deg": 30})"));
  const SceneView fixed_view = viewOf(fixed);
  EXPECT_EQ(fixed_view.strobeCamera().position, fixed_view.camera().position);
  EXPECT_EQ(fixed_view.strobeCamera().target, fixed_view.camera().target);
  for (const std::string camera :
       {R"({"fov_deg": 30, "follow": "cube", "position": [1, 2, 3]})",
        R"({"fov_deg": 30, "look_at": "cube"})",
        R"({"fov_deg": 30, "target": [5, 5, 5], "motion": {"type": "helix"}})"}) {
    const Viewed v = viewed(helixScene(camera));
    const SceneView view = viewOf(v);
    EXPECT_EQ(view.strobeCamera().position, fixed_view.camera().position) << camera;
    EXPECT_EQ(view.strobeCamera().target, fixed_view.camera().target) << camera;
    EXPECT_EQ(view.strobe(3).camera.position, fixed_view.camera().position) << camera;
  }
  const Viewed placed = viewed(helixScene(R"({"look_at": "cube", "position": [20, -20, 10]})"));
  EXPECT_EQ(viewOf(placed).strobeCamera().position, glm::vec3(20.0f, -20.0f, 10.0f));
}

TEST(CameraFit, SmallestFittingScaleBisectsToTheThreshold) {
  for (const double threshold : {3.7, 0.013, 1.0, 1.5e5}) {
    const double s = preview::smallestFittingScale([&](double x) { return x >= threshold; });
    EXPECT_GE(s, threshold);
    EXPECT_LE(s, threshold * (1 + 1.1e-5)) << threshold;
  }
  EXPECT_EQ(preview::smallestFittingScale([](double) { return true; }), 1.0 / 1048576.0);
  EXPECT_EQ(preview::smallestFittingScale([](double) { return false; }), 1048576.0);
}

TEST(CameraFit, InViewKeepsTheMargin) {
  renderer::Camera c;
  c.position = {0.0f, -10.0f, 0.0f};
  c.target = {0.0f, 0.0f, 0.0f};
  c.up = {0.0f, 0.0f, 1.0f};
  c.fov_deg = 90.0f;  // tan 45° = 1: at depth 10 the picture's half height is 10
  const double edge = 10.0 * (1.0 - 2.0 * preview::kFramingMargin);
  EXPECT_TRUE(preview::inView(c, {glm::vec3(0.0f, 0.0f, static_cast<float>(edge - 1e-3))}, 1.0));
  EXPECT_FALSE(preview::inView(c, {glm::vec3(0.0f, 0.0f, static_cast<float>(edge + 1e-3))}, 1.0));
  EXPECT_FALSE(preview::inView(c, {glm::vec3(0.0f, -11.0f, 0.0f)}, 1.0));  // behind the eye
  // Twice as wide as high: x may reach twice as far.
  EXPECT_TRUE(preview::inView(c, {glm::vec3(static_cast<float>(1.9 * edge), 0.0f, 0.0f)}, 2.0));
  c.projection = renderer::Camera::Projection::kOrthographic;
  c.ortho_height = 4.0f;
  EXPECT_TRUE(preview::inView(c, {glm::vec3(0.0f, -20.0f, 1.7f)}, 1.0));  // behind is seen
  EXPECT_FALSE(preview::inView(c, {glm::vec3(0.0f, 0.0f, 1.8f)}, 1.0));
}

}  // namespace
}  // namespace dqanim::test
