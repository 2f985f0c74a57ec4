// Standard output and error of every command (tools/cli/standard_streams.hpp): a write error on
// standard output is exit 1 with one message, and no line on standard error is longer than
// kMaxMessageLineBytes, whatever the input (a 1 MB body name). No GL.
#include "cli/standard_streams.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli/cli_test_support.hpp"

namespace dqanim {
namespace {

using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::StartsWith;
namespace fs = std::filesystem;

constexpr const char* kFullDiskMessage =
    "dqanim: cannot write to standard output: No space left on device\n";

TEST(CutMessageLine, KeepsShortLinesAndCutsLongOnesAtACharacter) {
  EXPECT_EQ(cli::cutMessageLine("short", 8), "short");
  EXPECT_EQ(cli::cutMessageLine("exactly8", 8), "exactly8");
  EXPECT_EQ(cli::cutMessageLine("123456789", 8), "12345678… (1 more bytes)");
  // "é" is two bytes: it is kept whole or not at all.
  EXPECT_EQ(cli::cutMessageLine("1234567é", 8), "1234567… (2 more bytes)");
  EXPECT_EQ(cli::cutMessageLine("123456é", 8), "123456é");
  EXPECT_EQ(cli::cutMessageLine(std::string(10000, 'x')),
            std::string(cli::kMaxMessageLineBytes, 'x') + "… (1808 more bytes)");
}

class StandardStreamsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  }
  test::CliRun toFullDisk(const std::vector<std::string>& args, const std::string& input = "") {
    return test::runCli(args,
                        {.cwd = dir_.path(), .stdin_text = input, .stdout_path = "/dev/full"});
  }
  std::string good(const std::string& name) const {
    return std::string(DQANIM_SOURCE_DIR) + "/tests/bad_inputs/diff/good/" + name;
  }
  test::ScratchDir dir_;
};

TEST_F(StandardStreamsTest, RegressionFactorToAFullDiskExitsOneWithAMessage) {
  // Exit 1 with no message before.
  const test::CliRun r = toFullDisk(
      {"factor", std::string(DQANIM_SOURCE_DIR) + "/tests/polynomial/data/example_6_24.json"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, kFullDiskMessage);
}

TEST_F(StandardStreamsTest, RegressionDiffToAFullDiskExitsOne) {
  // Exit 0 before: the comparison's report was lost without a word.
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"diff", good("reference.png"), good("reference.png")},
        std::vector<std::string>{"diff", good("reference.png"), good("reference.png"), "--json"}}) {
    const test::CliRun r = toFullDisk(args);
    EXPECT_EQ(r.exit_code, 1) << args.back();
    EXPECT_EQ(r.err, kFullDiskMessage) << args.back();
  }
  // A difference stays exit 1, and is still said to have lost its report.
  const test::CliRun r = toFullDisk({"diff", good("reference.png"), good("different.png")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, kFullDiskMessage);
}

TEST_F(StandardStreamsTest, PosesAndHelpToAFullDiskExitOne) {
  test::CliRun r = toFullDisk({"poses", test::sceneFile("helix_cube.json")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, kFullDiskMessage);
  r = toFullDisk({"--help"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, kFullDiskMessage);
}

TEST_F(StandardStreamsTest, BadInputKeepsExitTwoWhenStandardOutputFailsToo) {
  const test::CliRun r = toFullDisk({"diff", good("reference.png"), "missing.png", "--json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "dqanim diff: missing.png: no such file or directory\n" +
                       std::string(kFullDiskMessage));
}

class LongMessageTest : public ::testing::Test {
 protected:
  void put(const std::string& name, const std::string& text) {
    test::writeBytes(dir_ / name, std::vector<std::uint8_t>(text.begin(), text.end()));
  }
  test::ScratchDir dir_;
};

TEST_F(LongMessageTest, RegressionAMegabyteBodyNameIsCutToFortyBytes) {
  // A 1 MB body name gave a 1 MB message (a 2 MB one with the suggestion of a parent).
  const std::string name(1 << 20, 'b');
  put("dup.json", R"({"bodies": [{"name": ")" + name + R"(", "mesh": {"primitive": "cube"}},
                                {"name": ")" +
                      name + R"(", "mesh": {"primitive": "cube"}}]})");
  test::CliRun r = test::runCli({"poses", "dup.json"}, {.cwd = dir_.path()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "dqanim: dup.json: /bodies/1/name: the name '" + std::string(40, 'b') +
                       "…' is already used by /bodies/0\n");
  put("parent.json", R"({"bodies": [{"name": ")" + name + R"(", "mesh": {"primitive": "cube"}},
      {"name": "c", "parent": ")" +
                         name + R"(x", "mesh": {"primitive": "cube"}}]})");
  r = test::runCli({"poses", "parent.json"}, {.cwd = dir_.path()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "dqanim: parent.json: /bodies/1/parent: no body is named '" +
                       std::string(40, 'b') + "…' — did you mean '" + std::string(40, 'b') +
                       "…'?\n");
}

TEST_F(LongMessageTest, AnyLongLineIsCutAtTheLimit) {
  // A mesh path of 1 MB is shown in full by the parser; the command line cuts the line.
  const std::string file(1 << 20, 'm');
  put("mesh.json", R"({"bodies": [{"name": "a", "mesh": {"file": ")" + file + R"("}}]})");
  const test::CliRun r = test::runCli({"poses", "mesh.json"}, {.cwd = dir_.path()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, StartsWith("dqanim: mesh.json: /bodies/0/mesh/file: mesh file \""));
  EXPECT_THAT(r.err, EndsWith(" more bytes)\n"));
  EXPECT_LE(r.err.size(), cli::kMaxMessageLineBytes + 40);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

}  // namespace
}  // namespace dqanim
