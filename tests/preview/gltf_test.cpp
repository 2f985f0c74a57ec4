// glTF in and out: a file written here (GltfBuilder) with every interpolation on translation and
// rotation, half-turn and antipodal keys, normalized-integer rotations, a parent chain and channels
// of unequal lengths, read by readGltfNodeAnimation() and compared with a closed-form evaluation of
// the same keys; a "gltf" motion in a scene; export and import back (round trip at frame times);
// the Khronos validator on both files (skipped without node and gltf-validator).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/kinematics/keyframe_track.hpp"
#include "dqanim/preview/gltf_builder.hpp"
#include "dqanim/preview/gltf_export.hpp"
#include "dqanim/scene/gltf_animation.hpp"
#include "dqanim/scene/gltf_mesh.hpp"
#include "dqanim/scene/scene_parser.hpp"
#include "image/image_test_support.hpp"
#include "support/npm_peers.hpp"
#include "support/run_cli.hpp"

namespace dqanim::preview {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using scene::GltfAnimationSelector;

constexpr double kPi = std::numbers::pi;
/// The test file's keys are exact in float (or normalized after reading), so its evaluation
/// agrees with the closed form to the rounding of double arithmetic: a few ulps of values near 10.
constexpr double kTolerance = 1e-13;
/// An export read back: glTF stores floats, 2^-24 relative per value with a few roundings composed
/// along a parent chain, on scene coordinates of a few units.
constexpr double kFloatRoundTripTolerance = 1e-6;

/// The pose's rotation matrix and translation against the expected ones (sign-free).
::testing::AssertionResult samePose(const DualQuaterniond& actual, const Eigen::Matrix3d& rotation,
                                    const Eigen::Vector3d& translation, double tolerance) {
  const double dr = (actual.primal().toRotationMatrix() - rotation).cwiseAbs().maxCoeff();
  const double dt = (actual.translation() - translation).cwiseAbs().maxCoeff();
  if (dr <= tolerance && dt <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "rotation differs by " << dr << ", translation by " << dt << "\nactual R\n"
         << actual.primal().toRotationMatrix() << "\nexpected R\n"
         << rotation << "\nactual t " << actual.translation().transpose() << ", expected "
         << translation.transpose();
}

Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

/// Adds a sampler (input times, output floats) and its channel to `animation`.
void addChannel(GltfBuilder& b, ordered_json& animation, int node, const std::string& path,
                const std::string& interpolation, const std::vector<float>& times,
                const std::vector<float>& values) {
  const int input = b.addFloats(times, "SCALAR", true);
  const int output = b.addFloats(values, path == "rotation" ? "VEC4" : "VEC3", false);
  animation["samplers"].push_back(
      {{"input", input}, {"interpolation", interpolation}, {"output", output}});
  animation["channels"].push_back({{"sampler", animation["samplers"].size() - 1},
                                   {"target", {{"node", node}, {"path", path}}}});
}

/// The test file. Node 0 "base": static, translation (1, 2, 3), 90° about z, uniform scale 2;
/// its children, each with channels of unequal lengths:
///  1 "step":   translation STEP x = 0, 1, 2 at t = 0, 0.5, 2; rotation STEP about z by 0, 90°,
///              180° at t = 0, 1, 3;
///  2 "linear": translation LINEAR (0, 0, 0) → (4, 0, −2) over [0, 2]; rotation LINEAR from the
///              identity to Q, the half-turn about x (⟨P, Q⟩ = 0), over [0, 1], then −Q at 1.5
///              (antipodal keys: the short path does not move), then the identity at 2.5;
///  3 "cubic":  translation CUBICSPLINE through x = t³ with tangents 3t² at t = 0, 0.5, 1.5 (the
///              Hermite form of a cubic: exactly t³); rotation CUBICSPLINE with raw
///              (x, w) = (s³ − s, 1), s = t − 1, tangents (3s² − 1, 0), at t = 0, 1, 2 (unit at
///              the keys): normalized, a rotation about x by 2 atan(s³ − s);
///  4 "packed": rotation LINEAR as normalized SHORTs: (0, 0, 0, 32767) → (0, 0, 32767, 0), a
///              half-turn about z over [0, 1], then (−32768, 0, 0, 0) at t = 2 (−1 after clamping:
///              the half-turn about x).
GltfBuilder testFile() {
  GltfBuilder b;
  ordered_json& doc = b.document();
  doc["scene"] = 0;
  doc["scenes"] = ordered_json::array({{{"nodes", {0}}}});
  const double h = std::sqrt(0.5);
  doc["nodes"] = ordered_json::array({{{"name", "base"},
                                       {"translation", {1, 2, 3}},
                                       {"rotation", {0, 0, h, h}},
                                       {"scale", {2, 2, 2}},
                                       {"children", {1, 2, 3, 4}}},
                                      {{"name", "step"}},
                                      {{"name", "linear"}},
                                      {{"name", "cubic"}},
                                      {{"name", "packed"}}});
  ordered_json animation = {
      {"name", "test"}, {"channels", ordered_json::array()}, {"samplers", ordered_json::array()}};
  addChannel(b, animation, 1, "translation", "STEP", {0, 0.5f, 2}, {0, 0, 0, 1, 0, 0, 2, 0, 0});
  const float s = static_cast<float>(h);
  addChannel(b, animation, 1, "rotation", "STEP", {0, 1, 3}, {0, 0, 0, 1, 0, 0, s, s, 0, 0, 1, 0});
  addChannel(b, animation, 2, "translation", "LINEAR", {0, 2}, {0, 0, 0, 4, 0, -2});
  addChannel(b, animation, 2, "rotation", "LINEAR", {0, 1, 1.5f, 2.5f},
             {0, 0, 0, 1, 1, 0, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1});
  // Translation x = t³: (in-tangent, value, out-tangent) per key, tangents dx/dt = 3t².
  std::vector<float> cubic_t;
  for (const float t : {0.0f, 0.5f, 1.5f}) {
    const float d = 3 * t * t;
    for (const float v : {d, t * t * t, d}) cubic_t.insert(cubic_t.end(), {v, 0, 0});
  }
  addChannel(b, animation, 3, "translation", "CUBICSPLINE", {0, 0.5f, 1.5f}, cubic_t);
  std::vector<float> cubic_r;
  for (const float t : {0.0f, 1.0f, 2.0f}) {
    const float u = t - 1;
    const float d = 3 * u * u - 1;
    cubic_r.insert(cubic_r.end(), {d, 0, 0, 0, u * u * u - u, 0, 0, 1, d, 0, 0, 0});
  }
  addChannel(b, animation, 3, "rotation", "CUBICSPLINE", {0, 1, 2}, cubic_r);
  // Normalized shorts, little-endian.
  const std::vector<std::int16_t> packed = {0, 0, 0, 32767, 0, 0, 32767, 0, -32768, 0, 0, 0};
  std::vector<std::uint8_t> bytes(packed.size() * 2);
  std::memcpy(bytes.data(), packed.data(), bytes.size());
  const std::vector<float> packed_times = {0, 1, 2};
  const int input = b.addFloats(packed_times, "SCALAR", true);
  const int output = b.addRaw(bytes, 5122, 3, "VEC4", true);
  animation["samplers"].push_back(
      {{"input", input}, {"interpolation", "LINEAR"}, {"output", output}});
  animation["channels"].push_back({{"sampler", animation["samplers"].size() - 1},
                                   {"target", {{"node", 4}, {"path", "rotation"}}}});
  doc["animations"] = ordered_json::array({animation});
  return b;
}

fs::path scratch() {
  const fs::path dir =
      fs::temp_directory_path() / ("dqanim_gltf_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

fs::path writeTestFile() {
  const fs::path path = scratch() / "channels.glb";
  const std::vector<std::uint8_t> bytes = testFile().glb();
  EXPECT_TRUE(writeFileAtomically(path, bytes).ok());
  return path;
}

scene::GltfNodeAnimation read(const fs::path& file, const std::string& node) {
  std::vector<std::string> warnings;
  auto animation = scene::readGltfNodeAnimation(file, GltfAnimationSelector{std::size_t{0}}, node,
                                                std::uint64_t{1} << 30, warnings);
  EXPECT_TRUE(animation.ok()) << animation.error().message;
  return animation.ok() ? *animation : scene::GltfNodeAnimation{};
}

/// The node's world pose is base's T·R·S applied to its local (R, t): (t_b + 2 R_b t, R_b R).
void expectNode(const scene::GltfNodeAnimation& animation, double t, const Eigen::Matrix3d& r,
                const Eigen::Vector3d& translation) {
  const Eigen::Matrix3d base_r = rotationAbout(Eigen::Vector3d::UnitZ(), kPi / 2);
  const Eigen::Matrix3d world_r = base_r * r;
  const Eigen::Vector3d world_t = Eigen::Vector3d(1, 2, 3) + 2 * base_r * translation;
  EXPECT_TRUE(samePose(animation.worldAt(t).pose(), world_r, world_t, kTolerance)) << "t = " << t;
  EXPECT_NEAR(animation.worldAt(t).scale, 2.0, 1e-15);
}

const std::vector<double> kTimes = {-1, 0, 0.25, 0.5, 0.75, 1, 1.2, 1.5, 1.75, 2, 2.25, 2.5, 3, 4};

TEST(GltfAnimation, StepHoldsEachKeyUntilTheNextAndClamps) {
  const auto animation = read(writeTestFile(), "step");
  for (const double t : kTimes) {
    // translation keys 0, 1, 2 at 0, 0.5, 2; rotation 0, 90°, 180° about z at 0, 1, 3
    const double x = t < 0.5 ? 0 : t < 2 ? 1 : 2;
    const double angle = t < 1 ? 0 : t < 3 ? kPi / 2 : kPi;
    expectNode(animation, t, rotationAbout(Eigen::Vector3d::UnitZ(), angle), {x, 0, 0});
  }
}

TEST(GltfAnimation, LinearSlerpsHalfTurnsAndTakesTheShortPathBetweenAntipodalKeys) {
  const auto animation = read(writeTestFile(), "linear");
  for (const double t : kTimes) {
    const double u = std::clamp(t / 2, 0.0, 1.0);
    // Half-turn about x over [0, 1]; Q → −Q over [1, 1.5] stays; from −Q = (−1, 0, 0, 0) back to
    // the identity over [1.5, 2.5]: −cos(uπ/2) x + sin(uπ/2), about −x by (1 − u)π.
    const double angle = t <= 0     ? 0
                         : t <= 1   ? kPi * t
                         : t <= 1.5 ? kPi
                         : t <= 2.5 ? -kPi * (2.5 - t)
                                    : 0;
    expectNode(animation, t, rotationAbout(Eigen::Vector3d::UnitX(), angle), {4 * u, 0, -2 * u});
  }
}

TEST(GltfAnimation, CubicSplineScalesTangentsByTheKeyIntervalAndNormalizesRotations) {
  const auto animation = read(writeTestFile(), "cubic");
  for (const double t : kTimes) {
    const double tt = std::clamp(t, 0.0, 1.5);
    const double tr = std::clamp(t, 0.0, 2.0);
    // x(t) = t³ exactly (a cubic's Hermite form); rotation about x by 2 atan(s³ − s), s = t − 1
    const double u = tr - 1;
    const double angle = 2 * std::atan(u * u * u - u);
    expectNode(animation, t, rotationAbout(Eigen::Vector3d::UnitX(), angle), {tt * tt * tt, 0, 0});
  }
}

TEST(GltfAnimation, NormalizedShortRotationsAreReadAsFloats) {
  const auto animation = read(writeTestFile(), "packed");
  for (const double t : {0.0, 0.5, 1.0}) {
    expectNode(animation, t, rotationAbout(Eigen::Vector3d::UnitZ(), kPi * t), {0, 0, 0});
  }
  // −32768 is clamped to −1: (−1, 0, 0, 0) is the half-turn about x.
  expectNode(animation, 2, rotationAbout(Eigen::Vector3d::UnitX(), kPi), {0, 0, 0});
}

TEST(GltfAnimation, KeyTimesAreTheUnionOfTheChainsChannels) {
  const auto animation = read(writeTestFile(), "linear");
  EXPECT_EQ(animation.keyTimes(), (std::vector<double>{0, 1, 1.5, 2, 2.5}));
  EXPECT_EQ(animation.chain.size(), 2u);
  EXPECT_EQ(animation.chain.front().name, "base");
}

TEST(GltfAnimation, RefusesNonUniformScaleAndNamesMissingNodes) {
  GltfBuilder b = testFile();
  b.document()["nodes"][0]["scale"] = {1, 2, 1};
  const fs::path path = scratch() / "squashed.gltf";
  const std::string json = b.embeddedJson();
  ASSERT_TRUE(writeFileAtomically(
                  path, std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()))
                  .ok());
  std::vector<std::string> warnings;
  auto squashed = scene::readGltfNodeAnimation(path, std::size_t{0}, "step", 1 << 20, warnings);
  ASSERT_FALSE(squashed.ok());
  EXPECT_EQ(squashed.error().message,
            "node 0 \"base\": the scale (1, 2, 1) is not uniform: a rigid body can only carry a "
            "uniform scale");
  auto missing =
      scene::readGltfNodeAnimation(writeTestFile(), std::size_t{0}, "arm", 1 << 20, warnings);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message,
            "no node is named \"arm\" (the file's nodes: \"base\", \"step\", \"linear\", "
            "\"cubic\", \"packed\")");
  auto animation =
      scene::readGltfNodeAnimation(writeTestFile(), std::size_t{3}, "step", 1 << 20, warnings);
  ASSERT_FALSE(animation.ok());
  EXPECT_EQ(animation.error().message, "animation 3 does not exist: the file has 1 (0 to 0)");
}

// Key times whose count times their 4 bytes wraps around to 0 in size_t arithmetic: the bounds
// check once passed and the reader reserved 2^62 doubles (std::length_error); now it is an error.
TEST(GltfAnimation, AKeyCountWhoseByteSizeWrapsAroundIsRefusedBeforeAnythingIsRead) {
  GltfBuilder b = testFile();
  ordered_json& times = b.document()["accessors"][0];  // channel 0's key times
  ASSERT_EQ(times["type"], "SCALAR");
  const std::size_t count = (std::size_t{1} << 62) + 1;
  ASSERT_EQ((count - 1) * 4, 0u) << "the count must wrap around to reach the overflow";
  times["count"] = count;
  const int view = times["bufferView"].get<int>();
  const std::size_t length =
      b.document()["bufferViews"][static_cast<std::size_t>(view)]["byteLength"].get<std::size_t>();
  const std::size_t offset = times.value("byteOffset", std::size_t{0});
  const fs::path path = scratch() / "wrapping_count.gltf";
  const std::string json = b.embeddedJson();
  ASSERT_TRUE(writeFileAtomically(
                  path, std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()))
                  .ok());
  std::vector<std::string> warnings;
  auto read = scene::readGltfNodeAnimation(path, std::size_t{0}, "step", 1 << 20, warnings);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message,
            "animation 0 channel 0 (node 1 \"step\" translation)'s key times (accessor 0): its " +
                std::to_string(count) + " elements (4 bytes each, 4 apart, from byteOffset " +
                std::to_string(offset) + ") reach beyond its buffer view " + std::to_string(view) +
                " (" + std::to_string(length) + " bytes)");
}

/// Loads a scene text whose files are in scratch().
scene::LoadedScene load(const std::string& text) {
  auto loaded = scene::parseScene(text, "test.json", scratch());
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded.ok() ? *loaded : scene::LoadedScene{};
}

TEST(GltfMotion, ASceneBodyTakesTheNodesWorldPoseTurnedZUp) {
  writeTestFile();
  const scene::LoadedScene loaded =
      load(R"({"bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "motion":
      {"type": "gltf", "file": "channels.glb", "animation": "test", "node": "cubic"}}]})");
  auto motion = scene::SceneMotion::build(loaded.scene);
  ASSERT_TRUE(motion.ok()) << motion.error().message;
  const auto animation = read(scratch() / "channels.glb", "cubic");
  const Eigen::Matrix3d up = rotationAbout(Eigen::Vector3d::UnitX(), kPi / 2);
  for (const double t : kTimes) {
    const DualQuaterniond node = animation.worldAt(t).pose();
    EXPECT_TRUE(samePose(motion->worldPoses(t)[0], up * node.primal().toRotationMatrix(),
                         up * node.translation(), 1e-12));
  }
  // The base's scale 2 is not part of a pose: the parser says so.
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_NE(loaded.warnings[0].find("accumulated scale is 2"), std::string::npos)
      << loaded.warnings[0];
}

TEST(GltfMotion, ResampleReinterpolatesThePosesAtTheKeyTimes) {
  writeTestFile();
  // "spline" is the issue's case: glTF's keys re-interpolated C² through the same poses.
  for (const auto& [name, interpolation] : {std::pair{"sclerp", KeyframeInterpolation::kScLerp},
                                            std::pair{"spline", KeyframeInterpolation::kSpline}}) {
    SCOPED_TRACE(name);
    const scene::LoadedScene loaded =
        load(std::string(R"({"bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "motion":
      {"type": "gltf", "file": "channels.glb", "node": "linear", "up": "z", "resample": ")") +
             name + R"("}}]})");
    auto motion = scene::SceneMotion::build(loaded.scene);
    ASSERT_TRUE(motion.ok()) << motion.error().message;
    const KeyframeTrack* track = motion->keyframeTrack(0);
    ASSERT_NE(track, nullptr);
    EXPECT_EQ(track->options().interpolation, interpolation);
    const auto animation = read(scratch() / "channels.glb", "linear");
    ASSERT_EQ(track->keys().size(), animation.keyTimes().size());
    for (const Keyframe& key : track->keys()) {
      const DualQuaterniond node = animation.worldAt(key.time).pose();
      EXPECT_TRUE(samePose(track->poseAt(key.time), node.primal().toRotationMatrix(),
                           node.translation(), 1e-12));
    }
  }
}

TEST(GltfMotion, BadKeysAreRefusedWithTheirLocation) {
  writeTestFile();
  auto loaded =
      scene::parseScene(R"({"bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "motion":
      {"type": "gltf", "file": "channels.glb", "nodes": "cubic"}}]})",
                        "test.json", scratch());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("/bodies/0/motion"), std::string::npos)
      << loaded.error().message;
  EXPECT_NE(loaded.error().message.find("did you mean 'node'"), std::string::npos)
      << loaded.error().message;
  auto resample =
      scene::parseScene(R"({"bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "motion":
      {"type": "gltf", "file": "channels.glb", "node": "cubic", "resample": "slerpp"}}]})",
                        "test.json", scratch());
  ASSERT_FALSE(resample.ok());
  EXPECT_NE(resample.error().message.find("did you mean \"slerp\""), std::string::npos)
      << resample.error().message;
}

/// Exports `scene_file`, imports each body back as a "gltf" motion and compares world poses at
/// every frame time.
void roundTrip(const fs::path& scene_file, GltfContainer container, const fs::path& out) {
  auto loaded = scene::loadSceneFile(scene_file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const scene::Scene& original = loaded->scene;
  auto motion = scene::SceneMotion::build(original);
  ASSERT_TRUE(motion.ok()) << motion.error().message;
  auto meshes = buildSceneMeshes(original);
  ASSERT_TRUE(meshes.ok()) << meshes.error().message;
  const std::vector<std::uint8_t> bytes = exportSceneGltf(original, *motion, *meshes, container);
  ASSERT_TRUE(writeFileAtomically(out, bytes).ok());
  ordered_json back = {{"time", {{"start", original.time.start}, {"end", original.time.end}}},
                       {"output", {{"frames", original.output.frames}}},
                       {"bodies", ordered_json::array()}};
  for (const scene::BodySpec& body : original.bodies) {
    back["bodies"].push_back(
        {{"name", body.name},
         {"mesh", {{"primitive", "cube"}}},
         {"motion", {{"type", "gltf"}, {"file", out.string()}, {"node", body.name}}}});
  }
  auto imported = scene::parseScene(back.dump(), "back.json", out.parent_path());
  ASSERT_TRUE(imported.ok()) << imported.error().message;
  auto imported_motion = scene::SceneMotion::build(imported->scene);
  ASSERT_TRUE(imported_motion.ok()) << imported_motion.error().message;
  double worst = 0;
  for (int i = 0; i < original.output.frames; ++i) {
    const double t = scene::frameTime(original, i);
    const std::vector<DualQuaterniond> a = motion->worldPoses(t);
    const std::vector<DualQuaterniond> b = imported_motion->worldPoses(t);
    for (std::size_t k = 0; k < a.size(); ++k) {
      worst = std::max({worst,
                        (a[k].primal().toRotationMatrix() - b[k].primal().toRotationMatrix())
                            .cwiseAbs()
                            .maxCoeff(),
                        (a[k].translation() - b[k].translation()).cwiseAbs().maxCoeff()});
    }
  }
  // glTF's floats: 2^-24 relative per value, a few roundings composed along a chain; the samples
  // are taken at the float key times, so the time's rounding does not add velocity × 2^-25 t.
  EXPECT_LE(worst, kFloatRoundTripTolerance) << scene_file;
}

const fs::path kScenes = fs::path(DQANIM_SOURCE_DIR) / "scenes";

TEST(GltfExport, RoundTripReproducesThePosesAtTheFrameTimes) {
  for (const char* name : {"parent_child.json", "sclerp_keyframes.json", "helix_cube.json",
                           "interpolation_compare.json", "follow_helix.json"}) {
    roundTrip(kScenes / name, GltfContainer::kGlb, scratch() / (std::string(name) + ".glb"));
  }
  roundTrip(kScenes / "parent_child.json", GltfContainer::kEmbeddedJson,
            scratch() / "parent_child.gltf");
}

TEST(GltfExport, ANodesOwnMeshComesBackInTheNodesFrameWithItsColour) {
  const fs::path out = scratch() / "meshes.glb";
  roundTrip(kScenes / "parent_child.json", GltfContainer::kGlb, out);
  auto propeller = scene::readGltfNodeMesh(out, "propeller");
  ASSERT_TRUE(propeller.ok()) << propeller.error().message;
  // The box 2.2 × 0.35 × 0.08 about the node's origin, in the file's float coordinates.
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  for (const Eigen::Vector3f& p : propeller->positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3f(1.1f, 0.175f, 0.04f), 1e-6f)) << hi.transpose();
  EXPECT_TRUE(lo.isApprox(-hi, 1e-6f)) << lo.transpose();
  EXPECT_EQ(propeller->normals.size(), propeller->positions.size());
  ASSERT_EQ(propeller->colours.size(), propeller->positions.size());
  // sRGB → glTF's linear factor → sRGB.
  EXPECT_TRUE(propeller->colours[0].isApprox(Eigen::Vector3f(0.87f, 0.45f, 0.2f), 1e-5f))
      << propeller->colours[0].transpose();
  auto root = scene::readGltfNodeMesh(out, "dqanim");
  ASSERT_FALSE(root.ok());
  EXPECT_EQ(root.error().message, "node 0 \"dqanim\" has no mesh");
}

TEST(GltfExport, SlerpLinearKeyframesAreWrittenAsTheirKeys) {
  const fs::path file = scratch() / "keys.json";
  std::ofstream(file)
      << R"({"output": {"frames": 90}, "bodies": [{"name": "k", "mesh": {"primitive": "cube"}, "motion":
      {"type": "keyframes", "interpolation": "slerp", "keys": [
        {"time": 0, "translation": [0, 0, 0]},
        {"time": 0.5, "translation": [1, 0, 0], "rotation": {"axis": [0, 0, 1], "angle_deg": 90}},
        {"time": 1, "translation": [1, 1, 0], "rotation": {"axis": [0, 0, 1], "angle_deg": 180}}]}}]})";
  roundTrip(file, GltfContainer::kGlb, scratch() / "keys.glb");
  std::vector<std::string> warnings;
  auto animation =
      scene::readGltfNodeAnimation(scratch() / "keys.glb", std::size_t{0}, "k", 1 << 20, warnings);
  ASSERT_TRUE(animation.ok()) << animation.error().message;
  // Three keys, not 90 frames.
  EXPECT_EQ(animation->keyTimes(), (std::vector<double>{0, 0.5, 1}));
}

TEST(GltfExport, SplinesAreWrittenAsCubicSplinesWithTheirTangents) {
  // scenes/spline_compare.json: exact at the frame times (the round trip), and halfway between
  // two frames the glTF Hermite stays on the spline to second order, far closer than a chord.
  const fs::path out = scratch() / "spline_compare.glb";
  roundTrip(kScenes / "spline_compare.json", GltfContainer::kGlb, out);
  auto loaded = scene::loadSceneFile(kScenes / "spline_compare.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  auto motion = scene::SceneMotion::build(loaded->scene);
  ASSERT_TRUE(motion.ok()) << motion.error().message;
  for (const char* body : {"spline", "bspline"}) {
    SCOPED_TRACE(body);
    std::size_t index = 0;
    while (loaded->scene.bodies[index].name != body) ++index;
    std::vector<std::string> warnings;
    auto animation = scene::readGltfNodeAnimation(out, std::size_t{0}, body, 1 << 24, warnings);
    ASSERT_TRUE(animation.ok()) << animation.error().message;
    const Motion& local = motion->localMotion(index);
    double worst_cubic = 0, worst_chord = 0;
    for (int i = 0; i + 1 < loaded->scene.output.frames; ++i) {
      const double t0 = static_cast<float>(scene::frameTime(loaded->scene, i));
      const double t1 = static_cast<float>(scene::frameTime(loaded->scene, i + 1));
      const double mid = 0.5 * (t0 + t1);
      const Eigen::Vector3d expected = local.poseAt(mid).translation();
      const Eigen::Vector3d chord =
          0.5 * (local.poseAt(t0).translation() + local.poseAt(t1).translation());
      // The node's own channel (its parent is the static lane): the local pose.
      const Eigen::Vector3d file = animation->chain.back().localAt(mid).translation;
      worst_cubic = std::max(worst_cubic, (file - expected).norm());
      worst_chord = std::max(worst_chord, (chord - expected).norm());
    }
    EXPECT_LT(worst_cubic, 0.05 * worst_chord) << worst_cubic << " vs chords " << worst_chord;
  }
}

/// A scene whose keys start before 0 (issue 26): a time range from −1 with a sampled helix, and
/// a trajectory written as its keys whose time_origin is after its first row (scene time −2).
fs::path writeNegativeStartScene() {
  const fs::path dir = scratch() / "negative_start";
  fs::create_directories(dir);
  std::ofstream(dir / "run.tum") << "10 0 0 0 0 0 0 1\n12 1 0 0 0 0 0.7071068 0.7071068\n"
                                    "13 1 1 0 0 0 1 0\n";
  const fs::path file = dir / "negative_start.json";
  std::ofstream(file) << R"({"time": {"start": -1, "end": 1}, "output": {"frames": 21},
      "bodies": [{"name": "h", "mesh": {"primitive": "cube"},
                  "motion": {"type": "helix", "alpha": 1, "beta": 0.5}},
                 {"name": "k", "mesh": {"primitive": "cube"},
                  "motion": {"type": "trajectory", "file": "run.tum", "time_origin": 12,
                             "interpolation": "slerp"}}]})";
  return file;
}

/// The .gltf bytes `dqanim export` writes for `scene` moving by `motion`; empty when its meshes
/// cannot be built.
std::vector<std::uint8_t> embeddedGltf(const scene::Scene& scene,
                                       const scene::SceneMotion& motion) {
  auto meshes = buildSceneMeshes(scene);
  EXPECT_TRUE(meshes.ok()) << meshes.error().message;
  if (!meshes.ok()) return {};
  return exportSceneGltf(scene, motion, *meshes, GltfContainer::kEmbeddedJson);
}

TEST(GltfExport, KeyTimesOfASceneStartingBelowZeroAreShiftedToStartAtZero) {
  const fs::path out = scratch() / "negative_start.glb";
  auto loaded = scene::loadSceneFile(writeNegativeStartScene());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  auto motion = scene::SceneMotion::build(loaded->scene);
  ASSERT_TRUE(motion.ok()) << motion.error().message;
  const std::vector<std::uint8_t> bytes = embeddedGltf(loaded->scene, *motion);
  ASSERT_FALSE(bytes.empty());
  const ordered_json doc = ordered_json::parse(bytes.begin(), bytes.end());
  // The trajectory's first row is the earliest key: scene time 10 − 12 = −2 is key time 0.
  EXPECT_EQ(doc["animations"][0]["extras"]["scene_time_offset"], -2.0);
  ASSERT_TRUE(writeFileAtomically(out, bytes).ok());
  for (const auto& [index, name] : {std::pair{0, "h"}, std::pair{1, "k"}}) {
    SCOPED_TRACE(name);
    std::vector<std::string> warnings;
    auto animation = scene::readGltfNodeAnimation(out, std::size_t{0}, name, 1 << 20, warnings);
    ASSERT_TRUE(animation.ok()) << animation.error().message;
    const std::vector<double> times = animation->keyTimes();
    EXPECT_EQ(times.front(), index == 0 ? 1.0 : 0.0);
    // Scene time t is key time t + 2, every channel on the same clock (at the frame times, where
    // the helix's LINEAR samples are exact).
    for (const int frame : {0, 6, 15, 20}) {
      const double t = scene::frameTime(loaded->scene, frame);
      const Eigen::Vector3d expected =
          motion->localMotion(static_cast<std::size_t>(index)).poseAt(t).translation();
      const Eigen::Vector3d file = animation->chain.back().localAt(t + 2).translation;
      EXPECT_LT((file - expected).norm(), kFloatRoundTripTolerance) << "t = " << t;
    }
  }
}

TEST(GltfExport, TheCameraLooksDownItsMinusZWithYUp) {
  const fs::path file = scratch() / "camera.json";
  std::ofstream(file) << R"({"camera": {"position": [10, 0, 0], "target": [0, 0, 0],
      "up": [0, 0, 1]}, "bodies": [{"name": "c", "mesh": {"primitive": "cube"}}]})";
  auto loaded = scene::loadSceneFile(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  auto motion = scene::SceneMotion::build(loaded->scene);
  ASSERT_TRUE(motion.ok()) << motion.error().message;
  const std::vector<std::uint8_t> bytes = embeddedGltf(loaded->scene, *motion);
  ASSERT_FALSE(bytes.empty());
  const ordered_json doc = ordered_json::parse(bytes.begin(), bytes.end());
  const ordered_json& node = doc["nodes"].back();
  ASSERT_EQ(node["name"], "camera");
  EXPECT_EQ(doc["cameras"][0]["type"], "perspective");
  EXPECT_NEAR(doc["cameras"][0]["perspective"]["yfov"].get<double>(), 40 * kPi / 180, 1e-12);
  // In dqanim's world (the root turns it into glTF's): the eye at (10, 0, 0), its −Z towards
  // the origin (−x), its +Y up (+z).
  const Quaterniond q(node["rotation"][3], node["rotation"][0], node["rotation"][1],
                      node["rotation"][2]);
  const Eigen::Matrix3d r = q.toRotationMatrix();
  EXPECT_TRUE((r * -Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE((r * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_EQ(node["translation"], ordered_json({10.0, 0.0, 0.0}));
  // The root is −90° about x: dqanim's +z is glTF's +y.
  const ordered_json& root = doc["nodes"][0];
  const Quaterniond root_q(root["rotation"][3], root["rotation"][0], root["rotation"][1],
                           root["rotation"][2]);
  EXPECT_TRUE((root_q.toRotationMatrix() * Eigen::Vector3d::UnitZ())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

// ---------------------------------------------------------------------------------------------
// The Khronos glTF validator (npm gltf-validator, tools/install-npm-peers.sh).

const fs::path kModules = DQANIM_NPM_MODULES;

void expectValid(const fs::path& file) {
  const test::CliRun run = test::runProgram(
      "/usr/bin/env",
      {"NODE_PATH=" + kModules.string(), test::npmPeersNode(kModules).string(),
       (fs::path(DQANIM_SOURCE_DIR) / "tests/preview/validate_gltf.js").string(), file.string()});
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find(": 0 errors"), std::string::npos) << run.out << run.err;
}

TEST(GltfValidator, TheTestFileAndEveryExportHaveNoErrors) {
  if (const std::string why = test::npmPeersMissing(kModules, {"gltf-validator"}); !why.empty()) {
    GTEST_SKIP() << why;
  }
  expectValid(writeTestFile());
  std::vector<fs::path> files;
  for (const char* name : {"parent_child.json", "sclerp_keyframes.json", "mesh_keyframes.json",
                           "follow_helix.json", "bennett_6_24.json", "spline_compare.json"}) {
    files.push_back(kScenes / name);
  }
  // Keys before 0 were ACCESSOR_ANIMATION_INPUT_NEGATIVE (issue 26).
  files.push_back(writeNegativeStartScene());
  for (const fs::path& file : files) {
    const std::string name = file.filename().string();
    auto loaded = scene::loadSceneFile(file);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    auto motion = scene::SceneMotion::build(loaded->scene);
    auto meshes = buildSceneMeshes(loaded->scene);
    ASSERT_TRUE(motion.ok() && meshes.ok()) << name;
    for (const GltfContainer container : {GltfContainer::kGlb, GltfContainer::kEmbeddedJson}) {
      const fs::path out =
          scratch() / (std::string(name) + (container == GltfContainer::kGlb ? ".glb" : ".gltf"));
      ASSERT_TRUE(
          writeFileAtomically(out, exportSceneGltf(loaded->scene, *motion, *meshes, container))
              .ok());
      expectValid(out);
    }
  }
}

}  // namespace
}  // namespace dqanim::preview
