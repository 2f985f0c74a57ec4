// The scene's "label" key (scene_file.hpp: LabelSettings). The exact messages of bad labels are
// in the corpus (tests/bad_inputs/scene/label_*); here, the values read and the pointers named.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "dqanim/scene/scene_parser.hpp"

namespace dqanim::scene {
namespace {

std::string withLabel(const std::string& label) {
  return R"({"label": )" + label + R"(, "bodies": [{"name": "b", "mesh": {"primitive": "cube"}}]})";
}

Scene parsedScene(const std::string& text) {
  Result<LoadedScene> result = parseScene(text, "a.json", ".");
  EXPECT_TRUE(result.ok()) << text << ": " << (result.ok() ? "" : result.error().message);
  return result.ok() ? std::move(result).value().scene : Scene{};
}

std::string errorOf(const std::string& text) {
  const Result<LoadedScene> result = parseScene(text, "a.json", ".");
  EXPECT_FALSE(result.ok()) << text << " was accepted";
  return result.ok() ? "" : result.error().message;
}

TEST(SceneLabel, NoneWithoutTheKey) {
  EXPECT_FALSE(parsedScene(R"({"bodies": []})").label.has_value());
}

TEST(SceneLabel, AnEmptyObjectShowsTheTime) {
  const Scene scene = parsedScene(withLabel("{}"));
  ASSERT_TRUE(scene.label.has_value());
  EXPECT_EQ(scene.label->text, "");
  EXPECT_TRUE(scene.label->time);
  EXPECT_FALSE(scene.label->frame);
  EXPECT_EQ(scene.label->corner, LabelCorner::kTopLeft);
  EXPECT_EQ(scene.label->size_px, 16);
  EXPECT_FALSE(scene.label->color.has_value());
}

TEST(SceneLabel, EveryField) {
  const Scene scene = parsedScene(withLabel(
      R"({"text": "Helix motion", "time": false, "frame": true, "corner": "bottom_right",
          "size_px": 22.5, "color": [0.2, 0.4, 0.6]})"));
  ASSERT_TRUE(scene.label.has_value());
  EXPECT_EQ(scene.label->text, "Helix motion");
  EXPECT_FALSE(scene.label->time);
  EXPECT_TRUE(scene.label->frame);
  EXPECT_EQ(scene.label->corner, LabelCorner::kBottomRight);
  EXPECT_EQ(scene.label->size_px, 22.5);
  ASSERT_TRUE(scene.label->color.has_value());
  EXPECT_EQ(*scene.label->color, Rgb(0.2, 0.4, 0.6));
}

TEST(SceneLabel, EachCorner) {
  const std::vector<std::pair<std::string, LabelCorner>> corners{
      {"top_left", LabelCorner::kTopLeft},
      {"top_right", LabelCorner::kTopRight},
      {"bottom_left", LabelCorner::kBottomLeft},
      {"bottom_right", LabelCorner::kBottomRight}};
  for (const auto& [name, corner] : corners) {
    const Scene scene = parsedScene(withLabel(R"({"corner": ")" + name + R"("})"));
    ASSERT_TRUE(scene.label.has_value()) << name;
    EXPECT_EQ(scene.label->corner, corner) << name;
  }
}

TEST(SceneLabel, SizesAtTheBoundsAreAccepted) {
  EXPECT_EQ(parsedScene(withLabel(R"({"size_px": 4})")).label->size_px, kMinLabelSize);
  EXPECT_EQ(parsedScene(withLabel(R"({"size_px": 160})")).label->size_px, kMaxLabelSize);
  EXPECT_NE(errorOf(withLabel(R"({"size_px": 3.99})")), "");
  EXPECT_NE(errorOf(withLabel(R"({"size_px": 160.01})")), "");
}

TEST(SceneLabel, TitlesMayBeAnyUnicodeUpToTheLimit) {
  const std::string title = "Beispiel 2.7 — Schraubung, ω = 1";
  EXPECT_EQ(parsedScene(withLabel(R"({"text": ")" + title + R"("})")).label->text, title);
  const std::string longest(kMaxLabelTextBytes, 'x');
  EXPECT_EQ(parsedScene(withLabel(R"({"text": ")" + longest + R"("})")).label->text, longest);
  // A title alone is enough to show.
  EXPECT_TRUE(parsedScene(withLabel(R"({"text": "T", "time": false})")).label.has_value());
}

TEST(SceneLabel, EveryBadValueNamesItsPointer) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {R"("top_left")", "/label: expected an object"},
      {R"({"text": 1})", "/label/text: expected a string"},
      {R"({"text": "a\tb"})", "/label/text: expected one line of text"},
      {R"({"time": 1})", "/label/time: expected true or false"},
      {R"({"frame": null})", "/label/frame: expected true or false"},
      {R"({"corner": "left"})", "/label/corner: expected one of"},
      {R"({"size_px": 0})", "/label/size_px: expected a number of pixels in [4, 160]"},
      {R"({"color": [1, 1]})", "/label/color: expected an array of 3 numbers in [0, 1]"},
      {R"({"time": false, "frame": false})", "/label: the label shows nothing"},
      {R"({"frames": true})", "/label/frames: unknown key 'frames' — did you mean 'frame'?"},
  };
  for (const auto& [label, expected] : cases) {
    const std::string message = errorOf(withLabel(label));
    EXPECT_EQ(message.rfind("a.json: " + expected, 0), 0u) << label << " gave: " << message;
  }
}

TEST(SceneLabel, TheTopLevelSuggestsTheLabelKey) {
  EXPECT_EQ(errorOf(R"({"lable": {}, "bodies": []})"),
            "a.json: /lable: unknown key 'lable' — did you mean 'label'?");
}

}  // namespace
}  // namespace dqanim::scene
