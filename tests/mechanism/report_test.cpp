// The factorization and design jobs through the library (factor_report.hpp, design_report.hpp):
// the same bytes as the `dqanim factor` and `dqanim design` outputs, which are these calls, and
// the kinds of the errors the commands turn into exit codes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dqanim/common/read_file.hpp"
#include "dqanim/mechanism/design_report.hpp"
#include "dqanim/mechanism/factor_report.hpp"
#include "support/run_cli.hpp"

namespace dqanim::mechanism {
namespace {

const std::string kData = DQANIM_POLYNOMIAL_TEST_DATA;

std::string readText(const std::string& path) {
  const Result<std::string> text = readFileBounded(path, kMaxFactorInputBytes, "a JSON file");
  EXPECT_TRUE(text) << path;
  return text ? *text : std::string();
}

FactorOutcome factorFile(const std::string& path, const FactorOptions& options = {}) {
  const Result<FactorInput> input = parseFactorInput(readText(path), path);
  if (!input) return {input.error()};
  return factorMotionPolynomial(*input, options);
}

Result<DesignReport> designFile(const std::string& path, const DesignOptions& options = {}) {
  const Result<DesignInput> input = parseDesignInput(readText(path), path);
  if (!input) return input.error();
  return designMotion(*input, options);
}

TEST(FactorReport, IsWhatDqanimFactorPrints) {
  const std::string file = kData + "/example_6_24.json";
  for (const bool exact : {false, true}) {
    const Result<FactorReport> report = factorFile(file, {.exact = exact}).report;
    ASSERT_TRUE(report) << report.error().message;
    std::vector<std::string> args = {"factor", file};
    if (exact) args.push_back("--exact");
    EXPECT_EQ(formatFactorJson(*report), test::runCli(args).out) << "exact " << exact;
    args.insert(args.end(), {"--format", "text"});
    EXPECT_EQ(formatFactorText(*report), test::runCli(args).out) << "exact " << exact;
  }
}

TEST(FactorReport, OneOrderAndALimit) {
  const std::string file = kData + "/example_6_24.json";
  const Result<FactorReport> one = factorFile(file, {.order = {1, 0}}).report;
  ASSERT_TRUE(one) << one.error().message;
  ASSERT_EQ(one->factorizations.size(), 1u);
  EXPECT_EQ(one->factorizations[0].order, (std::vector<int>{1, 0}));
  EXPECT_EQ(one->ordering_count, 2u);
  const Result<FactorReport> first = factorFile(file, {.limit = 1}).report;
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_EQ(first->factorizations.size(), 1u);
}

TEST(FactorReport, ErrorsSayWhoseFaultTheyAre) {
  const std::string corpus = std::string(DQANIM_SOURCE_DIR) + "/tests/bad_inputs/factor/";
  const FactorOutcome real_factor = factorFile(corpus + "real_factor.json");
  ASSERT_FALSE(real_factor.report);
  EXPECT_TRUE(real_factor.not_generic);
  const FactorOutcome off_quadric = factorFile(corpus + "off_study_quadric.json");
  ASSERT_FALSE(off_quadric.report);
  EXPECT_FALSE(off_quadric.not_generic);
  EXPECT_EQ(off_quadric.report.error().kind, ErrorKind::kBadInput);
  const FactorOutcome bad_order = factorFile(kData + "/example_6_24.json", {.order = {0}});
  ASSERT_FALSE(bad_order.report);
  EXPECT_EQ(bad_order.report.error().kind, ErrorKind::kBadInput);
  EXPECT_EQ(bad_order.report.error().message.rfind("--order: ", 0), 0u)
      << bad_order.report.error().message;
}

TEST(DesignReport, IsWhatDqanimDesignPrints) {
  for (const char* name : {"design_three_poses.json", "design_four_rational_poses.json"}) {
    const std::string file = kData + "/" + name;
    for (const bool exact : {false, true}) {
      const Result<DesignReport> report = designFile(file, {.exact = exact});
      ASSERT_TRUE(report) << report.error().message;
      EXPECT_EQ(report->exact.has_value(), exact);
      std::vector<std::string> args = {"design", file};
      if (exact) args.push_back("--exact");
      EXPECT_EQ(formatDesignJson(*report), test::runCli(args).out) << name << " exact " << exact;
      args.insert(args.end(), {"--format", "text"});
      EXPECT_EQ(formatDesignText(*report), test::runCli(args).out) << name << " exact " << exact;
    }
  }
}

TEST(DesignReport, TheTextWritesEveryLinearFactor) {
  // Issue 26: degree 2 was "C2 (t - H1)...(t - H2)".
  for (const auto& [name, product] :
       {std::pair{"design_three_poses.json", "= C2 (t - H1)(t - H2) in "},
        std::pair{"design_four_rational_poses.json", "= C3 (t - H1)(t - H2)(t - H3) in "}}) {
    const Result<DesignReport> report = designFile(kData + "/" + name);
    ASSERT_TRUE(report) << report.error().message;
    const std::string text = formatDesignText(*report);
    EXPECT_NE(text.find(product), std::string::npos) << name << "\n" << text;
    EXPECT_EQ(text.find("..."), std::string::npos) << name << "\n" << text;
  }
}

TEST(DesignReport, AnInexactInputIsNoError) {
  // A turn of 30° has no rational quaternion.
  const std::string text = R"({"poses": [
      {"translation": [0, 0, 0]},
      {"translation": [1, 0, 0.5], "rotation": {"axis": [0, 0, 1], "angle_deg": 30}},
      {"translation": [1, 1, 1], "rotation": {"axis": [1, 0, 0], "angle_deg": 180}}]})";
  const Result<DesignInput> input = parseDesignInput(text, "-");
  ASSERT_TRUE(input) << input.error().message;
  EXPECT_EQ(input->name, "<stdin>");
  EXPECT_FALSE(input->exact);
  EXPECT_EQ(input->inexact_reason.rfind("/poses/1/rotation: a turn of 30", 0), 0u)
      << input->inexact_reason;
  const Result<DesignReport> report = designMotion(*input, {.exact = true});
  ASSERT_TRUE(report) << report.error().message;
  ASSERT_TRUE(report->exact);
  EXPECT_FALSE(report->exact->exact);
  EXPECT_EQ(exactFallbackMessage(*report->exact),
            input->inexact_reason + ": falling back to floating point");
}

}  // namespace
}  // namespace dqanim::mechanism
