// Runs the built `dqanim factor` binary: exit codes, stdout/stderr separation, messages.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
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

const std::string kExample624 =
    R"({"coefficients": [[-1,1,0,2,-2,0,-1,-1], [-1,1,-1,-2,0,-1,1,-2], [1,0,0,0,0,0,0,0]]})";

/// Example 6.24 with every number followed by `exponent` ("e300": each multiplied by 1e300).
std::string example624Times(const std::string& exponent) {
  std::string out;
  for (std::size_t i = 0; i < kExample624.size(); ++i) {
    out += kExample624[i];
    const bool digit = std::isdigit(static_cast<unsigned char>(kExample624[i]));
    if (digit && !std::isdigit(static_cast<unsigned char>(kExample624[i + 1]))) out += exponent;
  }
  return out;
}

// Was: "dqanim::normPolynomialQuadraticFactors(): odd root count" (abort): t² + 1e310 overflows.
TEST(FactorCli, RegressionTPlus1e155iIsFactoredAsARotationAboutI) {
  const CliRun r =
      runFactor({"-"}, R"({"coefficients": [[0,1e155,0,0,0,0,0,0],[1,0,0,0,0,0,0,0]]})");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["factorizations"][0]["factors"][0],
            nlohmann::json::array({0.0, -1e155, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}));
  // The norm polynomial is reported in u = t / 2^515 (t² + 1e310 is beyond double).
  EXPECT_EQ(j["parameter_scale"].get<double>(), std::ldexp(1.0, 515));
  EXPECT_EQ(j["norm_polynomial"].size(), 3u);
  EXPECT_NE(runFactor({kExample}).out.find("\"parameter_scale\": 1.0,"), std::string::npos)
      << "ordinary inputs keep parameter_scale 1";
}

// Was: × 1e300 exited 3 ("the real factor t") and × 1e-300 exited 2 ("a zero primal part").
TEST(FactorCli, RegressionExample624TimesHugeOrTinyConstantsGivesTheSameFactorizations) {
  const nlohmann::json expected = nlohmann::json::parse(runFactor({"-"}, kExample624).out);
  for (const std::string exponent : {"e300", "e-300", "e150"}) {
    const CliRun r = runFactor({"-"}, example624Times(exponent));
    ASSERT_EQ(r.exit_code, 0) << exponent << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["factorizations"].size(), 2u) << exponent;
    for (std::size_t k = 0; k < 2; ++k) {
      for (std::size_t i = 0; i < 2; ++i) {
        for (std::size_t c = 0; c < 8; ++c) {
          EXPECT_NEAR(j["factorizations"][k]["factors"][i][c].get<double>(),
                      expected["factorizations"][k]["factors"][i][c].get<double>(), 1e-14)
              << exponent;
        }
      }
    }
  }
}

// Was: the zero leading coefficient was dropped here but aborted a scene (now one function).
TEST(FactorCli, RegressionZeroLeadingCoefficientsAreDroppedLikeInScenes) {
  const CliRun r = runFactor(
      {"-"}, R"({"coefficients": [[-1,1,0,2,-2,0,-1,-1], [-1,1,-1,-2,0,-1,1,-2], [1,0,0,0,0,0,0,0],
                               [0,0,0,0,0,0,0,0]]})");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, runFactor({"-"}, kExample624).out);
}

TEST(FactorCli, HelpTeachesFormatKeysAndExitCodes) {
  const CliRun r = runFactor({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* needle : {"\"coefficients\"", "\"factors\"", "-3/7", "quadratic_factors",
                             "backward_error", "Exit codes: 0", "2 unusable input", "3 a motion"}) {
    EXPECT_NE(r.out.find(needle), std::string::npos) << needle;
  }
}

TEST(FactorCli, ExactGivesExample624InFractionsAgreeingWithTheFloatingResult) {
  const CliRun r = runFactor({kExample, "--exact"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& e = j["exact"];
  ASSERT_EQ(e["split"], true) << e.dump();
  EXPECT_EQ(e["norm_polynomial"], nlohmann::json::array({"6", "-4", "5", "-2", "1"}));
  EXPECT_EQ(e["quadratic_factors"], nlohmann::json::parse(R"([["2", "0"], ["3", "-2"]])"));
  ASSERT_EQ(e["factorizations"].size(), 2u);
  // The corrected H_2 of docs/motion-polynomials.md.
  EXPECT_EQ(e["factorizations"][0]["factors"][1],
            nlohmann::json::array({"0", "-4/7", "-1/7", "9/7", "0", "30/49", "-3/49", "13/49"}));
  // Every exact number agrees with the floating one (1e-12).
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(e["factorizations"][k]["order"], j["factorizations"][k]["order"]);
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t c = 0; c < 8; ++c) {
        const std::string q = e["factorizations"][k]["factors"][i][c].get<std::string>();
        const std::size_t slash = q.find('/');
        const double exact = slash == std::string::npos
                                 ? std::stod(q)
                                 : std::stod(q.substr(0, slash)) / std::stod(q.substr(slash + 1));
        EXPECT_NEAR(exact, j["factorizations"][k]["factors"][i][c].get<double>(), 1e-12);
      }
    }
  }
  // The floating keys are unchanged by --exact.
  nlohmann::json without = j;
  without.erase("exact");
  EXPECT_EQ(without, nlohmann::json::parse(runFactor({kExample}).out));
}

TEST(FactorCli, ExactTextPrintsFractions) {
  const CliRun r = runFactor({kExample, "--exact", "--format", "text"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string needle :
       {"exact rational arithmetic", "norm polynomial: t^4 - 2 t^3 + 5 t^2 - 4 t + 6",
        "M0 = t^2 + 2, M1 = t^2 - 2 t + 3",
        "H2 = (-4/7 + 30/49ε)i + (-1/7 - 3/49ε)j + (9/7 + 13/49ε)k"}) {
    EXPECT_NE(r.out.find(needle), std::string::npos) << needle << "\n" << r.out;
  }
}

TEST(FactorCli, ExactFactorsOfFractionsAndDecimalsAreRecoveredAsWritten) {
  // H_1 with a decimal and a JSON decimal (0.5 = 1/2, 0.25 = 1/4), H_2 with fractions.
  const CliRun r = runFactor(
      {"-", "--exact"},
      R"({"factors": [[0.5, "-3/7", "0.25", 1, 0, 0, 0, 0], [0, "-4/7", "-1/7", "9/7", 0, "30/49", "-3/49", "13/49"]]})");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json e = nlohmann::json::parse(r.out)["exact"];
  ASSERT_EQ(e["split"], true) << e.dump();
  bool found = false;
  for (const auto& f : e["factorizations"]) {
    if (f["order"] == nlohmann::json::array({1, 0}) ||
        f["order"] == nlohmann::json::array({0, 1})) {
      found = found || f["factors"][0] ==
                           nlohmann::json::array({"1/2", "-3/7", "1/4", "1", "0", "0", "0", "0"});
    }
  }
  EXPECT_TRUE(found) << e.dump();
}

TEST(FactorCli, ExactFallsBackWhenTheNormPolynomialDoesNotSplitOverQ) {
  // P = t² + i t + 2j: PP* = t⁴ + t² + 4 = (t² + √3 t + 2)(t² − √3 t + 2).
  const std::string input =
      R"({"coefficients": [[0,0,2,0,0,0,0,0], [0,1,0,0,0,0,0,0], [1,0,0,0,0,0,0,0]]})";
  const CliRun r = runFactor({"-", "--exact"}, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err,
            "dqanim factor: <stdin>: the norm polynomial does not split into quadratics over ℚ: "
            "falling back to floating point\n");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["exact"]["split"], false);
  EXPECT_EQ(j["exact"]["message"],
            "the norm polynomial does not split into quadratics over ℚ: falling back to floating "
            "point");
  EXPECT_EQ(j["factorizations"].size(), 2u);
  const CliRun text = runFactor({"-", "--exact", "--format", "text"}, input);
  EXPECT_EQ(text.out.rfind("exact: the norm polynomial does not split", 0), 0u) << text.out;
}

TEST(FactorCli, UrdfThatIsTheInputIsRefused) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("dqanim-factor-urdf-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path input = dir / "p.json";
  std::filesystem::copy_file(kExample, input);
  const CliRun r = runFactor({input.string(), "--urdf", input.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is the input file"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

TEST(FactorCli, UrdfThatCannotBeWrittenExits1AndWritesNoOutput) {
  const CliRun r = runFactor({kExample, "--order", "0,1", "--urdf", "/nonexistent-dir/l.urdf"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("dqanim factor: --urdf: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/nonexistent-dir/l.urdf"), std::string::npos) << r.err;
}

}  // namespace
