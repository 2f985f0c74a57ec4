// Image comparisons as JSON (preview/comparison_json.hpp): the keys of `dqanim diff --json`, null
// where a measure does not exist, the threshold as the metric reads it.
#include "dqanim/preview/comparison_json.hpp"

#include <gtest/gtest.h>

#include "dqanim/image/bound_options.hpp"

namespace dqanim::preview {
namespace {

using nlohmann::json;

TEST(ComparisonJson, IdenticalImagesHaveNoPsnrNorMaxDeltaPixel) {
  const image::Image a(4, 3, 3);
  const image::CompareOptions options;
  const json j = comparisonJson("a.png", "gold/a.png", "out/a.png",
                                image::compareImages(a, a, options), options, std::nullopt);
  EXPECT_EQ(j["name"], "a.png");
  EXPECT_EQ(j["expected"], "gold/a.png");
  EXPECT_EQ(j["result"], "pass");
  EXPECT_EQ(j["expected_size"], json::array({4, 3}));
  EXPECT_EQ(j["max_delta"], 0);
  EXPECT_TRUE(j["max_delta_x"].is_null());
  EXPECT_TRUE(json::parse(j.dump())["psnr"].is_null()) << "infinite PSNR is written as null";
  EXPECT_EQ(j["threshold"], 0);
  EXPECT_FALSE(j.contains("ssim")) << "only under --metric ssim";
  EXPECT_TRUE(j["diff_image"].is_null());
}

TEST(ComparisonJson, SizesThatDifferHaveNoMeasures) {
  const image::CompareOptions options;
  const json j =
      comparisonJson("b.png", "e.png", "a.png",
                     image::compareImages(image::Image(4, 3, 3), image::Image(5, 3, 3), options),
                     options, std::filesystem::path("diff/b.png"));
  EXPECT_EQ(j["result"], "different");
  EXPECT_TRUE(j["size_mismatch"]);
  EXPECT_TRUE(j["max_delta"].is_null());
  EXPECT_TRUE(j["mean_delta"].is_null());
  EXPECT_EQ(j["failures"].size(), 1u);
  EXPECT_EQ(j["diff_image"], "diff/b.png");
}

TEST(CompareOptionsJson, BoundsAsGivenAndNullOtherwise) {
  auto yiq =
      image::parseBoundOptions({"--metric", "yiq", "--threshold", "0.05", "--max-pixels", "0.5%"});
  ASSERT_TRUE(yiq.ok()) << yiq.error().message;
  const json j = compareOptionsJson(yiq->options);
  EXPECT_EQ(j["metric"], "yiq");
  EXPECT_EQ(j["threshold"], 0.05);
  EXPECT_EQ(j["max_pixels"], "0.5%");
  EXPECT_TRUE(j["max_delta"].is_null());
  EXPECT_TRUE(j["min_ssim"].is_null());
  EXPECT_FALSE(j["exact"]);
  const json exact = compareOptionsJson({});
  EXPECT_TRUE(exact["exact"]);
  EXPECT_TRUE(exact["threshold"].is_null());
}

}  // namespace
}  // namespace dqanim::preview
