#include "dqanim/kinematics/dual_quaternion.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;
using Vec3 = Eigen::Vector3d;
using DQ = DualQuaterniond;

TEST(DualQuaternion, DefaultIsIdentity) {
  EXPECT_EQ(DQ(), DQ(Quaterniond(1, 0, 0, 0), Quaterniond(0, 0, 0, 0)));
  EXPECT_MATRIX_NEAR(DQ().transformPoint(Vec3(1, 2, 3)), Vec3(1, 2, 3), 0.0);
}

TEST(DualQuaternion, ProductRule) {
  // (Q1 + εQ2)(P1 + εP2) = Q1P1 + ε(Q1P2 + Q2P1), and ε² = 0.
  const DQ eps(Quaterniond::zero(), Quaterniond(1, 0, 0, 0));
  EXPECT_EQ(eps * eps, DQ::zero());
  const DQ q(Quaterniond(1, 2, 3, 4), Quaterniond(-1, 0.5, 2, 0));
  const DQ p(Quaterniond(0.5, -1, 0, 2), Quaterniond(3, 1, -2, 1));
  const DQ qp = q * p;
  EXPECT_EQ(qp.primal(), q.primal() * p.primal());
  EXPECT_EQ(qp.dual(), q.primal() * p.dual() + q.dual() * p.primal());
}

TEST(DualQuaternion, Example47) {
  // Thesis Example 4.7: rotate v = (α, 0, 0) by 2π/3 about (1,1,1)/√3, then translate by
  // (0, 0, β): Q (1 + εV) Q̄ = 1 + ε(0, 0, α, β).
  const double alpha = 2.5, beta = -1.25;
  const Quaterniond r = Quaterniond::fromAxisAngle(Vec3(1, 1, 1), 2 * std::numbers::pi / 3);
  const DQ q = DQ::fromRotationTranslation(r, Vec3(0, 0, beta));
  const DQ point(Quaterniond(), Quaterniond::pure(Vec3(alpha, 0, 0)));
  const DQ image = q * point * q.fullyConjugated();
  EXPECT_DQ_NEAR(image, DQ(Quaterniond(), Quaterniond(0, 0, alpha, beta)), 1e-15);
  EXPECT_MATRIX_NEAR(q.transformPoint(Vec3(alpha, 0, 0)), Vec3(0, alpha, beta), 1e-15);
}

TEST(DualQuaternion, Trditev46RotationTranslationIsUnit) {
  // Q = R + (ε/2) T R is unit: QQ* = 1 (both parts).
  SeededRandom rng;
  for (int n = 0; n < 500; ++n) {
    const DQ q = DQ::fromRotationTranslation(rng.rotation(), rng.vector(100));
    const DualNumberd norm = q.squaredNorm();
    EXPECT_NEAR(norm.real, 1.0, 1e-15);
    EXPECT_NEAR(norm.dual, 0.0, 1e-13);  // |t| up to 170: the residual scales with |t| ε
    EXPECT_DQ_NEAR(q * q.conjugated(), DQ(), 1e-13);
  }
}

TEST(DualQuaternion, Trditev48TranslateThenRotate) {
  // R + (ε/2) R T maps v to R(v + t); its translation in the other order is R t.
  SeededRandom rng;
  for (int n = 0; n < 200; ++n) {
    const Quaterniond r = rng.rotation();
    const Vec3 t = rng.vector(5), v = rng.vector(5);
    const DQ q = DQ::fromTranslationRotation(t, r);
    EXPECT_MATRIX_NEAR(q.transformPoint(v), r.rotate(v + t), 1e-14);
    const DQ point(Quaterniond(), Quaterniond::pure(v));
    EXPECT_MATRIX_NEAR((q * point * q.fullyConjugated()).dual().vec(), r.rotate(v + t), 1e-14);
    EXPECT_MATRIX_NEAR(q.translationBeforeRotation(), t, 1e-14);
    EXPECT_MATRIX_NEAR(q.translation(), r.rotate(t), 1e-14);
  }
}

TEST(DualQuaternion, ExtractionRoundTrip) {
  SeededRandom rng;
  for (int n = 0; n < 200; ++n) {
    const Quaterniond r = rng.rotation();
    const Vec3 t = rng.vector(10);
    const DQ q = DQ::fromRotationTranslation(r, t);
    EXPECT_EQ(q.rotation(), r);
    EXPECT_MATRIX_NEAR(q.translation(), t, 1e-14);
  }
}

TEST(DualQuaternion, ProductsOfUnitStayUnit) {
  SeededRandom rng;
  DQ chain;
  for (int n = 0; n < 1000; ++n) {
    const DQ q = rng.pose(3);
    const DQ p = rng.pose(3);
    EXPECT_TRUE((q * p).isUnit(1e-14)) << q * p;
    chain = (q * chain).normalized();
  }
  // normalized() leaves |Q1| = 1 to an ulp and a Study residual at the rounding level of the
  // dual part, which grows with the translation (a random walk, |t| ≈ 100 after 1000 steps).
  const DualNumberd norm = chain.squaredNorm();
  EXPECT_NEAR(norm.real, 1.0, 2.3e-16);
  EXPECT_LE(std::abs(norm.dual), 1e-15 * (1 + chain.translation().norm()))
      << "|t| = " << chain.translation().norm();
}

TEST(DualQuaternion, CompositionOrder) {
  // Apply Q1 then Q2: Q2 Q1 (like matrices acting on column vectors).
  SeededRandom rng;
  for (int n = 0; n < 200; ++n) {
    const DQ q1 = rng.pose(2), q2 = rng.pose(2);
    const Vec3 v = rng.vector(2);
    EXPECT_MATRIX_NEAR((q2 * q1).transformPoint(v), q2.transformPoint(q1.transformPoint(v)), 1e-14);
  }
}

TEST(DualQuaternion, InverseAndConjugates) {
  SeededRandom rng;
  for (int n = 0; n < 200; ++n) {
    const DQ q = rng.pose(5);
    EXPECT_DQ_NEAR(q.inverted(), q.conjugated(), 4e-15);  // unit: Q⁻¹ = Q* (dual part up to ~3)
    EXPECT_DQ_NEAR(q * q.inverted(), DQ(), 1e-14);
    const Vec3 v = rng.vector(5);
    EXPECT_MATRIX_NEAR(q.inverted().transformPoint(q.transformPoint(v)), v, 1e-13);
  }
  // A general (non-unit) dual quaternion: Q Q⁻¹ = Q⁻¹ Q = 1 (Trditev 4.5).
  const DQ g(Quaterniond(2, -1, 0.5, 3), Quaterniond(1, 4, -2, 0.25));
  EXPECT_DQ_NEAR(g * g.inverted(), DQ(), 1e-15);
  EXPECT_DQ_NEAR(g.inverted() * g, DQ(), 1e-15);
  // Type I reverses products; type II too.
  const DQ h(Quaterniond(0.3, 1, -1, 2), Quaterniond(-2, 0.5, 1, 1));
  EXPECT_DQ_NEAR((g * h).conjugated(), h.conjugated() * g.conjugated(), 1e-14);
  EXPECT_DQ_NEAR((g * h).fullyConjugated(), h.fullyConjugated() * g.fullyConjugated(), 1e-14);
  EXPECT_EQ(g.fullyConjugated(), DQ(g.primal().conjugated(), -g.dual().conjugated()));
}

TEST(DualQuaternion, NormalizationIsExact) {
  // A perturbed pose: scaled and off the Study quadric. A plain division by |Q1| leaves the
  // residual; normalized() removes it.
  SeededRandom rng;
  for (int n = 0; n < 200; ++n) {
    const DQ q = rng.pose(4);
    const DQ bad(q.primal() * 3.0 + Quaterniond(1e-3, 0, 2e-3, 0),
                 q.dual() * 3.0 + q.primal() * 0.01);
    const DQ plain = bad / bad.primal().norm();
    EXPECT_GT(std::abs(plain.studyResidual()), 1e-3);
    const DQ fixed = bad.normalized();
    EXPECT_TRUE(fixed.isUnit(1e-15)) << fixed;
    // Normalizing a unit dual quaternion changes nothing (to rounding).
    EXPECT_DQ_NEAR(q.normalized(), q, 1e-15);
    // It is the division by the dual norm.
    EXPECT_DQ_NEAR(fixed, (DualNumberd(1) / bad.norm()) * bad, 1e-15);
  }
}

TEST(DualQuaternion, StudyResidual) {
  const DQ on =
      DQ::fromRotationTranslation(Quaterniond::fromAxisAngle(Vec3(1, 2, 3), 0.7), Vec3(1, -2, 0.5));
  EXPECT_NEAR(on.studyResidual(), 0.0, 1e-15);
  const DQ off(on.primal(), on.dual() + on.primal() * 0.5);
  EXPECT_NEAR(off.studyResidual(), 1.0, 1e-15);  // 2⟨Q1, 0.5 Q1⟩ = 1
  EXPECT_FALSE(off.isUnit(1e-6));
}

TEST(DualQuaternion, SamePoseUpToSign) {
  SeededRandom rng;
  const DQ q = rng.pose();
  EXPECT_TRUE(q.isSamePose(-q, 0.0));
  EXPECT_FALSE(q.isApprox(-q, 0.1));
  EXPECT_MATRIX_NEAR((-q).transformPoint(Vec3(1, 2, 3)), q.transformPoint(Vec3(1, 2, 3)), 1e-14);
}

TEST(DualQuaternion, CoefficientsOrder) {
  const DQ q(Quaterniond(1, 2, 3, 4), Quaterniond(5, 6, 7, 8));
  Eigen::Matrix<double, 8, 1> c;
  c << 1, 2, 3, 4, 5, 6, 7, 8;
  EXPECT_EQ(q.coefficients(), c);
  EXPECT_EQ(DQ::fromCoefficients(c), q);
}

TEST(DualQuaternionDeathTest, PreconditionMessages) {
  EXPECT_DEATH(DQ::zero().inverted(),
               "dqanim::DualQuaternion::inverted\\(\\): the primal part is zero");
  EXPECT_DEATH(DQ::zero().normalized(),
               "dqanim::DualQuaternion::normalized\\(\\): the primal part is zero");
}

TEST(DualQuaternion, FloatCompiles) {
  const DualQuaternionf q = DualQuaternionf::fromRotationTranslation(
      Quaternionf::fromAxisAngle(Eigen::Vector3f::UnitZ(), 1.0f), Eigen::Vector3f(1, 2, 3));
  EXPECT_TRUE(q.isUnit(1e-6f));
  EXPECT_NEAR(q.translation()[1], 2.0f, 1e-6f);
}

}  // namespace
}  // namespace dqanim
