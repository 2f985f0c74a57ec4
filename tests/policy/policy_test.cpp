#include "dqanim/policy/policy.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace dqanim::policy {
namespace {

namespace fs = std::filesystem;

const std::string kHint = " (docs/robustness.md, \"Resource policy\")";

/// A file in a fresh temporary directory, removed with it.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text) {
    std::string dir = (fs::temp_directory_path() / "dqanim_policy_XXXXXX").string();
    dir_ = mkdtemp(dir.data());
    path_ = dir_ / name;
    std::ofstream(path_) << text;
  }
  ~TempFile() { fs::remove_all(dir_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path dir_, path_;
};

TEST(Policy, EveryLimitIsAtItsDefaultAndNamedOnce) {
  const Policy p;
  for (std::size_t i = 0; i < kLimitCount; ++i) {
    EXPECT_EQ(kLimits[i].limit, static_cast<Limit>(i)) << kLimits[i].name;
    EXPECT_EQ(p.get(kLimits[i].limit), kLimits[i].default_value) << kLimits[i].name;
    EXPECT_EQ(limitNamed(kLimits[i].name), kLimits[i].limit);
    EXPECT_FALSE(kLimits[i].reason.empty()) << kLimits[i].name;
  }
  EXPECT_EQ(limitNames().size(), kLimitCount);
  EXPECT_FALSE(limitNamed("image_pixel").has_value());
}

TEST(Policy, EachLimitAcceptsItsValueAndRefusesOneMore) {
  const Policy p;
  for (const LimitInfo& info : kLimits) {
    EXPECT_TRUE(p.check(info.limit, info.default_value, "x").ok()) << info.name;
    const Result<void> over = p.check(info.limit, info.default_value + 1, "x");
    ASSERT_FALSE(over.ok()) << info.name;
    EXPECT_EQ(over.error().kind, ErrorKind::kBadInput);
    EXPECT_NE(over.error().message.find("above the limit of " + std::to_string(info.default_value) +
                                        " (" + std::string(info.name) + ")"),
              std::string::npos)
        << over.error().message;
  }
}

TEST(Policy, TheDefaultsAreTheDocumentedNumbers) {
  EXPECT_EQ(defaultLimit(Limit::kImagePixels), 268'435'456u);
  EXPECT_EQ(defaultLimit(Limit::kDrawsPerFrame), 1'000'000u);
  EXPECT_EQ(defaultLimit(Limit::kTrailPoints), 3'000'000u);
  EXPECT_EQ(defaultLimit(Limit::kPoses), 100'000'000u);
  EXPECT_EQ(defaultLimit(Limit::kMeshFileBytes), 1'073'741'824u);
  EXPECT_EQ(defaultLimit(Limit::kMeshElements), 50'000'000u);
  EXPECT_EQ(defaultLimit(Limit::kPngPixels), 268'435'456u);
  EXPECT_EQ(defaultLimit(Limit::kDiffBytes), 2'147'483'648u);
  EXPECT_EQ(defaultLimit(Limit::kPolynomialDegree), 64u);
  EXPECT_EQ(defaultLimit(Limit::kFactorsComputed), 350'000u);
  EXPECT_EQ(defaultLimit(Limit::kTrajectoryFileBytes), 1'073'741'824u);
  EXPECT_EQ(defaultLimit(Limit::kTrajectoryRows), 5'000'000u);
  EXPECT_EQ(defaultLimit(Limit::kGltfBytes), 1'073'741'824u);
  EXPECT_EQ(defaultLimit(Limit::kGltfJsonBytes), 134'217'728u);
  EXPECT_EQ(defaultLimit(Limit::kGltfMeshElements), 10'000'000u);
  EXPECT_EQ(defaultLimit(Limit::kSplineKeys), 100'000u);
  EXPECT_EQ(defaultLimit(Limit::kExportKeys), 10'000'000u);
}

TEST(Policy, TheMessageNamesValueLimitAndHowToRaiseIt) {
  const Policy p;
  EXPECT_EQ(
      p.check(Limit::kPoses, 10'000'000'000u, "1000000 frames × 10000 bodies").error().message,
      "1000000 frames × 10000 bodies is 10000000000 poses (frames × bodies), above the limit "
      "of 100000000 (poses); raise it with DQANIM_POLICY or DQANIM_LIMIT_POSES" +
          kHint);
  EXPECT_EQ(p.check(Limit::kPoses, UINT64_MAX, "x").error().message.substr(0, 19),
            "x is more than 2^64");
}

TEST(Policy, SetRaisesAndLowers) {
  Policy p;
  p.set(Limit::kPoses, 10).set(Limit::kImagePixels, std::uint64_t{1} << 40);
  EXPECT_TRUE(p.check(Limit::kPoses, 10, "x").ok());
  EXPECT_FALSE(p.check(Limit::kPoses, 11, "x").ok());
  EXPECT_TRUE(p.check(Limit::kImagePixels, std::uint64_t{1} << 40, "x").ok());
  p.set(Limit::kPoses, 0);
  EXPECT_FALSE(p.check(Limit::kPoses, 1, "x").ok());
  EXPECT_NE(p, Policy{});
}

TEST(Policy, SaturatingProduct) {
  EXPECT_EQ(saturatingProduct(10'000, 1'000'000), 10'000'000'000u);
  EXPECT_EQ(saturatingProduct(0, UINT64_MAX), 0u);
  EXPECT_EQ(saturatingProduct(std::uint64_t{1} << 32, std::uint64_t{1} << 32), UINT64_MAX);
}

TEST(ParseLimitValue, IntegersAndExponentForm) {
  EXPECT_EQ(*parseLimitValue("268435456"), 268'435'456u);
  EXPECT_EQ(*parseLimitValue("2e9"), 2'000'000'000u);
  EXPECT_EQ(*parseLimitValue("2.5e8"), 250'000'000u);
  EXPECT_EQ(*parseLimitValue("0"), 0u);
  EXPECT_EQ(*parseLimitValue("9223372036854775808"), std::uint64_t{1} << 63);
  EXPECT_EQ(parseLimitValue("9223372036854775809").error().message,
            "9223372036854775809 is above 2^63");
  EXPECT_EQ(parseLimitValue("1e30").error().message, "1e30 is above 2^63");
  EXPECT_EQ(parseLimitValue("-1").error().message, "expected a whole number ≥ 0, got -1");
  EXPECT_EQ(parseLimitValue("2.5").error().message, "expected a whole number ≥ 0, got 2.5");
  EXPECT_EQ(parseLimitValue("lots").error().message, "expected a whole number ≥ 0, got \"lots\"");
  EXPECT_EQ(parseLimitValue("").error().message, "expected a whole number ≥ 0, got \"\"");
  EXPECT_EQ(parseLimitValue(" 5").error().message, "expected a whole number ≥ 0, got \" 5\"");
  EXPECT_EQ(parseLimitValue("nan").error().message, "expected a whole number ≥ 0, got \"nan\"");
}

TEST(PolicyFile, AGoodFileSetsItsLimitsAndKeepsTheOthers) {
  const auto p = parsePolicyFile(
      R"({"limits": {"image_pixels": 2e9, "poses": 10, "diff_bytes": 4294967296}})", "p.json");
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->get(Limit::kImagePixels), 2'000'000'000u);
  EXPECT_EQ(p->get(Limit::kPoses), 10u);
  EXPECT_EQ(p->get(Limit::kDiffBytes), 4'294'967'296u);
  EXPECT_EQ(p->get(Limit::kPngPixels), defaultLimit(Limit::kPngPixels));
  EXPECT_EQ(*parsePolicyFile("{}", "p.json"), Policy{});
  EXPECT_EQ(*parsePolicyFile(R"({"limits": {}})", "p.json"), Policy{});
}

TEST(PolicyFile, AnUnknownLimitIsRefusedWithASuggestion) {
  EXPECT_EQ(parsePolicyFile(R"({"limits": {"image_pixel": 1}})", "p.json").error().message,
            "p.json: /limits/image_pixel: unknown limit 'image_pixel' — did you mean "
            "'image_pixels'?");
  EXPECT_EQ(parsePolicyFile(R"({"limits": {"zzz": 1}})", "p.json").error().message,
            "p.json: /limits/zzz: unknown limit 'zzz' (the limits are listed in "
            "docs/robustness.md, \"Resource policy\")");
  EXPECT_EQ(parsePolicyFile(R"({"limit": {}})", "p.json").error().message,
            "p.json: /limit: unknown key 'limit' (a policy file has only \"limits\")");
}

TEST(PolicyFile, BadValuesAndShapesNameTheKey) {
  EXPECT_EQ(parsePolicyFile(R"({"limits": {"poses": -1}})", "p.json").error().message,
            "p.json: /limits/poses: expected a whole number ≥ 0, got -1");
  EXPECT_EQ(parsePolicyFile(R"({"limits": {"poses": "many"}})", "p.json").error().message,
            "p.json: /limits/poses: expected a whole number ≥ 0, got \"many\"");
  EXPECT_EQ(parsePolicyFile(R"({"limits": {"poses": 1.5}})", "p.json").error().message,
            "p.json: /limits/poses: expected a whole number ≥ 0, got 1.5");
  EXPECT_EQ(parsePolicyFile(R"({"limits": {"poses": 1e300}})", "p.json").error().message,
            "p.json: /limits/poses: 1e+300 is above 2^63");
  EXPECT_EQ(parsePolicyFile(R"({"limits": [1]})", "p.json").error().message,
            "p.json: /limits: expected an object of limits, got [1]");
  EXPECT_EQ(parsePolicyFile("[]", "p.json").error().message,
            "p.json: expected an object {\"limits\": {…}}");
  EXPECT_EQ(parsePolicyFile(R"({"limits": {"poses": 1, "poses": 2}})", "p.json").error().message,
            "p.json: /limits/poses: duplicate key");
  const auto syntax = parsePolicyFile("{\"limits\": ", "p.json");
  ASSERT_FALSE(syntax.ok());
  EXPECT_EQ(syntax.error().message.rfind("p.json: not valid JSON: ", 0), 0u);
  EXPECT_EQ(syntax.error().kind, ErrorKind::kBadInput);
}

// The message formatted the bad value with dump(), which recurses: 10^5 nested arrays crashed
// every command (the command line reads the policy first). Now the value is described in a
// bounded way: its kind, or itself when it is a short array of scalars.
TEST(PolicyFile, RegressionDeeplyNestedValuesGetABoundedMessage) {
  constexpr std::size_t kDepth = 100000;
  const std::string nested = std::string(kDepth, '[') + std::string(kDepth, ']');
  EXPECT_EQ(parsePolicyFile(R"({"limits": )" + nested + "}", "p.json").error().message,
            "p.json: /limits: expected an object of limits, got an array of 1 element");
  EXPECT_EQ(parsePolicyFile(R"({"limits": {"poses": )" + nested + "}}", "p.json").error().message,
            "p.json: /limits/poses: expected a whole number ≥ 0, got an array of 1 element");
  EXPECT_EQ(parsePolicyFile(R"({"limits": {"poses": {"a": 1}}})", "p.json").error().message,
            "p.json: /limits/poses: expected a whole number ≥ 0, got an object");
  const std::string long_string = std::string(100, 'x');
  EXPECT_EQ(
      parsePolicyFile(R"({"limits": {"poses": ")" + long_string + R"("}})", "p.json")
          .error()
          .message,
      "p.json: /limits/poses: expected a whole number ≥ 0, got \"" + std::string(40, 'x') + "…\"");
}

TEST(PolicyFile, AMissingFileIsNamed) {
  const auto p = readPolicyFile("/nonexistent/policy.json");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().message, "/nonexistent/policy.json: cannot open: No such file or directory");
  EXPECT_EQ(p.error().kind, ErrorKind::kBadInput);
}

TEST(LoadPolicy, TheFileThenTheVariables) {
  const TempFile file("policy.json", R"({"limits": {"poses": 5, "png_pixels": 7}})");
  const auto p = loadPolicy({"HOME=/root", "DQANIM_POLICY=" + file.path().string(),
                             "DQANIM_LIMIT_POSES=1e3", "DQANIM_LIMIT_DIFF_BYTES=9"});
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->get(Limit::kPoses), 1000u);  // the variable wins over the file
  EXPECT_EQ(p->get(Limit::kPngPixels), 7u);
  EXPECT_EQ(p->get(Limit::kDiffBytes), 9u);
  EXPECT_EQ(*loadPolicy({}), Policy{});
  EXPECT_EQ(*loadPolicy({"DQANIM_POLICY="}), Policy{});  // set but empty: no file
}

TEST(LoadPolicy, ErrorsNameTheFileOrTheVariable) {
  EXPECT_EQ(loadPolicy({"DQANIM_LIMIT_IMAGE_PIXEL=5"}).error().message,
            "DQANIM_LIMIT_IMAGE_PIXEL: unknown limit 'image_pixel' — did you mean 'image_pixels'?");
  EXPECT_EQ(loadPolicy({"DQANIM_LIMIT_POSES=x"}).error().message,
            "DQANIM_LIMIT_POSES: expected a whole number ≥ 0, got \"x\"");
  EXPECT_EQ(loadPolicy({"DQANIM_POLICY=/nonexistent/p.json"}).error().message,
            "/nonexistent/p.json: cannot open: No such file or directory");
  const TempFile file("bad.json", R"({"limits": {"poses": true}})");
  EXPECT_EQ(loadPolicy({"DQANIM_POLICY=" + file.path().string()}).error().message,
            file.path().string() + ": /limits/poses: expected a whole number ≥ 0, got true");
}

TEST(Policy, TheDocumentationListsEveryLimit) {
  std::ifstream in(std::string(DQANIM_SOURCE_DIR) + "/docs/robustness.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  for (const LimitInfo& info : kLimits) {
    EXPECT_NE(doc.find("| `" + std::string(info.name) + "` |"), std::string::npos)
        << "docs/robustness.md has no row for " << info.name;
  }
}

}  // namespace
}  // namespace dqanim::policy
