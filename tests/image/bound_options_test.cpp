// The bounds of a comparison as options (image/bound_options.hpp): words read as `dqanim diff`
// reads its options, with the same messages, and the checks of the bounds against each other.
#include "dqanim/image/bound_options.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace dqanim::image {
namespace {

std::string errorOf(const std::vector<std::string>& words) {
  auto parsed = parseBoundOptions(words, {"--size", "--name"});
  EXPECT_FALSE(parsed.ok());
  return parsed ? std::string() : parsed.error().message;
}

TEST(ParseBoundOptions, BoundsTheirTextAndTextOptions) {
  auto parsed = parseBoundOptions(
      {"--size", "160x120", "--threshold", "2", "--max-pixels", "0.25%", "--ignore-aa"},
      {"--size"});
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_EQ(parsed->options.threshold, 2);
  EXPECT_EQ(parsed->options.max_pixels->toString(), "0.25%");
  EXPECT_TRUE(parsed->options.ignore_aa);
  EXPECT_EQ(parsed->bounds_text, "--threshold 2 --max-pixels 0.25% --ignore-aa");
  EXPECT_EQ(parsed->text.at("--size"), "160x120");
  auto none = parseBoundOptions({});
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->options.exact());
  EXPECT_EQ(none->bounds_text, "");
}

TEST(ParseBoundOptions, NumbersAsTheCommandLineReadsThem) {
  EXPECT_EQ(parseBoundOptions({"--max-delta", "0x10"})->options.max_delta, 16);
  EXPECT_EQ(parseBoundOptions({"--mean-delta", "1e1"})->options.mean_delta, 10.0);
  EXPECT_EQ(parseBoundOptions({"--metric", "yiq", "--threshold", "0.05"})->options.yiq_threshold,
            0.05);
  EXPECT_EQ(parseBoundOptions({"--metric", "ssim", "--min-ssim", "0.995"})->options.min_ssim,
            0.995);
}

TEST(ParseBoundOptions, ErrorsWordedAsOnTheCommandLine) {
  EXPECT_EQ(errorOf({"--treshold", "2"}), "unknown option --treshold (did you mean --threshold?)");
  EXPECT_EQ(errorOf({"--threshold"}), "--threshold: 1 required FLOAT missing");
  EXPECT_EQ(errorOf({"--max-delta"}), "--max-delta: 1 required INT:INT in [0 - 255] missing");
  EXPECT_EQ(errorOf({"--size"}), "--size: 1 required TEXT missing");
  EXPECT_EQ(errorOf({"--max-delta", "300"}), "--max-delta: Value 300 not in range 0 to 255");
  EXPECT_EQ(errorOf({"--mean-delta", "abc"}),
            "--mean-delta: Value abc not in range 0.000000 to 255.000000");
  EXPECT_EQ(errorOf({"--threshold", "2", "--threshold", "3"}),
            "--threshold: At Most 1 required but received 2");
  EXPECT_EQ(errorOf({"--name", "a", "--name", "b"}), "--name: At Most 1 required but received 2");
  EXPECT_EQ(errorOf({"--threshold", "abc"}), "Could not convert: --threshold = abc");
  EXPECT_EQ(errorOf({"foo"}), "The following argument was not expected: foo");
  EXPECT_EQ(errorOf({"foo", "bar"}), "The following arguments were not expected: bar foo");
  EXPECT_EQ(errorOf({"--metric", "yiq", "--threshold", "2"}),
            "--threshold 2: under --metric yiq the threshold is a YIQ colour distance from 0 to 1 "
            "(pixelmatch's threshold; default 0.1)");
  EXPECT_EQ(errorOf({"--metric", "sim"}),
            "--metric: unknown metric \"sim\" (did you mean ssim?); expected delta, yiq or ssim");
  EXPECT_EQ(errorOf({"--min-ssim", "0.9"}),
            "--min-ssim: bounds the mean SSIM, which only --metric ssim computes (add --metric "
            "ssim)");
}

TEST(CompareOptions, ChecksTheBoundsAgainstEachOther) {
  BoundArguments args;
  args.threshold = 2.5;
  EXPECT_EQ(compareOptions(args).error().message,
            "--threshold 2.5: under --metric delta the threshold is a whole channel delta from 0 "
            "to 255");
  args.threshold = 2;
  args.max_pixels = "0.5%";
  auto options = compareOptions(args);
  ASSERT_TRUE(options.ok()) << options.error().message;
  EXPECT_EQ(options->threshold, 2);
  EXPECT_EQ(options->max_pixels->toString(), "0.5%");
}

}  // namespace
}  // namespace dqanim::image
