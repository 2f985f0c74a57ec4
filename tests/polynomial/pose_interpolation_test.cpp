#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "dqanim/kinematics/polynomial/motion_polynomial_motion.hpp"
#include "polynomial/polynomial_test_support.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::dq;
using test::SeededRandom;
using P = ProjectiveParameter;

/// The projective distance of C(t) from `pose`: C(t) scaled to a unit primal part, its sign
/// aligned with the pose, max |difference| relative to max(1, |pose|∞).
double projectiveDistance(const DualQuaternionPolynomiald& c, P t, const DualQuaterniond& pose) {
  DualQuaterniond v = c.evaluateHomogeneous(t.a, t.b);
  v = v / v.primal().norm();
  const DualQuaterniond unit = pose / pose.primal().norm();
  if (v.primal().dot(unit.primal()) < 0) v = -v;
  return (v.coefficients() - unit.coefficients()).cwiseAbs().maxCoeff() /
         std::max(1.0, unit.coefficients().cwiseAbs().maxCoeff());
}

/// The coefficients of C scaled so that its leading coefficient is that of `reference`'s (both
/// with invertible leading coefficients): equal for the same curve in the same parameter.
double curveDifference(const DualQuaternionPolynomiald& c, const DualQuaternionPolynomiald& ref) {
  const DualQuaternionPolynomiald a = c.monic().value(), b = ref.monic().value();
  return a.maxCoefficientDifference(b) / b.maxAbsCoefficient();
}

std::string describe(const std::vector<P>& t) {
  std::string s;
  for (const P& x : t) s += (x.isInfinite() ? std::string("inf") : std::to_string(x.value())) + " ";
  return s;
}

TEST(PoseInterpolation, TheCurvePassesThroughEachPoseOnTheStudyQuadric) {
  SeededRandom random(20050101);
  const std::vector<std::vector<P>> parameter_sets = {
      {},  // the defaults 0, 1, ∞
      {P::finite(0.3), P::finite(-1.2), P::finite(2.0)},
      {P::infinity(), P::finite(0.0), P::finite(1.0)},
      {P::finite(-5.0), P::infinity(), P::finite(7.5)},
  };
  int designed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<DualQuaterniond> poses = {random.pose(2.0), random.pose(2.0),
                                                random.pose(2.0)};
    const std::vector<P>& t = parameter_sets[static_cast<std::size_t>(trial) % 4];
    const Result<PoseInterpolation> d = interpolatePoses(poses, t);
    // Random poses may give a conic through a singular pose (a real factor): refused, not wrong.
    if (!d) continue;
    ++designed;
    ASSERT_EQ(d->parameters.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_LE(projectiveDistance(d->polynomial, d->parameters[k], poses[k]), 1e-12)
          << "trial " << trial << ", pose " << k << ", parameters " << describe(d->parameters);
    }
    EXPECT_LE(d->polynomial.normPolynomial().relativeResidual(), 1e-12) << "trial " << trial;
    EXPECT_NEAR(d->polynomial.leading().primal().norm(), 1.0, 1e-15);
  }
  // Most random triples are designable.
  EXPECT_GE(designed, 150);
}

TEST(PoseInterpolation, DefaultParametersAreZeroOneInfinity) {
  const std::vector<P> t = defaultDesignParameters(3);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].value(), 0.0);
  EXPECT_EQ(t[1].value(), 1.0);
  EXPECT_TRUE(t[2].isInfinite());
  SeededRandom random(7);
  const std::vector<DualQuaterniond> poses = {random.pose(), random.pose(), random.pose()};
  const Result<PoseInterpolation> d = interpolatePoses(poses);
  ASSERT_TRUE(d) << d.error().message;
  // The pose at ∞ is the leading coefficient: the monic polynomial is relative to pose 2.
  EXPECT_TRUE(MotionPolynomialMotion::unitPose(d->polynomial.leading())
                  .isSamePose(poses[2].normalized(), 1e-13));
}

TEST(PoseInterpolation, RecoversTheQuadraticOfExample624FromThreeOfItsPoses) {
  // The conic through three poses of a quadratic motion polynomial is that polynomial's: the
  // design gives back P itself (up to a constant factor), in its own parameter.
  const DualQuaternionPolynomiald p = test::example624();
  const MotionPolynomialMotion motion(p);
  for (const std::array<double, 3>& t :
       {std::array<double, 3>{0.0, 1.0, 2.0}, std::array<double, 3>{-3.0, 0.5, 10.0}}) {
    const std::vector<DualQuaterniond> poses = {
        motion.poseAtParameter(t[0]), motion.poseAtParameter(t[1]), motion.poseAtParameter(t[2])};
    const std::vector<P> params = {P::finite(t[0]), P::finite(t[1]), P::finite(t[2])};
    const Result<PoseInterpolation> d = interpolatePoses(poses, params);
    ASSERT_TRUE(d) << d.error().message;
    EXPECT_LE(curveDifference(d->polynomial, p), 1e-13);
    // Its factorizations are those of Example 6.24: K_1 = (1 − ε) j + (1 + ε) k.
    ASSERT_EQ(d->factorizations.size(), 2u);
    EXPECT_DQ_NEAR(d->factorizations[1].factors[0], dq(0, 0, 1, 1, 0, 0, -1, 1), 1e-12);
  }
  // With t = ∞ among the parameters: the pose at ∞ is the leading coefficient 1.
  const std::vector<DualQuaterniond> poses = {motion.poseAtParameter(0.0),
                                              motion.poseAtParameter(1.0), DualQuaterniond()};
  const Result<PoseInterpolation> d = interpolatePoses(poses);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_LE(curveDifference(d->polynomial, p), 1e-13);
}

TEST(PoseInterpolation, TheTwoFactorizationsCloseIntoABennettLinkage) {
  SeededRandom random(424242);
  int checked = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<DualQuaterniond> poses = {random.pose(), random.pose(), random.pose()};
    const Result<PoseInterpolation> d = interpolatePoses(poses);
    if (!d) continue;
    ++checked;
    ASSERT_EQ(d->factorizations.size(), 2u);
    for (const Factorization<double>& f : d->factorizations) EXPECT_LE(f.backward_error, 1e-12);
    const ClosedLoopParameters& loop = d->linkage;
    ASSERT_EQ(loop.axes.size(), 4u);
    // Bennett: no offsets, equal opposite lengths and twists, sin α / a the same for both pairs.
    const std::array<Line<double>, 4> axes = {loop.axes[0], loop.axes[1], loop.axes[2],
                                              loop.axes[3]};
    EXPECT_LT(fourBarLoop(axes).bennettDefect(), 1e-9) << "trial " << trial;
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(loop.offsets[i], 0.0, 1e-9);
    EXPECT_NEAR(loop.link_lengths[0], loop.link_lengths[2], 1e-9);
    EXPECT_NEAR(std::abs(loop.twists[1]), std::abs(loop.twists[3]), 1e-9);
    // The linkage is drawn with the end effector at pose 0: both chains end there.
    for (const Factorization<double>& f : d->factorizations) {
      const std::vector<DualQuaterniond> links =
          linkPosesAt(d->polynomial.leading(), f.factors, d->parameters[0]);
      EXPECT_TRUE(links.back().isSamePose(poses[0].normalized(), 1e-11)) << "trial " << trial;
    }
  }
  EXPECT_GE(checked, 40);
}

TEST(PoseInterpolation, IsInvariantUnderAChangeOfTheFixedFrame) {
  SeededRandom random(1999);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<DualQuaterniond> poses = {random.pose(), random.pose(), random.pose()};
    const DualQuaterniond g = random.pose(3.0);
    const std::vector<DualQuaterniond> moved = {g * poses[0], g * poses[1], g * poses[2]};
    const std::vector<P> t = {P::finite(-1.0), P::finite(0.5), P::finite(4.0)};
    const Result<PoseInterpolation> a = interpolatePoses(poses, t);
    const Result<PoseInterpolation> b = interpolatePoses(moved, t);
    ASSERT_EQ(a.ok(), b.ok()) << "trial " << trial;
    if (!a) continue;
    // The curve of the moved poses is G C(t), up to a constant factor.
    const DualQuaternionPolynomiald gc = g * a->polynomial;
    double scale = gc.leading().primal().norm();
    if (gc.leading().primal().dot(b->polynomial.leading().primal()) < 0) scale = -scale;
    EXPECT_LE((gc * (1.0 / scale)).maxCoefficientDifference(b->polynomial) /
                  b->polynomial.maxAbsCoefficient(),
              1e-12)
        << "trial " << trial;
    // The linkage moves with the frame: the same DH parameters, the axes moved by G.
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(a->linkage.link_lengths[i], b->linkage.link_lengths[i], 1e-10);
      EXPECT_NEAR(std::abs(a->linkage.twists[i]), std::abs(b->linkage.twists[i]), 1e-10);
      EXPECT_LT(a->linkage.axes[i].transformed(g).distanceTo(b->linkage.axes[i]), 1e-10);
    }
  }
}

TEST(PoseInterpolation, AcceptsAnyNonZeroMultipleOfAPose) {
  SeededRandom random(31);
  const std::vector<DualQuaterniond> poses = {random.pose(), random.pose(), random.pose()};
  const std::vector<DualQuaterniond> scaled = {poses[0] * -3.0, poses[1] * 0.01, poses[2] * 7.0};
  const Result<PoseInterpolation> a = interpolatePoses(poses);
  const Result<PoseInterpolation> b = interpolatePoses(scaled);
  ASSERT_TRUE(a && b);
  EXPECT_LE(curveDifference(a->polynomial, b->polynomial), 1e-14);
}

/// The refusal's message for these poses and parameters (empty when the design succeeds).
std::string refusal(const std::vector<DualQuaterniond>& poses, const std::vector<P>& t = {}) {
  const Result<PoseInterpolation> d = interpolatePoses(poses, t);
  return d ? std::string() : d.error().message;
}

TEST(PoseInterpolation, RefusesDegenerateInputsAndSaysWhich) {
  SeededRandom random(5);
  const DualQuaterniond a = random.pose(), b = random.pose(), c = random.pose();
  EXPECT_NE(refusal({a, b}).find("expected 3 poses"), std::string::npos);
  EXPECT_NE(refusal({a, b, c, a, b}).find("or 4 (a cubic), got 5"), std::string::npos);
  EXPECT_NE(refusal({a, b, -a}).find("poses 0 and 2 are equal"), std::string::npos);
  EXPECT_NE(refusal({a, b, c}, {P::finite(1), P::finite(2), P::finite(1)})
                .find("poses 0 and 2 have the same parameter"),
            std::string::npos);
  EXPECT_NE(refusal({a, DualQuaterniond::zero(), c}).find("pose 1 has a zero primal part"),
            std::string::npos);
  const DualQuaterniond off(a.primal(), a.dual() + a.primal());
  EXPECT_NE(refusal({off, b, c}).find("pose 0 is not on the Study quadric"), std::string::npos);
  // Poses 0 and 1 differ by a pure rotation about a line: the line joining them is in S.
  const DualQuaterniond r = DualQuaterniond::fromRotationTranslation(
      Quaterniond::fromAxisAngle({0, 0, 1}, 1.0), {0, 0, 0});
  const DualQuaterniond shift = DualQuaterniond::fromRotationTranslation(Quaterniond(), {1, 2, 0});
  EXPECT_NE(refusal({a, a * shift * r * shift.conjugated(), c})
                .find("poses 0 and 1 differ by a displacement of zero pitch"),
            std::string::npos);
  // Issue 26: the refusal says how to fix it. The identity and a turn about z with a translation
  // perpendicular to z: move pose 1 along z (the axis, in the world frame).
  const DualQuaterniond perpendicular = DualQuaterniond::fromRotationTranslation(
      Quaterniond::fromAxisAngle({0, 0, 1}, std::numbers::pi / 2), {1, 0, 0});
  const std::string fix = refusal({DualQuaterniond(), perpendicular, c});
  EXPECT_NE(fix.find("no conic passes through all three poses; to design through them, add to "
                     "pose 1's translation a component along the axis of its rotation relative "
                     "to the other, direction (0, 0, 1) in the world frame"),
            std::string::npos)
      << fix;
  const DualQuaterniond moved = DualQuaterniond::fromRotationTranslation(Quaterniond(), {1, 2, 3});
  const std::string turn = refusal({DualQuaterniond(), moved, c});
  EXPECT_NE(turn.find("; to design through them, also turn pose 1 (two poses that differ by a "
                      "pure translation have zero pitch)"),
            std::string::npos)
      << turn;
  // Three rotations about the origin: every pair has zero pitch, the plane lies inside S.
  const auto rot = [](double angle, const Eigen::Vector3d& axis) {
    return DualQuaterniond::fromRotationTranslation(Quaterniond::fromAxisAngle(axis, angle),
                                                    Eigen::Vector3d::Zero());
  };
  EXPECT_NE(refusal({rot(0.3, {1, 0, 0}), rot(1.0, {0, 1, 0}), rot(2.0, {0, 0, 1})})
                .find("lies inside the Study quadric"),
            std::string::npos);
}

TEST(PoseInterpolation, RefusesAConicThroughASingularPose) {
  // P(t) = (i + εk) + (1 + j + ε) t − εi t²: a conic on the Study quadric (the dual part of PP*
  // vanishes term by term; B(A_1, A_1) = −2 B(A_0, A_2) = 2, so its plane is not inside S) whose
  // pose at t = ∞ is −εi, no rigid transform. Its poses at t = 0, 1, 2 designed at those
  // parameters give P back, refused. The conic is the plane's, whatever the parameters: at others
  // it still meets that singular pose, at a finite parameter, a real factor.
  const DualQuaternionPolynomiald p(
      {dq(0, 1, 0, 0, 0, 0, 0, 1), dq(1, 0, 1, 0, 1, 0, 0, 0), dq(0, 0, 0, 0, 0, -1, 0, 0)});
  ASSERT_LE(p.normPolynomial().relativeResidual(), 1e-15);
  const std::vector<DualQuaterniond> poses = {p(0.0).normalized(), p(1.0).normalized(),
                                              p(2.0).normalized()};
  EXPECT_NE(refusal(poses, {P::finite(0), P::finite(1), P::finite(2)}).find("no motion polynomial"),
            std::string::npos);
  // The same conic in s = 1/(t − 3): the singular pose at s = 3 is a real factor.
  const std::vector<P> s = {P::finite(1.0 / (0 - 3.0) + 3.0), P::finite(1.0 / (1 - 3.0) + 3.0),
                            P::finite(1.0 / (2 - 3.0) + 3.0)};
  // t = 1/(s − 3): (s − 3)² P(1/(s − 3)) has the primal factor (s − 3).
  EXPECT_NE(refusal(poses, s).find("real factor"), std::string::npos) << refusal(poses, s);
  EXPECT_NE(refusal(poses).find("real factor t + 1"), std::string::npos) << refusal(poses);
}

TEST(PoseInterpolation, TheCubicPassesThroughFourPosesAndClosesA6RLoop) {
  SeededRandom random(20150401);
  int designed = 0, no_lines = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const std::vector<DualQuaterniond> poses = {random.pose(), random.pose(), random.pose(),
                                                random.pose()};
    const Result<PoseInterpolation> d = interpolatePoses(poses);
    if (!d) {
      // The one refusal random poses meet: their quadric has no real lines.
      EXPECT_NE(d.error().message.find("no real lines"), std::string::npos) << d.error().message;
      ++no_lines;
      continue;
    }
    ++designed;
    ASSERT_EQ(d->polynomial.degree(), 3);
    ASSERT_EQ(d->parameters.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_LE(projectiveDistance(d->polynomial, d->parameters[k], poses[k]), 1e-12)
          << "trial " << trial << ", pose " << k;
    }
    EXPECT_LE(d->polynomial.normPolynomial().relativeResidual(), 1e-12) << "trial " << trial;
    ASSERT_EQ(d->factorizations.size(), 6u);
    EXPECT_FALSE(std::isnan(d->free_parameter));
    // The loop: both chains end at pose 0 in the configuration of t_0, and no two axes coincide.
    for (std::size_t f : d->loop_factorizations) {
      const auto links =
          linkPosesAt(d->polynomial.leading(), d->factorizations[f].factors, d->parameters[0]);
      EXPECT_TRUE(links.back().isSamePose(poses[0].normalized(), 1e-10)) << "trial " << trial;
    }
    ASSERT_EQ(d->linkage.axes.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) {
      const Line<double>& a = d->linkage.axes[i];
      const Line<double>& b = d->linkage.axes[(i + 1) % 6];
      EXPECT_GT(a.distanceTo(b) + a.undirectedAngleTo(b), 1e-6) << "trial " << trial;
    }
  }
  EXPECT_GE(designed, 60);
  EXPECT_GT(no_lines, 0);  // the refusal was reached
}

TEST(PoseInterpolation, TheCubicsParametersObeyThePfaffianCondition) {
  SeededRandom random(8);
  std::vector<DualQuaterniond> poses;
  Result<PoseInterpolation> d = Error{};
  while (!d) {
    poses = {random.pose(), random.pose(), random.pose(), random.pose()};
    d = interpolatePoses(poses);
  }
  const std::array<DualQuaterniond, 4> unit = {poses[0].normalized(), poses[1].normalized(),
                                               poses[2].normalized(), poses[3].normalized()};
  const std::vector<P> t3 =
      compatibleFourthParameters(unit, {P::finite(0), P::finite(1), P::infinity()});
  ASSERT_EQ(t3.size(), 2u);
  EXPECT_NEAR(d->parameters[3].value(), t3[0].value(),
              1e-12 * std::max(1.0, std::abs(t3[0].value())));
  // The other root is a second family of cubics, equally valid; a wrong t3 is refused with both.
  const std::vector<P> other = {P::finite(0), P::finite(1), P::infinity(), t3[1]};
  const Result<PoseInterpolation> e = interpolatePoses(poses, other);
  ASSERT_TRUE(e) << e.error().message;
  EXPECT_LE(projectiveDistance(e->polynomial, other[3], poses[3]), 1e-12);
  const std::vector<P> wrong = {P::finite(0), P::finite(1), P::infinity(),
                                P::finite(t3[0].value() + 0.5)};
  EXPECT_NE(refusal(poses, wrong).find("t3 must be"), std::string::npos) << refusal(poses, wrong);
  // An explicit free parameter is used; the one that drops pose 3 (μ = 0, u_3 = 0) is refused.
  CubicDesignOptions cubic;
  cubic.free_parameter = 0.7;
  const Result<PoseInterpolation> f = interpolatePoses(poses, {}, {}, cubic);
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->free_parameter, 0.7);
  EXPECT_LE(projectiveDistance(f->polynomial, f->parameters[3], poses[3]), 1e-12);
  cubic.free_parameter = 0.0;
  const Result<PoseInterpolation> g = interpolatePoses(poses, {}, {}, cubic);
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().message.find("drops pose 3"), std::string::npos) << g.error().message;
}

TEST(PoseInterpolation, TheCubicIsInvariantUnderAChangeOfTheFixedFrame) {
  SeededRandom random(77);
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<DualQuaterniond> poses = {random.pose(), random.pose(), random.pose(),
                                                random.pose()};
    const DualQuaterniond g = random.pose(3.0);
    const std::vector<DualQuaterniond> moved = {g * poses[0], g * poses[1], g * poses[2],
                                                g * poses[3]};
    CubicDesignOptions cubic;
    cubic.free_parameter = 0.37;
    const Result<PoseInterpolation> a = interpolatePoses(poses, {}, {}, cubic);
    const Result<PoseInterpolation> b = interpolatePoses(moved, {}, {}, cubic);
    ASSERT_EQ(a.ok(), b.ok()) << "trial " << trial;
    if (!a) continue;
    ++checked;
    EXPECT_NEAR(a->parameters[3].value(), b->parameters[3].value(), 1e-10);
    const DualQuaternionPolynomiald gc = g * a->polynomial;
    double scale = gc.leading().primal().norm();
    if (gc.leading().primal().dot(b->polynomial.leading().primal()) < 0) scale = -scale;
    EXPECT_LE((gc * (1.0 / scale)).maxCoefficientDifference(b->polynomial) /
                  b->polynomial.maxAbsCoefficient(),
              1e-10)
        << "trial " << trial;
  }
  EXPECT_GT(checked, 10);
}

TEST(PoseInterpolation, RefusesFourPosesInAPlane) {
  // Four poses of one quadratic motion lie on its conic, in one plane.
  const MotionPolynomialMotion motion(test::example624());
  const std::vector<DualQuaterniond> poses = {motion.poseAtParameter(0), motion.poseAtParameter(1),
                                              motion.poseAtParameter(2),
                                              motion.poseAtParameter(-1)};
  EXPECT_NE(refusal(poses).find("span only a plane"), std::string::npos) << refusal(poses);
}

TEST(ClosedLoopParameters, AreTheDenavitHartenbergParametersOfAKnownLoop) {
  // Axes built by hand: z through the origin, y through (2, 0, 0), x through (2, 0, 3), y through
  // (0, 0, 3).
  const std::vector<Line<double>> axes = {Line<double>::throughPoint({0, 0, 0}, {0, 0, 1}),
                                          Line<double>::throughPoint({2, 0, 0}, {0, 1, 0}),
                                          Line<double>::throughPoint({2, 0, 3}, {1, 0, 0}),
                                          Line<double>::throughPoint({0, 0, 3}, {0, 1, 0})};
  const ClosedLoopParameters loop = closedLoopParameters(axes);
  // Link 0: the normal from the origin to (2, 0, 0) is +x, a = 2; from z to y about +x is −90°.
  EXPECT_NEAR(loop.link_lengths[0], 2.0, 1e-15);
  EXPECT_NEAR(loop.twists[0], -std::numbers::pi / 2, 1e-15);
  // Link 1: from (2, 0, 0) to (2, 0, 3), +z, a = 3; from y to x about +z is −90°.
  EXPECT_NEAR(loop.link_lengths[1], 3.0, 1e-15);
  EXPECT_NEAR(loop.twists[1], -std::numbers::pi / 2, 1e-15);
  // Joint 1: the normals +x (in) and +z (out) meet the axis at the same point; x to z about y.
  EXPECT_NEAR(loop.offsets[1], 0.0, 1e-15);
  EXPECT_NEAR(loop.joint_angles[1], -std::numbers::pi / 2, 1e-15);
  // Link 2 meets axis 3 at (0, 0, 3): a = 0, the normal x × y = +z, the twist +90°.
  EXPECT_NEAR(loop.link_lengths[2], 0.0, 1e-15);
  EXPECT_NEAR(loop.twists[2], std::numbers::pi / 2, 1e-15);
  // Joint 0: from the foot of link 3's normal (z = 3) to that of link 0's (z = 0).
  EXPECT_NEAR(loop.offsets[0], -3.0, 1e-15);
}

TEST(JointAngle, TheParameterOfAJointAngleTurnsThatJointByIt) {
  // Measured between the consecutive links' poses of a random open chain: link k−1's pose
  // inverted times link k's is a rotation about the joint's axis by the angle asked for.
  SeededRandom random(6);
  const std::vector<DualQuaterniond> h = test::randomRotationQuaternions(random, 3);
  for (std::size_t k = 0; k < h.size(); ++k) {
    for (double theta : {1e-9, 0.3, 1.0, std::numbers::pi, 4.0, 6.2}) {
      const ProjectiveParameter t = parameterOfJointAngle(h[k], theta);
      EXPECT_NEAR(jointAngleOfParameter(h[k], t), theta, 1e-12) << "joint " << k;
      const std::vector<DualQuaterniond> links = linkPosesAt(DualQuaterniond(), h, t);
      const DualQuaterniond relative = links[k].conjugated() * links[k + 1];
      // cos(θ/2) up to the sign of the dual quaternion.
      EXPECT_NEAR(std::abs(relative.primal().w()), std::abs(std::cos(0.5 * theta)), 1e-12);
      // The same rotation as the factor's own at that angle.
      EXPECT_NEAR(rotationAngle(h[k], t.value()), theta, 1e-9) << "joint " << k;
      // The relative pose keeps the joint's axis (in link k−1's frame: the axis of H_k).
      const Line<double> axis = rotationAxis(h[k]);
      EXPECT_LT(axis.transformed(relative).distanceTo(axis), 1e-12);
    }
    // θ = 0 is the home configuration t = ∞.
    EXPECT_TRUE(parameterOfJointAngle(h[k], 0.0).isInfinite());
    EXPECT_EQ(jointAngleOfParameter(h[k], ProjectiveParameter::infinity()), 0.0);
  }
}

}  // namespace
}  // namespace dqanim
