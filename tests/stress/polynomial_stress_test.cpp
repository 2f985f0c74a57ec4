// Numerics under stress for the factorization of motion polynomials: nearly equal quadratic
// factors and nearly non-generic polynomials (the primal part nearly has a real factor). What the
// factorization reports must reflect the reduced accuracy: the reported backward error must bound
// the true one (recomputed in long double), and a factorization whose factors are inaccurate must
// carry a warning — never inaccurate factors printed silently.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dqanim/kinematics/polynomial/factorization.hpp"

namespace dqanim {
namespace {

using DQ = DualQuaterniond;
using DQL = DualQuaternion<long double>;

/// A rotation quaternion h0 + h + ε (c × h): d0 = 0 and h·d = 0.
DQ rotationQuaternion(double h0, const Eigen::Vector3d& h, const Eigen::Vector3d& c) {
  return DQ(Quaterniond(h0, h), Quaterniond::pure(c.cross(h)));
}

DQL toLong(const DQ& q) { return DQL::fromCoefficients(q.coefficients().cast<long double>()); }

/// (t − H_1)⋯(t − H_n) expanded in long double, ascending.
std::vector<DQL> expandLong(const std::vector<DQ>& factors) {
  std::vector<DQL> p = {DQL()};
  for (const DQ& h : factors) {
    // p ← p (t − H)
    std::vector<DQL> next(p.size() + 1, DQL::zero());
    const DQL hl = toLong(h);
    for (std::size_t i = 0; i < p.size(); ++i) {
      next[i + 1] = next[i + 1] + p[i];
      next[i] = next[i] - p[i] * hl;
    }
    p = std::move(next);
  }
  return p;
}

/// The backward error of computed factors against the monic P, evaluated in long double.
long double trueBackwardError(const DualQuaternionPolynomiald& monic,
                              const std::vector<DQ>& factors) {
  const std::vector<DQL> product = expandLong(factors);
  long double error = 0, scale = 0;
  for (std::size_t i = 0; i < monic.coefficients().size(); ++i) {
    // coefficients() returns by value: evaluate the cast before the temporary dies.
    const Eigen::Matrix<long double, 8, 1> p =
        monic.coefficients()[i].coefficients().cast<long double>();
    scale = std::max(scale, p.cwiseAbs().maxCoeff());
    error = std::max(error, (product[i].coefficients() - p).cwiseAbs().maxCoeff());
  }
  return error / scale;
}

/// The backward error as factorization.hpp defines it: of the factors K_i = H_i / 2^σ against the
/// monic polynomial in the analysis's parameter u = t / 2^σ (σ = 0: the monic P and the H_i).
long double trueBackwardError(const MotionPolynomialAnalysis<double>& analysis,
                              const std::vector<DQ>& factors) {
  std::vector<DQ> scaled;
  for (const DQ& h : factors)
    scaled.push_back(scaledByPowerOfTwo(h, -analysis.parameterExponent()));
  return trueBackwardError(analysis.scaled, scaled);
}

/// The distance of computed factors H_1..H_n from the exact ones (largest coefficient error).
double forwardError(const std::vector<DQ>& computed, const std::vector<DQ>& exact) {
  double e = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    e = std::max(e, (computed[i].coefficients() - exact[i].coefficients()).cwiseAbs().maxCoeff());
  }
  return e;
}

struct Outcome {
  bool warned = false;           // the analysis or the closest factorization warned
  double forward = 0;            // the closest factorization's distance from the exact factors
  double reported_backward = 0;  // its reported backward error
};

/// Factors P = (t − H_1)⋯(t − H_n) and checks every factorization's reported backward error
/// against the true one. Returns the factorization closest to the given factors.
Outcome factorAndCheck(const std::vector<DQ>& exact, const std::string& what) {
  const DualQuaternionPolynomiald p = DualQuaternionPolynomiald::fromLinearFactors(exact);
  const MotionPolynomialAnalysis<double> analysis = analyzeMotionPolynomial(p);
  Outcome outcome;
  if (analysis.status != MotionPolynomialStatus::kFactorizable) {
    // Refused as not generic: a reason, no factors printed.
    EXPECT_FALSE(analysis.reason.empty()) << what;
    outcome.warned = true;
    outcome.forward = 0;
    std::printf("%-40s refused: %s\n", what.c_str(), analysis.reason.c_str());
    return outcome;
  }
  const std::vector<Factorization<double>> all = factorizeAll(analysis);
  EXPECT_FALSE(all.empty()) << what;
  double best = std::numeric_limits<double>::infinity();
  for (const Factorization<double>& f : all) {
    EXPECT_TRUE(std::isfinite(f.backward_error)) << what;
    const long double truth = trueBackwardError(analysis, f.factors);
    // The reported backward error is computed in double: it may miss the true one by rounding in
    // the expansion (a few ulps, relative to it and to the largest coefficient), never by more.
    EXPECT_LE(static_cast<double>(truth), f.backward_error * (1 + 1e-12) + 1e-14)
        << what << ": reported " << f.backward_error << ", true " << static_cast<double>(truth);
    const double forward = forwardError(f.factors, exact);
    if (forward < best) {
      best = forward;
      outcome.forward = forward;
      outcome.reported_backward = f.backward_error;
      outcome.warned = !analysis.warnings.empty() || !factorizationWarnings(f).empty();
    }
  }
  std::printf("%-40s forward %.3g, backward %.3g, %s\n", what.c_str(), outcome.forward,
              outcome.reported_backward, outcome.warned ? "warned" : "no warning");
  return outcome;
}

/// How accurate an unwarned factorization must be: the tolerances warn below 1e-4 conditioning
/// and separation (at most ~4 of 16 digits lost), so without a warning 1e-9 is generous.
constexpr double kUnwarnedAccuracy = 1e-9;

void expectAccurateOrWarned(const Outcome& o, const std::string& what) {
  if (!o.warned) {
    EXPECT_LE(o.forward, kUnwarnedAccuracy) << what << ": inaccurate factors without a warning";
  }
}

TEST(PolynomialStress, NearlyEqualQuadraticFactorsAreWarnedAndTheBackwardErrorIsHonest) {
  const Eigen::Vector3d c1(0.3, -0.2, 0.5), c2(-0.4, 0.1, 0.2);
  for (double delta : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-10, 1e-12}) {
    // H1 = i + ε(c1 × i): M1 = t² + 1. H2 = δ + (cos δ) j + (sin δ) k: M2 = t² − 2δt + δ² + 1,
    // root δ + i against i: separation ≈ δ.
    const std::vector<DQ> exact = {
        rotationQuaternion(0.0, Eigen::Vector3d::UnitX(), c1),
        rotationQuaternion(delta, Eigen::Vector3d(0, std::cos(delta), std::sin(delta)), c2)};
    const std::string what = "separation " + std::to_string(delta);
    const Outcome o = factorAndCheck(exact, what);
    expectAccurateOrWarned(o, what);
    if (delta <= 1e-5) {
      EXPECT_TRUE(o.warned) << what << ": nearly equal factors must be reported";
    }
  }
}

TEST(PolynomialStress, NearlyNonGenericPolynomialsAreWarnedOrRefused) {
  const Eigen::Vector3d c1(0.1, 0.7, -0.3), c2(0.5, 0.5, 0.5);
  for (double eta : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-8, 1e-10, 1e-12, 0.0}) {
    // H1 = 1 + i, H2 = 1 − i + ηj: for η = 0 the primal part (t − 1 − i)(t − 1 + i) = t² − 2t + 2
    // is real, so P is not generic (a real factor of the primal part).
    const std::vector<DQ> exact = {rotationQuaternion(1.0, Eigen::Vector3d::UnitX(), c1),
                                   rotationQuaternion(1.0, Eigen::Vector3d(-1.0, eta, 0.0), c2)};
    const std::string what = "primal factor eta " + std::to_string(eta);
    const Outcome o = factorAndCheck(exact, what);
    expectAccurateOrWarned(o, what);
    if (eta <= 1e-5) {
      EXPECT_TRUE(o.warned) << what;
    }
  }
}

TEST(PolynomialStress, RepeatedFactorsAtHigherDegreeStayHonest) {
  // Three factors about nearby axes with nearly equal quadratics, and a degree-6 product of
  // random-looking factors scaled by 1e3 and 1e-3.
  for (double delta : {1e-3, 1e-6, 1e-9}) {
    const std::vector<DQ> exact = {
        rotationQuaternion(0.5, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)),
        rotationQuaternion(0.5 + delta, Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 1)),
        rotationQuaternion(0.5 - delta, Eigen::Vector3d(0, 0, 1 + delta),
                           Eigen::Vector3d(-1, 0, 0))};
    const std::string what = "three near factors " + std::to_string(delta);
    expectAccurateOrWarned(factorAndCheck(exact, what), what);
  }
  for (double scale : {1e3, 1e-3}) {
    std::vector<DQ> exact;
    for (int i = 0; i < 6; ++i) {
      const double a = 0.7 * i + 0.3;
      exact.push_back(rotationQuaternion(scale * std::cos(a),
                                         scale * Eigen::Vector3d(std::sin(a), std::cos(2 * a), 0.5),
                                         Eigen::Vector3d(std::sin(3 * a), 0.2 * i, -0.1)));
    }
    const std::string what = "degree 6, scale " + std::to_string(scale);
    expectAccurateOrWarned(factorAndCheck(exact, what), what);
  }
}

// Found by fuzzing
// (tests/fuzz/regressions/factor/fifty_two_equal_factors_zero_primal_remainder.json): (t − i)^52
// has a 52-fold quadratic factor that root clustering cannot resolve, a step met Primar(R_1) = 0
// and DualQuaternion::inverted() aborted. Now the step reports conditioning 0.
TEST(PolynomialStress, RegressionFiftyTwoEqualFactorsDoNotAbortAndAreWarned) {
  for (int n : {8, 20, 52, 64}) {
    const std::vector<DQ> exact(static_cast<std::size_t>(n),
                                DQ(Quaterniond(0, 1, 0, 0), Quaterniond::zero()));
    const MotionPolynomialAnalysis<double> analysis =
        analyzeMotionPolynomial(DualQuaternionPolynomiald::fromLinearFactors(exact));
    if (analysis.status != MotionPolynomialStatus::kFactorizable) continue;
    for (const Factorization<double>& f : factorizeAll(analysis, 4)) {
      const long double truth = trueBackwardError(analysis, f.factors);
      const bool warned = !analysis.warnings.empty() || !factorizationWarnings(f).empty();
      EXPECT_TRUE(warned || truth <= 1e-9L) << "n = " << n << ": backward error "
                                            << static_cast<double>(truth) << " without a warning";
      if (std::isfinite(f.backward_error)) {
        EXPECT_LE(static_cast<double>(truth), f.backward_error * (1 + 1e-12) + 1e-14)
            << "n = " << n;
      }
    }
  }
}

}  // namespace
}  // namespace dqanim
