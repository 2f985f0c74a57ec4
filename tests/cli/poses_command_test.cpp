// `dqanim poses` end to end: the JSON format, the values (against kinematics directly), --frames,
// composed parents, bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_test_support.hpp"
#include "dqanim/kinematics/helix.hpp"
#include "dqanim/kinematics/homogeneous_matrix.hpp"

namespace dqanim {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

class PosesCommandTest : public ::testing::Test {
 protected:
  test::CliRun poses(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"poses"};
    all.insert(all.end(), args.begin(), args.end());
    return test::runCli(all, {.cwd = dir_.path()});
  }
  void put(const std::string& name, const std::string& text) {
    test::writeBytes(dir_ / name, std::vector<std::uint8_t>(text.begin(), text.end()));
  }
  test::ScratchDir dir_;
};

TEST_F(PosesCommandTest, HelixPosesAreExample27AtTheFrameTimes) {
  const test::CliRun run = poses({test::sceneFile("helix_cube.json")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json j = json::parse(run.out);
  ASSERT_TRUE(j.contains("frames"));
  const json& frames = j["frames"];
  ASSERT_EQ(frames.size(), 120u);
  const HelixMotion helix(2, 0.5, 6.283185307179586);
  const double end = 12.566370614359172;
  for (int i : {0, 1, 37, 119}) {
    const json& f = frames[static_cast<std::size_t>(i)];
    EXPECT_EQ(f["index"].get<int>(), i);
    const double t = std::lerp(0.0, end, i / 119.0);
    EXPECT_EQ(f["time"].get<double>(), t);
    ASSERT_EQ(f["bodies"].size(), 1u);
    const json& b = f["bodies"][0];
    EXPECT_EQ(b["name"], "cube");
    const auto expected = helix.poseAt(t).coefficients();
    ASSERT_EQ(b["dual_quaternion"].size(), 8u);
    for (int k = 0; k < 8; ++k) EXPECT_EQ(b["dual_quaternion"][k].get<double>(), expected[k]);
    const Eigen::Matrix4d m = toGraphicsMatrix(helix.poseAt(t));
    ASSERT_EQ(b["matrix"].size(), 4u);
    for (int r = 0; r < 4; ++r) {
      ASSERT_EQ(b["matrix"][r].size(), 4u);
      for (int c = 0; c < 4; ++c) EXPECT_EQ(b["matrix"][r][c].get<double>(), m(r, c));
    }
    // Row-major graphics convention: the translation is the last column and is γ(t).
    const Eigen::Vector3d gamma = helix.curve(t);
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(b["matrix"][r][3].get<double>(), gamma[r], 1e-12);
    EXPECT_EQ(b["matrix"][3], json::parse("[0.0, 0.0, 0.0, 1.0]"));
  }
  // Key order as documented.
  EXPECT_EQ(run.out.rfind("{\"frames\": [", 0), 0u);
  EXPECT_THAT(
      run.out,
      HasSubstr("{\"index\":0,\"time\":0.0,\"bodies\":[{\"name\":\"cube\",\"dual_quaternion\":["));
}

TEST_F(PosesCommandTest, FramesSelectsBothEndsIncluded) {
  const test::CliRun run = poses({test::sceneFile("helix_cube.json"), "--frames", "10:12"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json frames = json::parse(run.out)["frames"];
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0]["index"], 10);
  EXPECT_EQ(frames[2]["index"], 12);
  const test::CliRun one = poses({test::sceneFile("helix_cube.json"), "--frames", "119"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(json::parse(one.out)["frames"][0]["time"].get<double>(), 12.566370614359172);
}

TEST_F(PosesCommandTest, DerivativesAddTheBodyTwistAndKeepTheOtherFields) {
  const std::string scene = test::sceneFile("helix_cube.json");
  const test::CliRun plain = poses({scene, "--frames", "37"});
  const test::CliRun run = poses({scene, "--frames", "37", "--derivatives"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json b = json::parse(run.out)["frames"][0]["bodies"][0];
  const json plain_body = json::parse(plain.out)["frames"][0]["bodies"][0];
  EXPECT_EQ(b["dual_quaternion"], plain_body["dual_quaternion"]);
  EXPECT_EQ(b["matrix"], plain_body["matrix"]);
  // The helix of helix_cube.json: ω = (0, 0, 2π/T), v = Rᵀ γ′ (docs/cli.md), both exact.
  const HelixMotion helix(2, 0.5, 6.283185307179586);
  const double t = json::parse(run.out)["frames"][0]["time"].get<double>();
  const PoseDerivatives expected = helix.derivativesAt(t);
  ASSERT_EQ(b["body_twist"].size(), 6u);
  ASSERT_EQ(b["body_twist_derivative"].size(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(b["body_twist"][k].get<double>(), expected.body_twist[k]);
    EXPECT_EQ(b["body_twist_derivative"][k].get<double>(), expected.body_twist_derivative[k]);
  }
  EXPECT_NEAR(b["body_twist"][2].get<double>(), 1.0, 1e-15);
  EXPECT_FALSE(json::parse(plain.out)["frames"][0]["bodies"][0].contains("body_twist"));
}

TEST_F(PosesCommandTest, ParentsAreComposed) {
  const test::CliRun run = poses({test::sceneFile("parent_child.json"), "--frames", "7"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json bodies = json::parse(run.out)["frames"][0]["bodies"];
  ASSERT_EQ(bodies.size(), 5u);
  auto matrix = [&](std::size_t i) {
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = bodies[i]["matrix"][r][c].get<double>();
    return m;
  };
  // marker = hub · axle-offset · propeller spin · rim offset: the marker's matrix is the
  // propeller's times the marker's static local pose (translation (1.05, 0, 0.1)).
  Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
  local.topRightCorner<3, 1>() = Eigen::Vector3d(1.05, 0, 0.1);
  EXPECT_EQ(bodies[4]["name"], "marker");
  EXPECT_LT((matrix(3) * local - matrix(4)).cwiseAbs().maxCoeff(), 1e-12);
  // The axle sits at x = 4 in the hub frame.
  Eigen::Matrix4d axle = Eigen::Matrix4d::Identity();
  axle.topLeftCorner<3, 3>() << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  axle.topRightCorner<3, 1>() = Eigen::Vector3d(4, 0, 0);
  EXPECT_LT((matrix(0) * axle - matrix(2)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST_F(PosesCommandTest, DashReadsTheSceneFromStandardInputWithPathsFromTheCurrentDirectory) {
  // Issue 26: `poses -` looked for a file named "-".
  put("run.tum", "0 0 0 0 0 0 0 1\n1 1 2 3 0 0 0.7071068 0.7071068\n");
  const std::string scene = R"({"output": {"frames": 3}, "bodies": [{"name": "r",
      "mesh": {"primitive": "cube"}, "motion": {"type": "trajectory", "file": "run.tum"}}]})";
  put("scene.json", scene);
  const test::CliRun piped =
      test::runCli({"poses", "-"}, {.cwd = dir_.path(), .stdin_text = scene});
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.out, poses({"scene.json"}).out);
  EXPECT_THAT(piped.out, HasSubstr("\"name\":\"r\""));
  const test::CliRun bad = test::runCli({"poses", "-"}, {.cwd = dir_.path(), .stdin_text = "{"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err.rfind("dqanim: <stdin>:1:2: ", 0), 0u) << bad.err;
}

TEST_F(PosesCommandTest, BadInputExitsTwo) {
  put("bad.json",
      R"({"bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "colr": [1, 0, 0]}]})");
  test::CliRun run = poses({"bad.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "dqanim: bad.json: /bodies/0/colr: unknown key 'colr' — did you mean 'color'?\n");
  EXPECT_EQ(run.out, "");
  run = poses({test::sceneFile("helix_cube.json"), "--frames", "5:200"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("frame 200 does not exist"));
  run = poses({});
  EXPECT_EQ(run.exit_code, 2);
  run = poses({"missing.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("missing.json: cannot open"));
}

}  // namespace
}  // namespace dqanim
