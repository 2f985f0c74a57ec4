#include "dqanim/kinematics/interpolation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;
using Vec3 = Eigen::Vector3d;
using Quat = Quaterniond;
using DQ = DualQuaterniond;
using LD = long double;

/// Unit to the accuracy §5 asks for: |Q|² within 1e-14 of 1.
constexpr double kUnit = 1e-14;

bool hasNaN(const Quat& q) { return q.coefficients().hasNaN(); }
bool hasNaN(const DQ& q) { return q.coefficients().hasNaN(); }

// ---------------------------------------------------------------------------------------------
// Lerp, NLerp
// ---------------------------------------------------------------------------------------------

TEST(Lerp, EndpointsAndChordBelowTheSphere) {
  SeededRandom rng;
  for (int n = 0; n < 200; ++n) {
    const Quat p = rng.rotation(), q = rng.rotation();
    EXPECT_QUAT_NEAR(lerp(p, q, 0.0), p, 0.0);
    EXPECT_QUAT_NEAR(lerp(p, q, 1.0), q, 0.0);
    // |Lerp(½)| = cos(φ/2) for the S³ angle φ: under the sphere unless P = Q.
    const double phi = sphericalAngle(p, q);
    EXPECT_NEAR(lerp(p, q, 0.5).norm(), std::cos(phi / 2), 1e-15);
    EXPECT_LE(lerpShortestPath(p, q, 0.5).norm(), 1.0);
    EXPECT_GE(lerpShortestPath(p, q, 0.5).norm(), std::sqrt(0.5) - 1e-15);
  }
}

TEST(NLerp, UnitAndOnTheSlerpGreatCircle) {
  SeededRandom rng;
  for (int n = 0; n < 200; ++n) {
    const Quat p = rng.rotation(), q = rng.rotation();
    for (double t : {-0.3, 0.0, 0.2, 0.5, 0.9, 1.0, 1.4}) {
      const Quat a = nlerpShortestPath(p, q, t);
      EXPECT_NEAR(a.squaredNorm(), 1.0, kUnit);
    }
    // By symmetry the midpoints of NLerp and Slerp coincide.
    EXPECT_QUAT_NEAR(nlerp(p, q, 0.5), slerp(p, q, 0.5), 1e-15);
    EXPECT_QUAT_NEAR(nlerpShortestPath(p, q, 0.5), slerpShortestPath(p, q, 0.5), 1e-15);
    EXPECT_QUAT_NEAR(nlerpShortestPath(p, q, 1.0), p.dot(q) < 0 ? -q : q,
                     2.3e-16);  // the normalization rounds
  }
}

TEST(NLerpDeathTest, AntipodalMidpointMessage) {
  const Quat p = Quat::fromAxisAngle(Vec3(1, 2, 3), 0.7);
  EXPECT_DEATH(nlerp(p, -p, 0.5),
               "dqanim::nlerp\\(\\): Lerp is zero \\(antipodal keys at t = 1/2\\); use "
               "nlerpShortestPath\\(\\)");
  // The shortest path variant is defined there.
  EXPECT_QUAT_NEAR(nlerpShortestPath(p, -p, 0.5), p, 1e-16);
}

// ---------------------------------------------------------------------------------------------
// Slerp: the properties of Trditev 5.25 and 5.21
// ---------------------------------------------------------------------------------------------

TEST(Slerp, Endpoints) {
  SeededRandom rng;
  for (int n = 0; n < 500; ++n) {
    const Quat p = rng.rotation(), q = rng.rotation();
    EXPECT_QUAT_NEAR(slerp(p, q, 0.0), p, 1e-15);
    EXPECT_QUAT_NEAR(slerp(p, q, 1.0), q, 1e-15);
    EXPECT_QUAT_NEAR(slerpShortestPath(p, q, 0.0), p, 1e-15);
    EXPECT_QUAT_NEAR(slerpShortestPath(p, q, 1.0), p.dot(q) < 0 ? -q : q, 1e-15);
  }
}

TEST(Slerp, StaysUnitIncludingExtrapolation) {
  SeededRandom rng;
  for (int n = 0; n < 500; ++n) {
    const Quat p = rng.rotation(), q = rng.rotation();
    for (int k = -5; k <= 15; ++k) {
      const double t = k / 10.0;
      EXPECT_NEAR(slerp(p, q, t).squaredNorm(), 1.0, kUnit) << p << q << t;
      EXPECT_NEAR(slerpShortestPath(p, q, t).squaredNorm(), 1.0, kUnit) << p << q << t;
    }
  }
}

TEST(Slerp, ConstantAngularSpeed) {
  SeededRandom rng;
  for (int n = 0; n < 100; ++n) {
    const Quat p = rng.rotation(), q = rng.rotation();
    const double phi = sphericalAngle(p, q);
    constexpr int kSteps = 16;
    for (int k = 0; k < kSteps; ++k) {
      const Quat a = slerp(p, q, double(k) / kSteps);
      const Quat b = slerp(p, q, double(k + 1) / kSteps);
      EXPECT_NEAR(sphericalAngle(a, b), phi / kSteps, 1e-14);
    }
  }
}

TEST(Slerp, ReversedKeysRunBackwards) {
  // Slerp(Q, P; t) = Slerp(P, Q; 1 − t)  (after Trditev 5.21).
  SeededRandom rng;
  for (int n = 0; n < 300; ++n) {
    const Quat p = rng.rotation(), q = rng.rotation();
    const double t = rng.uniform(-0.5, 1.5);
    EXPECT_QUAT_NEAR(slerp(q, p, t), slerp(p, q, 1 - t), 1e-14);
    const Quat q_near = p.dot(q) < 0 ? -q : q;
    EXPECT_QUAT_NEAR(slerpShortestPath(q_near, p, t), slerpShortestPath(p, q_near, 1 - t), 1e-14);
  }
}

TEST(Slerp, SineAndPowerFormsAgree) {
  // Trditev 5.21 (P (P*Q)^t) and Trditev 5.28 (the sine formula) are the same curve, on both
  // hemispheres (away from antipodal keys, where only the power form is defined).
  SeededRandom rng;
  int far_hemisphere = 0;
  for (int n = 0; n < 1000; ++n) {
    const Quat p = rng.rotation(), q = rng.rotation();
    if ((p + q).norm() < 0.1) continue;
    far_hemisphere += p.dot(q) < 0;
    const double t = rng.uniform(-0.5, 1.5);
    EXPECT_QUAT_NEAR(slerpSineForm(p, q, t), slerpPowerForm(p, q, t), 1e-14) << p << q << t;
  }
  EXPECT_GT(far_hemisphere, 300);  // both hemispheres were exercised
}

TEST(Slerp, ShortestPathIsSlerpToTheNearSign) {
  SeededRandom rng;
  for (int n = 0; n < 300; ++n) {
    const Quat p = rng.rotation(), q = rng.rotation();
    const double t = rng.uniform(0, 1);
    EXPECT_QUAT_NEAR(slerpShortestPath(p, q, t), slerp(p, p.dot(q) < 0 ? -q : q, t), 1e-15);
    // The relative rotation it follows turns by at most π: its scalar part is ≥ 0.
    EXPECT_GE((p.conjugated() * slerpShortestPath(p, q, 1.0)).w(), -1e-16);
  }
}

TEST(Slerp, MatchesEigenAndRotatesAboutOneAxis) {
  SeededRandom rng;
  for (int n = 0; n < 300; ++n) {
    const Quat p = rng.rotation(), q = rng.rotation();
    const double t = rng.uniform(0, 1);
    const Quat ours = slerpShortestPath(p, q, t);
    const Quat eigen = Quat::fromEigen(p.toEigen().slerp(t, q.toEigen()));
    EXPECT_QUAT_NEAR(ours, eigen, 1e-14);
    // P* Slerp(t) is the relative rotation P*Q scaled: same axis, t times the angle.
    const Quat rel = p.conjugated() * (p.dot(q) < 0 ? -q : q);
    EXPECT_QUAT_NEAR(p.conjugated() * ours, pow(rel, t), 1e-14);
  }
}

// ---------------------------------------------------------------------------------------------
// Slerp corner cases: each first shows the branch it reaches.
// ---------------------------------------------------------------------------------------------

TEST(SlerpCornerCase, IdenticalKeys) {
  const Quat p = Quat::fromAxisAngle(Vec3(1, -1, 2), 2.5);
  EXPECT_EQ(sphericalAngle(p, p), 0.0);  // the sinc() series branch with φ = 0 exactly
  EXPECT_EQ(slerpMethod(p, p), SlerpMethod::kSine);
  for (double t : {-1.0, 0.0, 0.25, 0.5, 1.0, 3.0}) {
    const Quat a = slerp(p, p, t);
    EXPECT_FALSE(hasNaN(a));
    EXPECT_QUAT_NEAR(a, p, 4.5e-16 * std::max(1.0, std::abs(t)));
    EXPECT_QUAT_NEAR(slerpShortestPath(p, p, t), p, 4.5e-16 * std::max(1.0, std::abs(t)));
    EXPECT_QUAT_NEAR(slerpPowerForm(p, p, t), p, 4.5e-16);
  }
}

TEST(SlerpCornerCase, AntipodalKeysUseThePowerForm) {
  SeededRandom rng;
  for (int n = 0; n < 50; ++n) {
    const Quat p = rng.rotation();
    const Quat q = -p;
    EXPECT_EQ(slerpMethod(p, q), SlerpMethod::kPower);  // the fallback branch
    EXPECT_EQ((p + q).norm(), 0.0);                     // exactly antipodal: sin φ = 0
    for (int k = -5; k <= 15; ++k) {
      const double t = k / 10.0;
      const Quat a = slerp(p, q, t);
      EXPECT_FALSE(hasNaN(a)) << t;
      EXPECT_NEAR(a.squaredNorm(), 1.0, kUnit) << t;
      // The long way round from P to −P (the same rotation): a full turn about one axis,
      // ⟨P, Slerp(t)⟩ = cos(tπ).
      EXPECT_NEAR(p.dot(a), std::cos(t * std::numbers::pi), 1e-15) << t;
    }
    EXPECT_QUAT_NEAR(slerp(p, q, 1.0), q, 1e-15);
    // The shortest path flips Q to P: the constant rotation.
    EXPECT_QUAT_NEAR(slerpShortestPath(p, q, 0.3), p, 4.5e-16);
  }
}

TEST(SlerpCornerCase, NearlyAntipodalKeysStayUnit) {
  SeededRandom rng;
  for (double gap : {1e-3, 1e-6, 1e-9, 1e-12}) {
    const Quat p = rng.rotation();
    // Q = −P turned by `gap` on S³: ⟨P, Q⟩ = −cos(gap).
    const Quat q = -(p * Quat::fromAxisAngle(rng.vector().normalized(), 2 * gap));
    EXPECT_EQ(slerpMethod(p, q), SlerpMethod::kPower);
    EXPECT_NEAR(sphericalAngle(p, q), std::numbers::pi - gap, 1e-15);
    for (double t : {0.0, 0.1, 0.5, 0.77, 1.0}) {
      const Quat a = slerp(p, q, t);
      EXPECT_NEAR(a.squaredNorm(), 1.0, kUnit) << gap << " " << t;
      EXPECT_NEAR(sphericalAngle(p, a), t * (std::numbers::pi - gap), 1e-14) << gap << " " << t;
    }
  }
}

TEST(SlerpCornerCase, KeysOneNanoradianApart) {
  // φ = 0.5e-9 on S³ (a 1e-9 rad rotation): the sinc() series branch. Compared with the power
  // form in long double, the error must stay ≤ 1e-12 (it is at rounding level).
  SeededRandom rng;
  for (int n = 0; n < 100; ++n) {
    const Quat p = rng.rotation();
    const Quat q = p * Quat::fromAxisAngle(rng.vector().normalized(), 1e-9);
    const double phi = sphericalAngle(p, q);
    EXPECT_LT(phi, 1e-2);  // below the series threshold
    const Quaternion<LD> pl = p.cast<LD>(), ql = q.cast<LD>();
    // φ of the stored keys to full relative precision (acos⟨P, Q⟩ would be off by ~1e-8 rad).
    EXPECT_NEAR(phi, static_cast<double>(sphericalAngle(pl, ql)), 1e-24);
    EXPECT_NEAR(phi, 0.5e-9, 4.5e-16);  // the keys themselves are rounded
    for (double t : {-0.5, 0.0, 0.1, 0.5, 0.9, 1.0, 1.5}) {
      const Quaternion<LD> ref = pl * pow(pl.conjugated() * ql, LD(t));
      EXPECT_QUAT_NEAR(slerp(p, q, t), ref.cast<double>(), 1e-12);
      EXPECT_QUAT_NEAR(slerpShortestPath(p, q, t), ref.cast<double>(), 1e-12);
      EXPECT_NEAR(slerp(p, q, t).squaredNorm(), 1.0, kUnit);
      // Well below the budget: a few ulps.
      EXPECT_QUAT_NEAR(slerp(p, q, t), ref.cast<double>(), 1e-15);
    }
  }
}

TEST(SlerpCornerCase, ExactHalfTurns) {
  // Keys a half-turn apart: ⟨P, Q⟩ = 0, φ = π/2, the boundary between the two methods.
  const Vec3 axes[] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), Vec3(1, 1, 1).normalized()};
  for (const Vec3& axis : axes) {
    const Quat p;
    const Quat q(0, axis);  // the half-turn about `axis`, exactly
    EXPECT_EQ(p.dot(q), 0.0);
    EXPECT_EQ(slerpMethod(p, q), SlerpMethod::kSine);  // ⟨P, Q⟩ ≥ 0 branch
    EXPECT_NEAR(sphericalAngle(p, q), std::numbers::pi / 2, 1e-15);
    for (double t : {0.0, 0.25, 0.5, 1.0}) {
      const Quat a = slerp(p, q, t);
      const Quat b = slerpShortestPath(p, q, t);
      EXPECT_FALSE(hasNaN(a));
      EXPECT_NEAR(a.squaredNorm(), 1.0, kUnit);
      EXPECT_QUAT_NEAR(a, Quat::fromAxisAngle(axis, t * std::numbers::pi), 1e-15);
      EXPECT_QUAT_NEAR(b, a, 1e-15);
    }
    // Between two half-turns about perpendicular axes, and from a half-turn to its negative.
    const Quat r(0, axis.unitOrthogonal());
    EXPECT_QUAT_NEAR(slerp(q, r, 0.5), Quat(0, (axis + axis.unitOrthogonal()) / std::sqrt(2.0)),
                     1e-15);
    EXPECT_EQ(slerpMethod(q, -q), SlerpMethod::kPower);
    EXPECT_NEAR(slerp(q, -q, 0.5).squaredNorm(), 1.0, kUnit);
    EXPECT_FALSE(hasNaN(slerp(q, -q, 0.5)));
  }
}

TEST(SlerpCornerCase, TOutsideTheUnitInterval) {
  // Extrapolation continues along the great circle: Slerp(P, Q; 2) = Q P* Q and
  // Slerp(P, Q; −1) = P Q* P.
  SeededRandom rng;
  for (int n = 0; n < 200; ++n) {
    const Quat p = rng.rotation();
    Quat q = rng.rotation();
    if (p.dot(q) < 0) q = -q;
    EXPECT_EQ(slerpMethod(p, q), SlerpMethod::kSine);
    EXPECT_QUAT_NEAR(slerp(p, q, 2.0), q * p.conjugated() * q, 1e-14);
    EXPECT_QUAT_NEAR(slerp(p, q, -1.0), p * q.conjugated() * p, 1e-14);
    EXPECT_NEAR(slerp(p, q, 7.3).squaredNorm(), 1.0, kUnit);
    EXPECT_NEAR(sphericalAngle(p, slerp(p, q, -0.2)), 0.2 * sphericalAngle(p, q), 1e-14);
  }
}

TEST(SlerpDeathTest, SineFormAntipodalMessage) {
  const Quat p = Quat::fromAxisAngle(Vec3::UnitY(), 1.0);
  EXPECT_DEATH(slerpSineForm(p, -p, 0.5),
               "dqanim::slerpSineForm\\(\\): the keys are antipodal \\(Q = -P\\); use slerp\\(\\)");
}

TEST(Slerp, FloatAndLongDouble) {
  const Quaternionf pf, qf = Quaternionf::fromAxisAngle(Eigen::Vector3f::UnitZ(), 1.0f);
  EXPECT_NEAR(slerp(pf, qf, 0.5).angle(), 0.5f, 1e-6f);
  const Quaternion<LD> pl, ql = Quaternion<LD>::fromAxisAngle(Eigen::Matrix<LD, 3, 1>::UnitZ(), 1);
  EXPECT_NEAR(static_cast<double>(slerp(pl, ql, 0.5).angle()), 0.5, 1e-18);
}

// ---------------------------------------------------------------------------------------------
// ScLerp
// ---------------------------------------------------------------------------------------------

TEST(ScLerp, EndpointsAndUnit) {
  SeededRandom rng;
  for (int n = 0; n < 500; ++n) {
    const DQ p = rng.pose(3), q = rng.pose(3);
    EXPECT_DQ_NEAR(sclerp(p, q, 0.0), p, 1e-15);
    EXPECT_DQ_NEAR(sclerp(p, q, 1.0), q, 1e-13);
    EXPECT_TRUE(sclerpShortestPath(p, q, 1.0).isSamePose(q, 1e-13));
    for (int k = -5; k <= 15; ++k) {
      const double t = k / 10.0;
      EXPECT_TRUE(sclerp(p, q, t).isUnit(kUnit)) << t;
      EXPECT_TRUE(sclerpShortestPath(p, q, t).isUnit(kUnit)) << t;
    }
  }
}

TEST(ScLerp, ConstantScrewAxis) {
  // ScLerp(t) P* = (Q P*)^t: one fixed axis, angle and slide linear in t (Trditev 5.35).
  SeededRandom rng;
  for (int n = 0; n < 200; ++n) {
    const DQ p = rng.pose(3), q = rng.pose(3);
    const ScLerpSegment<double> segment(p, q);
    const Screw<double> whole = segment.screw();
    ASSERT_GT(whole.angle, 1e-3);  // an axis that is well defined
    for (double t : {0.1, 0.35, 0.5, 0.8, 1.3}) {
      const Screw<double> s = toScrew(segment(t) * p.conjugated());
      EXPECT_MATRIX_NEAR(s.direction, whole.direction, 1e-12) << t;
      EXPECT_MATRIX_NEAR(s.moment, whole.moment, 1e-11) << t;
      EXPECT_NEAR(s.angle, t * whole.angle, 1e-12) << t;
      EXPECT_NEAR(s.slide, t * whole.slide, 1e-12) << t;
    }
    // The axis is fixed: its points only slide along it.
    const Vec3 c = whole.pointOnAxis();
    const double t = rng.uniform(0, 1);
    EXPECT_MATRIX_NEAR((segment(t) * p.conjugated()).transformPoint(c),
                       c + t * whole.slide * whole.direction, 1e-12);
  }
}

TEST(ScLerp, HalfComposedWithItselfIsTheRelativeMotion) {
  SeededRandom rng;
  for (int n = 0; n < 300; ++n) {
    const DQ p = rng.pose(3), q = rng.pose(3);
    const DQ half = sclerp(p, q, 0.5);
    // In P's frame: (P* ScLerp(½))² = P* Q; in the parent frame: (ScLerp(½) P*)² = Q P*.
    const DQ body_half = p.conjugated() * half;
    EXPECT_DQ_NEAR(body_half * body_half, p.conjugated() * q, 1e-13);
    const DQ world_half = half * p.conjugated();
    EXPECT_DQ_NEAR(world_half * world_half, q * p.conjugated(), 1e-13);
    // Applying the world half-step twice from P reaches Q.
    EXPECT_DQ_NEAR(world_half * half, q, 1e-13);
  }
}

TEST(ScLerp, ReversedKeysRunBackwards) {
  SeededRandom rng;
  for (int n = 0; n < 300; ++n) {
    const DQ p = rng.pose(3), q = rng.pose(3);
    const double t = rng.uniform(0, 1);
    EXPECT_TRUE(sclerpShortestPath(q, p, t).isSamePose(sclerpShortestPath(p, q, 1 - t), 1e-12));
  }
}

TEST(ScLerp, PureRotationsAreSlerp) {
  SeededRandom rng;
  for (int n = 0; n < 200; ++n) {
    const Quat a = rng.rotation(), b = rng.rotation();
    const double t = rng.uniform(-0.5, 1.5);
    const DQ s = sclerp(DQ::fromRotation(a), DQ::fromRotation(b), t);
    EXPECT_QUAT_NEAR(s.primal(), slerp(a, b, t), 1e-14);
    EXPECT_QUAT_NEAR(s.dual(), Quat::zero(), 1e-15);
  }
}

TEST(ScLerp, ShortestPathFlipsOnThePrimalDot) {
  SeededRandom rng;
  int flipped = 0;
  for (int n = 0; n < 200; ++n) {
    const DQ p = rng.pose(3), q = rng.pose(3);
    const bool negative = p.primal().dot(q.primal()) < 0;
    const ScLerpSegment<double> segment(p, q, /*shortest_path=*/true);
    EXPECT_EQ(segment.end() == -q, negative);
    flipped += negative;
    // The flipped segment turns by at most π, the unflipped one (if the dot is negative) by more.
    EXPECT_LE(segment.screw().angle, std::numbers::pi + 1e-12);
    const ScLerpSegment<double> long_way(p, q, /*shortest_path=*/false);
    EXPECT_EQ(long_way.end(), q);
    if (negative) {
      EXPECT_GT(long_way.screw().angle, std::numbers::pi);
    }
    const double t = rng.uniform(0, 1);
    EXPECT_DQ_NEAR(segment(t), sclerpShortestPath(p, q, t), 1e-14);
    EXPECT_DQ_NEAR(long_way(t), sclerp(p, q, t), 1e-14);
  }
  EXPECT_GT(flipped, 50);
}

// ---------------------------------------------------------------------------------------------
// ScLerp corner cases
// ---------------------------------------------------------------------------------------------

TEST(ScLerpCornerCase, PureTranslationIsTheStraightLine) {
  const Vec3 a(1, -2, 0.5), b(-3, 4, 2);
  const DQ p = DQ::fromTranslation(a), q = DQ::fromTranslation(b);
  const ScLerpSegment<double> segment(p, q);
  EXPECT_EQ(segment.relativeLog().primal, Vec3::Zero());  // A = 0: the pure-translation case
  for (double t : {-0.5, 0.0, 0.125, 0.5, 0.75, 1.0, 2.0}) {
    const DQ s = sclerp(p, q, t);
    EXPECT_EQ(s.primal(), Quat());  // no rotation at all, exactly
    EXPECT_MATRIX_NEAR(s.translation(), (1 - t) * a + t * b, 1e-15) << t;
    EXPECT_DQ_NEAR(segment(t), s, 1e-15);
  }
  // The screw: along the translation, no rotation, slide |b − a|.
  const Screw<double> s = segment.screw();
  EXPECT_EQ(s.angle, 0.0);
  EXPECT_MATRIX_NEAR(s.direction, (b - a).normalized(), 1e-15);
  EXPECT_NEAR(s.slide, (b - a).norm(), 1e-14);
  // The same rotation with different translations: also a straight line of the reference point.
  const Quat r = Quat::fromAxisAngle(Vec3(0, 1, 1), 0.8);
  const DQ pr = DQ::fromRotationTranslation(r, a), qr = DQ::fromRotationTranslation(r, b);
  EXPECT_NEAR(log(pr.conjugated() * qr).primal.norm(), 0.0, 1e-16);
  EXPECT_MATRIX_NEAR(sclerp(pr, qr, 0.3).translation(), 0.7 * a + 0.3 * b, 1e-14);
  EXPECT_QUAT_NEAR(sclerp(pr, qr, 0.3).rotation(), r, 1e-15);
}

TEST(ScLerpCornerCase, IdenticalKeys) {
  SeededRandom rng;
  const DQ p = rng.pose(3);
  const ScLerpSegment<double> segment(p, p);
  EXPECT_EQ(segment.relativeLog().primal.norm(), 0.0);  // the A = 0 branch of exp/log
  EXPECT_NEAR(segment.relativeLog().dual.norm(), 0.0, 1e-15);
  for (double t : {-1.0, 0.0, 0.5, 1.0, 2.0}) {
    EXPECT_DQ_NEAR(sclerp(p, p, t), p, 1e-15);
    EXPECT_FALSE(hasNaN(sclerp(p, p, t)));
  }
  EXPECT_NEAR(segment.screw().angle, 0.0, 1e-15);
  EXPECT_NEAR(segment.screw().slide, 0.0, 1e-15);
}

TEST(ScLerpCornerCase, AntipodalKeys) {
  SeededRandom rng;
  const DQ p = rng.pose(3);
  const DQ q = -p;  // the same pose
  // Without shortest path P*Q = −1: the Q1 = −1 branch of log (a 2π turn).
  const DQ rel = p.conjugated() * q;
  EXPECT_NEAR(rel.primal().vec().norm(), 0.0, 1e-16);
  EXPECT_LT(rel.primal().w(), 0.0);
  for (int k = -5; k <= 15; ++k) {
    const double t = k / 10.0;
    const DQ s = sclerp(p, q, t);
    EXPECT_FALSE(hasNaN(s)) << t;
    EXPECT_TRUE(s.isUnit(kUnit)) << t;
  }
  EXPECT_DQ_NEAR(sclerp(p, q, 1.0), q, 1e-14);
  // With shortest path: flipped to P, the constant pose.
  const ScLerpSegment<double> segment(p, q);
  EXPECT_EQ(segment.end(), p);
  EXPECT_DQ_NEAR(segment(0.4), p, 1e-15);
}

TEST(ScLerpCornerCase, KeysOneNanoradianApart) {
  // A 1e-9 rad rotation and a translation across its axis: the series branches of sinc() and
  // cosMinusSincOverX2(). Compared with long double, error ≤ 1e-12.
  SeededRandom rng;
  for (int n = 0; n < 100; ++n) {
    const DQ p = rng.pose(3);
    const DQ d = DQ::fromRotationTranslation(Quat::fromAxisAngle(rng.vector().normalized(), 1e-9),
                                             rng.vector(1));
    const DQ q = d * p;
    const ScLerpSegment<double> segment(p, q);
    EXPECT_LT(segment.relativeLog().primal.norm(), 0.1);  // below both series thresholds
    const DualQuaternion<LD> pl = p.cast<LD>(), ql = q.cast<LD>();
    for (double t : {-0.5, 0.0, 0.3, 0.5, 1.0, 1.5}) {
      const DualQuaternion<LD> ref = pl * pow(pl.conjugated() * ql, LD(t));
      EXPECT_DQ_NEAR(sclerp(p, q, t), ref.cast<double>(), 1e-12) << t;
      EXPECT_DQ_NEAR(segment(t), ref.cast<double>(), 1e-12) << t;
      EXPECT_TRUE(sclerp(p, q, t).isUnit(kUnit));
    }
  }
}

TEST(ScLerpCornerCase, ExactHalfTurns) {
  // From the identity to a half-turn about an axis through (0, 1, 0) with a slide of 2.
  const Screw<double> screw =
      screwThroughPoint(Vec3::UnitX(), Vec3(0, 1, 0), std::numbers::pi, 2.0);
  const DQ p;
  const DQ q = fromScrew(screw);
  EXPECT_NEAR(q.primal().w(), 0.0, 1e-16);  // ⟨P1, Q1⟩ = 0: the boundary of the shortest path
  const ScLerpSegment<double> segment(p, q);
  EXPECT_NEAR(segment.screw().angle, std::numbers::pi, 1e-15);
  for (double t : {0.0, 0.25, 0.5, 1.0}) {
    const DQ s = segment(t);
    EXPECT_FALSE(hasNaN(s));
    EXPECT_TRUE(s.isUnit(kUnit));
    Screw<double> expected = screw;
    expected.angle *= t;
    expected.slide *= t;
    EXPECT_DQ_NEAR(s, fromScrew(expected), 1e-15) << t;
  }
  // Half-turn to half-turn about the same axis, different slides: a pure slide along it.
  const DQ q2 = fromScrew(screwThroughPoint(Vec3::UnitX(), Vec3(0, 1, 0), std::numbers::pi, 5.0));
  EXPECT_MATRIX_NEAR(sclerp(q, q2, 0.5).translation(), (q.translation() + q2.translation()) / 2,
                     1e-15);
}

}  // namespace
}  // namespace dqanim
