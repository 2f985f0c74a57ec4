// `dqanim info` end to end: the bodies, their motions and spans, the frame times (and where the
// time range came from), the bounds; a scene without "time" playing its motions' span.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_test_support.hpp"

namespace dqanim {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

class InfoCommandTest : public ::testing::Test {
 protected:
  test::CliRun run(const std::vector<std::string>& args) {
    return test::runCli(args, {.cwd = dir_.path()});
  }
  void put(const std::string& name, const std::string& text) {
    test::writeBytes(dir_ / name, std::vector<std::uint8_t>(text.begin(), text.end()));
  }
  json infoJson(const std::string& scene) {
    const test::CliRun r = run({"info", scene, "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? json::parse(r.out) : json::object();
  }
  test::ScratchDir dir_;
};

// Two keyframe bodies over 0 … 2.5 s and -1 … 1 s: without "time" the frames sample -1 … 2.5.
constexpr const char* kKeyframesWithoutTime = R"({
  "output": {"frames": 8},
  "bodies": [
    {"name": "a", "mesh": {"primitive": "cube"}, "motion": {"type": "keyframes", "keys": [
      {"time": 0, "translation": [0, 0, 0]}, {"time": 2.5, "translation": [4, 0, 0]}]}},
    {"name": "b", "mesh": {"primitive": "cube"}, "parent": "a", "motion": {"type": "keyframes", "keys": [
      {"time": -1, "translation": [0, 0, 0]}, {"time": 1, "translation": [0, 1, 0]}]}},
    {"name": "c", "mesh": {"primitive": "cube"}, "motion": {"type": "helix"}}
  ]})";

TEST_F(InfoCommandTest, ASceneWithoutTimePlaysTheSpanOfItsMotions) {
  put("k.json", kKeyframesWithoutTime);
  const json j = infoJson("k.json");
  EXPECT_EQ(j["frames"], 8);
  EXPECT_EQ(j["time"]["start"].get<double>(), -1.0);
  EXPECT_EQ(j["time"]["end"].get<double>(), 2.5);
  EXPECT_EQ(j["time"]["step"].get<double>(), 0.5);
  EXPECT_EQ(j["time"]["source"], "motions");
  ASSERT_EQ(j["bodies"].size(), 3u);
  EXPECT_EQ(j["bodies"][0]["motion"], "keyframes");
  EXPECT_EQ(j["bodies"][0]["span"], json::parse("[0.0, 2.5]"));
  EXPECT_EQ(j["bodies"][0]["keys"], 2);
  EXPECT_EQ(j["bodies"][1]["parent"], "a");
  EXPECT_EQ(j["bodies"][2]["motion"], "helix");
  EXPECT_TRUE(j["bodies"][2]["span"].is_null());
  EXPECT_TRUE(j["bodies"][0]["parent"].is_null());

  // The poses the frames draw are at those times: the last frame is at 2.5 s, a at its last key.
  const test::CliRun poses = run({"poses", "k.json", "--frames", "7"});
  ASSERT_EQ(poses.exit_code, 0) << poses.err;
  const json p = json::parse(poses.out);
  EXPECT_EQ(p["frames"][0]["time"].get<double>(), 2.5);
  EXPECT_EQ(p["frames"][0]["bodies"][0]["matrix"][0][3].get<double>(), 4.0);
}

TEST_F(InfoCommandTest, ATrajectoryFileGivesItsRowsSpan) {
  put("t.csv", "t,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n4,1,0,0,1,0,0,0\n10,2,0,0,1,0,0,0\n");
  put("t.json",
      R"({"bodies": [{"name": "robot", "mesh": {"primitive": "cube"}, "motion": {"type": "trajectory", "file": "t.csv"}}]})");
  const json j = infoJson("t.json");
  EXPECT_EQ(j["time"]["start"].get<double>(), 0.0);
  EXPECT_EQ(j["time"]["end"].get<double>(), 10.0);
  EXPECT_EQ(j["time"]["source"], "motions");
  EXPECT_EQ(j["bodies"][0]["motion"], "trajectory");
  EXPECT_EQ(j["bodies"][0]["keys"], 3);
}

TEST_F(InfoCommandTest, TheFileTimeWinsAndMotionsWithoutSpanKeepTheDefault) {
  put("given.json", R"({"time": {"start": 0, "end": 1},
    "bodies": [{"name": "a", "mesh": {"primitive": "cube"}, "motion": {"type": "keyframes", "keys": [
      {"time": 0, "translation": [0, 0, 0]}, {"time": 5, "translation": [1, 0, 0]}]}}]})");
  EXPECT_EQ(infoJson("given.json")["time"]["end"].get<double>(), 1.0);
  EXPECT_EQ(infoJson("given.json")["time"]["source"], "file");
  put("helix.json",
      R"({"bodies": [{"name": "h", "mesh": {"primitive": "cube"}, "motion": {"type": "helix"}}]})");
  const json h = infoJson("helix.json");
  EXPECT_EQ(h["time"]["source"], "default");
  EXPECT_EQ(h["time"]["end"].get<double>(), 1.0);
}

TEST_F(InfoCommandTest, BoundsAreTheMeshesOverTheMotion) {
  // A cube of edge 2 moving from x = 5 to x = 9: bounds x 4 … 10, y and z −1 … 1.
  put("b.json", R"({"bodies": [{"name": "a", "mesh": {"primitive": "cube", "size": 2},
    "motion": {"type": "keyframes", "keys": [
      {"time": 0, "translation": [5, 0, 0]}, {"time": 1, "translation": [9, 0, 0]}]}}]})");
  const json j = infoJson("b.json");
  ASSERT_TRUE(j["bounds"].is_object()) << j.dump();
  EXPECT_NEAR(j["bounds"]["min"][0].get<double>(), 4, 1e-5);
  EXPECT_NEAR(j["bounds"]["max"][0].get<double>(), 10, 1e-5);
  for (int axis : {1, 2}) {
    EXPECT_NEAR(j["bounds"]["min"][axis].get<double>(), -1, 1e-5);
    EXPECT_NEAR(j["bounds"]["max"][axis].get<double>(), 1, 1e-5);
  }
  EXPECT_EQ(j["bodies"][0]["mesh"], "cube 2");
}

TEST_F(InfoCommandTest, TextNamesTheFramesTimesAndEveryBody) {
  const test::CliRun r = run({"info", test::sceneFile("parent_child.json")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("frames"));
  EXPECT_THAT(r.out, HasSubstr("s per frame (the scene's \"time\")"));
  EXPECT_THAT(r.out, HasSubstr("(child of "));
  EXPECT_THAT(r.out, HasSubstr("bounds ("));
}

TEST_F(InfoCommandTest, ABadSceneIsExitTwoNamingIt) {
  put("bad.json",
      R"({"bodies": [{"name": "a", "mesh": {"primitive": "cube"}, "motion": {"type": "helx"}}]})");
  const test::CliRun r = run({"info", "bad.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.json"));
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace dqanim
