#include "dqanim/kinematics/keyframe_track.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;
using Vec3 = Eigen::Vector3d;
using Quat = Quaterniond;
using DQ = DualQuaterniond;

/// Keys at the non-equidistant times 0, 0.5, 2, 2.25, 4 with random poses.
std::vector<Keyframe> randomKeys(SeededRandom& rng) {
  std::vector<Keyframe> keys;
  for (double t : {0.0, 0.5, 2.0, 2.25, 4.0}) keys.push_back({t, rng.pose(3)});
  return keys;
}

KeyframeTrackOptions options(
    KeyframeInterpolation interpolation,
    TranslationInterpolation translation = TranslationInterpolation::kLinear,
    bool shortest_path = true) {
  KeyframeTrackOptions o;
  o.interpolation = interpolation;
  o.translation = translation;
  o.shortest_path = shortest_path;
  return o;
}

const KeyframeTrackOptions kAllModes[] = {
    options(KeyframeInterpolation::kScLerp),
    options(KeyframeInterpolation::kSlerp),
    options(KeyframeInterpolation::kSlerp, TranslationInterpolation::kLagrange),
    options(KeyframeInterpolation::kNLerp),
    options(KeyframeInterpolation::kNLerp, TranslationInterpolation::kLagrange),
    options(KeyframeInterpolation::kScLerp, TranslationInterpolation::kLinear, false),
    options(KeyframeInterpolation::kSlerp, TranslationInterpolation::kLinear, false),
};

TEST(KeyframeTrack, PassesThroughTheKeysAndClamps) {
  SeededRandom rng;
  const std::vector<Keyframe> keys = randomKeys(rng);
  for (const KeyframeTrackOptions& o : kAllModes) {
    const KeyframeTrack track(keys, o);
    for (const Keyframe& key : keys) {
      EXPECT_TRUE(track.poseAt(key.time).isSamePose(key.pose, 1e-13)) << key.time;
      EXPECT_TRUE(track.poseAt(key.time).isUnit(1e-14));
    }
    EXPECT_TRUE(track.poseAt(-5.0).isSamePose(keys.front().pose, 0.0));
    EXPECT_TRUE(track.poseAt(4.0 + 1e-9).isSamePose(keys.back().pose, 0.0));
    EXPECT_TRUE(track.poseAt(1e300).isSamePose(keys.back().pose, 0.0));
    EXPECT_EQ(track.startTime(), 0.0);
    EXPECT_EQ(track.endTime(), 4.0);
    for (double t = 0; t < 4; t += 0.05) EXPECT_TRUE(track.poseAt(t).isUnit(1e-14)) << t;
  }
}

TEST(KeyframeTrack, IsContinuousAtTheKeys) {
  // C⁰ (not C¹): the left limit equals the key; with shortest path even as dual quaternions.
  SeededRandom rng;
  const std::vector<Keyframe> keys = randomKeys(rng);
  for (const KeyframeTrackOptions& o : kAllModes) {
    const KeyframeTrack track(keys, o);
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
      const double t = keys[i].time;
      const DQ left = track.poseAt(t - 1e-9), at = track.poseAt(t);
      if (o.shortest_path) {
        EXPECT_DQ_NEAR(left, at, 1e-7);
      } else {
        EXPECT_TRUE(left.isSamePose(at, 1e-7));
      }
    }
  }
}

TEST(KeyframeTrack, ScLerpSegmentsAreScLerpBetweenTheirKeys) {
  SeededRandom rng;
  const std::vector<Keyframe> keys = randomKeys(rng);
  const KeyframeTrack track(keys);  // the default: ScLerp with shortest path
  EXPECT_EQ(track.options().interpolation, KeyframeInterpolation::kScLerp);
  ASSERT_EQ(track.segmentCount(), keys.size() - 1);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    for (double s : {0.1, 0.5, 0.9}) {
      const double t = keys[i].time + s * (keys[i + 1].time - keys[i].time);
      EXPECT_EQ(track.segmentAt(t), i);
      EXPECT_TRUE(
          track.poseAt(t).isSamePose(sclerpShortestPath(keys[i].pose, keys[i + 1].pose, s), 1e-13))
          << t;
    }
    // The segment's screw axis, in the parent frame, is the axis of Q_{i+1} Q_i*.
    const Screw<double> screw = track.segmentScrew(i);
    const Screw<double> direct =
        toScrew(track.segment(i).end() * track.segment(i).start().conjugated());
    EXPECT_MATRIX_NEAR(screw.direction, direct.direction, 0.0);
    EXPECT_LE(screw.angle, std::numbers::pi + 1e-12);  // shortest path
  }
}

TEST(KeyframeTrack, SlerpRotationWithLinearOrLagrangeTranslation) {
  SeededRandom rng;
  const std::vector<Keyframe> keys = randomKeys(rng);
  std::vector<double> times;
  std::vector<Vec3> points;
  for (const Keyframe& k : keys) {
    times.push_back(k.time);
    points.push_back(k.pose.translation());
  }
  const LagrangeCurve lagrange(times, points);
  const KeyframeTrack linear(keys, options(KeyframeInterpolation::kSlerp));
  const KeyframeTrack poly(
      keys, options(KeyframeInterpolation::kSlerp, TranslationInterpolation::kLagrange));
  const KeyframeTrack nlerped(keys, options(KeyframeInterpolation::kNLerp));
  for (double t = 0.01; t < 4; t += 0.13) {
    const std::size_t i = linear.segmentAt(t);
    const double s = (t - times[i]) / (times[i + 1] - times[i]);
    const Quat r0 = keys[i].pose.rotation(), r1 = keys[i + 1].pose.rotation();
    EXPECT_TRUE(linear.poseAt(t).rotation().isSameRotation(slerpShortestPath(r0, r1, s), 1e-14));
    EXPECT_MATRIX_NEAR(linear.poseAt(t).translation(), (1 - s) * points[i] + s * points[i + 1],
                       1e-13);
    EXPECT_TRUE(poly.poseAt(t).rotation().isSameRotation(slerpShortestPath(r0, r1, s), 1e-14));
    EXPECT_MATRIX_NEAR(poly.poseAt(t).translation(), lagrange(t), 1e-13);
    EXPECT_TRUE(nlerped.poseAt(t).rotation().isSameRotation(nlerpShortestPath(r0, r1, s), 1e-14));
  }
}

TEST(KeyframeTrack, ShortestPathOffFollowsTheCoefficients) {
  // Two keys with ⟨Q0, Q1⟩ < 0: a quarter turn about z given with the negative sign.
  const DQ q0;
  const DQ q1 = -DQ::fromRotation(Quat::fromAxisAngle(Vec3::UnitZ(), std::numbers::pi / 2));
  ASSERT_LT(q0.primal().dot(q1.primal()), 0.0);
  const std::vector<Keyframe> keys = {{0.0, q0}, {1.0, q1}};
  for (KeyframeInterpolation mode :
       {KeyframeInterpolation::kScLerp, KeyframeInterpolation::kSlerp}) {
    const KeyframeTrack near_way(keys, options(mode, TranslationInterpolation::kLinear, true));
    const KeyframeTrack long_way(keys, options(mode, TranslationInterpolation::kLinear, false));
    // Halfway: a turn by π/4 the short way, by (2π − π/2)/2 = 3π/4 the other way round (−z).
    EXPECT_NEAR(near_way.poseAt(0.5).rotation().angle(), std::numbers::pi / 4, 1e-15);
    EXPECT_NEAR(long_way.poseAt(0.5).rotation().angle(), 3 * std::numbers::pi / 4, 1e-15);
    EXPECT_MATRIX_NEAR(near_way.poseAt(0.5).rotation().axis(), Vec3::UnitZ(), 1e-15);
    EXPECT_MATRIX_NEAR(long_way.poseAt(0.5).rotation().axis(), -Vec3::UnitZ(), 1e-15);
  }
}

// NLerp without the shortest path between Q and −Q (the same pose) aborted at the midpoint
// ("dqanim::nlerp(): Lerp is zero"): a trajectory file whose rows flip the quaternion's sign,
// read with "interpolation": "nlerp", "shortest_path": false. Lerp = (1 − 2s) Q1 is ±Q1 on both
// sides, so the rotation stands still; at s = ½ it is the first key's.
TEST(KeyframeTrack, RegressionNLerpBetweenAntipodalKeysAsGivenStandsStillInsteadOfAborting) {
  const DQ q0 = DQ::fromRotationTranslation(Quat::fromAxisAngle(Vec3::UnitX(), 0.5), Vec3(1, 2, 3));
  const std::vector<Keyframe> keys = {{0.0, q0}, {2.0, -q0}};
  const KeyframeTrack track(
      keys, options(KeyframeInterpolation::kNLerp, TranslationInterpolation::kLinear, false));
  ASSERT_LT(track.keys()[0].pose.primal().dot(track.keys()[1].pose.primal()), 0.0)
      << "the keys' signs are kept";
  for (const double t : {0.5, 1.0, 1.5}) {
    const DQ pose = track.poseAt(t);
    EXPECT_TRUE(pose.coefficients().allFinite()) << t;
    EXPECT_NEAR(std::abs(pose.rotation().dot(q0.rotation())), 1.0, 1e-15) << t;
    EXPECT_MATRIX_NEAR(pose.translation(), Vec3(1, 2, 3), 1e-14);
  }
  EXPECT_MATRIX_NEAR(track.poseAt(1.0).coefficients(), q0.coefficients(), 1e-15);
  const PoseDerivatives d = track.derivativesAt(1.0);
  EXPECT_TRUE(d.body_twist.allFinite());
  EXPECT_NEAR(d.body_twist.head<3>().norm(), 0.0, 1e-15);
}

TEST(KeyframeTrack, SingleKeyAndSegmentSearch) {
  SeededRandom rng;
  const DQ pose = rng.pose();
  const KeyframeTrack one({{1.5, pose}});
  EXPECT_EQ(one.segmentCount(), 0u);
  for (double t : {-1.0, 1.5, 9.0}) EXPECT_EQ(one.poseAt(t), pose);

  const KeyframeTrack track(randomKeys(rng));
  EXPECT_EQ(track.segmentAt(-1.0), 0u);
  EXPECT_EQ(track.segmentAt(0.0), 0u);
  EXPECT_EQ(track.segmentAt(0.5), 1u);
  EXPECT_EQ(track.segmentAt(2.1), 2u);
  EXPECT_EQ(track.segmentAt(2.25), 3u);
  EXPECT_EQ(track.segmentAt(4.0), 3u);
  EXPECT_EQ(track.segmentAt(1e9), 3u);
}

TEST(KeyframeTrack, CornerCaseKeys) {
  // Identical consecutive poses, antipodal copies (−Q, the same pose), exact half-turns and a
  // pure translation, in every mode: no NaN, unit, and the right pose where it is determined.
  const DQ a = DQ::fromTranslation(Vec3(1, 2, 3));
  const DQ half_turn = DQ::fromRotationTranslation(Quat(0, 1, 0, 0), Vec3(1, 2, 3));
  const std::vector<Keyframe> keys = {
      {0.0, a}, {1.0, a}, {2.0, -a}, {3.0, half_turn}, {4.0, DQ::fromTranslation(Vec3(-1, 0, 0))}};
  for (const KeyframeTrackOptions& o : kAllModes) {
    if (!o.shortest_path && o.interpolation == KeyframeInterpolation::kNLerp) continue;
    const KeyframeTrack track(keys, o);
    for (double t = 0; t <= 4; t += 0.0625) {
      const DQ q = track.poseAt(t);
      EXPECT_FALSE(q.coefficients().hasNaN()) << t;
      EXPECT_TRUE(q.isUnit(1e-14)) << t;
    }
    // Between a key and the same pose (±) the body rests when the path is shortest (except with
    // the Lagrange polynomial, which is one curve through all keys and does not rest).
    if (o.translation == TranslationInterpolation::kLagrange) {
      EXPECT_FALSE(track.poseAt(0.5).isSamePose(a, 1e-3));
      continue;
    }
    EXPECT_TRUE(track.poseAt(0.5).isSamePose(a, 1e-15));
    if (o.shortest_path) {
      EXPECT_TRUE(track.poseAt(1.5).isSamePose(a, 1e-15));
    }
    // From the half-turn (with the same translation) to the pure translation.
    EXPECT_TRUE(track.poseAt(3.0).isSamePose(half_turn, 1e-15));
  }
}

TEST(KeyframeTrack, ValidateKeyframes) {
  const DQ pose;
  EXPECT_EQ(validateKeyframes(std::vector<Keyframe>{{0.0, pose}, {1.0, pose}}), "");
  EXPECT_EQ(validateKeyframes({}), "a keyframe track needs at least one key");
  EXPECT_EQ(validateKeyframes(std::vector<Keyframe>{{0.0, pose}, {1.0, pose}, {1.0, pose}}),
            "key 2: time 1 is not later than key 1's time 1; key times must increase strictly");
  EXPECT_EQ(validateKeyframes(std::vector<Keyframe>{{0.0, pose}, {NAN, pose}}),
            "key 1: the time is not a finite number");
  const DQ not_unit(Quat(2, 0, 0, 0), Quat::zero());
  EXPECT_EQ(validateKeyframes(std::vector<Keyframe>{{0.0, not_unit}}),
            "key 0: the pose is not a unit dual quaternion (|Q1|^2 = 4, Study residual 0)");
}

TEST(KeyframeTrack, TheStudyResidualIsJudgedAgainstTheTranslation) {
  // A unit pose 1e9 away, rounded to doubles, has a residual of about 1e-7 (ε·|t|): accepted,
  // as the same pose 1 away is. The same relative defect as a real error (a dual part with a
  // component along Q1 of 1e-6 of its size) is refused at any size.
  const Quat r = Quat::fromAxisAngle(Eigen::Vector3d(1, 2, 3).normalized(), 0.7);
  for (double size : {1.0, 1e9, 1e12}) {
    SCOPED_TRACE(size);
    const DQ far = DQ::fromRotationTranslation(r, size * Eigen::Vector3d(0.3, -0.8, 0.52));
    EXPECT_EQ(validateKeyframes(std::vector<Keyframe>{{0.0, far}}), "");
    const DQ sheared(far.primal(), far.dual() + far.primal() * (1e-6 * far.dual().norm()));
    EXPECT_NE(validateKeyframes(std::vector<Keyframe>{{0.0, sheared}}), "");
  }
}

TEST(KeyframeTrackDeathTest, PreconditionMessages) {
  const DQ pose;
  EXPECT_DEATH(KeyframeTrack({}), "dqanim::KeyframeTrack::KeyframeTrack\\(\\): no keys");
  EXPECT_DEATH(KeyframeTrack({{1.0, pose}, {0.5, pose}}),
               "dqanim::KeyframeTrack::KeyframeTrack\\(\\): key times must increase strictly");
  EXPECT_DEATH(KeyframeTrack({{0.0, pose}, {INFINITY, pose}}),
               "dqanim::KeyframeTrack::KeyframeTrack\\(\\): key times must be finite");
  EXPECT_DEATH(KeyframeTrack({{0.0, DQ(Quat(1, 1, 0, 0), Quat::zero())}}),
               "dqanim::KeyframeTrack::KeyframeTrack\\(\\): key poses must be unit");
  const KeyframeTrack one({{0.0, pose}});
  EXPECT_DEATH(one.segmentAt(0.0),
               "dqanim::KeyframeTrack::segmentAt\\(\\): the track has a single key");
  EXPECT_DEATH(one.poseAt(NAN), "dqanim::KeyframeTrack::poseAt\\(\\): t is NaN");
  EXPECT_DEATH(one.segment(0),
               "dqanim::KeyframeTrack::segment\\(\\): the segment index is out of range");
}

}  // namespace
}  // namespace dqanim
