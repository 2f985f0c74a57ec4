// The bad-input corpus: every tests/scene/bad/NAME.json must be refused with exactly the message
// in NAME.expected (see bad/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scene/scene_parser.hpp"

namespace dqanim::scene {
namespace {

namespace fs = std::filesystem;

const fs::path kBadDir = fs::path(DQANIM_SCENE_TEST_DIR) / "bad";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> corpusNames() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kBadDir)) {
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string expectedMessage(const std::string& name) {
  std::string message = readFile(kBadDir / (name + ".expected"));
  while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
  const std::string placeholder = "{dir}";
  for (std::size_t at; (at = message.find(placeholder)) != std::string::npos;) {
    message.replace(at, placeholder.size(), kBadDir.string());
  }
  return message;
}

class BadScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BadScene, IsRefusedWithTheExpectedMessage) {
  const std::string name = GetParam();
  const std::string text = readFile(kBadDir / (name + ".json"));
  const Result<LoadedScene> result = parseScene(text, "tests/scene/bad/" + name + ".json", kBadDir);
  ASSERT_FALSE(result.ok()) << name << " was accepted";
  EXPECT_EQ(result.error().message, expectedMessage(name));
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
