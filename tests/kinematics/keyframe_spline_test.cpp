// Properties of the smooth keyframe interpolations: the C² spline (lie_cubic_spline.hpp) and the
// cumulative B-spline (cumulative_bspline.hpp), through KeyframeTrack.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "dqanim/kinematics/helix.hpp"
#include "dqanim/kinematics/interpolation.hpp"
#include "dqanim/kinematics/keyframe_track.hpp"
#include "dqanim/kinematics/lie_cubic_spline.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;
using DQ = DualQuaterniond;

KeyframeTrackOptions mode(KeyframeInterpolation interpolation) {
  KeyframeTrackOptions o;
  o.interpolation = interpolation;
  return o;
}

const KeyframeTrackOptions kSpline = mode(KeyframeInterpolation::kSpline);
const KeyframeTrackOptions kBSpline = mode(KeyframeInterpolation::kBSpline);

/// Keys at the non-uniform times 0, 0.5, 2, 2.25, 4, 4.6 with random poses (rotations anywhere
/// on SO(3), translations in [−3, 3]³).
std::vector<Keyframe> randomKeys(SeededRandom& rng) {
  std::vector<Keyframe> keys;
  for (double t : {0.0, 0.5, 2.0, 2.25, 4.0, 4.6}) keys.push_back({t, rng.pose(3)});
  return keys;
}

/// Keys at the equally spaced times 0, 1, … (the B-spline is C² only for those).
std::vector<Keyframe> uniformKeys(SeededRandom& rng, int count) {
  std::vector<Keyframe> keys;
  for (int i = 0; i < count; ++i) keys.push_back({double(i), rng.pose(2)});
  return keys;
}

double difference(const DQ& a, const DQ& b) {
  const double plus = (a.coefficients() - b.coefficients()).cwiseAbs().maxCoeff();
  const double minus = (a.coefficients() + b.coefficients()).cwiseAbs().maxCoeff();
  return std::min(plus, minus);
}

/// The track's pose sign-aligned with `reference` (so differences of nearby poses are small).
DQ alignedPose(const Motion& m, double t, const DQ& reference) {
  const DQ x = m.poseAt(t);
  return reference.primal().dot(x.primal()) < 0 ? -x : x;
}

/// The jumps of the first and second one-sided difference quotients across t:
/// |D⁺ − D⁻| for velocity (step δ) and acceleration (three points each side). A C² curve gives
/// O(δ) for both; a velocity jump gives O(1) for the first.
std::pair<double, double> jumpsAt(const Motion& m, double t, double delta) {
  const DQ x = m.poseAt(t);
  using Vector8 = DQ::Vector8;
  const auto at = [&](double k) -> Vector8 {
    return alignedPose(m, t + k * delta, x).coefficients();
  };
  const Vector8 v_left = (at(0) - at(-1)) / delta, v_right = (at(1) - at(0)) / delta;
  const Vector8 a_left = (at(0) - 2 * at(-1) + at(-2)) / (delta * delta);
  const Vector8 a_right = (at(2) - 2 * at(1) + at(0)) / (delta * delta);
  return {(v_right - v_left).cwiseAbs().maxCoeff(), (a_right - a_left).cwiseAbs().maxCoeff()};
}

TEST(KeyframeSpline, PassesExactlyThroughEveryKey) {
  SeededRandom rng;
  const std::vector<Keyframe> keys = randomKeys(rng);
  const KeyframeTrack track(keys, kSpline);
  for (const Keyframe& key : keys) {
    EXPECT_LE(difference(track.poseAt(key.time), key.pose), 1e-12) << "t = " << key.time;
  }
  // Just before each interior key the previous segment's end also reaches it (s → 1).
  for (std::size_t i = 1; i < keys.size(); ++i) {
    const double t = std::nextafter(keys[i].time, 0.0);
    EXPECT_LE(difference(track.poseAt(t), keys[i].pose), 1e-12) << "t -> " << keys[i].time;
  }
}

TEST(KeyframeSpline, IsUnitEverywhere) {
  SeededRandom rng;
  const std::vector<Keyframe> keys = randomKeys(rng);
  for (const KeyframeTrackOptions& o : {kSpline, kBSpline}) {
    const KeyframeTrack track(keys, o);
    for (int k = 0; k <= 2000; ++k) {
      const double t = -0.1 + 4.8 * k / 2000.0;
      EXPECT_TRUE(track.poseAt(t).isUnitRelative(1e-14)) << "t = " << t;
    }
  }
}

TEST(KeyframeSpline, IsC2AtEveryKeyWherePiecewiseScLerpJumps) {
  SeededRandom rng;
  const std::vector<Keyframe> keys = randomKeys(rng);
  const KeyframeTrack sclerp(keys, mode(KeyframeInterpolation::kScLerp));
  const KeyframeTrack spline(keys, kSpline);
  const double delta = 1e-5;
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    const auto [sclerp_velocity, sclerp_acceleration] = jumpsAt(sclerp, keys[i].time, delta);
    ASSERT_GT(sclerp_velocity, 0.05) << "ScLerp has a velocity jump at key " << i;
    const auto [velocity, acceleration] = jumpsAt(spline, keys[i].time, delta);
    // 2δ |X‴| (|X‴| reaches a few hundred for these keys) plus the ε/δ² rounding of the
    // second difference; an acceleration jump would not shrink with δ.
    EXPECT_LT(velocity, 1e-3 * sclerp_velocity) << "key " << i;
    EXPECT_LT(acceleration, 1e-2) << "key " << i << " (velocity jump " << velocity << ")";
    const auto [velocity2, acceleration2] = jumpsAt(spline, keys[i].time, 2 * delta);
    EXPECT_LT(acceleration, 0.75 * acceleration2) << "key " << i << ": shrinks with the step";
  }
}

TEST(KeyframeSpline, BSplineIsC2AtEveryKeyForEquallySpacedKeys) {
  SeededRandom rng;
  const std::vector<Keyframe> keys = uniformKeys(rng, 6);
  const KeyframeTrack track(keys, kBSpline);
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    const auto [velocity, acceleration] = jumpsAt(track, keys[i].time, 1e-5);
    EXPECT_LT(velocity, 1e-3) << "key " << i;
    EXPECT_LT(acceleration, 1e-2) << "key " << i;
  }
}

TEST(KeyframeSpline, BSplineStartsAtTheFirstKeyAndEndsAtTheLast) {
  SeededRandom rng;
  const std::vector<Keyframe> keys = randomKeys(rng);
  const KeyframeTrack track(keys, kBSpline);
  EXPECT_LE(difference(track.poseAt(keys.front().time), keys.front().pose), 1e-12);
  EXPECT_LE(difference(track.poseAt(std::nextafter(keys.back().time, 0.0)), keys.back().pose),
            1e-12);
  // Approximating: an interior key is not hit in general.
  EXPECT_GT(difference(track.poseAt(keys[2].time), keys[2].pose), 1e-3);
}

TEST(KeyframeSpline, LeftAndRightMultiplicationMoveTheCurveTheSameWay) {
  SeededRandom rng;
  const std::vector<Keyframe> keys = randomKeys(rng);
  const DQ g = rng.pose(5), h = rng.pose(5);
  std::vector<Keyframe> moved = keys;
  for (Keyframe& key : moved) key.pose = (g * key.pose * h).normalized();
  for (const KeyframeTrackOptions& o : {kSpline, kBSpline}) {
    const KeyframeTrack track(keys, o), moved_track(moved, o);
    for (int k = 0; k <= 200; ++k) {
      const double t = 4.6 * k / 200.0;
      EXPECT_LE(difference(moved_track.poseAt(t), g * track.poseAt(t) * h), 1e-12) << t;
    }
  }
}

TEST(KeyframeSpline, EquallySpacedHelixSamplesReproduceTheHelix) {
  // With T = 2π the helix of Example 2.7 is one screw motion: the body twist
  // (ω, v) = ((0, 0, 1), (0, α, β)) is constant.
  const HelixMotion helix(1.5, 0.4, 2.0 * std::numbers::pi);
  std::vector<Keyframe> keys;
  for (int i = 0; i <= 8; ++i) keys.push_back({0.7 * i, helix.poseAt(0.7 * i)});
  for (const KeyframeTrackOptions& o : {kSpline, kBSpline}) {
    const KeyframeTrack track(keys, o);
    for (int k = 0; k <= 400; ++k) {
      const double t = 5.6 * k / 400.0;
      EXPECT_LE(difference(track.poseAt(t), helix.poseAt(t)), 1e-12) << t;
    }
  }
}

TEST(KeyframeSpline, TwoKeysReduceToScLerp) {
  SeededRandom rng;
  for (int trial = 0; trial < 20; ++trial) {
    const DQ p = rng.pose(3), q = rng.pose(3);
    const std::vector<Keyframe> keys = {{1.0, p}, {3.5, q}};
    const ScLerpSegment<double> segment(p, q);
    for (const KeyframeTrackOptions& o : {kSpline, kBSpline}) {
      const KeyframeTrack track(keys, o);
      for (int k = 0; k <= 50; ++k) {
        const double s = k / 50.0;
        EXPECT_LE(difference(track.poseAt(1.0 + 2.5 * s), segment(s)), 1e-12) << s;
      }
    }
  }
}

TEST(KeyframeSpline, NoNaNForAntipodalKeysHalfTurnsTranslationsAndRepeatedPoses) {
  SeededRandom rng;
  const DQ p = rng.pose(2);
  const DQ half_turn = DQ::fromRotation(Quaterniond(0.0, 0.0, 1.0, 0.0));
  const DQ shift = DQ::fromTranslation({2.0, -1.0, 0.5});
  const std::vector<std::vector<Keyframe>> cases = {
      {{0, p}, {1, -p}, {2, p}, {3, -p}},  // antipodal coefficients
      {{0, p}, {1, p * half_turn}, {2, p * half_turn * half_turn}, {3, p}},  // half-turns
      {{0, DQ()}, {1, shift}, {1.5, shift * shift}, {4, DQ()}},              // pure translations
      {{0, p}, {1, p}, {2, p * shift}, {3, p * shift}, {5, p}},              // repeated poses
      {{0, p}, {1, p}},                                                      // nothing moves
  };
  for (std::size_t c = 0; c < cases.size(); ++c) {
    for (const KeyframeTrackOptions& o : {kSpline, kBSpline}) {
      const KeyframeTrack track(cases[c], o);
      for (int k = 0; k <= 300; ++k) {
        const double t = cases[c].back().time * k / 300.0;
        const PoseDerivatives d = track.derivativesAt(t);
        ASSERT_TRUE(d.pose.coefficients().allFinite()) << "case " << c << " t " << t;
        ASSERT_TRUE(d.body_twist.allFinite() && d.body_twist_derivative.allFinite())
            << "case " << c << " t " << t;
        ASSERT_TRUE(d.pose.isUnitRelative(1e-13)) << "case " << c << " t " << t;
      }
      if (o.interpolation == KeyframeInterpolation::kSpline) {
        for (const Keyframe& key : cases[c]) {
          EXPECT_LE(difference(track.poseAt(key.time), key.pose), 1e-12) << "case " << c;
        }
      }
    }
  }
  // Repeated poses stay put between them (the spline may overshoot elsewhere, not there in
  // the all-equal case).
  const KeyframeTrack still({{0, p}, {1, p}}, kSpline);
  EXPECT_LE(difference(still.poseAt(0.4), p), 1e-15);
}

TEST(KeyframeSpline, LargeTurnsInShortSegmentsStayFiniteInterpolatingAndC1) {
  // Keys 1 ms apart that turn by up to 170° beside segments of 1 and 3 s (a recorded trajectory
  // with a dropped sample): the fixed-point solve for the acceleration match does not converge
  // there. The spline keeps its best iterate: finite, through every key, velocity continuous.
  SeededRandom rng;
  std::vector<Keyframe> keys;
  double t = 0.0;
  for (int i = 0; i < 40; ++i) {
    t += std::array{0.001, 1.0, 3.0}[static_cast<std::size_t>(i % 3)];
    const Eigen::Vector3d axis = rng.vector() + Eigen::Vector3d(0.0, 0.0, 1e-3);
    const double angle = (i % 2 == 0 ? 170.0 : 90.0) * std::numbers::pi / 180.0;
    keys.push_back({t, DQ::fromRotationTranslation(
                           Quaterniond::fromAxisAngle(axis, angle),
                           Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0))});
  }
  const KeyframeTrack track(keys, kSpline);
  for (int k = 0; k <= 4000; ++k) {
    const PoseDerivatives d = track.derivativesAt(t * k / 4000.0);
    ASSERT_TRUE(d.pose.coefficients().allFinite() && d.body_twist.allFinite() &&
                d.body_twist_derivative.allFinite())
        << "t " << t * k / 4000.0;
  }
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    EXPECT_LE(difference(track.poseAt(keys[i].time), keys[i].pose), 1e-12) << "key " << i;
    const double delta = 1e-7;
    EXPECT_LE(jumpsAt(track, keys[i].time, delta).first,
              1e-3 * (1.0 + track.derivativesAt(keys[i].time).body_twist.norm()))
        << "velocity jumps at key " << i;
  }
}

TEST(KeyframeSpline, TheFixedPointSolveConverges) {
  SeededRandom rng;
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> times;
    std::vector<DualVector<double>> logs;
    DQ previous = rng.pose(3);
    times.push_back(0.0);
    for (int i = 0; i < 12; ++i) {
      DQ next = rng.pose(3);
      if (previous.primal().dot(next.primal()) < 0) next = -next;
      logs.push_back(log(previous.conjugated() * next));
      times.push_back(times.back() + rng.uniform(0.2, 2.0));
      previous = next;
    }
    const LieCubicSpline spline(times, logs);
    EXPECT_LT(spline.iterations(), kLieSplineMaxIterations) << "trial " << trial;
    EXPECT_LE(spline.residual(), kLieSplineTolerance) << "trial " << trial;
  }
}

}  // namespace
}  // namespace dqanim
