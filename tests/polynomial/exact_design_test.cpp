// Exact rational motion design (exact_design.hpp): Example 6.24 recovered in fractions from three
// of its poses, a cubic with rational factors recovered from four, random rational triples whose
// curve passes exactly through the poses, the rational pose forms, the fallbacks.
#include "dqanim/kinematics/exact/exact_design.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "polynomial/exact_test_support.hpp"

namespace dqanim {
namespace {

using test::exactOf;
using test::Q;
using test::randomRationalRotationQuaternion;
using test::RDQ;
using test::rdq;
using test::RPoly;
using test::text;

using RP = RationalParameter;

std::vector<DualQuaterniond> toDoubles(const std::vector<RDQ>& q) {
  std::vector<DualQuaterniond> d;
  for (const RDQ& x : q) d.push_back(toDouble(x));
  return d;
}

std::vector<ProjectiveParameter> toDoubles(const std::vector<RP>& t) {
  std::vector<ProjectiveParameter> d;
  for (const RP& x : t) d.push_back({x.a.get_d(), x.b.get_d()});
  return d;
}

/// C(a/b) = Σ C_i a^i b^(n−i), homogeneously (t = ∞ gives C_n).
RDQ evaluate(const RPoly& c, const RP& t) {
  RDQ sum = RDQ::zero();
  const int n = c.degree();
  for (int i = 0; i <= n; ++i) {
    Q weight = 1;
    for (int k = 0; k < i; ++k) weight *= t.a;
    for (int k = i; k < n; ++k) weight *= t.b;
    sum += c[static_cast<std::size_t>(i)] * weight;
  }
  return sum;
}

/// Whether x is an exact non-zero multiple of y (every 2×2 minor of the pair vanishes).
bool exactMultiple(const RDQ& x, const RDQ& y) {
  const auto a = x.coefficients();
  const auto b = y.coefficients();
  if (a == Eigen::Matrix<Q, 8, 1>::Zero()) return false;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      if (a[i] * b[j] != a[j] * b[i]) return false;
    }
  }
  return true;
}

/// The floating design of the same input, which guides the exact one; a μ^P for the exact poses
/// is converted to the floating design's μ^U = μ^P / κ.
PoseInterpolation floatingDesign(const ExactDesignInput& input) {
  CubicDesignOptions cubic;
  if (input.free_parameter) cubic.free_parameter = input.free_parameter->get_d();
  Result<PoseInterpolation> d =
      interpolatePoses(toDoubles(input.poses), toDoubles(input.parameters), {}, cubic);
  if (d && input.pose_free_parameter) {
    cubic.free_parameter = input.pose_free_parameter->get_d() / freeParameterScale(input, *d);
    d = interpolatePoses(toDoubles(input.poses), toDoubles(input.parameters), {}, cubic);
  }
  EXPECT_TRUE(d) << d.error().message;
  return d ? *d : PoseInterpolation{};
}

/// The checks every exact design must pass: C(t_k) ∝ P_k exactly, products of the exact factors
/// equal the monic curve exactly and agree with the floating factors to 1e-12.
void expectExactDesign(const ExactPoseInterpolation& e, const ExactDesignInput& input,
                       const PoseInterpolation& floating) {
  ASSERT_TRUE(e.exact) << e.reason;
  ASSERT_TRUE(e.curve_exact);
  for (std::size_t k = 0; k < input.poses.size(); ++k) {
    EXPECT_TRUE(exactMultiple(evaluate(e.polynomial, e.parameters[k]), input.poses[k]))
        << "pose " << k;
  }
  bool on_quadric = false;
  exactNormPolynomial(e.polynomial, &on_quadric);
  EXPECT_TRUE(on_quadric);
  ASSERT_EQ(e.factorizations.size(), floating.factorizations.size());
  for (std::size_t f = 0; f < e.factorizations.size(); ++f) {
    EXPECT_EQ(RPoly::fromLinearFactors(e.factorizations[f].factors).coefficients(),
              e.analysis.monic.coefficients());
    for (std::size_t i = 0; i < e.factorizations[f].factors.size(); ++i) {
      const DualQuaterniond d = toDouble(e.factorizations[f].factors[i]);
      const DualQuaterniond& x = floating.factorizations[f].factors[i];
      EXPECT_TRUE(d.isApprox(x, 1e-12 * std::max(1.0, d.coefficients().norm())))
          << "factorization " << f << " H" << i + 1 << " exact " << d << " floating " << x;
    }
  }
}

TEST(ExactDesign, Example624IsRecoveredInFractionsFromThreeOfItsPoses) {
  const RPoly p = exactOf(test::example624());
  // P(0), P(1) and P(∞) = C_2, given as the multiples 3, −2 and 5 of themselves.
  ExactDesignInput input;
  input.poses = {p[0] * Q(3), (p[0] + p[1] + p[2]) * Q(-2), p[2] * Q(5)};
  input.parameters = {RP::finite(0), RP::finite(1), RP::infinity()};
  const PoseInterpolation floating = floatingDesign(input);
  const ExactPoseInterpolation e = designExactly(input, floating);
  expectExactDesign(e, input, floating);
  // The conic through three poses is unique: C is a multiple of P, with coprime integers.
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_TRUE(exactMultiple(e.polynomial[i], p[i]) || p[i] == RDQ::zero());
  EXPECT_EQ(e.analysis.monic.coefficients(), p.coefficients());
  EXPECT_EQ(e.analysis.norm, (std::vector<Q>{6, -4, 5, -2, 1}));
  // K_1 = (1 − ε) j + (1 + ε) k and the corrected H_2 (docs/motion-polynomials.md).
  ASSERT_EQ(e.factorizations.size(), 2u);
  EXPECT_EQ(text(e.factorizations[0].factors[1]), "0 -4/7 -1/7 9/7 0 30/49 -3/49 13/49");
  EXPECT_EQ(text(e.factorizations[1].factors[0]), "0 0 1 1 0 0 -1 1");
}

TEST(ExactDesign, TheDefaultParametersAreZeroOneAndInfinity) {
  const RPoly p = exactOf(test::example624());
  ExactDesignInput input;
  input.poses = {p[0], p[0] + p[1] + p[2], p[2]};
  const ExactPoseInterpolation e = designExactly(input, floatingDesign(input));
  ASSERT_TRUE(e.exact) << e.reason;
  ASSERT_EQ(e.parameters.size(), 3u);
  EXPECT_EQ(e.parameters[0].a, 0);
  EXPECT_EQ(e.parameters[1].a, e.parameters[1].b);
  EXPECT_TRUE(e.parameters[2].isInfinite());
}

TEST(ExactDesign, RandomRationalTriplesGiveAnExactCurveThroughThePoses) {
  test::SeededRandom random;
  int split = 0;
  for (int trial = 0; trial < 40; ++trial) {
    ExactDesignInput input;
    for (int k = 0; k < 3; ++k) {
      const RDQ h = randomRationalRotationQuaternion(random, 1 + k);
      RationalVector3 t = {Q(std::lround(random.uniform(-5, 5)), 2),
                           Q(std::lround(random.uniform(-5, 5)), 3), Q(trial % 4)};
      for (Q& x : t) x.canonicalize();  // GMP's arithmetic needs lowest terms
      input.poses.push_back(exactPose(h.primal(), t));
    }
    input.parameters = {RP::finite(Q(trial % 3) - 1), RP::finite(Q(2, 3)), RP::finite(Q(5, 2))};
    CubicDesignOptions none;
    const Result<PoseInterpolation> floating =
        interpolatePoses(toDoubles(input.poses), toDoubles(input.parameters), {}, none);
    if (!floating) continue;  // e.g. a pair of poses with a zero-pitch displacement
    SCOPED_TRACE("trial " + std::to_string(trial));
    const ExactPoseInterpolation e = designExactly(input, *floating);
    ASSERT_TRUE(e.curve_exact) << e.reason;
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_TRUE(exactMultiple(evaluate(e.polynomial, e.parameters[k]), input.poses[k])) << k;
    }
    bool on_quadric = false;
    exactNormPolynomial(e.polynomial, &on_quadric);
    EXPECT_TRUE(on_quadric);
    // The exact curve is a positive multiple of the floating one.
    const double scale = toDouble(e.polynomial.leading()).primal().coefficients().norm();
    for (std::size_t i = 0; i < 3; ++i) {
      const DualQuaterniond d = toDouble(e.polynomial[i]) * (1.0 / scale);
      EXPECT_TRUE(
          d.isApprox(floating->polynomial[i], 1e-12 * std::max(1.0, d.coefficients().norm())));
    }
    if (e.exact) {
      ++split;
      expectExactDesign(e, input, *floating);
    } else {
      EXPECT_EQ(e.reason, "the norm polynomial does not split into quadratics over ℚ");
    }
  }
  RecordProperty("split", split);
}

/// D_k = Π_{m≠k} [k, m].
Q bracketProduct(const std::array<RP, 4>& t, std::size_t k) {
  Q d = 1;
  for (std::size_t m = 0; m < 4; ++m) {
    if (m != k) d *= bracket(t[k], t[m]);
  }
  return d;
}

/// A cubic with rational factors (denominators 1, 2 and `third`) and its poses at t = 0, 1, ∞, 2,
/// with all four parameters and μ^P = −D_0 / D_3: C(t_k) = w_k P_k with w_k = u_k D_k = 1, so
/// u_k = 1 / D_k and μ = −u_3 / u_0.
struct RationalCubic {
  RPoly curve;
  ExactDesignInput input;
};

RationalCubic rationalCubic(int third) {
  test::SeededRandom random;
  RationalCubic c;
  c.curve = RPoly::fromLinearFactors(std::vector<RDQ>{
      randomRationalRotationQuaternion(random, 1), randomRationalRotationQuaternion(random, 2),
      randomRationalRotationQuaternion(random, third)});
  const std::array<RP, 4> t = {RP::finite(0), RP::finite(1), RP::infinity(), RP::finite(2)};
  for (const RP& x : t) c.input.poses.push_back(evaluate(c.curve, x));
  c.input.parameters.assign(t.begin(), t.end());
  c.input.pose_free_parameter = Q(-bracketProduct(t, 0) / bracketProduct(t, 3));
  return c;
}

TEST(ExactDesign, ACubicWithRationalFactorsIsRecoveredFromFourOfItsPoses) {
  const RationalCubic cubic = rationalCubic(3);
  const RPoly& c = cubic.curve;
  ExactDesignInput input = cubic.input;
  const PoseInterpolation floating = floatingDesign(input);
  const ExactPoseInterpolation e = designExactly(input, floating);
  expectExactDesign(e, input, floating);
  EXPECT_EQ(*e.free_parameter, *input.pose_free_parameter);
  EXPECT_EQ(e.factorizations.size(), 6u);
  EXPECT_EQ(e.analysis.monic.coefficients(), c.coefficients());
  // Without t_3 the condition's roots are rational (one is 2), so t_3 is found exactly; the
  // floating design may take the other root, where the μ above means another cubic, so the
  // default μ (the double's dyadic rational) is taken.
  input.parameters.pop_back();
  input.pose_free_parameter.reset();
  const PoseInterpolation guess = floatingDesign(input);
  input.pose_free_parameter =
      simpleFreeParameter(guess.free_parameter, freeParameterScale(input, guess));
  const PoseInterpolation floating3 = floatingDesign(input);
  const ExactPoseInterpolation e3 = designExactly(input, floating3);
  ASSERT_TRUE(e3.curve_exact) << e3.reason;
  EXPECT_NEAR(Q(e3.parameters[3].a / e3.parameters[3].b).get_d(), floating3.parameters[3].value(),
              1e-12);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_TRUE(exactMultiple(evaluate(e3.polynomial, e3.parameters[k]), input.poses[k])) << k;
  }
}

TEST(ExactDesign, AFourthParameterThatFailsTheConditionExactlyIsRefused) {
  ExactDesignInput input = rationalCubic(1).input;
  const PoseInterpolation floating = floatingDesign(input);
  // 2 + 10⁻¹⁵ passes in floating point, not exactly.
  input.parameters[3] = RP::finite(Q(2) + Q(1, 1000000000000000));
  const ExactPoseInterpolation e = designExactly(input, floating);
  EXPECT_FALSE(e.exact);
  EXPECT_FALSE(e.curve_exact);
  EXPECT_NE(e.reason.find("the given t3 does not satisfy the condition on t3"), std::string::npos)
      << e.reason;
}

TEST(ExactDesign, APoseOffTheStudyQuadricFallsBack) {
  const RPoly p = exactOf(test::example624());
  ExactDesignInput input;
  input.poses = {p[0], p[0] + p[1] + p[2], p[2]};
  const PoseInterpolation floating = floatingDesign(input);
  // The unit pose of a 30° turn, rounded to doubles: ⟨Q1, Q2⟩ is tiny but not zero.
  input.poses[1] = exactOf(DualQuaternionPolynomiald({DualQuaterniond::fromRotationTranslation(
      Quaterniond::fromAxisAngle(Eigen::Vector3d(0, 0, 1), 0.5), Eigen::Vector3d(1, 2, 3))}))[0];
  const ExactPoseInterpolation e = designExactly(input, floating);
  EXPECT_FALSE(e.exact);
  EXPECT_NE(e.reason.find("pose 1 is not exactly on the Study quadric"), std::string::npos)
      << e.reason;
}

TEST(ExactDesign, QuarterTurnsAreTheRotationsOfTheirAngle) {
  for (const RationalVector3& axis :
       {RationalVector3{Q(0), Q(0), Q(1)}, RationalVector3{Q(3), Q(4), Q(0)},
        RationalVector3{Q(2, 3), Q(-1, 3), Q(2, 3)}}) {
    const Eigen::Vector3d u(axis[0].get_d(), axis[1].get_d(), axis[2].get_d());
    for (long k = -5; k <= 5; ++k) {
      const std::optional<RationalQuaternion> q = exactQuarterTurns(axis, k);
      ASSERT_TRUE(q) << k;
      const Quaterniond d = toDouble(RDQ(*q, RationalQuaternion::zero())).primal().normalized();
      const Quaterniond expected =
          Quaterniond::fromAxisAngle(u.normalized(), k * std::numbers::pi / 2);
      EXPECT_NEAR(std::abs(d.dot(expected)), 1.0, 1e-15) << k << " turns about " << u.transpose();
    }
  }
  // |[1, 1, 0]| = √2: quarter turns are irrational, half-turns are not.
  const RationalVector3 diagonal{Q(1), Q(1), Q(0)};
  EXPECT_FALSE(exactQuarterTurns(diagonal, 1));
  EXPECT_FALSE(exactQuarterTurns(diagonal, -1));
  EXPECT_TRUE(exactQuarterTurns(diagonal, 2));
  EXPECT_FALSE(exactQuarterTurns({Q(0), Q(0), Q(0)}, 2));
}

/// R(q) / |q|² for a rational quaternion q: a rotation matrix with rational entries.
RationalMatrix3 rotationMatrix(const RationalQuaternion& q) {
  const Q w = q.w(), x = q.vec()[0], y = q.vec()[1], z = q.vec()[2];
  const Q n = w * w + x * x + y * y + z * z;
  return {{{Q((w * w + x * x - y * y - z * z) / n), Q(2 * (x * y - w * z) / n),
            Q(2 * (x * z + w * y) / n)},
           {Q(2 * (x * y + w * z) / n), Q((w * w - x * x + y * y - z * z) / n),
            Q(2 * (y * z - w * x) / n)},
           {Q(2 * (x * z - w * y) / n), Q(2 * (y * z + w * x) / n),
            Q((w * w - x * x - y * y + z * z) / n)}}};
}

TEST(ExactDesign, ExactRotationMatricesGiveTheirQuaternion) {
  test::SeededRandom random;
  std::vector<RationalQuaternion> quaternions = {
      RationalQuaternion(Q(1), Q(0), Q(0), Q(0)),  // identity
      RationalQuaternion(Q(0), Q(1), Q(0), Q(0)),  // half-turns: 1 + tr = 0
      RationalQuaternion(Q(0), Q(0), Q(3), Q(4)), RationalQuaternion(Q(0), Q(1), Q(-2), Q(2))};
  for (int i = 0; i < 20; ++i)
    quaternions.push_back(randomRationalRotationQuaternion(random, 1 + i % 3).primal());
  for (const RationalQuaternion& q : quaternions) {
    if (q == RationalQuaternion::zero()) continue;
    const std::optional<RationalQuaternion> r = exactRotationFromMatrix(rotationMatrix(q));
    ASSERT_TRUE(r);
    EXPECT_TRUE(
        exactMultiple(RDQ(*r, RationalQuaternion::zero()), RDQ(q, RationalQuaternion::zero())))
        << text(RDQ(q, RationalQuaternion::zero())) << " gave "
        << text(RDQ(*r, RationalQuaternion::zero()));
  }
  RationalMatrix3 mirror = rotationMatrix(RationalQuaternion(Q(1), Q(0), Q(0), Q(0)));
  mirror[2][2] = -1;
  EXPECT_FALSE(exactRotationFromMatrix(mirror));
  RationalMatrix3 rounded = rotationMatrix(RationalQuaternion(Q(1), Q(0), Q(0), Q(0)));
  rounded[0][0] = Q(999999, 1000000);
  EXPECT_FALSE(exactRotationFromMatrix(rounded));
}

TEST(ExactDesign, SimplestFractions) {
  EXPECT_EQ(simplestRationalBetween(Q(3, 10), Q(4, 10)), Q(1, 3));
  EXPECT_EQ(simplestRationalBetween(Q(5, 2), Q(27, 10)), Q(5, 2));
  EXPECT_EQ(simplestRationalBetween(Q(-4, 10), Q(-3, 10)), Q(-1, 3));
  EXPECT_EQ(simplestRationalBetween(Q(-1), Q(1)), Q(0));
  EXPECT_EQ(simplestRationalBetween(Q(3), Q(3)), Q(3));
  EXPECT_EQ(simplestRationalBetween(Q(33, 100), Q(34, 100)), Q(1, 3));
  // 333/106 = 3.141509…: the simplest in [3.1415, 3.1416]; 355/113 only in [3.14159, 3.1416].
  EXPECT_EQ(simplestRationalBetween(Q(31415, 10000), Q(31416, 10000)), Q(333, 106));
  EXPECT_EQ(simplestRationalBetween(Q(314159, 100000), Q(31416, 10000)), Q(355, 113));
  for (const double mu : {0.0, 0.7313, -2.5, 1e-4, 40.0, 3000.0, -0.999}) {
    const Q q = simpleFreeParameter(mu);
    if (std::abs(mu) < 900) {
      // κ = −2: the window of μ scaled (and flipped) by κ.
      const double step = std::numbers::pi / 2880;
      EXPECT_EQ(simpleFreeParameter(mu, -2.0),
                simplestRationalBetween(Q(-2 * std::tan(std::atan(mu) + step)),
                                        Q(-2 * std::tan(std::atan(mu) - step))))
          << mu;
    }
    EXPECT_LE(std::abs(std::atan(q.get_d()) - std::atan(mu)), std::numbers::pi / 2880 + 1e-15)
        << mu;
    EXPECT_LE(q.get_den(), 1000) << mu << " gave " << q.get_str();
  }
}

TEST(ExactDesign, TheFreeParameterOfUnitPosesScalesWithThePoses) {
  // κ = σ_0 / σ_3 relates the document's μ (for unit poses) to μ^P = κ μ for the exact poses.
  ExactDesignInput input = rationalCubic(3).input;
  input.pose_free_parameter.reset();
  const PoseInterpolation guess = floatingDesign(input);
  const double kappa = freeParameterScale(input, guess);
  const double expected = std::sqrt(Q(input.poses[0].primal().dot(input.poses[0].primal()) /
                                      input.poses[3].primal().dot(input.poses[3].primal()))
                                        .get_d());
  EXPECT_NEAR(std::abs(kappa), expected, 1e-15 * expected);
  // Exact poses 2 P_0 and −3 P_3 against the unit poses of P_0 and P_3: κ times −2/3. Against their
  // own unit poses (the sign kept): κ times 2/3.
  ExactDesignInput scaled = input;
  scaled.poses[0] = input.poses[0] * Q(2);
  scaled.poses[3] = input.poses[3] * Q(-3);
  EXPECT_NEAR(freeParameterScale(scaled, guess), kappa * -2.0 / 3.0, 1e-14 * std::abs(kappa));
  const PoseInterpolation guess_scaled = floatingDesign(scaled);
  EXPECT_NEAR(freeParameterScale(scaled, guess_scaled), kappa * 2.0 / 3.0, 1e-14 * std::abs(kappa));
}

}  // namespace
}  // namespace dqanim
