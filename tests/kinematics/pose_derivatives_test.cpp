// The analytic body twists and their derivatives (Motion::derivativesAt()) against finite
// differences of poseAt(), for every keyframe interpolation and the other motions.
#include "dqanim/kinematics/pose_derivatives.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <vector>

#include "dqanim/kinematics/helix.hpp"
#include "dqanim/kinematics/keyframe_track.hpp"
#include "dqanim/kinematics/motions.hpp"
#include "dqanim/kinematics/polynomial/motion_polynomial_motion.hpp"
#include "dqanim/kinematics/screw_derivatives.hpp"
#include "polynomial/polynomial_test_support.hpp"
#include "support/finite_differences.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim {
namespace {

using test::SeededRandom;
using DQ = DualQuaterniond;

double difference(const DQ& a, const DQ& b) {
  return std::min((a.coefficients() - b.coefficients()).cwiseAbs().maxCoeff(),
                  (a.coefficients() + b.coefficients()).cwiseAbs().maxCoeff());
}

using test::finiteDifferences;

/// Compares analytic and numeric derivatives, relative to the size of the twist.
void expectMatchesFiniteDifferences(const Motion& m, double t, const std::string& what) {
  const PoseDerivatives analytic = m.derivativesAt(t);
  const PoseDerivatives numeric = finiteDifferences(m, t, 1e-4);
  EXPECT_LE(difference(analytic.pose, m.poseAt(t)), 0.0) << what << " t = " << t;
  const double scale = 1.0 + analytic.body_twist.cwiseAbs().maxCoeff() +
                       analytic.body_twist_derivative.cwiseAbs().maxCoeff();
  EXPECT_LE((analytic.body_twist - numeric.body_twist).cwiseAbs().maxCoeff(), 1e-7 * scale)
      << what << " t = " << t << "\n analytic " << analytic.body_twist.transpose() << "\n numeric  "
      << numeric.body_twist.transpose();
  EXPECT_LE((analytic.body_twist_derivative - numeric.body_twist_derivative).cwiseAbs().maxCoeff(),
            1e-5 * scale)
      << what << " t = " << t << "\n analytic " << analytic.body_twist_derivative.transpose()
      << "\n numeric  " << numeric.body_twist_derivative.transpose();
}

KeyframeTrackOptions mode(
    KeyframeInterpolation interpolation,
    TranslationInterpolation translation = TranslationInterpolation::kLinear) {
  KeyframeTrackOptions o;
  o.interpolation = interpolation;
  o.translation = translation;
  return o;
}

TEST(PoseDerivatives, ExpWithDerivativesMatchesFiniteDifferencesOfExp) {
  SeededRandom rng;
  for (double scale : {0.0, 1e-7, 0.05, 0.9, 1.9, 2.1, 3.0}) {
    const DualVector<double> x0{rng.vector(1).normalized() * scale, rng.vector(2)};
    const DualVector<double> x1{rng.vector(1), rng.vector(1)}, x2{rng.vector(1), rng.vector(1)};
    const auto at = [&](double s) {
      return exp(DualVector<double>{x0.primal + x1.primal * s + x2.primal * (s * s / 2),
                                    x0.dual + x1.dual * s + x2.dual * (s * s / 2)});
    };
    const DualQuaternionJet<double> j = expWithDerivatives<double>({x0, x1, x2});
    const double h = 1e-4;
    EXPECT_TRUE(j.value.isApprox(at(0), 1e-15)) << scale;
    EXPECT_TRUE(j.first.isApprox((at(h) - at(-h)) / (2 * h), 1e-7)) << scale;
    EXPECT_TRUE(j.second.isApprox((at(h) - at(0) * 2.0 + at(-h)) / (h * h), 1e-6)) << scale;
  }
}

TEST(PoseDerivatives, EveryKeyframeInterpolationMatchesFiniteDifferences) {
  SeededRandom rng;
  std::vector<Keyframe> keys;
  for (double t : {0.0, 0.5, 2.0, 2.25, 4.0}) keys.push_back({t, rng.pose(3)});
  const struct {
    const char* name;
    KeyframeTrackOptions options;
  } modes[] = {
      {"sclerp", mode(KeyframeInterpolation::kScLerp)},
      {"slerp", mode(KeyframeInterpolation::kSlerp)},
      {"nlerp", mode(KeyframeInterpolation::kNLerp)},
      {"slerp+lagrange", mode(KeyframeInterpolation::kSlerp, TranslationInterpolation::kLagrange)},
      {"nlerp+lagrange", mode(KeyframeInterpolation::kNLerp, TranslationInterpolation::kLagrange)},
      {"spline", mode(KeyframeInterpolation::kSpline)},
      {"bspline", mode(KeyframeInterpolation::kBSpline)},
  };
  for (const auto& m : modes) {
    const KeyframeTrack track(keys, m.options);
    for (double t : {0.1, 0.37, 1.2, 2.1, 3.3, 3.9})
      expectMatchesFiniteDifferences(track, t, m.name);
  }
}

TEST(PoseDerivatives, LagrangeDerivativesAtAKeyMatchTheNeighbourhood) {
  SeededRandom rng;
  std::vector<Keyframe> keys;
  for (double t : {0.0, 0.5, 2.0, 2.25, 4.0}) keys.push_back({t, rng.pose(3)});
  const KeyframeTrack track(
      keys, mode(KeyframeInterpolation::kSlerp, TranslationInterpolation::kLagrange));
  // The translation is smooth through the key; its derivatives there equal the limits.
  const LagrangeCurve curve(
      {0.0, 0.5, 2.0, 2.25, 4.0},
      {keys[0].pose.translation(), keys[1].pose.translation(), keys[2].pose.translation(),
       keys[3].pose.translation(), keys[4].pose.translation()});
  const auto at_key = curve.derivatives(2.0);
  const auto near = curve.derivatives(2.0 + 1e-7);
  EXPECT_LE((at_key[1] - near[1]).norm(), 1e-5 * (1 + at_key[1].norm()));
  EXPECT_LE((at_key[2] - near[2]).norm(), 1e-4 * (1 + at_key[2].norm()));
  EXPECT_EQ(at_key[0], keys[2].pose.translation());
}

TEST(PoseDerivatives, HelixConstantAndComposedMotionsMatchFiniteDifferences) {
  SeededRandom rng;
  const auto helix = std::make_shared<HelixMotion>(1.5, 0.4, 3.0);
  const auto still = std::make_shared<ConstantMotion>(rng.pose(2));
  std::vector<Keyframe> keys;
  for (double t : {0.0, 1.0, 2.5, 4.0}) keys.push_back({t, rng.pose(2)});
  const auto spline = std::make_shared<KeyframeTrack>(keys, mode(KeyframeInterpolation::kSpline));
  const ComposedMotion arm(helix, spline);
  const ComposedMotion chain(std::make_shared<ComposedMotion>(still, helix), spline);
  for (double t : {0.3, 1.7, 3.2}) {
    expectMatchesFiniteDifferences(*helix, t, "helix");
    expectMatchesFiniteDifferences(*still, t, "static");
    expectMatchesFiniteDifferences(arm, t, "helix * spline");
    expectMatchesFiniteDifferences(chain, t, "static * helix * spline");
  }
  EXPECT_EQ(still->derivativesAt(1.0).body_twist, Vector6d::Zero());
}

// Motion polynomials used central differences; their derivatives are now the product rule on
// P_h(a, b) and its normalization, for both parametrizations and the scaled branch |t| > 1.
TEST(PoseDerivatives, MotionPolynomialsMatchFiniteDifferences) {
  const DualQuaternionPolynomiald p = test::example624();
  const MotionPolynomialMotion by_parameter(p);
  for (double t : {-12.0, -1.5, -0.2, 0.0, 1e-3, 0.7, 1.0, 3.7, 40.0}) {
    expectMatchesFiniteDifferences(by_parameter, t, "parameter");
  }
  const MotionPolynomialMotion whole(p, MotionPolynomialMotion::Parametrization::kWholeMotion, 2.0);
  for (double t : {0.01, 0.3, 0.9, 1.0, 1.4, 1.99}) {
    expectMatchesFiniteDifferences(whole, t, "whole motion");
  }
  // Against the default central differences too (their own step), and not equal to them.
  const PoseDerivatives analytic = whole.derivativesAt(0.3);
  const PoseDerivatives numeric = whole.Motion::derivativesAt(0.3);
  EXPECT_LE((analytic.body_twist - numeric.body_twist).cwiseAbs().maxCoeff(),
            1e-6 * (1.0 + analytic.body_twist.cwiseAbs().maxCoeff()));
  EXPECT_NE(analytic.body_twist, numeric.body_twist);
}

TEST(PoseDerivatives, HelixBodyTwistIsTheDocumentedOne) {
  // ω = (0, 0, 2π/T), v = Rᵀ γ′
  const HelixMotion helix(1.5, 0.4, 3.0);
  const double t = 1.1;
  const PoseDerivatives d = helix.derivativesAt(t);
  const Eigen::Vector3d gamma_dot(-1.5 * std::sin(t), 1.5 * std::cos(t), 0.4);
  EXPECT_NEAR(d.body_twist[2], 2 * std::numbers::pi / 3.0, 1e-15);
  EXPECT_LE((d.body_twist.tail<3>() - helix.rotation(t).conjugated().rotate(gamma_dot)).norm(),
            1e-14);
}

/// A motion without its own derivativesAt(): the default finite differences.
class Wobble final : public Motion {
 public:
  DualQuaterniond poseAt(double t) const override {
    return DQ::fromRotationTranslation(exp<double>(Eigen::Vector3d(0.3 * std::sin(t), 0.2 * t, 0)),
                                       Eigen::Vector3d(t * t, std::cos(t), 0));
  }
};

TEST(PoseDerivatives, TheDefaultMatchesTheExactDerivativesOfAComposition) {
  // Wobble = exp(ξ(t)) translated: compare the default with the jets of the same formula.
  const Wobble wobble;
  for (double t : {0.2, 1.4}) {
    const PoseDerivatives numeric = wobble.derivativesAt(t);
    const DualQuaternionJet<double> r =
        expWithDerivatives<double>({{{0.3 * std::sin(t), 0.2 * t, 0}, {}},
                                    {{0.3 * std::cos(t), 0.2, 0}, {}},
                                    {{-0.3 * std::sin(t), 0, 0}, {}}});
    const PoseDerivatives exact = fromPoseJet(poseJetFromRotationTranslation(
        {r.value.primal(), r.first.primal(), r.second.primal()},
        {Eigen::Vector3d(t * t, std::cos(t), 0), Eigen::Vector3d(2 * t, -std::sin(t), 0),
         Eigen::Vector3d(2, -std::cos(t), 0)}));
    EXPECT_LE((numeric.body_twist - exact.body_twist).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LE((numeric.body_twist_derivative - exact.body_twist_derivative).cwiseAbs().maxCoeff(),
              1e-5);
  }
}

TEST(PoseDerivatives, ToAndFromPoseJetAreInverse) {
  SeededRandom rng;
  PoseDerivatives d;
  d.pose = rng.pose(2);
  d.body_twist << rng.vector(2), rng.vector(2);
  d.body_twist_derivative << rng.vector(2), rng.vector(2);
  const PoseDerivatives back = fromPoseJet(toPoseJet(d));
  EXPECT_LE((back.body_twist - d.body_twist).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE((back.body_twist_derivative - d.body_twist_derivative).cwiseAbs().maxCoeff(), 1e-14);
}

}  // namespace
}  // namespace dqanim
