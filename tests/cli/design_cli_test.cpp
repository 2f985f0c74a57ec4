// Runs the built `dqanim design` binary: the JSON and text outputs, refusals and exit codes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/run_cli.hpp"

namespace {

using dqanim::test::CliRun;

CliRun runDesign(std::vector<std::string> args, const std::string& stdin_text = "") {
  args.insert(args.begin(), "design");
  return dqanim::test::runCli(args, {.stdin_text = stdin_text});
}

const std::string kThreePoses =
    std::string(DQANIM_POLYNOMIAL_TEST_DATA) + "/design_three_poses.json";

/// Σ C_i t^i at a real t, or C_n at t = ∞ (null), as 8 numbers.
std::vector<double> evaluate(const nlohmann::json& polynomial, const nlohmann::json& t) {
  std::vector<double> v(8, 0.0);
  if (t.is_null()) {
    for (std::size_t c = 0; c < 8; ++c) v[c] = polynomial.back()[c].get<double>();
    return v;
  }
  double power = 1.0;
  for (const nlohmann::json& coefficient : polynomial) {
    for (std::size_t c = 0; c < 8; ++c) v[c] += coefficient[c].get<double>() * power;
    power *= t.get<double>();
  }
  return v;
}

TEST(DesignCli, JsonHasTheFixedKeysAndTheCurvePassesThroughThePoses) {
  const CliRun r = runDesign({kThreePoses});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["polynomial"].size(), 3u);
  EXPECT_EQ(j["parameters"], nlohmann::json::parse("[0, 1, null]"));
  ASSERT_EQ(j["factorizations"].size(), 2u);
  EXPECT_EQ(j["factorizations"][0]["order"], nlohmann::json::array({0, 1}));
  EXPECT_EQ(j["factorizations"][0]["factors"].size(), 2u);
  ASSERT_EQ(j["linkage"]["joint_axes"].size(), 4u);
  ASSERT_EQ(j["linkage"]["denavit_hartenberg"].size(), 4u);
  EXPECT_TRUE(j["linkage"]["joint_axes"][0].contains("moment"));
  // Pose 2 is 2i + ε(−1 + j − k), twice a unit pose: C(∞) = C_2 is a multiple of it.
  const std::vector<double> at_infinity = evaluate(j["polynomial"], j["parameters"][2]);
  const std::vector<double> pose2 = {0, 2, 0, 0, -1, 0, 1, -1};
  for (std::size_t c = 0; c < 8; ++c) {
    EXPECT_NEAR(at_infinity[c] / at_infinity[1], pose2[c] / 2.0, 1e-14) << c;
  }
  // Pose 0 is the identity: C(0) has no vector or dual part.
  const std::vector<double> at0 = evaluate(j["polynomial"], j["parameters"][0]);
  for (std::size_t c = 1; c < 8; ++c) EXPECT_NEAR(at0[c] / at0[0], 0.0, 1e-14) << c;
  // A Bennett linkage has no offsets.
  for (const nlohmann::json& row : j["linkage"]["denavit_hartenberg"]) {
    EXPECT_NEAR(row["d"].get<double>(), 0.0, 1e-12);
  }
  EXPECT_EQ(runDesign({kThreePoses}).out, r.out);
}

TEST(DesignCli, ThePolynomialIsTheInputOfFactor) {
  const CliRun r = runDesign({kThreePoses});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  nlohmann::json input;
  input["coefficients"] = j["polynomial"];
  input["parameters"] = j["parameters"];
  const CliRun f = dqanim::test::runCli({"factor"}, {.stdin_text = input.dump()});
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const nlohmann::json k = nlohmann::json::parse(f.out);
  EXPECT_EQ(k["factorizations"], j["factorizations"]);
}

// design | factor: the design document is factor's input as it stands (its "polynomial" and
// "parameters"), and gives the same factorizations with the same joint angles.
TEST(DesignCli, TheWholeOutputIsTheInputOfFactor) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{kThreePoses}, std::vector<std::string>{kThreePoses, "--exact"}}) {
    const CliRun r = runDesign(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const CliRun f = dqanim::test::runCli({"factor", "-"}, {.stdin_text = r.out});
    ASSERT_EQ(f.exit_code, 0) << f.err;
    const nlohmann::json k = nlohmann::json::parse(f.out);
    ASSERT_EQ(k["factorizations"].size(), j["factorizations"].size());
    for (std::size_t i = 0; i < j["factorizations"].size(); ++i) {
      EXPECT_EQ(k["factorizations"][i]["order"], j["factorizations"][i]["order"]);
      const nlohmann::json& ka = k["factorizations"][i]["joint_angles"];
      const nlohmann::json& ja = j["factorizations"][i]["joint_angles"];
      if (args.size() == 1) {
        EXPECT_EQ(ka, ja);  // the same polynomial, factored the same way
        continue;
      }
      // --exact: factor reads the exact curve ("exact"/"polynomial"), design's floating
      // factorizations are of its rounded one.
      ASSERT_EQ(ka.size(), ja.size());
      for (std::size_t p = 0; p < ka.size(); ++p) {
        for (std::size_t q = 0; q < ka[p].size(); ++q) {
          EXPECT_NEAR(ka[p][q].get<double>(), ja[p][q].get<double>(), 1e-12);
        }
      }
    }
  }
  // A key design does not write is still refused, named.
  const CliRun bad = dqanim::test::runCli(
      {"factor", "-"}, {.stdin_text = R"({"polynomial": [[1,0,0,0,0,0,0,0]], "polynomail": 1})"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("/polynomail: unknown key"), std::string::npos) << bad.err;
}

/// The Hamilton product of two quaternions [w, x, y, z].
std::vector<double> hamilton(const std::vector<double>& p, const std::vector<double>& q) {
  return {p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
          p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
          p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
          p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0]};
}

// Joint i turned by θ_i about its axis u_i = −h_i/|h_i| (the vector part of H_i's primal): the
// product of the rotations cos(θ_i/2) + sin(θ_i/2) u_i is the rotation of (t − H_1)(t − H_2) at
// each pose's parameter, up to sign — the angles place the links where the curve is.
TEST(DesignCli, JointAnglesTurnTheChainIntoThePosesRotations) {
  const CliRun r = runDesign({kThreePoses});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const nlohmann::json& f : j["factorizations"]) {
    ASSERT_EQ(f["joint_angles"].size(), j["parameters"].size());
    for (std::size_t k = 0; k < j["parameters"].size(); ++k) {
      const nlohmann::json& t = j["parameters"][k];
      std::vector<double> chain = {1, 0, 0, 0};    // Π rotations from the angles
      std::vector<double> product = {1, 0, 0, 0};  // Π primal(t − H_i), or 1 at t = ∞
      for (std::size_t i = 0; i < f["factors"].size(); ++i) {
        const nlohmann::json& h = f["factors"][i];
        const double hx = h[1], hy = h[2], hz = h[3];
        const double norm = std::sqrt(hx * hx + hy * hy + hz * hz);
        const double theta = f["joint_angles"][k][i].get<double>();
        EXPECT_GE(theta, 0.0);
        EXPECT_LT(theta, 2 * M_PI);
        const double c = std::cos(theta / 2), s = std::sin(theta / 2);
        chain = hamilton(chain, {c, -s * hx / norm, -s * hy / norm, -s * hz / norm});
        if (!t.is_null()) {
          product = hamilton(product, {t.get<double>() - h[0].get<double>(), -hx, -hy, -hz});
        }
      }
      const double length = std::sqrt(product[0] * product[0] + product[1] * product[1] +
                                      product[2] * product[2] + product[3] * product[3]);
      double plus = 0, minus = 0;
      for (int c = 0; c < 4; ++c) {
        plus = std::max(plus, std::abs(chain[c] - product[c] / length));
        minus = std::max(minus, std::abs(chain[c] + product[c] / length));
      }
      EXPECT_LT(std::min(plus, minus), 1e-12) << "pose " << k;
    }
  }
  const CliRun text = runDesign({kThreePoses, "--format", "text"});
  EXPECT_NE(text.out.find("joint angles at t = 0: θ1 = "), std::string::npos) << text.out;
}

TEST(DesignCli, TextFormatNamesTheLinkage) {
  const CliRun r = runDesign({kThreePoses, "--format", "text"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("parameters: t0 = 0, t1 = 1, t2 = ∞"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("factorization 2 of 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Bennett linkage"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Denavit-Hartenberg"), std::string::npos) << r.out;
}

TEST(DesignCli, RefusesEqualPosesWithExit2AndTheReason) {
  const CliRun r =
      runDesign({}, R"({"poses": [{"translation": [0, 0, 0]}, {"translation": [1, 0, 0]},
                        {"dual_quaternion": [-3, 0, 0, 0, 0, 0, 0, 0]}]})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("<stdin>: no motion through the poses: poses 0 and 2 are "
                       "equal"),
            std::string::npos)
      << r.err;
}

TEST(DesignCli, RefusesAPlaneInsideTheStudyQuadric) {
  const CliRun r = runDesign({}, R"({"poses": [
      {"rotation": {"axis": [1, 0, 0], "angle_deg": 10}},
      {"rotation": {"axis": [0, 1, 0], "angle_deg": 20}},
      {"rotation": {"axis": [0, 0, 1], "angle_deg": 30}}]})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lies inside the Study quadric"), std::string::npos) << r.err;
}

TEST(DesignCli, FourPosesGiveACubicAndA6RLinkage) {
  const CliRun r =
      runDesign({std::string(DQANIM_POLYNOMIAL_TEST_DATA) + "/design_four_poses.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["polynomial"].size(), 4u);
  ASSERT_EQ(j["parameters"].size(), 4u);
  EXPECT_TRUE(j["parameters"][2].is_null());
  EXPECT_TRUE(j["parameters"][3].is_number());
  EXPECT_EQ(j["factorizations"].size(), 6u);
  EXPECT_EQ(j["linkage"]["kind"], "6R");
  EXPECT_EQ(j["linkage"]["joint_axes"].size(), 6u);
  EXPECT_TRUE(j["free_parameter"].is_number());
  // Pose 0 is the identity: C(0) has no vector or dual part.
  const std::vector<double> at0 = evaluate(j["polynomial"], j["parameters"][0]);
  for (std::size_t c = 1; c < 8; ++c) EXPECT_NEAR(at0[c] / at0[0], 0.0, 1e-12) << c;
  // Pose 3 = 3 + j + ε(1 − 3j) at its parameter.
  const std::vector<double> at3 = evaluate(j["polynomial"], j["parameters"][3]);
  const std::vector<double> pose3 = {3, 0, 1, 0, 1, 0, -3, 0};
  for (std::size_t c = 0; c < 8; ++c) EXPECT_NEAR(at3[c] / at3[0], pose3[c] / 3.0, 1e-12) << c;
  // An explicit free parameter is used.
  const CliRun mu = runDesign({}, R"({"poses": [{"dual_quaternion": [1, 0, 0, 0, 0, 0, 0, 0]},
      {"dual_quaternion": [0, 0, 0, 1, 1, 0, 1, 0]}, {"dual_quaternion": [1, 2, 0, 0, -2, 1, 0, 0]},
      {"dual_quaternion": [3, 0, 1, 0, 1, 0, -3, 0]}], "free_parameter": 0.5})");
  ASSERT_EQ(mu.exit_code, 0) << mu.err;
  EXPECT_EQ(nlohmann::json::parse(mu.out)["free_parameter"], 0.5);
}

TEST(DesignCli, InputErrorsNameTheJsonPointer) {
  const CliRun wrong_key = runDesign({}, R"({"pose": []})");
  EXPECT_EQ(wrong_key.exit_code, 2);
  EXPECT_NE(wrong_key.err.find("poses"), std::string::npos) << wrong_key.err;
  const CliRun bad_rotation = runDesign({}, R"({"poses": [{"translation": [0, 0, 0]},
      {"rotation": {"axis": [0, 0, 0], "angle_deg": 3}}, {"translation": [1, 0, 0]}]})");
  EXPECT_EQ(bad_rotation.exit_code, 2);
  EXPECT_NE(bad_rotation.err.find("/poses/1/rotation/axis"), std::string::npos) << bad_rotation.err;
  const CliRun two = runDesign({}, R"({"poses": [{"translation": [0, 0, 0]}, {}]})");
  EXPECT_EQ(two.exit_code, 2);
  EXPECT_NE(two.err.find("/poses: expected 3 poses"), std::string::npos) << two.err;
  const CliRun params = runDesign({}, R"({"poses": [{}, {"translation": [1, 0, 0]},
      {"translation": [0, 1, 0]}], "parameters": [0, "x", 1]})");
  EXPECT_EQ(params.exit_code, 2);
  EXPECT_NE(params.err.find("/parameters/1"), std::string::npos) << params.err;
}

}  // namespace

TEST(DesignCli, UrdfThatIsTheInputOrCannotBeWrittenWritesNothing) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("dqanim-design-urdf-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path input = dir / "poses.json";
  std::filesystem::copy_file(kThreePoses, input);
  const CliRun same = runDesign({input.string(), "--urdf", input.string()});
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_NE(same.err.find("is the input file"), std::string::npos) << same.err;
  EXPECT_TRUE(same.out.empty());
  const CliRun unwritable = runDesign({input.string(), "--urdf", "/nonexistent-dir/l.urdf"});
  EXPECT_EQ(unwritable.exit_code, 1);
  EXPECT_NE(unwritable.err.find("dqanim design: --urdf: "), std::string::npos) << unwritable.err;
  EXPECT_TRUE(unwritable.out.empty()) << "the design is not printed after a failed --urdf";
  std::filesystem::remove_all(dir);
}

namespace {

const std::string kExample624Exact =
    std::string(DQANIM_POLYNOMIAL_TEST_DATA) + "/design_example_6_24_exact.json";

/// The exact rational a "p/q" string of the output spells, as a double (for comparisons).
double fraction(const nlohmann::json& s) {
  const std::string text = s.get<std::string>();
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::stod(text);
  return std::stod(text.substr(0, slash)) / std::stod(text.substr(slash + 1));
}

TEST(DesignCli, ExactGivesExample624InFractionsFromThreeOfItsPoses) {
  const CliRun r = runDesign({kExample624Exact, "--exact"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& e = j["exact"];
  ASSERT_TRUE(e["split"].get<bool>()) << e.dump();
  EXPECT_EQ(e["parameters"], nlohmann::json::parse(R"(["0", "1", null])"));
  EXPECT_EQ(e["norm_polynomial"], nlohmann::json::parse(R"(["6", "-4", "5", "-2", "1"])"));
  // The monic curve is Example 6.24 itself, and the corrected H_2 and K_1 come out in fractions.
  EXPECT_EQ(e["monic"][0],
            nlohmann::json::parse(R"(["-1", "1", "0", "2", "-2", "0", "-1", "-1"])"));
  EXPECT_EQ(
      e["factorizations"][0]["factors"][1],
      nlohmann::json::parse(R"(["0", "-4/7", "-1/7", "9/7", "0", "30/49", "-3/49", "13/49"])"));
  EXPECT_EQ(e["factorizations"][1]["factors"][0],
            nlohmann::json::parse(R"(["0", "0", "1", "1", "0", "0", "-1", "1"])"));
  // The exact factors agree with the floating ones.
  for (std::size_t f = 0; f < 2; ++f) {
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t c = 0; c < 8; ++c) {
        EXPECT_NEAR(fraction(e["factorizations"][f]["factors"][i][c]),
                    j["factorizations"][f]["factors"][i][c].get<double>(), 1e-12);
      }
    }
  }
  const CliRun text = runDesign({kExample624Exact, "--exact", "--format", "text"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("H2 = (-4/7 + 30/49ε)i + (-1/7 - 3/49ε)j + (9/7 + 13/49ε)k"),
            std::string::npos)
      << text.out;
}

/// The poses of scenes/design_three_poses.json, pose 1 turned by `degrees` about z.
std::string scenePoses(int degrees) {
  return R"({"poses": [{"translation": [0, 0, 0]},
      {"translation": [1, 0, 0.5], "rotation": {"axis": [0, 0, 1], "angle_deg": )" +
         std::to_string(degrees) + R"(}},
      {"translation": [1, 1, 1], "rotation": {"axis": [1, 0, 0], "angle_deg": 180}}]})";
}

TEST(DesignCli, ExactWithAnIrrationalNormPolynomialKeepsTheExactCurveAndFallsBack) {
  // Quarter and half turns about axes of rational length: the curve is rational.
  const CliRun e = runDesign({"--exact"}, scenePoses(90));
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.err.find("does not split into quadratics over ℚ: falling back to floating point"),
            std::string::npos)
      << e.err;
  const nlohmann::json j = nlohmann::json::parse(e.out);
  EXPECT_FALSE(j["exact"]["split"].get<bool>());
  ASSERT_EQ(j["exact"]["polynomial"].size(), 3u);
  // The exact curve is a positive multiple of the floating one.
  const nlohmann::json& exact = j["exact"]["polynomial"];
  const double scale = fraction(exact[2][1]) / j["polynomial"][2][1].get<double>();
  EXPECT_GT(scale, 0.0);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t c = 0; c < 8; ++c) {
      EXPECT_NEAR(fraction(exact[i][c]) / scale, j["polynomial"][i][c].get<double>(), 1e-12);
    }
  }
}

TEST(DesignCli, ExactNamesThePoseThatHasNoRationalForm) {
  const CliRun r = runDesign({"--exact"}, scenePoses(30));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("/poses/1/rotation: a turn of 30° has no rational quaternion"),
            std::string::npos)
      << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["exact"]["split"].get<bool>());
  EXPECT_FALSE(j["exact"].contains("polynomial"));
  // The floating design is printed as without --exact.
  const CliRun plain = runDesign({}, scenePoses(30));
  nlohmann::json without = j;
  without.erase("exact");
  EXPECT_EQ(without, nlohmann::json::parse(plain.out));
}

TEST(DesignCli, ExactFourPosesTakeASimpleFractionForTheDefaultFreeParameter) {
  const std::string poses = R"({"poses": [{"translation": [0, 0, 0]},
      {"translation": [1, 0, "1/2"], "rotation": {"axis": [0, 0, 1], "angle_deg": 90}},
      {"translation": [1, 1, 1], "rotation": {"axis": [1, 0, 0], "angle_deg": 180}},
      {"translation": [0, 1, 0.5], "rotation": {"axis": [0, 1, 0], "angle_deg": -90}}],
      "parameters": [0, 1, null]})";
  const CliRun plain = runDesign({}, poses);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const CliRun r = runDesign({"--exact"}, poses);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& e = j["exact"];
  // t3 solves a quadratic with an irrational root here: the message says so.
  EXPECT_FALSE(e["split"].get<bool>());
  EXPECT_NE(e["message"].get<std::string>().find("has irrational roots"), std::string::npos)
      << e.dump();
  EXPECT_NEAR(j["free_parameter"].get<double>(),
              nlohmann::json::parse(plain.out)["free_parameter"].get<double>(), 0.01);
}

TEST(DesignCli, ExactFourRationalPosesGiveARationalCubicThroughThem) {
  const std::string file =
      std::string(DQANIM_POLYNOMIAL_TEST_DATA) + "/design_four_rational_poses.json";
  const CliRun plain = runDesign({file});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const CliRun r = runDesign({file, "--exact"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& e = j["exact"];
  EXPECT_EQ(e["parameters"], nlohmann::json::parse(R"(["0", "1", null, "2"])"));
  // μ: a simple fraction for the exact poses, and the floating design's μ within half of the
  // default's search step of the default.
  const std::string mu = e["free_parameter"].get<std::string>();
  ASSERT_NE(mu.find('/'), std::string::npos) << mu;
  EXPECT_LE(std::stol(mu.substr(mu.find('/') + 1)), 1000) << mu;
  const double mu_default = nlohmann::json::parse(plain.out)["free_parameter"].get<double>();
  EXPECT_LE(std::abs(std::atan(j["free_parameter"].get<double>()) - std::atan(mu_default)),
            std::acos(-1.0) / 2880 + 1e-12);
  // The exact cubic passes through the poses: C(t_k) is a multiple of pose k (t = 0, 1, ∞, 2).
  const nlohmann::json input = nlohmann::json::parse(std::ifstream(file), nullptr, true, true);
  const nlohmann::json& c = e["polynomial"];
  ASSERT_EQ(c.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    std::vector<double> value(8, 0.0);
    for (std::size_t i = 0; i < 4; ++i) {
      const double t = k == 0 ? 0.0 : k == 1 ? 1.0 : 2.0;
      const double power = k == 2 ? (i == 3 ? 1.0 : 0.0) : std::pow(t, static_cast<double>(i));
      for (std::size_t m = 0; m < 8; ++m) value[m] += fraction(c[i][m]) * power;
    }
    const nlohmann::json& pose = input["poses"][k]["dual_quaternion"];
    std::size_t big = 0;
    for (std::size_t m = 1; m < 8; ++m) {
      if (std::abs(pose[m].get<double>()) > std::abs(pose[big].get<double>())) big = m;
    }
    const double scale = value[big] / pose[big].get<double>();
    for (std::size_t m = 0; m < 8; ++m) {
      EXPECT_NEAR(value[m], scale * pose[m].get<double>(), 1e-9 * std::abs(value[big]))
          << "pose " << k << " component " << m;
    }
  }
}

}  // namespace
