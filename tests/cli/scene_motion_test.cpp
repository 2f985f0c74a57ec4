// scene/scene_motion.hpp: motions from scene specs, parents composed, worldPoses().
#include "dqanim/scene/scene_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dqanim/kinematics/helix.hpp"
#include "dqanim/kinematics/keyframe_track.hpp"
#include "dqanim/scene/scene_parser.hpp"
#include "support/finite_differences.hpp"

namespace dqanim::scene {
namespace {

Scene parse(const std::string& text) {
  auto loaded = parseScene(text, "test.json", ".");
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
  return loaded.ok() ? loaded->scene : Scene{};
}

TEST(SceneMotionTest, HelixIsExample27) {
  const Scene s = parse(R"({"bodies": [{"name": "c", "mesh": {"primitive": "cube"},
      "motion": {"type": "helix", "alpha": 2, "beta": 0.5, "T": 3}}]})");
  auto m = SceneMotion::build(s);
  ASSERT_TRUE(m.ok());
  const HelixMotion helix(2, 0.5, 3);
  for (double t : {0.0, 0.3, 1.7, 2.9}) {
    EXPECT_EQ(m->worldPoses(t)[0], helix.poseAt(t)) << "t = " << t;
  }
}

TEST(SceneMotionTest, ChildWorldPoseIsParentTimesChild) {
  // Listed child first: the evaluation order must still be parents first.
  const Scene s = parse(R"({"bodies": [
      {"name": "child", "parent": "mid", "mesh": {"primitive": "cube"},
       "motion": {"type": "keyframes", "keys": [{"time": 0, "translation": [1, 0, 0]},
         {"time": 1, "translation": [0, 2, 0], "rotation": {"axis": [1, 0, 0], "angle_deg": 90}}]}},
      {"name": "mid", "parent": "root", "mesh": {"primitive": "cube"},
       "motion": {"type": "static", "translation": [0, 0, 3],
                  "rotation": {"axis": [0, 1, 0], "angle_deg": 30}}},
      {"name": "root", "mesh": {"primitive": "cube"}, "motion": {"type": "helix"}}]})");
  auto m = SceneMotion::build(s);
  ASSERT_TRUE(m.ok());
  for (double t : {0.0, 0.25, 0.8}) {
    const auto poses = m->worldPoses(t);
    const DualQuaterniond root = m->localMotion(2).poseAt(t);
    const DualQuaterniond mid = root * m->localMotion(1).poseAt(t);
    const DualQuaterniond child = mid * m->localMotion(0).poseAt(t);
    EXPECT_EQ(poses[2], root);
    EXPECT_EQ(poses[1], mid);
    EXPECT_EQ(poses[0], child);
    // The composed motion gives the same numbers.
    EXPECT_EQ(m->worldMotion(0).poseAt(t), child);
    // A point of the child lands where the matrices say.
    const Eigen::Vector3d p(0.5, -1, 2);
    const Eigen::Vector3d via_parts = root.transformPoint(
        m->localMotion(1).poseAt(t).transformPoint(m->localMotion(0).poseAt(t).transformPoint(p)));
    EXPECT_LT((poses[0].transformPoint(p) - via_parts).norm(), 1e-12);
  }
  EXPECT_EQ(m->parentIndex(0), 1);
  EXPECT_EQ(m->parentIndex(2), -1);
  EXPECT_NE(m->keyframeTrack(0), nullptr);
  EXPECT_EQ(m->keyframeTrack(1), nullptr);
}

// "origin": parent_T_body(t) = origin · motion(t). A link of length 2 turning about its far end
// through keys that hold only the rotation poses as the same link with the offset in every key.
TEST(SceneMotionTest, OriginSitsBetweenTheParentAndTheMotion) {
  const Scene s = parse(R"({"bodies": [
      {"name": "base", "mesh": {"primitive": "cube"}, "motion": {"type": "static",
       "translation": [0, 0, 1], "rotation": {"axis": [1, 0, 0], "angle_deg": 30}}},
      {"name": "with_origin", "parent": "base", "mesh": {"primitive": "cube"},
       "origin": {"translation": [2, 0, 0], "rotation": {"axis": [0, 1, 0], "angle_deg": 45}},
       "motion": {"type": "keyframes", "keys": [{"time": 0},
         {"time": 1, "rotation": {"axis": [0, 0, 1], "angle_deg": 90}}]}},
      {"name": "spelled_out", "parent": "base", "mesh": {"primitive": "cube"},
       "motion": {"type": "keyframes", "interpolation": "slerp", "keys": [
         {"time": 0, "translation": [2, 0, 0], "rotation": {"axis": [0, 1, 0], "angle_deg": 45}},
         {"time": 1, "translation": [2, 0, 0],
          "rotation": {"quaternion": [0.6532814824381883, 0.27059805007309845,
                                      0.27059805007309845, 0.6532814824381883]}}]}}]})");
  auto m = SceneMotion::build(s);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const DualQuaterniond origin = m->parentTMotion(1);
  EXPECT_NEAR((origin.translation() - Eigen::Vector3d(2, 0, 0)).norm(), 0, 1e-15);
  EXPECT_EQ(m->parentTMotion(0), DualQuaterniond());  // no origin: the identity
  for (double t : {0.0, 0.3, 1.0}) {
    const auto poses = m->worldPoses(t);
    const DualQuaterniond expected =
        poses[0] * origin * m->localMotion(1).poseAt(t);  // world_T_parent · origin · motion
    EXPECT_LT((poses[1].coefficients() - expected.coefficients()).norm(), 1e-15) << "t = " << t;
    EXPECT_EQ(m->worldMotion(1).poseAt(t), poses[1]) << "t = " << t;
    EXPECT_EQ(m->parentTBody(1, t), origin * m->localMotion(1).poseAt(t));
    EXPECT_LT(
        (m->worldTMotionFrame(1, t).coefficients() - (poses[0] * origin).coefficients()).norm(),
        1e-15);
    // The pivot: the body origin stays at base · (2, 0, 0) while the link turns.
    EXPECT_LT((poses[1].translation() - poses[0].transformPoint(Eigen::Vector3d(2, 0, 0))).norm(),
              1e-14);
  }
  // At the end both spell the same pose (the rotation about z after the origin's about y).
  const auto end = m->worldPoses(1.0);
  EXPECT_LT((end[1].coefficients() - end[2].coefficients()).norm(), 1e-12);
  // The body twist is the motion's own: a constant on the left does not change it.
  const auto derivatives = m->worldDerivatives(0.5);
  const PoseDerivatives own = m->localMotion(1).derivativesAt(0.5);
  EXPECT_LT((derivatives[1].body_twist - own.body_twist).norm(), 1e-14);
  EXPECT_LT((derivatives[1].pose.coefficients() - m->worldPoses(0.5)[1].coefficients()).norm(),
            1e-15);
}

TEST(SceneMotionTest, KeyframesFollowTheSpecOptions) {
  const Scene s = parse(R"({"bodies": [{"name": "b", "mesh": {"primitive": "cube"},
      "motion": {"type": "keyframes", "interpolation": "nlerp", "translation": "lagrange",
        "keys": [{"time": 0}, {"time": 1, "translation": [1, 1, 0]},
                 {"time": 2, "translation": [3, 0, 0], "rotation": {"axis": [0, 0, 1], "angle_deg": 170}}]}}]})");
  auto m = SceneMotion::build(s);
  ASSERT_TRUE(m.ok());
  const KeyframeTrack* track = m->keyframeTrack(0);
  ASSERT_NE(track, nullptr);
  EXPECT_EQ(track->options().interpolation, KeyframeInterpolation::kNLerp);
  EXPECT_EQ(track->options().translation, TranslationInterpolation::kLagrange);
  EXPECT_EQ(m->worldPoses(0.7)[0], track->poseAt(0.7));
}

TEST(SceneMotionTest, ExtremeValuesGiveFinitePoses) {
  // Huge and tiny translations, keys 1e-12 apart, antipodal and half-turn keys.
  const Scene s = parse(R"({"bodies": [
      {"name": "huge", "mesh": {"primitive": "cube"}, "motion": {"type": "keyframes", "keys": [
        {"time": 0, "translation": [1e6, -1e6, 1e6]},
        {"time": 1, "translation": [-1e6, 1e6, 0], "rotation": {"axis": [0, 0, 1], "angle_deg": 180}}]}},
      {"name": "tiny", "mesh": {"primitive": "cube"}, "motion": {"type": "keyframes", "keys": [
        {"time": 0, "translation": [1e-9, 0, 0]},
        {"time": 1e-12, "translation": [0, 1e-9, 0], "rotation": {"axis": [1, 0, 0], "angle_deg": 1e-7}}]}},
      {"name": "antipodal", "mesh": {"primitive": "cube"}, "motion": {"type": "keyframes",
        "interpolation": "slerp", "shortest_path": false, "keys": [
        {"time": 0, "rotation": {"quaternion": [1, 0, 0, 0]}},
        {"time": 1, "rotation": {"quaternion": [-1, 0, 0, 0]}}]}},
      {"name": "half_turn", "mesh": {"primitive": "cube"}, "motion": {"type": "keyframes",
        "interpolation": "sclerp", "keys": [
        {"time": 0}, {"time": 1, "translation": [2, 0, 0], "rotation": {"axis": [0, 1, 0], "angle_deg": 180}}]}}]})");
  auto m = SceneMotion::build(s);
  ASSERT_TRUE(m.ok());
  for (double t : {0.0, 5e-13, 1e-12, 0.5, 1.0}) {
    for (const DualQuaterniond& q : m->worldPoses(t)) {
      EXPECT_TRUE(q.coefficients().allFinite()) << "t = " << t << ": " << q;
      EXPECT_NEAR(q.primal().norm(), 1.0, 1e-9);
    }
  }
}

TEST(SceneMotionTest, MotionPolynomialLinkageEndsAtThePose) {
  // Example 6.24; both factorizations end at the pose of P.
  for (int order : {0, 1}) {
    const Scene s = parse(R"({"time": {"start": 0, "end": 2}, "bodies": [{"name": "p",
        "mesh": {"primitive": "cube"}, "motion": {"type": "motion_polynomial",
        "coefficients": [[-1, 1, 0, 2, -2, 0, -1, -1], [-1, 1, -1, -2, 0, -1, 1, -2],
                         [1, 0, 0, 0, 0, 0, 0, 0]], "order": )" +
                          std::to_string(order) + R"(, "linkage": true}}]})");
    auto m = SceneMotion::build(s);
    ASSERT_TRUE(m.ok()) << m.error().message;
    const PolynomialMotion* p = m->polynomialMotion(0);
    ASSERT_NE(p, nullptr);
    ASSERT_EQ(p->factors().size(), 2u);
    // "full": the sweep starts and ends at t = ∞, the identity for a monic P.
    EXPECT_TRUE(m->worldPoses(0)[0].isSamePose(DualQuaterniond(), 1e-12));
    EXPECT_TRUE(m->worldPoses(2)[0].isSamePose(DualQuaterniond(), 1e-12));
    for (double t : {0.0, 0.3, 1.0, 1.7, 2.0}) {
      const DualQuaterniond pose = m->worldPoses(t)[0];
      EXPECT_TRUE(pose.coefficients().allFinite());
      EXPECT_TRUE(p->linkPoses(t).back().isSamePose(pose, 1e-12))
          << "order " << order << ", t " << t;
      EXPECT_EQ(p->jointAxes(t).size(), 2u);
    }
  }
  const Scene bad = parse(R"({"bodies": [{"name": "p", "mesh": {"primitive": "cube"},
      "motion": {"type": "motion_polynomial", "coefficients": [[-1, 1, 0, 2, -2, 0, -1, -1],
        [-1, 1, -1, -2, 0, -1, 1, -2], [1, 0, 0, 0, 0, 0, 0, 0]], "order": 1}},
      {"name": "q", "mesh": {"primitive": "cube"}, "motion": {"type": "motion_polynomial",
        "coefficients": [[1, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 1, 0, 0, 0]]}}]})");
  auto m = SceneMotion::build(bad);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message.rfind("/bodies/1/motion: not a motion polynomial", 0), 0u)
      << m.error().message;
}

/// One body with the given "motion_polynomial" fields (after "type").
Scene polynomialScene(const std::string& fields) {
  return parse(R"({"time": {"start": 0, "end": 2}, "bodies": [{"name": "p",
      "mesh": {"primitive": "cube"}, "motion": {"type": "motion_polynomial", )" +
               fields + "}}]}");
}

const char* const kExample624Coefficients =
    R"([[-1, 1, 0, 2, -2, 0, -1, -1], [-1, 1, -1, -2, 0, -1, 1, -2], [1, 0, 0, 0, 0, 0, 0, 0]])";

/// Example 6.24's coefficients times `factor`, as JSON with round-trip digits.
std::string example624Times(double factor) {
  const double c[3][8] = {
      {-1, 1, 0, 2, -2, 0, -1, -1}, {-1, 1, -1, -2, 0, -1, 1, -2}, {1, 0, 0, 0, 0, 0, 0, 0}};
  std::string out = "[";
  for (int i = 0; i < 3; ++i) {
    out += i ? ", [" : "[";
    for (int k = 0; k < 8; ++k) {
      char number[32];
      std::snprintf(number, sizeof number, "%.17g", c[i][k] * factor);
      out += (k ? ", " : "") + std::string(number);
    }
    out += "]";
  }
  return out + "]";
}

/// Every world pose, link pose and joint axis at a few times is finite; returns the poses.
std::vector<DualQuaterniond> finitePoses(const SceneMotion& m) {
  std::vector<DualQuaterniond> poses;
  for (double t : {0.0, 0.3, 1.0, 1.7, 2.0}) {
    const DualQuaterniond pose = m.worldPoses(t)[0];
    EXPECT_TRUE(pose.coefficients().allFinite()) << t;
    EXPECT_TRUE(pose.isUnit(1e-12)) << t;
    poses.push_back(pose);
    if (const PolynomialMotion* p = m.polynomialMotion(0); p != nullptr && p->linkage()) {
      EXPECT_TRUE(p->linkPoses(t).back().isSamePose(pose, 1e-9)) << t;
      for (const Line<double>& axis : p->jointAxes(t)) {
        EXPECT_TRUE(axis.direction.allFinite() && axis.moment.allFinite()) << t;
      }
    }
  }
  return poses;
}

// Was: "dqanim::MotionPolynomialMotion::MotionPolynomialMotion(): the leading coefficient is not
// invertible" (abort): `factor` dropped a zero leading coefficient, the scene did not.
TEST(SceneMotionTest, RegressionZeroLeadingCoefficientIsDroppedAsByFactor) {
  const std::string padded = std::string(kExample624Coefficients);
  const std::string with_zero =
      padded.substr(0, padded.size() - 1) + ", [0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0]]";
  auto plain = SceneMotion::build(polynomialScene(std::string("\"coefficients\": ") +
                                                  kExample624Coefficients + ", \"linkage\": true"));
  auto zero =
      SceneMotion::build(polynomialScene("\"coefficients\": " + with_zero + ", \"linkage\": true"));
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  ASSERT_TRUE(zero.ok()) << zero.error().message;
  const std::vector<DualQuaterniond> a = finitePoses(*plain), b = finitePoses(*zero);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].coefficients(), b[i].coefficients());
}

// Was: "order" k enumerated the first k + 1 factorizations: 2147483647 with 13 factors threw
// std::bad_alloc, 2000000 took 28 s and 2.3 GB.
TEST(SceneMotionTest, RegressionAHugeOrderIsDecodedNotEnumerated) {
  // H_k = k/8 + i + (k/4) j + 0.5 k about an axis through (0, k/8, 0): distinct quadratic
  // factors, every number exact in binary (so the product is on the Study quadric to rounding).
  std::string factors = "[";
  for (int k = 0; k < 13; ++k) {
    const double a = k / 8.0;
    const double h[8] = {a, 1.0, k / 4.0, 0.5, 0.0, a * 0.5, 0.0, -a};  // d = (0, a, 0) × h
    factors += k ? ", [" : "[";
    for (int c = 0; c < 8; ++c) factors += (c ? ", " : "") + std::to_string(h[c]);
    factors += "]";
  }
  factors += "]";
  for (const char* order : {"2147483647", "2000000", "0"}) {
    auto m = SceneMotion::build(polynomialScene("\"factors\": " + factors +
                                                ", \"order\": " + order + ", \"linkage\": true"));
    ASSERT_TRUE(m.ok()) << m.error().message;
    ASSERT_EQ(m->polynomialMotion(0)->factors().size(), 13u);
    finitePoses(*m);
  }
}

// Was: aborts in the root finder ("odd root count") for coefficients whose squares overflow.
TEST(SceneMotionTest, RegressionHugeAndTinyPolynomialsMoveAsTheirUnscaledSelves) {
  // t + 2^515 i: a rotation about i, whatever the size of the number.
  auto huge = SceneMotion::build(polynomialScene(
      R"("coefficients": [[0, 1e155, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0, 0, 0]], "linkage": true)"));
  ASSERT_TRUE(huge.ok()) << huge.error().message;
  for (const DualQuaterniond& pose : finitePoses(*huge)) {
    EXPECT_LT(pose.translation().norm(), 1e-12);
    EXPECT_LT(std::abs(pose.primal().y()) + std::abs(pose.primal().z()), 1e-12);
  }
  EXPECT_EQ(huge->polynomialMotion(0)->factors()[0].coefficients()[1], -1e155);
  // A power of two times Example 6.24 is the same motion, to the last digit.
  auto plain = SceneMotion::build(
      polynomialScene(std::string("\"coefficients\": ") + kExample624Coefficients));
  auto tiny = SceneMotion::build(
      polynomialScene("\"coefficients\": " + example624Times(std::ldexp(1.0, -1000))));
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  ASSERT_TRUE(tiny.ok()) << tiny.error().message;
  const std::vector<DualQuaterniond> a = finitePoses(*plain), b = finitePoses(*tiny);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].coefficients(), b[i].coefficients());
  // A parameter range far beyond where P(t) is representable.
  auto wide = SceneMotion::build(
      polynomialScene(std::string("\"coefficients\": ") + kExample624Coefficients +
                      R"(, "parameter": [-1e300, 1e300], "linkage": true)"));
  ASSERT_TRUE(wide.ok()) << wide.error().message;
  finitePoses(*wide);
}

TEST(SceneMotionTest, FactorsWhoseProductOverflowsAreRefused) {
  auto m = SceneMotion::build(polynomialScene(
      R"("factors": [[0, 1e200, 0, 0, 0, 0, 0, 0], [0, 0, 1e200, 0, 0, 0, 0, 0]])"));
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message,
            "/bodies/0/motion: the product (t - H1)...(t - Hn) of the factors has coefficients "
            "beyond the range of double");
}

TEST(SceneMotionTest, MotionErrorsNameTheBody) {
  Scene s;
  BodySpec b;
  b.name = "k";
  KeyframesSpec keys;  // no keys: refused
  b.motion = keys;
  s.bodies.push_back(b);
  auto m = SceneMotion::build(s);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message.rfind("/bodies/0/motion: ", 0), 0u) << m.error().message;
}

TEST(SceneMotionTest, ThroughPosesPassesThroughThePosesAndDrawsTheClosedLoop) {
  // Parameters 0, 1, ∞ over the full sweep: the pose at t = ∞ is the start of the scene time.
  const Scene s = parse(R"({"bodies": [{"name": "b", "mesh": {"primitive": "cube"},
      "motion": {"type": "through_poses", "linkage": true,
                 "poses": [{"translation": [0, 0, 0]},
                           {"translation": [1, 0, 0.5], "rotation": {"axis": [0, 0, 1], "angle_deg": 90}},
                           {"translation": [1, 1, 1], "rotation": {"axis": [1, 0, 0], "angle_deg": 180}}]}}]})");
  auto m = SceneMotion::build(s);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const DualQuaterniond last = DualQuaterniond::fromRotationTranslation(
      Quaterniond::fromAxisAngle({1, 0, 0}, std::acos(-1.0)), {1, 1, 1});
  EXPECT_TRUE(m->worldPoses(0.0)[0].isSamePose(last, 1e-12));
  const PolynomialMotion* p = m->polynomialMotion(0);
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->chainCount(), 2u);
  // Both chains carry the end effector.
  for (double t : {0.1, 0.5, 0.8}) {
    for (std::size_t c = 0; c < 2; ++c) {
      EXPECT_TRUE(p->linkPoses(t, c).back().isSamePose(p->poseAt(t), 1e-10)) << t << " " << c;
    }
  }
}

TEST(SceneMotionTest, ADriveTurnsItsJointAtConstantSpeed) {
  const Scene s = parse(R"({"time": {"start": 0, "end": 4}, "bodies": [{"name": "b",
      "mesh": {"primitive": "cube"}, "motion": {"type": "motion_polynomial",
      "coefficients": [[-1, 1, 0, 2, -2, 0, -1, -1], [-1, 1, -1, -2, 0, -1, 1, -2],
                       [1, 0, 0, 0, 0, 0, 0, 0]], "drive": {"joint": 1, "speed_deg_per_s": 30}}}]})");
  auto m = SceneMotion::build(s);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const PolynomialMotion* p = m->polynomialMotion(0);
  ASSERT_NE(p, nullptr);
  for (double time : {0.5, 1.0, 2.5, 3.9}) {
    // The angle measured between links 1 and 2 (the driven joint 1): 30° per second.
    const std::vector<DualQuaterniond> links = p->linkPoses(time);
    const DualQuaterniond relative = links[1].conjugated() * links[2];
    const double angle = 2.0 * std::acos(std::min(1.0, std::abs(relative.primal().w())));
    const double expected = 30.0 * time * std::acos(-1.0) / 180.0;
    EXPECT_NEAR(angle, std::min(expected, 2.0 * std::acos(-1.0) - expected), 1e-10) << time;
    EXPECT_TRUE(links.back().isSamePose(p->poseAt(time), 1e-12));
  }
}

// θ = ω t overflowed at 1e308 °/s and the pose's primal part was NaN: DualQuaternion::normalized()
// aborted. A speed whose angle over the scene or whose rate squared overflows is refused.
TEST(SceneMotionTest, RegressionADriveOf1e308DegreesPerSecondIsRefused) {
  const Scene s = parse(R"({"time": {"start": 0, "end": 4}, "bodies": [{"name": "b",
      "mesh": {"primitive": "cube"}, "motion": {"type": "motion_polynomial",
      "coefficients": [[-1, 1, 0, 2, -2, 0, -1, -1], [-1, 1, -1, -2, 0, -1, 1, -2],
                       [1, 0, 0, 0, 0, 0, 0, 0]], "drive": {"joint": 1, "speed_deg_per_s": 1e308}}}]})");
  auto m = SceneMotion::build(s);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message,
            "/bodies/0/motion: the drive's speed_deg_per_s 1e+308 is beyond double precision: the "
            "joint angle over the scene's 4 s or its rate squared overflows");
}

// The analytic derivatives of a polynomial motion follow the jet of its homogeneous parameter:
// the whole-motion sweep, a parameter range (with |t| > 1, the scaled branch) and a drive.
TEST(SceneMotionTest, PolynomialMotionDerivativesMatchFiniteDifferences) {
  const std::string coefficients = R"("coefficients": [[-1, 1, 0, 2, -2, 0, -1, -1],
      [-1, 1, -1, -2, 0, -1, 1, -2], [1, 0, 0, 0, 0, 0, 0, 0]])";
  for (const std::string& options :
       {std::string(R"("parameter": "full")"), std::string(R"("parameter": [-3, 5])"),
        std::string(R"("drive": {"joint": 0, "speed_deg_per_s": 40})")}) {
    const Scene s = parse(R"({"time": {"start": 1, "end": 5}, "bodies": [{"name": "b",
        "mesh": {"primitive": "cube"}, "motion": {"type": "motion_polynomial", )" +
                          coefficients + ", " + options + "}}]}");
    auto m = SceneMotion::build(s);
    ASSERT_TRUE(m.ok()) << m.error().message;
    const Motion& motion = m->localMotion(0);
    for (double time : {1.2, 2.0, 3.3, 4.9}) {
      const PoseDerivatives analytic = motion.derivativesAt(time);
      const PoseDerivatives numeric = test::finiteDifferences(motion, time, 1e-4);
      EXPECT_TRUE(analytic.pose.isSamePose(motion.poseAt(time), 0.0)) << options << " " << time;
      const double scale = 1.0 + analytic.body_twist.cwiseAbs().maxCoeff() +
                           analytic.body_twist_derivative.cwiseAbs().maxCoeff();
      EXPECT_LE((analytic.body_twist - numeric.body_twist).cwiseAbs().maxCoeff(), 1e-7 * scale)
          << options << " at " << time << "\n analytic " << analytic.body_twist.transpose()
          << "\n numeric  " << numeric.body_twist.transpose();
      EXPECT_LE(
          (analytic.body_twist_derivative - numeric.body_twist_derivative).cwiseAbs().maxCoeff(),
          1e-5 * scale)
          << options << " at " << time;
    }
  }
}

}  // namespace
}  // namespace dqanim::scene
