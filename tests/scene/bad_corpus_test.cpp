// The scene part of the bad-input corpus: every tests/bad_inputs/scene/NAME.json must be refused
// by the parser with exactly the message in NAME.expected (tests/bad_inputs/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bad_inputs/bad_input_corpus.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace dqanim::scene {
namespace {

namespace fs = std::filesystem;

const fs::path kBadDir =
    (fs::path(DQANIM_SCENE_TEST_DIR) / ".." / "bad_inputs" / "scene").lexically_normal();

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> corpusNames() { return test::badInputCaseNames(kBadDir); }

class BadScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BadScene, IsRefusedWithTheExpectedMessage) {
  const std::string name = GetParam();
  const test::BadInputCase expected = test::readBadInputCase(kBadDir, name);
  ASSERT_TRUE(expected.input) << name << " has no input file";
  EXPECT_EQ(expected.exit_code, 2) << "a bad scene is bad input";
  const std::string text = readFile(*expected.input);
  const Result<LoadedScene> result =
      parseScene(text, "tests/bad_inputs/scene/" + expected.input->filename().string(), kBadDir);
  ASSERT_FALSE(result.ok()) << name << " was accepted";
  EXPECT_EQ(result.error().message, test::replaceAll(expected.message, "{dir}", kBadDir.string()));
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScene, ::testing::ValuesIn(corpusNames()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

TEST(BadSceneCorpus, EveryCaseHasItsExpectedMessageAndNoneIsOrphaned) {
  std::vector<std::string> json, expected;
  for (const auto& entry : fs::directory_iterator(kBadDir)) {
    const std::string stem = entry.path().stem().string();
    if (entry.path().extension() == ".json") json.push_back(stem);
    if (entry.path().extension() == ".expected") expected.push_back(stem);
  }
  std::sort(json.begin(), json.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(json, expected);
  EXPECT_GE(json.size(), 90u);
}

TEST(BadSceneCorpus, LoadSceneFileNamesTheFileAsGiven) {
  const fs::path path = kBadDir / "width_zero.json";
  const Result<LoadedScene> result = loadSceneFile(path);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().message,
            path.string() + ": /output/width: expected an integer in [1, 16384], got 0");
}

}  // namespace
}  // namespace dqanim::scene
