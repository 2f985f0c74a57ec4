// A scene's "trajectory" motion: the parser reads the file into a keyframes spec (scene_parser.hpp,
// trajectory_file.hpp) and the scene's motion plays it through a KeyframeTrack (scene_motion.hpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "dqanim/kinematics/helix.hpp"
#include "dqanim/kinematics/homogeneous_matrix.hpp"
#include "dqanim/kinematics/interpolation.hpp"
#include "dqanim/scene/scene_motion.hpp"
#include "dqanim/scene/scene_parser.hpp"
#include "dqanim/scene/trajectory_file.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim::scene {
namespace {

namespace fs = std::filesystem;
using Vec3 = Eigen::Vector3d;

// `a` or −a (the same pose), whichever has the sign of `b`.
DualQuaterniond signedLike(const DualQuaterniond& a, const DualQuaterniond& b) {
  return a.primal().dot(b.primal()) < 0 ? -a : a;
}

std::string g17(double x) {
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", x);
  return s;
}

// The numbers with %.17g (exact in double), separated by `separator`, and a line end.
std::string row(const std::vector<double>& numbers, char separator) {
  std::string out;
  for (std::size_t i = 0; i < numbers.size(); ++i) {
    if (i > 0) out += separator;
    out += g17(numbers[i]);
  }
  out += '\n';
  return out;
}

class SceneTrajectory : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("dqanim_scene_trajectory_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "data");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  // A scene with one body moved by `motion`, parsed with dir_ as the scene's folder.
  Result<LoadedScene> parse(const std::string& motion, const std::string& time = "") {
    const std::string text =
        "{" + time + R"("bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "motion": )" +
        motion + "}]}";
    return parseScene(text, "s.json", dir_);
  }
  KeyframesSpec keys(const std::string& motion) {
    Result<LoadedScene> loaded = parse(motion);
    EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
    if (!loaded.ok()) return {};
    return std::get<KeyframesSpec>(loaded->scene.bodies.at(0).motion);
  }
  std::string errorOf(const std::string& motion) {
    const Result<LoadedScene> loaded = parse(motion);
    EXPECT_FALSE(loaded.ok()) << motion << " was accepted";
    return loaded.ok() ? "" : loaded.error().message;
  }
  fs::path dir_;
};

const std::string kTum =
    "# t tx ty tz qx qy qz qw\n"
    "1305031102.5 0 0 0 0 0 0 1\n"
    "1305031103.5 1 0 0 0 0 0 1\n"
    "1305031104.5 1 2 0 0 0 1 0\n";

TEST_F(SceneTrajectory, TheFirstRowIsSceneTimeZeroByDefault) {
  write("data/run.txt", kTum);
  const KeyframesSpec spec = keys(R"({"type": "trajectory", "file": "data/run.txt"})");
  ASSERT_EQ(spec.keyframes().size(), 3u);
  EXPECT_EQ(spec.keyframes()[0].time, 0);
  EXPECT_EQ(spec.keyframes()[1].time, 1);
  EXPECT_EQ(spec.keyframes()[2].time, 2);
  EXPECT_EQ(spec.options.interpolation, KeyframeInterpolation::kScLerp);
  EXPECT_TRUE(spec.options.shortest_path);
}

TEST_F(SceneTrajectory, TimeOriginAndScaleMapFileTimesToSceneTimes) {
  write("run.tum", kTum);
  const KeyframesSpec file =
      keys(R"({"type": "trajectory", "file": "run.tum", "time_origin": "file"})");
  EXPECT_EQ(file.keyframes().at(0).time, 1305031102.5);
  const KeyframesSpec given = keys(
      R"({"type": "trajectory", "file": "run.tum", "time_origin": 1305031102, "time_scale": 2})");
  EXPECT_EQ(given.keyframes().at(0).time, 1);
  EXPECT_EQ(given.keyframes().at(2).time, 5);
  // Issue 26: a fraction, as the design inputs take them: frames at 24 fps.
  const KeyframesSpec fraction =
      keys(R"({"type": "trajectory", "file": "run.tum", "time_scale": "1/24"})");
  EXPECT_EQ(fraction.keyframes().at(2).time, 2 * (1.0 / 24));
  EXPECT_EQ(errorOf(R"({"type": "trajectory", "file": "run.tum", "time_scale": "-1/24"})"),
            "s.json: /bodies/0/motion/time_scale: expected a positive number or a string such as "
            "\"1/24\", got \"-1/24\"");
  EXPECT_EQ(errorOf(R"({"type": "trajectory", "file": "run.tum", "time_scale": "1/0"})")
                .rfind("s.json: /bodies/0/motion/time_scale: \"1/0\" divides by zero", 0),
            0u);
  // Nanoseconds, as robot logs write them.
  write("ns.csv",
        "timestamp,x,y,z,qw,qx,qy,qz\n1403636579758555392,0,0,0,1,0,0,0\n"
        "1403636579763555584,1,0,0,1,0,0,0\n");
  const KeyframesSpec ns = keys(R"({"type": "trajectory", "file": "ns.csv", "time_scale": 1e-9})");
  // 1403636579763555584 − 1403636579758555392 ns = 5000192 ns, to the 256 ns spacing of doubles
  // at 1.4e18.
  EXPECT_NEAR(ns.keyframes().at(1).time, 0.005000192, 1e-6);
}

TEST_F(SceneTrajectory, TheFormatComesFromTheExtensionUnlessGiven) {
  write("run.csv", "t,x,y,z,qw,qx,qy,qz\n0,1,2,3,1,0,0,0\n");
  write("run.dat", kTum);
  EXPECT_EQ(keys(R"({"type": "trajectory", "file": "run.csv"})").keyframes().size(), 1u);
  EXPECT_EQ(
      keys(R"({"type": "trajectory", "file": "run.dat", "format": "tum"})").keyframes().size(), 3u);
  EXPECT_EQ(errorOf(R"({"type": "trajectory", "file": "run.dat"})"),
            "s.json: /bodies/0/motion: cannot tell the format of \"run.dat\" from its extension: "
            "give \"format\": \"tum\" or \"csv\"");
  EXPECT_EQ(errorOf(R"({"type": "trajectory", "file": "run.csv", "format": "tum"})"),
            "s.json: /bodies/0/motion/file: run.csv:1: timestamp 't,x,y,z,qw,qx,qy,qz' is not a "
            "number (TUM separates numbers by spaces; is this a CSV file?)");
}

TEST_F(SceneTrajectory, ErrorsNameTheSceneLocationAndTheFileLine) {
  write("bad.tum", "0 0 0 0 0 0 0 1\n# c\n1 0 0 0 0 0 0 0.9\n");
  EXPECT_EQ(errorOf(R"({"type": "trajectory", "file": "bad.tum"})"),
            "s.json: /bodies/0/motion/file: bad.tum:3: quaternion norm 0.9 is off unit by more "
            "than 0.001");
  EXPECT_EQ(errorOf(R"({"type": "trajectory", "file": "none.tum"})"),
            "s.json: /bodies/0/motion/file: trajectory file \"none.tum\" (" +
                (dir_ / "none.tum").string() + ") does not exist");
  EXPECT_EQ(errorOf(R"({"type": "trajectory"})"),
            "s.json: /bodies/0/motion: missing required key 'file'");
  write("run.tum", kTum);
  EXPECT_EQ(errorOf(R"({"type": "trajectory", "file": "run.tum", "time_origin": "start"})"),
            "s.json: /bodies/0/motion/time_origin: expected \"first_row\", \"file\" or a number "
            "(the file time at scene time 0), got \"start\"");
  EXPECT_EQ(errorOf(R"({"type": "trajectory", "file": "run.tum", "interpolation": "sclerp",)"
                    R"( "translation": "linear"})"),
            "s.json: /bodies/0/motion/translation: 'translation' applies only to \"slerp\" and "
            "\"nlerp\" interpolation (ScLerp moves along the screw)");
  // 1e-300 · 1e-30 underflows to 0, the first row's scene time.
  write("tiny.tum", "0 0 0 0 0 0 0 1\n1e-300 0 0 0 0 0 0 1\n");
  EXPECT_EQ(errorOf(R"({"type": "trajectory", "file": "tiny.tum", "time_scale": 1e-30})"),
            "s.json: /bodies/0/motion: tiny.tum: rows 1 and 2 map to the same scene time 0 (their "
            "file times are too close for the double precision of (time − time_origin) · "
            "time_scale)");
}

TEST_F(SceneTrajectory, TheScenesPolicyBoundsTheRows) {
  write("run.tum", kTum);
  policy::Policy policy;
  policy.set(policy::Limit::kTrajectoryRows, 2);
  const Result<LoadedScene> loaded =
      parseScene(R"({"bodies": [{"name": "b", "mesh": {"primitive": "cube"},)"
                 R"( "motion": {"type": "trajectory", "file": "run.tum"}}]})",
                 "s.json", dir_, policy);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().message,
            "s.json: /bodies/0/motion/file: run.tum: the file is 3 rows, above the limit of 2 "
            "(trajectory_rows); raise it with DQANIM_POLICY or DQANIM_LIMIT_TRAJECTORY_ROWS "
            "(docs/robustness.md, \"Resource policy\")");
}

TEST_F(SceneTrajectory, ATrajectoryMayMoveTheCamera) {
  write("camera.tum", kTum);
  const Result<LoadedScene> loaded =
      parseScene(R"({"camera": {"position": [0, 0, 0], "target": [0, 0, 1], "up": [0, -1, 0],)"
                 R"( "motion": {"type": "trajectory", "file": "camera.tum"}},)"
                 R"( "bodies": [{"name": "b", "mesh": {"primitive": "cube"}}]})",
                 "s.json", dir_);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_TRUE(loaded->scene.camera.motion.has_value());
  EXPECT_EQ(std::get<KeyframesSpec>(*loaded->scene.camera.motion).keyframes().size(), 3u);
}

TEST_F(SceneTrajectory, CsvWarningsAreTheScenesWarnings) {
  write("run.csv", "t,x,y,z,qw,qx,qy,qz,vx\n0,1,2,3,1,0,0,0,9\n");
  const Result<LoadedScene> loaded = parse(R"({"type": "trajectory", "file": "run.csv"})");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->warnings.size(), 1u);
  EXPECT_EQ(loaded->warnings[0], "s.json: /bodies/0/motion/file: run.csv: column 'vx' is not used");
}

TEST_F(SceneTrajectory, LagrangeTranslationIsLimitedToAThousandRows) {
  std::string rows;
  for (int i = 0; i <= 1000; ++i) rows += std::to_string(i) + " 0 0 0 0 0 0 1\n";
  write("long.tum", rows);
  EXPECT_EQ(errorOf(R"({"type": "trajectory", "file": "long.tum", "interpolation": "slerp",)"
                    R"( "translation": "lagrange"})"),
            "s.json: /bodies/0/motion: \"translation\": \"lagrange\" takes at most 1000 rows (one "
            "polynomial through all of them), the file has 1001: use \"linear\"");
  EXPECT_EQ(keys(R"({"type": "trajectory", "file": "long.tum", "interpolation": "nlerp"})")
                .keyframes()
                .size(),
            1001u);
}

// The pose of body 0 of the scene at scene time t.
DualQuaterniond bodyPose(const Scene& scene, double t) {
  const Result<SceneMotion> motion = SceneMotion::build(scene);
  EXPECT_TRUE(motion.ok()) << (motion.ok() ? "" : motion.error().message);
  return motion.ok() ? motion->worldPoses(t).at(0) : DualQuaterniond::zero();
}

TEST_F(SceneTrajectory, QuaternionSignFlipsBetweenRowsPlaySmoothly) {
  // Turning about z by 0°, 40°, 80°, 120°, every other row written with the opposite sign.
  std::string flipped;
  std::string plain;
  for (int i = 0; i < 4; ++i) {
    const Quaterniond q =
        Quaterniond::fromAxisAngle(Vec3::UnitZ(), i * 40 * std::numbers::pi / 180);
    const double s = i % 2 == 1 ? -1 : 1;
    plain += row({double(i), 0, 0, 0, 0, 0, q.z(), q.w()}, ' ');
    flipped += row({double(i), 0, 0, 0, 0, 0, s * q.z(), s * q.w()}, ' ');
  }
  write("plain.tum", plain);
  write("flipped.tum", flipped);
  for (const std::string interpolation : {"sclerp", "slerp", "nlerp"}) {
    const std::string options = R"(, "interpolation": ")" + interpolation + "\"}";
    const Result<LoadedScene> a = parse(R"({"type": "trajectory", "file": "plain.tum")" + options);
    const Result<LoadedScene> b =
        parse(R"({"type": "trajectory", "file": "flipped.tum")" + options);
    ASSERT_TRUE(a.ok() && b.ok());
    for (double t = 0; t <= 3; t += 0.125) {
      const DualQuaterniond p = bodyPose(a->scene, t);
      const DualQuaterniond q = bodyPose(b->scene, t);
      EXPECT_DQ_NEAR(signedLike(q, p), p, 1e-14) << interpolation << " at t = " << t;
      // Never the long way round: the angle about z grows with t, 40° a second (exactly so for
      // the constant-speed ScLerp and Slerp; NLerp's speed varies, by less than 0.1° here).
      EXPECT_NEAR(2 * std::atan2(p.rotation().z(), p.rotation().w()),
                  t * 40 * std::numbers::pi / 180, interpolation == "nlerp" ? 2e-3 : 1e-12)
          << interpolation << " at t = " << t;
    }
  }
}

// Rows Q and −Q (the same pose) read with NLerp as given: the midpoint frame aborted
// ("dqanim::nlerp(): Lerp is zero"); the body now holds still there.
TEST_F(SceneTrajectory, RegressionNLerpThroughAFlippedRowDoesNotAbort) {
  write("flip.tum", "0 1 2 3 0 0 0.6 0.8\n2 1 2 3 0 0 -0.6 -0.8\n");
  const Result<LoadedScene> a = parse(
      R"({"type": "trajectory", "file": "flip.tum", "interpolation": "nlerp",
          "shortest_path": false})");
  ASSERT_TRUE(a.ok()) << a.error().message;
  for (const double t : {0.0, 0.5, 1.0, 1.5, 2.0}) {
    const DualQuaterniond p = bodyPose(a->scene, t);
    EXPECT_TRUE(p.coefficients().allFinite()) << t;
    EXPECT_NEAR(std::abs(p.rotation().z()), 0.6, 1e-15) << t;
    EXPECT_MATRIX_NEAR(p.translation(), Vec3(1, 2, 3), 1e-14);
  }
}

// A known motion sampled into a TUM and a CSV file plays back: at the sample times the poses are
// the motion's, between them ScLerp of the neighbouring samples.
TEST_F(SceneTrajectory, RoundTripOfASampledHelixThroughTumAndCsv) {
  const HelixMotion helix(2, 0.5, 4);
  constexpr int kSamples = 41;
  constexpr double kStep = 0.1;
  std::string tum = "# a helix\n";
  std::string csv = "t,qw,qx,qy,qz,x,y,z\n";
  std::string matrix = "t";
  const std::vector<std::string> columns = trajectoryMatrixColumns();
  for (int k = 0; k < 12; ++k) {
    matrix += ",";
    matrix += columns[static_cast<std::size_t>(k)];
  }
  matrix += "\n";
  for (int i = 0; i < kSamples; ++i) {
    const double t = 100 + i * kStep;  // file times; the first row becomes scene time 0
    const DualQuaterniond pose = helix.poseAt(i * kStep);
    const Quaterniond r = pose.rotation();
    const Vec3 p = pose.translation();
    tum += row({t, p.x(), p.y(), p.z(), r.x(), r.y(), r.z(), r.w()}, ' ');
    csv += row({t, r.w(), r.x(), r.y(), r.z(), p.x(), p.y(), p.z()}, ',');
    const Eigen::Matrix4d m = toGraphicsMatrix(pose);
    std::vector<double> numbers = {t};
    for (int k = 0; k < 12; ++k) numbers.push_back(m(k / 4, k % 4));
    matrix += row(numbers, ',');
  }
  write("helix.tum", tum);
  write("helix.csv", csv);
  write("helix_matrix.csv", matrix);
  for (const std::string file : {"helix.tum", "helix.csv", "helix_matrix.csv"}) {
    const Result<LoadedScene> loaded =
        parse(R"({"type": "trajectory", "file": ")" + file + R"(", "interpolation": "sclerp"})");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const KeyframesSpec& spec = std::get<KeyframesSpec>(loaded->scene.bodies[0].motion);
    ASSERT_EQ(spec.keyframes().size(), static_cast<std::size_t>(kSamples));
    const Result<SceneMotion> motion = SceneMotion::build(loaded->scene);
    ASSERT_TRUE(motion.ok());
    // (i·0.1 + 100) − 100 is i·0.1 only to rounding of the file times: compare at the key times.
    for (int i = 0; i < kSamples; ++i) {
      const double t = spec.keyframes()[static_cast<std::size_t>(i)].time;
      EXPECT_NEAR(t, i * kStep, 1e-12);
      const DualQuaterniond expected = helix.poseAt(i * kStep);
      EXPECT_DQ_NEAR(signedLike(motion->worldPoses(t)[0], expected), expected, 1e-12)
          << file << ", sample " << i;
    }
    for (int i = 0; i + 1 < kSamples; ++i) {
      const double t0 = spec.keyframes()[static_cast<std::size_t>(i)].time;
      const double t1 = spec.keyframes()[static_cast<std::size_t>(i) + 1].time;
      for (const double s : {0.25, 0.5, 0.75}) {
        const DualQuaterniond expected =
            sclerpShortestPath(helix.poseAt(i * kStep), helix.poseAt((i + 1) * kStep), s);
        const DualQuaterniond got = motion->worldPoses(t0 + s * (t1 - t0))[0];
        EXPECT_DQ_NEAR(signedLike(got, expected), expected, 1e-12)
            << file << ", between samples " << i << " and " << i + 1 << " at " << s;
      }
    }
  }
}

}  // namespace
}  // namespace dqanim::scene
