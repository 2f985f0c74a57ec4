// The two ways a user's motion polynomial enters dqanim, under stress: `dqanim factor` (run in
// process through dqanim::cli::run(), the function the binary's main() calls) and a scene's
// "motion_polynomial" body (parseScene(), SceneMotion::build(), the poses `dqanim poses` prints and
// the linkage `render` draws). Inputs at the edges of double: Example 6.24 scaled by 1e-300 …
// 1e300, single huge and tiny coefficients, and random polynomials with fixed, printed seeds
// (random degrees up to 6, magnitudes 1e-300 … 1e300, random zero coefficients). Nothing may abort
// (an abort ends the test executable, which fails it); each run ends in a result without NaN or
// in an error with a message.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/scene/scene_motion.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace dqanim {
namespace {

using Coefficients = std::vector<std::vector<double>>;  // 8 numbers each

const Coefficients kExample624 = {
    {-1, 1, 0, 2, -2, 0, -1, -1}, {-1, 1, -1, -2, 0, -1, 1, -2}, {1, 0, 0, 0, 0, 0, 0, 0}};

/// [[…8 numbers…], …] with round-trip digits.
std::string toJson(const Coefficients& c) {
  std::string out = "[";
  for (std::size_t i = 0; i < c.size(); ++i) {
    out += i ? ", [" : "[";
    for (std::size_t k = 0; k < c[i].size(); ++k) {
      char number[32];
      std::snprintf(number, sizeof number, "%.17g", c[i][k]);
      out += (k ? ", " : "") + std::string(number);
    }
    out += "]";
  }
  return out + "]";
}

Coefficients scaled(Coefficients c, double factor) {
  for (auto& a : c)
    for (double& x : a) x *= factor;
  return c;
}

struct FactorRun {
  int exit_code = -1;
  std::string out, err;
  nlohmann::json json;  // the parsed output when exit_code == 0
};

/// `dqanim factor FILE ARGS…` in process, with stdout and stderr captured.
FactorRun runFactor(const std::string& key, const Coefficients& values,
                    const std::vector<std::string>& args = {"--limit", "24"}) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("dqanim_entry_stress_" + std::to_string(::getpid()) + ".json");
  std::ofstream(file) << "{\"" << key << "\": " << toJson(values) << "}";
  std::vector<std::string> words = {"dqanim", "factor", file.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  std::ostringstream out, err;
  std::streambuf* const old_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* const old_err = std::cerr.rdbuf(err.rdbuf());
  FactorRun r;
  r.exit_code = cli::run(static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  std::filesystem::remove(file);
  r.out = out.str();
  r.err = err.str();
  const std::string what = key + " " + toJson(values);
  // Exit codes of `factor`: 0 ok, 1 numeric failure, 2 unusable input, 3 not generic.
  EXPECT_TRUE(r.exit_code >= 0 && r.exit_code <= 3) << r.exit_code << " for " << what;
  if (r.exit_code != 0) {
    EXPECT_EQ(r.out, "") << what;
    EXPECT_EQ(r.err.rfind("dqanim", 0), 0u) << "no message for " << what << ": " << r.err;
    return r;
  }
  EXPECT_EQ(r.err, "") << what;
  r.json = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(r.json.is_discarded()) << what;
  if (r.json.is_discarded()) return r;
  // Every reported factor and backward error is a number (∞ and NaN would be written as null).
  for (const auto& f : r.json["factorizations"]) {
    EXPECT_TRUE(f["backward_error"].is_number()) << what;
    for (const auto& h : f["factors"]) {
      for (const auto& x : h) EXPECT_TRUE(x.is_number()) << what;
    }
  }
  for (const auto& c : r.json["monic"]) {
    for (const auto& x : c) EXPECT_TRUE(x.is_number()) << what;
  }
  return r;
}

struct SceneRun {
  bool ok = false;
  std::string message;
  std::vector<DualQuaterniond> poses;  // at the scene times kTimes
};

/// One "motion_polynomial" body through the parser and SceneMotion::build(); its poses, link
/// poses and joint axes at a few times must be finite.
SceneRun runScene(const std::string& key, const Coefficients& values, bool linkage,
                  const std::string& parameter = "\"full\"") {
  const std::string text =
      R"({"time": {"start": 0, "end": 2}, "bodies": [{"name": "p", "mesh": {"primitive": "cube"},
      "motion": {"type": "motion_polynomial", ")" +
      key + "\": " + toJson(values) + ", \"linkage\": " + (linkage ? "true" : "false") +
      ", \"parameter\": " + parameter + "}}]}";
  SceneRun r;
  const auto loaded = scene::parseScene(text, "stress.json", ".");
  if (!loaded) {
    r.message = loaded.error().message;
    EXPECT_FALSE(r.message.empty());
    return r;
  }
  const auto motion = scene::SceneMotion::build(loaded->scene);
  if (!motion) {
    r.message = motion.error().message;
    EXPECT_EQ(r.message.rfind("/bodies/0/motion: ", 0), 0u) << r.message;
    return r;
  }
  r.ok = true;
  const std::string what = key + " " + toJson(values);
  for (double t : {0.0, 0.25, 0.7, 1.0, 1.5, 2.0}) {
    const DualQuaterniond pose = motion->worldPoses(t)[0];
    EXPECT_TRUE(pose.coefficients().allFinite()) << what << " at " << t;
    EXPECT_TRUE(pose.isUnit(1e-9)) << what << " at " << t;
    r.poses.push_back(pose);
    const scene::PolynomialMotion* p = motion->polynomialMotion(0);
    if (p == nullptr || !p->linkage()) continue;
    for (const DualQuaterniond& link : p->linkPoses(t)) {
      EXPECT_TRUE(link.coefficients().allFinite()) << what << " at " << t;
    }
    for (const Line<double>& axis : p->jointAxes(t)) {
      EXPECT_TRUE(axis.direction.allFinite() && axis.moment.allFinite()) << what << " at " << t;
    }
  }
  return r;
}

double largestDifference(const nlohmann::json& a, const nlohmann::json& b) {
  double d = 0;
  for (std::size_t k = 0; k < a["factorizations"].size(); ++k) {
    for (std::size_t i = 0; i < a["factorizations"][k]["factors"].size(); ++i) {
      for (std::size_t c = 0; c < 8; ++c) {
        d = std::max(d, std::abs(a["factorizations"][k]["factors"][i][c].get<double>() -
                                 b["factorizations"][k]["factors"][i][c].get<double>()));
      }
    }
  }
  return d;
}

TEST(PolynomialEntryStress, Example624AtEveryScaleFactorsAndMovesAlike) {
  const FactorRun reference = runFactor("coefficients", kExample624);
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const SceneRun reference_scene = runScene("coefficients", kExample624, true);
  ASSERT_TRUE(reference_scene.ok) << reference_scene.message;
  for (int e = -300; e <= 300; e += 25) {
    for (double sign : {1.0, -1.0}) {
      const double c = sign * std::pow(10.0, e);
      const FactorRun r = runFactor("coefficients", scaled(kExample624, c));
      ASSERT_EQ(r.exit_code, 0) << c << ": " << r.err;
      EXPECT_EQ(r.json["factorizations"].size(), 2u) << c;
      EXPECT_LT(largestDifference(reference.json, r.json), 1e-13) << c;
      EXPECT_EQ(r.json["parameter_scale"].get<double>(), 1.0) << c;
      const SceneRun s = runScene("coefficients", scaled(kExample624, c), true);
      ASSERT_TRUE(s.ok) << c << ": " << s.message;
      for (std::size_t i = 0; i < s.poses.size(); ++i) {
        EXPECT_TRUE(s.poses[i].isSamePose(reference_scene.poses[i], 1e-12)) << c << ", pose " << i;
      }
    }
  }
}

TEST(PolynomialEntryStress, SingleHugeAndTinyCoefficientsNeverAbort) {
  // Rotations about i of any size: t + h i has the factor −h i, exactly.
  for (double h : {1e300, 1e155, 1e-155, 1e-300, 4.9e-324, 1.7976931348623157e308}) {
    const Coefficients p = {{0, h, 0, 0, 0, 0, 0, 0}, {1, 0, 0, 0, 0, 0, 0, 0}};
    const FactorRun r = runFactor("coefficients", p);
    ASSERT_EQ(r.exit_code, 0) << h << ": " << r.err;
    EXPECT_EQ(r.json["factorizations"][0]["factors"][0][1].get<double>(), -h);
    EXPECT_TRUE(runScene("coefficients", p, true).ok) << h;
    EXPECT_TRUE(runScene("factors", {{0, -h, 0, 0, 0, 0, 0, 0}}, true).ok) << h;
  }
  // One coefficient of Example 6.24, or one entry, blown up or shrunk: whatever the verdict
  // (mostly "off the Study quadric"), no abort and a message.
  int outcomes[4] = {0, 0, 0, 0};
  for (double m : {1e300, 1e155, 1e20, 1e-20, 1e-155, 1e-300}) {
    for (std::size_t i = 0; i < 3; ++i) {
      Coefficients p = kExample624;
      for (double& x : p[i]) x *= m;
      ++outcomes[runFactor("coefficients", p).exit_code & 3];
      runScene("coefficients", p, true);
      for (std::size_t k = 0; k < 8; ++k) {
        Coefficients q = kExample624;
        q[i][k] = q[i][k] == 0 ? m : q[i][k] * m;
        ++outcomes[runFactor("coefficients", q).exit_code & 3];
        runScene("coefficients", q, false, "[-1e300, 1e300]");
      }
    }
  }
  std::printf("single coefficients: exit 0: %d, 1: %d, 2: %d, 3: %d\n", outcomes[0], outcomes[1],
              outcomes[2], outcomes[3]);
}

/// A rotation quaternion h0 + h + ε (c × h) with |h0|, |h| ≤ 1, c ∈ [−1, 1]³.
std::vector<double> randomRotationQuaternion(std::mt19937& engine) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h0 = u(engine), hx = u(engine), hy = u(engine), hz = u(engine);
  const double cx = u(engine), cy = u(engine), cz = u(engine);
  return {h0, hx, hy, hz, 0.0, cy * hz - cz * hy, cz * hx - cx * hz, cx * hy - cy * hx};
}

TEST(PolynomialEntryStress, RandomPolynomialsThroughFactorAndSceneNeverAbort) {
  for (std::uint32_t seed : {1u, 2u, 3u, 20261217u}) {
    std::printf("seed %u\n", seed);
    std::mt19937 engine(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_real_distribution<double> exponent(-300.0, 300.0);
    std::uniform_int_distribution<int> degree(1, 6), kind(0, 2);
    int factor_outcomes[4] = {0, 0, 0, 0}, scene_ok = 0, scene_refused = 0;
    for (int iteration = 0; iteration < 150; ++iteration) {
      const int n = degree(engine);
      Coefficients values;
      std::string key = "coefficients";
      switch (kind(engine)) {
        case 0:  // raw coefficients: entries ±10^[-300, 300], a fifth of them zero
          for (int i = 0; i <= n; ++i) {
            std::vector<double> a(8);
            for (double& x : a) {
              x = unit(engine) < 0.2
                      ? 0.0
                      : (unit(engine) < 0.5 ? -1 : 1) * std::pow(10, exponent(engine));
            }
            values.push_back(a);
          }
          break;
        case 1: {
          // A product of rotation quaternions of one size 10^[-150, 150] (each within 10^±2 of
          // it) or of independent sizes, times 10^[-300, 300].
          Coefficients factors;
          const bool one_size = unit(engine) < 0.5;
          const double common = std::pow(10, exponent(engine) / 2);
          for (int i = 0; i < n; ++i) {
            std::vector<double> h = randomRotationQuaternion(engine);
            const double size = one_size ? common * std::pow(10, exponent(engine) / 150)
                                         : std::pow(10, exponent(engine) / 2);
            for (double& x : h) x *= size;
            factors.push_back(h);
          }
          // Expanded here as the scene and `factor` would: (t − H_1)⋯(t − H_n).
          std::vector<DualQuaterniond> hs;
          for (const auto& h : factors) {
            hs.push_back(DualQuaterniond::fromCoefficients(
                Eigen::Map<const Eigen::Matrix<double, 8, 1>>(h.data())));
          }
          std::vector<DualQuaterniond> p{DualQuaterniond()};
          for (std::size_t i = hs.size(); i-- > 0;) {
            std::vector<DualQuaterniond> next(p.size() + 1, DualQuaterniond::zero());
            for (std::size_t k = 0; k < p.size(); ++k) {
              next[k + 1] += p[k];
              next[k] -= hs[i] * p[k];
            }
            p = std::move(next);
          }
          const double c = std::pow(10, exponent(engine));
          for (const DualQuaterniond& a : p) {
            std::vector<double> v(8);
            for (int k = 0; k < 8; ++k) v[static_cast<std::size_t>(k)] = a.coefficients()[k] * c;
            values.push_back(v);
          }
          if (unit(engine) < 0.3) values.push_back(std::vector<double>(8, 0.0));  // zero leading
          break;
        }
        default:  // the factors themselves
          key = "factors";
          for (int i = 0; i < n; ++i) {
            std::vector<double> h = randomRotationQuaternion(engine);
            const double size = std::pow(10, exponent(engine) / 4);
            for (double& x : h) x = unit(engine) < 0.1 ? 0.0 : x * size;
            values.push_back(h);
          }
          break;
      }
      bool finite = true;
      for (const auto& a : values)
        for (double x : a) finite = finite && std::isfinite(x);
      if (!finite) continue;  // not expressible in JSON
      ++factor_outcomes[runFactor(key, values).exit_code & 3];
      const SceneRun s = runScene(key, values, unit(engine) < 0.5);
      ++(s.ok ? scene_ok : scene_refused);
    }
    std::printf("  factor exit 0: %d, 1: %d, 2: %d, 3: %d; scene ok: %d, refused: %d\n",
                factor_outcomes[0], factor_outcomes[1], factor_outcomes[2], factor_outcomes[3],
                scene_ok, scene_refused);
    EXPECT_GT(factor_outcomes[0], 0) << "seed " << seed << ": no input was factored";
    EXPECT_GT(scene_ok, 0) << "seed " << seed << ": no scene moved";
  }
}

}  // namespace
}  // namespace dqanim
