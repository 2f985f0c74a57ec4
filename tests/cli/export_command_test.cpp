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

TEST_F(ExportCommandTest, PlayingTheExportBackGivesThePosesAtTheFrameTimes) {
  ASSERT_EQ(run({"export", test::sceneFile("sclerp_keyframes.json"), "-o", "k.glb"}).exit_code, 0);
  const test::CliRun original = run({"poses", test::sceneFile("sclerp_keyframes.json")});
  ASSERT_EQ(original.exit_code, 0) << original.err;
  const json a = json::parse(original.out);
  json scene = json::parse(R"({"time": {}, "output": {}, "bodies": []})");
  const json source = json::parse(read(test::sceneFile("sclerp_keyframes.json").c_str()), nullptr,
                                  true, /*ignore_comments=*/true);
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
