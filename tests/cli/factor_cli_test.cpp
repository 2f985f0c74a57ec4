// Runs the built `dqanim factor` binary: exit codes, stdout/stderr separation, messages.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/run_cli.hpp"

namespace {

using dqanim::test::CliRun;

/// Runs `dqanim factor ARGS` with `stdin_text` on stdin.
CliRun runFactor(std::vector<std::string> args, const std::string& stdin_text = "") {
  args.insert(args.begin(), "factor");
  return dqanim::test::runCli(args, {.stdin_text = stdin_text});
}

const std::string kExample = std::string(DQANIM_POLYNOMIAL_TEST_DATA) + "/example_6_24.json";

TEST(FactorCli, Example624JsonHasTheFixedKeysAndBothFactorizations) {
  const CliRun r = runFactor({kExample});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["degree"], 2);
  ASSERT_EQ(j["monic"].size(), 3u);
  ASSERT_EQ(j["norm_polynomial"].size(), 5u);
  const std::vector<double> norm = {6, -4, 5, -2, 1};
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_NEAR(j["norm_polynomial"][i].get<double>(), norm[i], 1e-14);
  ASSERT_EQ(j["quadratic_factors"].size(), 2u);
  EXPECT_NEAR(j["quadratic_factors"][0][0].get<double>(), 2.0, 1e-14);
  EXPECT_NEAR(j["quadratic_factors"][1][1].get<double>(), -2.0, 1e-14);
  EXPECT_EQ(j["generic"], true);
  ASSERT_EQ(j["factorizations"].size(), 2u);
  EXPECT_EQ(j["factorizations"][0]["order"], nlohmann::json::array({0, 1}));
  EXPECT_EQ(j["factorizations"][1]["order"], nlohmann::json::array({1, 0}));
  // K_1 = (1 − ε) j + (1 + ε) k.
  const std::vector<double> k1 = {0, 0, 1, 1, 0, 0, -1, 1};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(j["factorizations"][1]["factors"][0][i].get<double>(), k1[i], 1e-14);
  }
  EXPECT_LT(j["factorizations"][0]["backward_error"].get<double>(), 1e-15);
  EXPECT_TRUE(j["warnings"].is_array());
  EXPECT_EQ(j["factorizations"][0]["conditioning"].size(), 2u);
  // Deterministic: the same input gives the same bytes.
  EXPECT_EQ(runFactor({kExample}).out, r.out);
}

TEST(FactorCli, TextFormatWritesTheThesisNotationWithFractions) {
  const CliRun r = runFactor({kExample, "--format", "text"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("norm polynomial: t^4 - 2 t^3 + 5 t^2 - 4 t + 6"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("M0 = t^2 + 2, M1 = t^2 - 2 t + 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("H1 = 1 + (-3/7 + 19/49ε)i + (8/7 - 46/49ε)j + (5/7 + 85/49ε)k"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("H2 = (-4/7 + 30/49ε)i + (-1/7 - 3/49ε)j + (9/7 + 13/49ε)k"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("H1 = (1 - ε)j + (1 + ε)k"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("H2 = 1 + (-1 + ε)i + (1 + ε)k"), std::string::npos) << r.out;
}

TEST(FactorCli, OrderAndLimitSelectFactorizations) {
  CliRun r = runFactor({kExample, "--order", "1,0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["factorizations"].size(), 1u);
  EXPECT_EQ(j["factorizations"][0]["order"], nlohmann::json::array({1, 0}));
  r = runFactor({kExample, "--limit", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["factorizations"].size(), 1u);
  EXPECT_EQ(j["factorizations"][0]["order"], nlohmann::json::array({0, 1}));
  r = runFactor({kExample, "--order", "0,0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("--order: the order uses quadratic factor 0 more often"), std::string::npos)
      << r.err;
}

TEST(FactorCli, FactorsFromStdinWithExactFractionStrings) {
  // The corrected H_1, H_2 of Example 6.24 as exact strings; their product is the example.
  const std::string input = R"({"factors": [
      [1, "-3/7", "8/7", "5/7", 0, "19/49", "-46/49", "85/49"],
      [0, "-4/7", "-1/7", "9/7", 0, "30/49", "-3/49", "13/49"]]})";
  const CliRun r = runFactor({"-"}, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const std::vector<double> a1 = {-1, 1, -1, -2, 0, -1, 1, -2};
  for (std::size_t i = 0; i < 8; ++i) EXPECT_NEAR(j["monic"][1][i].get<double>(), a1[i], 1e-15);
}

TEST(FactorCli, MalformedInputNamesTheJsonLocation) {
  CliRun r = runFactor(
      {"-"}, R"({"coefficients": [[1,0,0,0,0,0,0,0], [1,0,0,0,0,0,0,0], [1,0,0,0,0,true,0,0]]})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "dqanim factor: <stdin>: /coefficients/2/5: expected a number or a string like "
            "\"-3/7\", got a boolean\n");
  r = runFactor({"-"}, R"({"coefficients": [[1,0,0,0,0,0,0]]})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/coefficients/0: expected an array of 8 numbers"), std::string::npos);
  r = runFactor({"-"}, R"({"coefficients": [[1,0,0,0,0,"1/0",0,0]]})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/coefficients/0/5: \"1/0\" divides by zero"), std::string::npos) << r.err;
  r = runFactor({"-"}, R"({"coefficents": []})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/coefficents: unknown key \"coefficents\"; did you mean \"coefficients\"?"),
            std::string::npos)
      << r.err;
  r = runFactor({"-"}, "{\"coefficients\": [");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "dqanim factor: <stdin>:1:19: syntax error: unexpected end of input; expected '[', "
            "'{', or a literal (in /coefficients/0)\n");
  r = runFactor({"-"}, R"({"factors": [[1,0,0,0,0,0,0,0]], "factors": []})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "dqanim factor: <stdin>: /factors: duplicate key 'factors'\n");
  r = runFactor({"/nonexistent/p.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "dqanim factor: /nonexistent/p.json: cannot open: No such file or directory\n");
}

TEST(FactorCli, OffTheStudyQuadricExits2AndPrintsTheDualPart) {
  const CliRun r = runFactor(
      {"-"},
      R"({"coefficients": [[-1,1,0,2,-1.5,0,-1,-1], [-1,1,-1,-2,0,-1,1,-2], [1,0,0,0,0,0,0,0]]})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("not a motion polynomial"), std::string::npos) << r.err;
  // C_0 changes by 0.5 (its scalar part), so D_k = Σ_{i+j=k} 2⟨B_i, C_j⟩ changes by 2⟨B_k, 0.5⟩:
  // −1, −1, +1 for the scalar parts −1, −1, 1 of B_0, B_1, B_2.
  EXPECT_NE(r.err.find("dual part of the norm polynomial (ascending): [-1, -1, 1, 0, 0]"),
            std::string::npos)
      << r.err;
}

TEST(FactorCli, NotGenericExits3AndNamesTheRealFactor) {
  // P = (t² + 1)(t − j): the primal part has the real factor t² + 1.
  const CliRun r = runFactor(
      {"-"},
      R"({"coefficients": [[0,0,-1,0,0,0,0,0], [1,0,0,0,0,0,0,0], [0,0,-1,0,0,0,0,0], [1,0,0,0,0,0,0,0]]})");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("not generic"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the primal part has the real factor t^2 + 1"), std::string::npos) << r.err;
}

TEST(FactorCli, HelpTeachesFormatKeysAndExitCodes) {
  const CliRun r = runFactor({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* needle : {"\"coefficients\"", "\"factors\"", "-3/7", "quadratic_factors",
                             "backward_error", "Exit codes: 0", "2 unusable input", "3 a motion"}) {
    EXPECT_NE(r.out.find(needle), std::string::npos) << needle;
  }
}

}  // namespace
