// Numerics under stress for the motions: keyframes 1e-12 apart (in time and in pose), antipodal and
// half-turn keys, translations of 1e6 and 1e-9, through Slerp, ScLerp, KeyframeTrack and
// HelixMotion. Every pose must be finite and unit (with a Study residual relative to the size of
// the translation), and the keys must be reproduced to the accuracy their magnitude allows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "dqanim/kinematics/helix.hpp"
#include "dqanim/kinematics/interpolation.hpp"
#include "dqanim/kinematics/keyframe_track.hpp"

namespace dqanim {
namespace {

using Vector3 = Eigen::Vector3d;

/// Finite, |Q1| = 1 to 1e-12 and ⟨Q1, Q2⟩ = 0 to 1e-12 relative to max(1, scale), where scale is
/// the largest |Q2| of the inputs (half the largest translation): rounding in a motion between
/// translations of 1e6 leaves residuals of about 1e6 ε, also where the result itself is small.
::testing::AssertionResult isFiniteUnit(const DualQuaterniond& q, double scale = 0.0) {
  if (!q.coefficients().allFinite()) {
    return ::testing::AssertionFailure() << "not finite: " << q.coefficients().transpose();
  }
  const double norm_error = std::abs(q.primal().norm() - 1.0);
  const double study = std::abs(q.primal().dot(q.dual())) / std::max({1.0, q.dual().norm(), scale});
  if (norm_error > 1e-12 || study > 1e-12) {
    return ::testing::AssertionFailure()
           << "not unit: | |Q1| - 1 | = " << norm_error << ", relative <Q1, Q2> = " << study
           << " for " << q.coefficients().transpose();
  }
  return ::testing::AssertionSuccess();
}

/// |a − b| ≤ tolerance · max(1e-300, |b|), printing both.
::testing::AssertionResult relativelyNear(const Vector3& a, const Vector3& b, double tolerance) {
  const double error = (a - b).norm();
  if (error <= tolerance * std::max(1e-300, b.norm())) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a.transpose() << " vs " << b.transpose() << ": error "
                                       << error << " relative " << error / b.norm();
}

DualQuaterniond pose(const Vector3& axis, double angle, const Vector3& t) {
  return DualQuaterniond::fromRotationTranslation(Quaterniond::fromAxisAngle(axis, angle), t);
}

std::vector<double> sampleParameters() {
  std::vector<double> t = {0.0, 1e-15, 1e-12, 1e-9, 0.25, 0.5, 0.75, 1.0 - 1e-12, 1.0};
  return t;
}

const KeyframeTrackOptions kModes[] = {
    {KeyframeInterpolation::kScLerp, TranslationInterpolation::kLinear, true},
    {KeyframeInterpolation::kSlerp, TranslationInterpolation::kLinear, true},
    {KeyframeInterpolation::kSlerp, TranslationInterpolation::kLagrange, true},
    {KeyframeInterpolation::kNLerp, TranslationInterpolation::kLinear, true},
};

std::string modeName(const KeyframeTrackOptions& o) {
  const char* i = o.interpolation == KeyframeInterpolation::kScLerp  ? "sclerp"
                  : o.interpolation == KeyframeInterpolation::kSlerp ? "slerp"
                                                                     : "nlerp";
  return std::string(i) + (o.translation == TranslationInterpolation::kLagrange ? "+lagrange" : "");
}

/// Samples the track densely over [start − 1, end + 1] and in the first and last segments.
void expectTrackFiniteAndUnit(const std::vector<Keyframe>& keys, const std::string& what) {
  ASSERT_EQ(validateKeyframes(keys), "") << what;
  for (const KeyframeTrackOptions& mode : kModes) {
    const KeyframeTrack track(keys, mode);
    const double t0 = track.startTime(), t1 = track.endTime();
    std::vector<double> times;
    for (int i = -10; i <= 110; ++i) times.push_back(t0 + (t1 - t0) * i / 100.0);
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
      for (double s : sampleParameters()) {
        times.push_back(keys[k].time + s * (keys[k + 1].time - keys[k].time));
      }
    }
    double scale = 0.0;
    for (const Keyframe& key : keys) scale = std::max(scale, key.pose.dual().norm());
    for (double t : times) {
      EXPECT_TRUE(isFiniteUnit(track.poseAt(t), scale))
          << what << ", " << modeName(mode) << ", t = " << t;
    }
    for (const Keyframe& key : keys) {
      EXPECT_TRUE(
          track.poseAt(key.time).isSamePose(key.pose, 1e-9 * std::max(1.0, key.pose.dual().norm())))
          << what << ", " << modeName(mode) << ": key at " << key.time << " not reproduced";
    }
  }
}

TEST(KinematicsStress, KeyTimesOneEMinus12ApartStayFiniteAndUnit) {
  const std::vector<Keyframe> keys = {
      {0.0, pose(Vector3::UnitZ(), 0.0, Vector3(0, 0, 0))},
      {1e-12, pose(Vector3(1, 2, 3), 2.0, Vector3(1, -2, 0.5))},
      {2e-12, pose(Vector3::UnitX(), -1.0, Vector3(3, 0, 0))},
      {1.0, pose(Vector3::UnitY(), 0.5, Vector3(0, 1, 0))},
  };
  expectTrackFiniteAndUnit(keys, "keys 1e-12 apart in time");
  // Times near 1e6 with 1e-6 gaps: about 1e-10 relative, eleven digits of the time left.
  std::vector<Keyframe> late = keys;
  for (std::size_t i = 0; i < late.size(); ++i) late[i].time = 1e6 + 1e-6 * static_cast<double>(i);
  expectTrackFiniteAndUnit(late, "keys 1e-6 apart at t = 1e6");
}

TEST(KinematicsStress, PosesOneEMinus12ApartInterpolateSmoothly) {
  const DualQuaterniond p = pose(Vector3(1, 1, 0), 0.7, Vector3(1, 2, 3));
  for (double delta : {1e-12, 1e-15, 1e-300, 0.0}) {
    const DualQuaterniond q = pose(Vector3(1, 1, 0), 0.7 + delta, Vector3(1, 2, 3 + delta));
    for (double t : sampleParameters()) {
      const DualQuaterniond s = sclerp(p, q, t);
      EXPECT_TRUE(isFiniteUnit(s)) << "delta " << delta << ", t " << t;
      // Between two nearly equal poses, the result is both of them to rounding.
      EXPECT_TRUE(s.isApprox(p, 1e-11)) << "delta " << delta << ", t " << t;
      const Quaterniond r = slerp(p.primal(), q.primal(), t);
      EXPECT_TRUE(r.coefficients().allFinite());
      EXPECT_NEAR(r.norm(), 1.0, 1e-15);
    }
  }
  std::vector<Keyframe> keys = {{0.0, p},
                                {1.0, pose(Vector3(1, 1, 0), 0.7 + 1e-12, Vector3(1, 2, 3))}};
  expectTrackFiniteAndUnit(keys, "poses 1e-12 apart");
}

TEST(KinematicsStress, AntipodalKeysAreTheSamePoseAndShortestPathStaysThere) {
  const DualQuaterniond p = pose(Vector3(0, 1, 1), 1.2, Vector3(-4, 5, 6));
  const DualQuaterniond q = -p;  // the same pose
  for (double t : sampleParameters()) {
    const DualQuaterniond s = sclerpShortestPath(p, q, t);
    EXPECT_TRUE(isFiniteUnit(s)) << t;
    EXPECT_TRUE(s.isApprox(p, 1e-12)) << t;
    // Followed as given, −P is a full turn (angle 2π): still unit and finite, and a pose that
    // moves points on circles, never to NaN.
    EXPECT_TRUE(isFiniteUnit(sclerp(p, q, t))) << t;
    EXPECT_TRUE(slerpShortestPath(p.primal(), q.primal(), t).isApprox(p.primal(), 1e-12)) << t;
    EXPECT_TRUE(slerp(p.primal(), q.primal(), t).coefficients().allFinite()) << t;
  }
  // −1 exactly (rotation by 2π with and without a translation): the log's corner case.
  for (const Vector3& translation : {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1e-9, 1e6)}) {
    const DualQuaterniond id = DualQuaterniond::fromTranslation(translation);
    for (double t : sampleParameters()) {
      EXPECT_TRUE(isFiniteUnit(sclerp(id, -id, t))) << translation.transpose() << ", t " << t;
    }
  }
  const std::vector<Keyframe> keys = {{0.0, p}, {1.0, q}, {2.0, p}, {3.0, -q}};
  expectTrackFiniteAndUnit(keys, "antipodal keys");
  KeyframeTrackOptions as_given;
  as_given.shortest_path = false;
  as_given.interpolation = KeyframeInterpolation::kScLerp;
  const KeyframeTrack long_way(keys, as_given);
  for (int i = 0; i <= 300; ++i) EXPECT_TRUE(isFiniteUnit(long_way.poseAt(i / 100.0))) << i;
}

TEST(KinematicsStress, HalfTurnKeysInterpolateWithoutNaN) {
  // Half turns about different axes: ⟨P1, Q1⟩ = 0 exactly, the shortest-path choice is a tie.
  const std::vector<DualQuaterniond> half_turns = {
      pose(Vector3::UnitX(), std::numbers::pi, Vector3(0, 0, 0)),
      pose(Vector3::UnitY(), std::numbers::pi, Vector3(1, 0, 0)),
      pose(Vector3::UnitZ(), std::numbers::pi, Vector3(0, 1e6, 0)),
      pose(Vector3(1, 1, 1), std::numbers::pi, Vector3(0, 0, 1e-9)),
      pose(Vector3::UnitX(), -std::numbers::pi, Vector3(2, 2, 2)),
      DualQuaterniond::identity()};
  std::vector<Keyframe> keys;
  for (std::size_t i = 0; i < half_turns.size(); ++i) {
    keys.push_back({static_cast<double>(i), half_turns[i]});
    for (std::size_t j = 0; j < half_turns.size(); ++j) {
      const double scale = std::max(half_turns[i].dual().norm(), half_turns[j].dual().norm());
      for (double t : sampleParameters()) {
        EXPECT_TRUE(isFiniteUnit(sclerpShortestPath(half_turns[i], half_turns[j], t), scale))
            << i << " to " << j << ", t " << t;
        EXPECT_TRUE(isFiniteUnit(sclerp(half_turns[i], half_turns[j], t), scale))
            << i << " to " << j;
        const Quaterniond r = slerpShortestPath(half_turns[i].primal(), half_turns[j].primal(), t);
        EXPECT_NEAR(r.norm(), 1.0, 1e-14) << i << " to " << j << ", t " << t;
      }
    }
  }
  expectTrackFiniteAndUnit(keys, "half-turn keys");
  // A half turn from the identity reaches the key exactly at the end and passes a quarter turn
  // at the middle.
  const DualQuaterniond mid = sclerp(DualQuaterniond::identity(), half_turns[0], 0.5);
  EXPECT_NEAR(std::abs(mid.primal().w()), std::cos(std::numbers::pi / 4), 1e-15);
}

TEST(KinematicsStress, HugeAndTinyTranslationsKeepTheirRelativeAccuracy) {
  // Up to 1e12: the keys' Study residual is checked relative to |Q2| (an absolute 1e-9 refused
  // keys from translations of about 1e7 on, where rounding alone exceeds it).
  for (double scale : {1e6, 1e9, 1e12, 1e-9, 1e-12}) {
    const Vector3 a = scale * Vector3(1, -2, 0.5), b = scale * Vector3(-3, 1, 2);
    const DualQuaterniond p = pose(Vector3(1, 0, 1), 0.3, a);
    const DualQuaterniond q = pose(Vector3(0, 1, 1), 2.5, b);
    for (double t : sampleParameters()) {
      EXPECT_TRUE(isFiniteUnit(sclerp(p, q, t), q.dual().norm()))
          << "scale " << scale << ", t " << t;
    }
    EXPECT_TRUE(relativelyNear(sclerp(p, q, 0.0).translation(), a, 1e-12)) << scale;
    EXPECT_TRUE(relativelyNear(sclerp(p, q, 1.0).translation(), b, 1e-12)) << scale;
    // A pure translation 1e12 (…, 1e-12) long: ScLerp is the straight line, to rounding.
    const DualQuaterniond ta = DualQuaterniond::fromTranslation(a);
    const DualQuaterniond tb = DualQuaterniond::fromTranslation(b);
    EXPECT_TRUE(relativelyNear(sclerp(ta, tb, 0.25).translation(), 0.75 * a + 0.25 * b, 1e-14));
    const std::vector<Keyframe> keys = {{0.0, p}, {1.0, q}, {2.0, ta}, {3.0, tb}};
    expectTrackFiniteAndUnit(keys, "translations of scale " + std::to_string(scale));
    for (const KeyframeTrackOptions& mode : kModes) {
      const KeyframeTrack track(keys, mode);
      EXPECT_TRUE(relativelyNear(track.poseAt(0.0).translation(), a, 1e-12)) << modeName(mode);
      EXPECT_TRUE(relativelyNear(track.poseAt(1.0).translation(), b, 1e-12)) << modeName(mode);
    }
  }
}

TEST(KinematicsStress, HelixWithExtremeParametersStaysFiniteAndUnit) {
  struct Case {
    double alpha, beta, period;
  };
  const Case cases[] = {{1e6, 1e6, 1.0},   {1e-9, 1e-9, 1.0}, {1.0, 1.0, 1e-12}, {1.0, 1.0, 1e12},
                        {1e6, 1e-9, -3.0}, {0.0, 0.0, 1.0},   {-1e6, 1e6, 1e-6}};
  for (const Case& c : cases) {
    const HelixMotion helix(c.alpha, c.beta, c.period);
    for (double t : {0.0, 1e-12, 1e-9, 0.5, 1.0, 2.0 * std::numbers::pi, 1e3, 1e6, -1e6}) {
      const DualQuaterniond q = helix.poseAt(t);
      EXPECT_TRUE(isFiniteUnit(q, q.dual().norm()))
          << c.alpha << ", " << c.beta << ", " << c.period << ", t " << t;
      // The translation is γ(t) to the accuracy of its magnitude.
      const Vector3 gamma = helix.curve(t);
      EXPECT_LE((q.translation() - gamma).norm(), 1e-14 * std::max(1e-300, gamma.norm()) + 1e-300)
          << c.alpha << ", " << c.beta << ", " << c.period << ", t " << t;
    }
  }
}

TEST(KinematicsStress, RandomKeysAtExtremeScalesStayFiniteAndUnit) {
  const unsigned seed = 20240604;
  std::printf("seed %u\n", seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int round = 0; round < 20; ++round) {
    const double scale = std::pow(10.0, -9.0 + 15.0 * (u(rng) + 1.0) / 2.0);  // 1e-9 to 1e6
    std::vector<Keyframe> keys;
    double time = 0.0;
    for (int i = 0; i < 6; ++i) {
      Vector3 axis(u(rng), u(rng), u(rng));
      if (axis.norm() < 1e-3) axis = Vector3::UnitX();
      DualQuaterniond q =
          pose(axis, std::numbers::pi * u(rng), scale * Vector3(u(rng), u(rng), u(rng)));
      if (i % 2 == 1) q = -q;
      keys.push_back({time, q});
      time += i == 2 ? 1e-12 : 1.0 + u(rng);
    }
    expectTrackFiniteAndUnit(keys, "random round " + std::to_string(round));
  }
}

}  // namespace
}  // namespace dqanim
