#include "dqanim/scene/scene_parser.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>

#include "dqanim/kinematics/homogeneous_matrix.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim::scene {
namespace {

namespace fs = std::filesystem;
using Vec3 = Eigen::Vector3d;

const fs::path kTestDir = fs::path(DQANIM_SCENE_TEST_DIR);
const fs::path kGoodDir = kTestDir / "good";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

LoadedScene parsed(std::string_view text, const fs::path& base_dir = kGoodDir) {
  Result<LoadedScene> result = parseScene(text, "a.json", base_dir);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
  if (!result.ok()) return LoadedScene{};
  return std::move(result).value();
}

std::string errorOf(std::string_view text) {
  const Result<LoadedScene> result = parseScene(text, "a.json", kGoodDir);
  EXPECT_FALSE(result.ok()) << text << " was accepted";
  return result.ok() ? "" : result.error().message;
}

// A scene with one cube body whose motion is `motion`.
std::string withMotion(const std::string& motion) {
  return R"({"bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "motion": )" + motion + "}]}";
}
// The pose of a static motion.
DualQuaterniond staticPose(const std::string& pose_fields,
                           std::vector<std::string>* warnings = nullptr) {
  const LoadedScene loaded = parsed(withMotion(R"({"type": "static", )" + pose_fields + "}"));
  if (warnings) *warnings = loaded.warnings;
  if (loaded.scene.bodies.empty()) return DualQuaterniond::zero();
  return std::get<StaticSpec>(loaded.scene.bodies[0].motion).pose;
}
Quaterniond staticRotation(const std::string& rotation,
                           std::vector<std::string>* warnings = nullptr) {
  return staticPose(R"("rotation": )" + rotation, warnings).rotation();
}

TEST(ParseScene, ContractExample) {
  const Result<LoadedScene> result = loadSceneFile(kGoodDir / "contract_example.json");
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->warnings.empty());
  const Scene& scene = result->scene;
  EXPECT_EQ(scene.output.width, 640);
  EXPECT_EQ(scene.output.height, 480);
  EXPECT_EQ(scene.output.frames, 120);
  EXPECT_EQ(scene.output.fps, 30);
  EXPECT_EQ(scene.output.samples, 4);
  EXPECT_EQ(scene.output.background, Rgb(1, 1, 1));
  EXPECT_EQ(scene.time.start, 0);
  EXPECT_EQ(scene.time.end, 2 * std::numbers::pi);
  EXPECT_EQ(scene.camera.position, Vec3(10, -12, 8));
  EXPECT_EQ(scene.camera.target, Vec3(-2, 0, 1.5));
  EXPECT_EQ(scene.camera.up, Vec3(0, 0, 1));
  EXPECT_EQ(scene.camera.fov_deg, 40);
  EXPECT_EQ(scene.camera.projection, Projection::kPerspective);
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_MATRIX_NEAR(scene.lights[0].direction, Vec3(-0.4, -0.6, -1).normalized(), 1e-16);
  EXPECT_EQ(scene.lights[0].intensity, 0.8);
  EXPECT_EQ(scene.ambient, 0.3);
  EXPECT_FALSE(scene.ground);
  EXPECT_FALSE(scene.world_axes);
  ASSERT_EQ(scene.bodies.size(), 1u);
  const BodySpec& body = scene.bodies[0];
  EXPECT_EQ(body.name, "cube");
  ASSERT_TRUE(std::holds_alternative<CubeMesh>(body.mesh));
  EXPECT_EQ(std::get<CubeMesh>(body.mesh).size, 2);
  EXPECT_EQ(body.color, Rgb(0.85, 0.35, 0.2));
  EXPECT_FALSE(body.axes);
  EXPECT_FALSE(body.trail);
  EXPECT_EQ(body.ghosts, 0);
  EXPECT_TRUE(body.parent.empty());
  EXPECT_FALSE(body.parent_index);
  ASSERT_TRUE(std::holds_alternative<HelixSpec>(body.motion));
  const HelixSpec& helix = std::get<HelixSpec>(body.motion);
  EXPECT_EQ(helix.alpha, 2);
  EXPECT_EQ(helix.beta, 0.5);
  EXPECT_EQ(helix.period, 2 * std::numbers::pi);
}

TEST(ParseScene, EveryField) {
  const Result<LoadedScene> result = loadSceneFile(kGoodDir / "every_field.json");
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->warnings.empty());
  const Scene& scene = result->scene;
  EXPECT_EQ(scene.output.width, 320);
  EXPECT_EQ(scene.output.height, 200);
  EXPECT_EQ(scene.output.frames, 7);
  EXPECT_EQ(scene.output.fps, 24);
  EXPECT_EQ(scene.output.samples, 1);
  EXPECT_EQ(scene.output.background, Rgb(0.1, 0.2, 0.3));
  EXPECT_EQ(scene.time.start, -1);
  EXPECT_EQ(scene.time.end, 2.5);
  EXPECT_EQ(scene.camera.position, Vec3(1, 2, 3));
  EXPECT_EQ(scene.camera.target, Vec3(0, 0, 1));
  EXPECT_EQ(scene.camera.up, Vec3(0, 1, 0));
  EXPECT_EQ(scene.camera.projection, Projection::kOrthographic);
  EXPECT_EQ(scene.camera.ortho_height, 7.5);
  ASSERT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.lights[0].direction, Vec3(0, 0, -1));
  EXPECT_EQ(scene.lights[0].intensity, 1.25);
  EXPECT_EQ(scene.lights[0].color, Rgb(1, 0.9, 0.8));
  EXPECT_EQ(scene.lights[1].direction, Vec3(1, 0, 0));
  EXPECT_EQ(scene.lights[1].intensity, Light{}.intensity);
  EXPECT_EQ(scene.lights[1].color, Rgb(1, 1, 1));
  EXPECT_FALSE(scene.lights[0].camera_space);
  EXPECT_TRUE(scene.lights[1].camera_space);
  EXPECT_FALSE(scene.default_lights);
  EXPECT_EQ(scene.ambient, 0.15);
  EXPECT_TRUE(scene.ground);
  EXPECT_TRUE(scene.ground_shadow);
  EXPECT_TRUE(scene.world_axes);
  ASSERT_EQ(scene.bodies.size(), 8u);

  const BodySpec& base = scene.bodies[0];
  EXPECT_EQ(std::get<BoxMesh>(base.mesh).size, Vec3(1, 2, 3));
  EXPECT_EQ(base.color, Rgb(0, 0.5, 1));
  EXPECT_EQ(base.opacity, 0.5);
  EXPECT_TRUE(base.axes);
  EXPECT_TRUE(base.trail);
  EXPECT_EQ(base.ghosts, 3);
  const DualQuaterniond base_pose = std::get<StaticSpec>(base.motion).pose;
  EXPECT_TRUE(base_pose.isUnit(1e-15));
  // Rotate by 90° about z, then translate by (1, 2, 3): x ↦ (1, 3, 3).
  EXPECT_MATRIX_NEAR(base_pose.transformPoint(Vec3(1, 0, 0)), Vec3(1, 3, 3), 1e-15);

  const BodySpec& arm = scene.bodies[1];
  EXPECT_EQ(arm.parent, "base");
  EXPECT_EQ(arm.parent_index, std::optional<std::size_t>(0));
  const FileMesh& arm_mesh = std::get<FileMesh>(arm.mesh);
  EXPECT_TRUE(arm_mesh.path.is_absolute());
  EXPECT_TRUE(fs::equivalent(arm_mesh.path, kTestDir / "data" / "triangle.obj"));
  EXPECT_EQ(arm_mesh.path, arm_mesh.path.lexically_normal());
  EXPECT_EQ(arm_mesh.scale, 1);
  const KeyframesSpec& keys = std::get<KeyframesSpec>(arm.motion);
  EXPECT_EQ(keys.options.interpolation, KeyframeInterpolation::kSlerp);
  EXPECT_EQ(keys.options.translation, TranslationInterpolation::kLagrange);
  EXPECT_FALSE(keys.options.shortest_path);
  ASSERT_EQ(keys.keys.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(keys.keys[i].time, i);
  EXPECT_EQ(keys.keys[0].pose, DualQuaterniond::identity());
  EXPECT_QUAT_NEAR(keys.keys[1].pose.rotation(), Quaterniond(0, 0, 0, 1), 0);
  EXPECT_MATRIX_NEAR(keys.keys[1].pose.translation(), Vec3(1, 0, 0), 1e-16);
  EXPECT_EQ(keys.keys[2].pose, DualQuaterniond(Quaterniond(0, 1, 0, 0), Quaterniond::zero()));
  const DualQuaterniond from_matrix = DualQuaterniond::fromRotationTranslation(
      Quaterniond::fromAxisAngle(Vec3::UnitZ(), std::numbers::pi / 2), Vec3(1, 2, 3));
  EXPECT_TRUE(keys.keys[3].pose.isSamePose(from_matrix, 1e-15)) << keys.keys[3].pose;

  const BodySpec& hand = scene.bodies[2];
  EXPECT_EQ(hand.parent_index, std::optional<std::size_t>(1));
  EXPECT_EQ(std::get<FileMesh>(hand.mesh).scale, 0.5);
  const MotionPolynomialSpec& factors = std::get<MotionPolynomialSpec>(hand.motion);
  EXPECT_EQ(factors.form, MotionPolynomialSpec::Form::kFactors);
  ASSERT_EQ(factors.values.size(), 2u);
  EXPECT_EQ(factors.values[1][2], 1);
  EXPECT_FALSE(factors.full);
  EXPECT_EQ(factors.parameter_start, -1);
  EXPECT_EQ(factors.parameter_end, 1);
  EXPECT_EQ(factors.order, std::optional<int>(1));
  EXPECT_TRUE(factors.linkage);

  const MotionPolynomialSpec& coefficients = std::get<MotionPolynomialSpec>(scene.bodies[3].motion);
  EXPECT_EQ(coefficients.form, MotionPolynomialSpec::Form::kCoefficients);
  EXPECT_EQ(coefficients.values.size(), 2u);
  EXPECT_TRUE(coefficients.full);
  EXPECT_FALSE(coefficients.order);
  EXPECT_FALSE(coefficients.linkage);
  EXPECT_EQ(std::get<SphereMesh>(scene.bodies[3].mesh).radius, 0.25);
  EXPECT_EQ(std::get<CylinderMesh>(scene.bodies[4].mesh).radius, 0.5);
  EXPECT_EQ(std::get<CylinderMesh>(scene.bodies[4].mesh).height, 3);
  EXPECT_EQ(std::get<ConeMesh>(scene.bodies[5].mesh).radius, 0.75);
  EXPECT_EQ(std::get<ConeMesh>(scene.bodies[5].mesh).height, 1.5);
  EXPECT_EQ(std::get<ArrowMesh>(scene.bodies[6].mesh).length, 4);
  EXPECT_EQ(std::get<ArrowMesh>(scene.bodies[6].mesh).radius, 0.2);
  EXPECT_EQ(std::get<PlaneMesh>(scene.bodies[7].mesh).size, Eigen::Vector2d(20, 30));
  const HelixSpec& helix = std::get<HelixSpec>(scene.bodies[7].motion);
  EXPECT_EQ(helix.alpha, 1);
  EXPECT_EQ(helix.beta, -0.25);
  EXPECT_EQ(helix.period, 3);
}

TEST(ParseScene, DefaultsWhenFieldsAreLeftOut) {
  const LoadedScene loaded =
      parsed(R"({"bodies": [{"name": "b", "mesh": {"primitive": "cube"}}]})");
  const Scene& scene = loaded.scene;
  const Scene defaults;
  EXPECT_EQ(scene.output.width, defaults.output.width);
  EXPECT_EQ(scene.output.height, defaults.output.height);
  EXPECT_EQ(scene.output.frames, defaults.output.frames);
  EXPECT_EQ(scene.output.samples, 4);
  EXPECT_EQ(scene.output.background, Rgb(1, 1, 1));
  EXPECT_EQ(scene.time.start, 0);
  EXPECT_EQ(scene.time.end, 1);
  EXPECT_EQ(scene.camera.position, defaults.camera.position);
  EXPECT_EQ(scene.camera.fov_deg, 40);
  EXPECT_TRUE(scene.lights.empty());
  EXPECT_TRUE(scene.default_lights);
  EXPECT_EQ(scene.ambient, 0.3);
  EXPECT_FALSE(scene.ground);
  EXPECT_FALSE(scene.ground_shadow);
  EXPECT_FALSE(scene.world_axes);
  const BodySpec& body = scene.bodies[0];
  EXPECT_EQ(std::get<CubeMesh>(body.mesh).size, 2);
  EXPECT_EQ(body.color, Rgb(0.8, 0.8, 0.8));
  EXPECT_EQ(body.opacity, 1);
  EXPECT_FALSE(body.axes);
  EXPECT_FALSE(body.trail);
  EXPECT_EQ(body.ghosts, 0);
  EXPECT_EQ(std::get<StaticSpec>(body.motion).pose, DualQuaterniond::identity());
  // Empty sections take their defaults too; an explicit empty light list means no lights.
  const Scene empty_sections =
      parsed(R"({"output": {}, "time": {}, "camera": {}, "lights": [], "bodies": []})").scene;
  EXPECT_EQ(empty_sections.output.width, 640);
  EXPECT_TRUE(empty_sections.lights.empty());
  EXPECT_TRUE(empty_sections.bodies.empty());
}

TEST(ParseScene, MaterialsOfABody) {
  const LoadedScene loaded = parsed(R"({"bodies": [
      {"name": "a", "mesh": {"primitive": "cube"}, "specular": 0, "shininess": 200,
       "outline": false, "outline_color": [0.1, 0.3, 0.9]},
      {"name": "b", "mesh": {"primitive": "cube"}}]})");
  const BodySpec& a = loaded.scene.bodies[0];
  EXPECT_EQ(a.specular, 0.0);
  EXPECT_EQ(a.shininess, 200.0);
  EXPECT_FALSE(a.outline);
  EXPECT_EQ(a.outline_color, Rgb(0.1, 0.3, 0.9));
  const BodySpec& b = loaded.scene.bodies[1];  // the renderer's defaults
  EXPECT_FALSE(b.specular.has_value());
  EXPECT_FALSE(b.shininess.has_value());
  EXPECT_TRUE(b.outline);
  EXPECT_FALSE(b.outline_color.has_value());
}

TEST(ParseScene, AMeshOffsetIsAPoseInAnyForm) {
  const LoadedScene loaded = parsed(R"({"bodies": [
      {"name": "a", "mesh": {"primitive": "cube"}, "mesh_offset": {"translation": [1, 0, 0]}},
      {"name": "b", "mesh": {"primitive": "cube"},
       "mesh_offset": {"dual_quaternion": [1, 0, 0, 0, 0, 0.5, 0, 0]}},
      {"name": "c", "mesh": {"primitive": "cube"}}]})");
  EXPECT_MATRIX_NEAR(loaded.scene.bodies[0].mesh_offset.translation(), Vec3(1, 0, 0), 1e-15);
  EXPECT_MATRIX_NEAR(loaded.scene.bodies[1].mesh_offset.translation(), Vec3(1, 0, 0), 1e-15);
  EXPECT_EQ(loaded.scene.bodies[2].mesh_offset.coefficients(), DualQuaterniond().coefficients());
}

TEST(ParseScene, AMeshFileSaysWhichAxisIsUp) {
  const LoadedScene loaded = parsed(R"({"bodies": [
      {"name": "a", "mesh": {"file": "../data/triangle.obj", "up": "y"}},
      {"name": "b", "mesh": {"file": "../data/triangle.obj", "up": "z"}},
      {"name": "c", "mesh": "../data/triangle.obj"}]})");
  EXPECT_TRUE(std::get<FileMesh>(loaded.scene.bodies[0].mesh).y_up);
  EXPECT_FALSE(std::get<FileMesh>(loaded.scene.bodies[1].mesh).y_up);
  EXPECT_FALSE(std::get<FileMesh>(loaded.scene.bodies[2].mesh).y_up);
  const auto x_up = parseScene(
      R"({"bodies": [{"name": "a", "mesh": {"file": "../data/triangle.obj", "up": "x"}}]})",
      "t.json", kGoodDir);
  ASSERT_FALSE(x_up.ok());
  EXPECT_EQ(x_up.error().message,
            "t.json: /bodies/0/mesh/up: expected one of \"z\" or \"y\", got \"x\" — did you mean "
            "\"z\"?");
}

TEST(ParseScene, MotionDefaults) {
  const Scene helix = parsed(withMotion(R"({"type": "helix"})")).scene;
  EXPECT_EQ(std::get<HelixSpec>(helix.bodies[0].motion).alpha, 2);
  EXPECT_EQ(std::get<HelixSpec>(helix.bodies[0].motion).beta, 0.5);
  EXPECT_EQ(std::get<HelixSpec>(helix.bodies[0].motion).period, 2 * std::numbers::pi);
  const Scene keys = parsed(withMotion(R"({"type": "keyframes", "keys": [{"time": 0}]})")).scene;
  const KeyframesSpec& spec = std::get<KeyframesSpec>(keys.bodies[0].motion);
  EXPECT_EQ(spec.options.interpolation, KeyframeInterpolation::kScLerp);
  EXPECT_EQ(spec.options.translation, TranslationInterpolation::kLinear);
  EXPECT_TRUE(spec.options.shortest_path);
  const Scene nlerp =
      parsed(
          withMotion(
              R"({"type": "keyframes", "interpolation": "nlerp", "translation": "linear", "keys": [{"time": 0}]})"))
          .scene;
  EXPECT_EQ(std::get<KeyframesSpec>(nlerp.bodies[0].motion).options.interpolation,
            KeyframeInterpolation::kNLerp);
  const Scene perspective =
      parsed(R"({"camera": {"projection": "perspective", "fov_deg": 60}, "bodies": []})").scene;
  EXPECT_EQ(perspective.camera.fov_deg, 60);
}

TEST(ParseScene, SplineAndBSplineInterpolations) {
  for (const auto& [name, expected] : {std::pair{"spline", KeyframeInterpolation::kSpline},
                                       std::pair{"bspline", KeyframeInterpolation::kBSpline}}) {
    const Scene scene =
        parsed(withMotion(std::string(R"({"type": "keyframes", "interpolation": ")") + name +
                          R"(", "keys": [{"time": 0}, {"time": 1}]})"))
            .scene;
    EXPECT_EQ(std::get<KeyframesSpec>(scene.bodies[0].motion).options.interpolation, expected);
    EXPECT_THAT(errorOf(withMotion(std::string(R"({"type": "keyframes", "interpolation": ")") +
                                   name + R"(", "translation": "linear", "keys": [{"time": 0}]})")),
                ::testing::HasSubstr("/bodies/0/motion/translation: 'translation' applies only to "
                                     "\"slerp\" and \"nlerp\" interpolation (\"spline\" and "
                                     "\"bspline\" move the whole pose in the screw logarithm)"));
    EXPECT_THAT(errorOf(withMotion(std::string(R"({"type": "keyframes", "interpolation": ")") +
                                   name + R"(", "shortest_path": false, "keys": [{"time": 0}]})")),
                ::testing::HasSubstr("/bodies/0/motion/shortest_path: \"spline\" and \"bspline\" "
                                     "always take the shortest path"));
  }
}

TEST(ParseScene, RotationFormsAgree) {
  const Vec3 axis(1, -2, 0.5);
  const double degrees = 73;
  const Quaterniond expected = Quaterniond::fromAxisAngle(axis, degrees * std::numbers::pi / 180);
  const Quaterniond from_deg = staticRotation(R"({"axis": [1, -2, 0.5], "angle_deg": 73})");
  const Quaterniond from_rad =
      staticRotation(R"({"axis": [2, -4, 1], "angle_rad": )" +
                     nlohmann::json(degrees * std::numbers::pi / 180).dump() + "}");
  const nlohmann::json q = {expected.w(), expected.x(), expected.y(), expected.z()};
  const Quaterniond from_quaternion = staticRotation(R"({"quaternion": )" + q.dump() + "}");
  const Eigen::Matrix3d m = expected.toRotationMatrix();
  const nlohmann::json rows = {
      {m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}};
  const Quaterniond from_matrix = staticRotation(R"({"matrix": )" + rows.dump() + "}");
  // Rounding only: the quaternion form is divided by its norm (within an ulp of 1).
  EXPECT_QUAT_NEAR(from_deg, expected, 1e-16);
  EXPECT_QUAT_NEAR(from_rad, expected, 1e-16);
  EXPECT_QUAT_NEAR(from_quaternion, expected, 3e-16);
  EXPECT_TRUE(from_matrix.isSameRotation(expected, 1e-15)) << from_matrix;
  for (const Quaterniond& r : {from_deg, from_rad, from_quaternion, from_matrix}) {
    EXPECT_NEAR(r.squaredNorm(), 1, 1e-15);
  }
}

TEST(ParseScene, RotationsKeepTheGivenSign) {
  // 270° about z is the long way round to -90°: w = cos(135°) < 0, kept for shortest_path false.
  const Quaterniond long_way = staticRotation(R"({"axis": [0, 0, 1], "angle_deg": 270})");
  EXPECT_LT(long_way.w(), 0);
  EXPECT_QUAT_NEAR(long_way, Quaterniond::fromAxisAngle(Vec3::UnitZ(), 1.5 * std::numbers::pi),
                   1e-16);
  const Quaterniond negative = staticRotation(R"({"quaternion": [-1, 0, 0, 0]})");
  EXPECT_EQ(negative, Quaterniond(-1, 0, 0, 0));
  // Axes of any length, even tiny, are directions.
  const Quaterniond tiny_axis = staticRotation(R"({"axis": [0, 0, 1e-200], "angle_deg": 90})");
  EXPECT_QUAT_NEAR(tiny_axis, Quaterniond::fromAxisAngle(Vec3::UnitZ(), std::numbers::pi / 2),
                   1e-16);
}

TEST(ParseScene, HalfTurnMatrix) {
  const Quaterniond r = staticRotation(R"({"matrix": [[1, 0, 0], [0, -1, 0], [0, 0, -1]]})");
  EXPECT_TRUE(r.isSameRotation(Quaterniond(0, 1, 0, 0), 1e-16)) << r;
}

TEST(ParseScene, QuaternionNormalizationWarns) {
  std::vector<std::string> warnings;
  const Quaterniond r = staticRotation(R"({"quaternion": [2, 0, 0, 0]})", &warnings);
  EXPECT_EQ(r, Quaterniond(1, 0, 0, 0));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "a.json: /bodies/0/motion/rotation/quaternion: the quaternion has norm 2, not 1; it "
            "was normalized");
  // Within the tolerance: normalized silently.
  const Quaterniond close = staticRotation(R"({"quaternion": [1.0000005, 0, 0, 0]})", &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(close, Quaterniond(1, 0, 0, 0));
  // Far below 1 but not zero: still a direction.
  EXPECT_QUAT_NEAR(staticRotation(R"({"quaternion": [0, 1e-300, 0, 1e-300]})", &warnings),
                   Quaterniond(0, std::sqrt(0.5), 0, std::sqrt(0.5)), 1e-16);
  EXPECT_EQ(warnings.size(), 1u);
}

TEST(ParseScene, PoseForms) {
  const DualQuaterniond parts =
      staticPose(R"("translation": [1, 2, 3], "rotation": {"axis": [1, 1, 0], "angle_deg": 120})");
  EXPECT_TRUE(parts.isUnit(1e-15));
  EXPECT_MATRIX_NEAR(parts.translation(), Vec3(1, 2, 3), 1e-15);
  const DualQuaternionCoefficients c = parts.coefficients();
  const nlohmann::json dq = std::vector<double>(c.data(), c.data() + 8);
  std::vector<std::string> warnings;
  EXPECT_TRUE(staticPose(R"("dual_quaternion": )" + dq.dump(), &warnings).isApprox(parts, 1e-15));
  EXPECT_TRUE(warnings.empty());
  const Eigen::Matrix4d m = toGraphicsMatrix(parts);
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  EXPECT_TRUE(staticPose(R"("matrix4": )" + rows.dump()).isSamePose(parts, 1e-15));
  // Translation alone and rotation alone.
  EXPECT_EQ(staticPose(R"("translation": [4, 5, 6])").translation(), Vec3(4, 5, 6));
  EXPECT_EQ(staticPose(R"("rotation": {"quaternion": [0, 0, 1, 0]})").rotation(),
            Quaterniond(0, 0, 1, 0));
}

TEST(ParseScene, DualQuaternionNormalizationWarns) {
  std::vector<std::string> warnings;
  // 2·(1 + ε(0, 0.5, 0, 0)) with a Study residual: normalized to the translation (1, 0, 0).
  const DualQuaterniond pose =
      staticPose(R"("dual_quaternion": [2, 0, 0, 0, 0.5, 1, 0, 0])", &warnings);
  EXPECT_TRUE(pose.isUnit(1e-15));
  EXPECT_MATRIX_NEAR(pose.translation(), Vec3(1, 0, 0), 1e-15);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "a.json: /bodies/0/motion/dual_quaternion: the dual quaternion is not unit (|Q1|² = "
            "4, Study residual 2⟨Q1, Q2⟩ = 2); it was normalized");
}

TEST(ParseScene, IntegersMayBeWrittenAsIntegralFloats) {
  const Scene scene =
      parsed(R"({"output": {"width": 640.0, "height": 4.8e2}, "bodies": []})").scene;
  EXPECT_EQ(scene.output.width, 640);
  EXPECT_EQ(scene.output.height, 480);
}

TEST(ParseScene, SingleFrameAndEmptyTimeRange) {
  const Scene scene =
      parsed(R"({"output": {"frames": 1}, "time": {"start": 3, "end": 3}, "bodies": []})").scene;
  EXPECT_EQ(scene.output.frames, 1);
  EXPECT_EQ(frameTime(scene, 0), 3);
}

// "$schema" names a schema for editors: any string is accepted and changes nothing.
TEST(ParseScene, ASchemaKeyIsAnyStringAndIgnored) {
  const std::string body = R"("bodies": [{"name": "b", "mesh": {"primitive": "cube"}}])";
  const LoadedScene plain = parsed("{" + body + "}");
  for (const char* schema :
       {R"("../docs/scene.schema.json")", R"("")", R"("https://example.org/scene.schema.json")"}) {
    const LoadedScene loaded = parsed("{\"$schema\": " + std::string(schema) + ", " + body + "}");
    EXPECT_TRUE(loaded.warnings.empty()) << schema;
    ASSERT_EQ(loaded.scene.bodies.size(), plain.scene.bodies.size()) << schema;
    EXPECT_EQ(loaded.scene.bodies[0].name, "b") << schema;
  }
  EXPECT_EQ(errorOf("{\"$schema\": null, " + body + "}"),
            "a.json: /$schema: expected a string (the path or URL of a JSON schema), got null");
  EXPECT_EQ(errorOf("{\"schema\": \"s.json\", " + body + "}"),
            "a.json: /schema: unknown key 'schema' — did you mean '$schema'?");
}

TEST(ParseScene, ErrorsOutsideTheCorpus) {
  // Keys in pointers are escaped; messages keep them readable.
  EXPECT_EQ(
      errorOf(R"({"a/b": 1, "bodies": []})"),
      "a.json: /a~1b: unknown key 'a/b' (expected one of: $schema, output, time, camera, "
      "lights, ambient, ground, ground_shadow, world_axes, axes_length, label, bodies, robots)");
  EXPECT_EQ(errorOf(R"({"bodies": [], "axes_length": 0})"),
            "a.json: /axes_length: expected a positive number, got 0");
  EXPECT_EQ(errorOf(R"({"bodies": [], "axes_length": 1e19})"),
            "a.json: /axes_length: expected a positive number ≤ 1e18, got 1e+19");
  EXPECT_EQ(errorOf(R"({"bodies": [], "ground_shadow": 1})"),
            "a.json: /ground_shadow: expected true or false, got 1");
  EXPECT_EQ(errorOf(R"({"bodies": [], "ambient": "\n"})"),
            R"(a.json: /ambient: expected a number in [0, 1], got "\n")");
  EXPECT_EQ(errorOf(R"({"bodies": [], "camera": {"projection": "orthographic", "fov_deg": 30}})"),
            "a.json: /camera/fov_deg: 'fov_deg' applies only to \"projection\": \"perspective\"");
  EXPECT_EQ(
      errorOf(R"({"bodies": [], "camera": {"position": [1e308, 0, 0], "target": [-1e308, 0, 0]}})"),
      "a.json: /camera/target: the target is too far from the camera position");
  EXPECT_EQ(errorOf(R"({"bodies": [], "time": {"start": -1e308, "end": 1e308}})"),
            "a.json: /time: the span end − start is too large for a double");
  // Long strings are cut in messages.
  EXPECT_EQ(errorOf(R"({"bodies": [], "ground": ")" + std::string(100, 'x') + R"("})"),
            "a.json: /ground: expected true or false, got \"" + std::string(40, 'x') + "…\"");
  // A mesh path with a NUL character cannot name a file.
  EXPECT_EQ(errorOf(R"({"bodies": [{"name": "b", "mesh": "a\u0000b"}]})"),
            "a.json: /bodies/0/mesh: the mesh path contains a NUL character");
  // Absolute mesh paths are used as they are.
  EXPECT_EQ(errorOf(R"({"bodies": [{"name": "b", "mesh": "/nonexistent/x.obj"}]})"),
            "a.json: /bodies/0/mesh: mesh file \"/nonexistent/x.obj\" (/nonexistent/x.obj) does "
            "not exist");
}

TEST(ParseScene, MeshPathsResolveAgainstTheBaseDirectory) {
  const std::string text = R"({"bodies": [{"name": "b", "mesh": "data/triangle.obj"}]})";
  const Scene scene = parsed(text, kTestDir).scene;
  EXPECT_TRUE(fs::equivalent(std::get<FileMesh>(scene.bodies[0].mesh).path,
                             kTestDir / "data" / "triangle.obj"));
  // The same text with another base directory refers to another file.
  EXPECT_FALSE(parseScene(text, "a.json", kGoodDir).ok());
}

TEST(ParseScene, RegressionAMeshSymlinkLoopSaidTheFileDidNotExist) {
  const fs::path dir = fs::temp_directory_path() / ("dqanim_loop_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink("loop.obj", dir / "loop.obj");
  const auto parsed_loop =
      parseScene(R"({"bodies": [{"name": "b", "mesh": "loop.obj"}]})", "a.json", dir);
  ASSERT_FALSE(parsed_loop.ok());
  EXPECT_EQ(parsed_loop.error().message, "a.json: /bodies/0/mesh: mesh file \"loop.obj\" (" +
                                             (dir / "loop.obj").string() +
                                             ") is a symbolic link loop (it cannot be resolved)");
  fs::remove_all(dir);
}

TEST(LoadSceneFile, FileErrors) {
  EXPECT_EQ(loadSceneFile(kTestDir / "no_such.json").error().message,
            (kTestDir / "no_such.json").string() + ": cannot open: No such file or directory");
  EXPECT_EQ(loadSceneFile(kTestDir / "good").error().message,
            (kTestDir / "good").string() + ": is a directory, not a scene file");
  EXPECT_EQ(loadSceneFile("/dev/null").error().message, "/dev/null: is not a regular file");
}

// The parser is total: mutated and truncated scene files are parsed or refused, never crash or
// throw, and every refusal names the file.
TEST(ParseScene, SurvivesMutatedInput) {
  const std::string original = readFile(kGoodDir / "every_field.json");
  ASSERT_FALSE(original.empty());
  const std::uint32_t seed = 20240605;
  ::testing::Test::RecordProperty("seed", static_cast<int>(seed));
  std::mt19937 rng(seed);
  const std::string alphabet = "{}[]:,\"0123456789.eE-+ \n/*tfnaxyz\\\xFF\xC3";
  int refused = 0, accepted = 0;
  const auto check = [&](const std::string& text) {
    const Result<LoadedScene> result = parseScene(text, "m.json", kGoodDir);
    if (result.ok()) {
      ++accepted;
    } else {
      ++refused;
      ASSERT_EQ(result.error().message.rfind("m.json", 0), 0u) << result.error().message;
    }
  };
  for (std::size_t cut = 0; cut < original.size(); cut += 7) check(original.substr(0, cut));
  for (int n = 0; n < 3000; ++n) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = rng() % text.size();
      const char c = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0:
          text[at] = c;
          break;
        case 1:
          text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), c);
          break;
        default:
          text.erase(at, 1 + rng() % 8);
          break;
      }
    }
    check(text);
  }
  std::string noise(512, '\0');
  for (int n = 0; n < 200; ++n) {
    for (char& c : noise) c = static_cast<char>(rng() & 0xFF);
    check(noise);
  }
  // Some mutations leave a valid scene (e.g. a changed digit), most do not.
  EXPECT_GT(refused, 1000);
  EXPECT_GT(accepted, 10);
}

}  // namespace
}  // namespace dqanim::scene
