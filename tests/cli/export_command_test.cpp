// `dqanim export` end to end: the containers, a round trip through `dqanim poses` of a scene that
// plays the export back, and the exit codes of bad input and failed writes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli/cli_test_support.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"

namespace dqanim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

class ExportCommandTest : public ::testing::Test {
 protected:
  test::CliRun run(const std::vector<std::string>& args) {
    return test::runCli(args, {.cwd = dir_.path()});
  }
  void put(const std::string& name, const std::string& text) {
    test::writeBytes(dir_ / name, std::vector<std::uint8_t>(text.begin(), text.end()));
  }
  std::string read(const std::string& name) {
    std::ifstream in(dir_ / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void expectPlaysBack(const std::string& scene_path);
  test::ScratchDir dir_;
};

/// The PID of a process that has ended (a child that exited at once and was waited for).
pid_t deadPid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

TEST_F(ExportCommandTest, RegressionTheTemporaryOfAKilledExportIsRemovedByTheNextOne) {
  // What a SIGKILL during the write leaves: the temporary of a process that is gone. The one of
  // a live process (this test's) and another file's stay.
  const std::string stale = (std::string(".a.glb.") += std::to_string(deadPid())) += ".0.tmp";
  const std::string live = (std::string(".a.glb.") += std::to_string(getpid())) += ".0.tmp";
  const std::string other = (std::string(".b.glb.") += std::to_string(deadPid())) += ".0.tmp";
  for (const std::string& name : {stale, live, other}) put(name, "partial");
  const test::CliRun r = run({"export", test::sceneFile("parent_child.json"), "-q", "-o", "a.glb"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / stale));
  EXPECT_TRUE(fs::exists(dir_ / live));
  EXPECT_TRUE(fs::exists(dir_ / other));
}

TEST_F(ExportCommandTest, GlbAndGltfContainers) {
  const test::CliRun glb = run({"export", test::sceneFile("parent_child.json"), "-o", "a.glb"});
  ASSERT_EQ(glb.exit_code, 0) << glb.err;
  EXPECT_THAT(glb.err, HasSubstr("wrote a.glb (5 bodies"));
  EXPECT_EQ(read("a.glb").substr(0, 4), "glTF");
  const test::CliRun gltf =
      run({"export", test::sceneFile("parent_child.json"), "-o", "a.gltf", "--quiet"});
  ASSERT_EQ(gltf.exit_code, 0) << gltf.err;
  EXPECT_EQ(gltf.err, "");
  const json doc = json::parse(read("a.gltf"));
  EXPECT_EQ(doc["asset"]["version"], "2.0");
  EXPECT_THAT(doc["buffers"][0]["uri"].get<std::string>(),
              HasSubstr("data:application/octet-stream;base64,"));
  EXPECT_EQ(doc["animations"].size(), 1u);
  EXPECT_EQ(doc["nodes"][1]["name"], "hub");
}

TEST_F(ExportCommandTest, TheSummaryOfOneBodySaysOneBody) {
  // Issue 26: "(1 bodies, …)".
  put("one.json", R"({"bodies": [{"name": "c", "mesh": {"primitive": "cube"}}]})");
  const test::CliRun one = run({"export", "one.json", "-o", "one.glb"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_THAT(one.err, HasSubstr("wrote one.glb (1 body, "));
  EXPECT_THAT(one.err, HasSubstr(" bytes)\n"));
}

/// Every body's world pose of a `dqanim poses` output.
std::vector<DualQuaterniond> poses(const json& frames, std::size_t frame) {
  std::vector<DualQuaterniond> out;
  for (const json& body : frames["frames"][frame]["bodies"]) {
    Eigen::Matrix<double, 8, 1> c;
    for (int k = 0; k < 8; ++k) c[k] = body["dual_quaternion"][k].get<double>();
    out.push_back(DualQuaterniond::fromCoefficients(c));
  }
  return out;
}

// Exports `scene_path` to k.glb, plays every body back as a "gltf" motion of its node and compares
// the poses at every frame with the original's.
void ExportCommandTest::expectPlaysBack(const std::string& scene_path) {
  ASSERT_EQ(run({"export", scene_path, "-o", "k.glb"}).exit_code, 0);
  const test::CliRun original = run({"poses", scene_path});
  ASSERT_EQ(original.exit_code, 0) << original.err;
  const json a = json::parse(original.out);
  json scene = json::parse(R"({"time": {}, "output": {}, "bodies": []})");
  const json source = json::parse(read(scene_path.c_str()), nullptr, true,
                                  /*ignore_comments=*/true);
  scene["time"] = source["time"];
  scene["output"]["frames"] = a["frames"].size();
  for (const json& body : a["frames"][0]["bodies"]) {
    scene["bodies"].push_back(
        {{"name", body["name"]},
         {"mesh", {{"primitive", "cube"}}},
         {"motion", {{"type", "gltf"}, {"file", "k.glb"}, {"node", body["name"]}}}});
  }
  put("back.json", scene.dump());
  const test::CliRun back = run({"poses", "back.json"});
  ASSERT_EQ(back.exit_code, 0) << back.err;
  const json b = json::parse(back.out);
  ASSERT_EQ(b["frames"].size(), a["frames"].size());
  for (std::size_t f = 0; f < a["frames"].size(); ++f) {
    const auto pa = poses(a, f);
    const auto pb = poses(b, f);
    for (std::size_t i = 0; i < pa.size(); ++i) {
      const double dr = (pa[i].primal().toRotationMatrix() - pb[i].primal().toRotationMatrix())
                            .cwiseAbs()
                            .maxCoeff();
      const double dt = (pa[i].translation() - pb[i].translation()).cwiseAbs().maxCoeff();
      EXPECT_LE(dr, 1e-6) << "frame " << f << " body " << i;
      EXPECT_LE(dt, 1e-6) << "frame " << f;
    }
  }
}

TEST_F(ExportCommandTest, PlayingTheExportBackGivesThePosesAtTheFrameTimes) {
  expectPlaysBack(test::sceneFile("sclerp_keyframes.json"));
}

// A body's "origin" is part of its node's local pose: origin · key for a track written as its keys
// (slerp, linear translation), origin · motion(t) for a sampled one (sclerp), and a static one.
TEST_F(ExportCommandTest, AnOriginIsPartOfTheExportedLocalPose) {
  put("o.json", R"({"time": {"start": 0, "end": 2}, "output": {"frames": 9}, "bodies": [
    {"name": "base", "mesh": {"primitive": "cube"}, "origin": {"translation": [0, 0, 1]},
     "motion": {"type": "static", "rotation": {"axis": [0, 0, 1], "angle_deg": 20}}},
    {"name": "slerp", "parent": "base", "mesh": {"primitive": "cube"},
     "origin": {"translation": [2, 0, 0], "rotation": {"axis": [1, 0, 0], "angle_deg": 90}},
     "motion": {"type": "keyframes", "interpolation": "slerp", "keys": [{"time": 0},
       {"time": 2, "translation": [0, 1, 0], "rotation": {"axis": [0, 0, 1], "angle_deg": 120}}]}},
    {"name": "sclerp", "parent": "slerp", "mesh": {"primitive": "cube"},
     "origin": {"translation": [1, 0, 0]},
     "motion": {"type": "keyframes", "keys": [{"time": 0},
       {"time": 2, "translation": [0, 0, 1], "rotation": {"axis": [0, 1, 0], "angle_deg": 60}}]}}
  ]})");
  expectPlaysBack((dir_ / "o.json").string());
}

// Issue 28: frame times near 1e8 collided as float key times and made an invalid file that
// dqanim's own reader refused; now such an export is refused, naming the body and the times, and
// times that stay distinct as floats (50 s apart, floats 8 s apart there) export and read back.
TEST_F(ExportCommandTest, RegressionKeyTimesThatCollideAsFloatsAreRefused) {
  const std::string body = R"("bodies": [{"name": "b", "mesh": {"primitive": "cube"},
      "motion": {"type": "helix", "alpha": 1, "beta": 0.1, "T": 4}}]})";
  put("dense.json", R"({"time": {"start": 1e8, "end": 100000001},
      "output": {"width": 64, "height": 48, "frames": 25}, )" +
                        body);
  const test::CliRun dense = run({"export", "dense.json", "-o", "dense.glb"});
  EXPECT_EQ(dense.exit_code, 2);
  EXPECT_EQ(dense.err.rfind("dqanim: dense.json: body 'b': the key times 100000000 and "
                            "100000000.04166667 are one key time in glTF, 100000000 (",
                            0),
            0u)
      << dense.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "dense.glb"));
  put("sparse.json", R"({"time": {"start": 1e8, "end": 100000100},
      "output": {"width": 64, "height": 48, "frames": 3}, )" +
                         body);
  ASSERT_EQ(run({"export", "sparse.json", "-o", "sparse.glb"}).exit_code, 0);
  put("back.json", R"({"time": {"start": 1e8, "end": 100000100}, "output": {"frames": 3},
      "bodies": [{"name": "b", "mesh": {"primitive": "cube"},
      "motion": {"type": "gltf", "file": "sparse.glb", "node": "b"}}]})");
  const test::CliRun back = run({"poses", "back.json"});
  EXPECT_EQ(back.exit_code, 0) << back.err;
}

TEST_F(ExportCommandTest, BadInputIsExit2AndAFailedWriteExit1) {
  const test::CliRun extension =
      run({"export", test::sceneFile("parent_child.json"), "-o", "a.obj"});
  EXPECT_EQ(extension.exit_code, 2);
  EXPECT_EQ(
      extension.err,
      "dqanim: -o a.obj: expected a file ending in .glb (binary glTF) or .gltf (glTF JSON)\n");
  EXPECT_EQ(run({"export", "missing.json", "-o", "a.glb"}).exit_code, 2);
  EXPECT_EQ(run({"export", test::sceneFile("parent_child.json")}).exit_code, 2);
  // The export of a scene never replaces the glTF file the scene plays back.
  ASSERT_EQ(run({"export", test::sceneFile("parent_child.json"), "-o", "in.glb"}).exit_code, 0);
  put("play.json", R"({"bodies": [{"name": "hub", "mesh": {"primitive": "cube"},
      "motion": {"type": "gltf", "file": "in.glb", "node": "hub"}}]})");
  const std::string before = read("in.glb");
  const test::CliRun input = run({"export", "play.json", "-o", "in.glb"});
  EXPECT_EQ(input.exit_code, 2);
  EXPECT_THAT(input.err, HasSubstr("the glTF file of /bodies/0/motion"));
  EXPECT_EQ(read("in.glb"), before);
  const test::CliRun write =
      run({"export", test::sceneFile("parent_child.json"), "-o", "/proc/a.glb"});
  EXPECT_EQ(write.exit_code, 1) << write.err;
  EXPECT_THAT(write.err, HasSubstr("cannot write /proc/a.glb"));
}

}  // namespace
}  // namespace dqanim
