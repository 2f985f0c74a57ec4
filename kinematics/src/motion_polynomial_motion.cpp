// The analytic derivatives of a motion polynomial's motion (motion_polynomial_motion.hpp).
#include "dqanim/kinematics/polynomial/motion_polynomial_motion.hpp"

#include <cmath>
#include <numbers>

namespace dqanim {
namespace {

/// x^k, and 0 for k < 0 (the vanishing terms of a derivative of a^i b^m).
double power(double x, int k) { return k < 0 ? 0.0 : std::pow(x, k); }

/// Q = P_h(a, b), Q̇ and Q̈ for the jet of (a, b), term by term: with f = a^i b^m (m = n − i),
///   ḟ = i a^{i−1} b^m ȧ + m a^i b^{m−1} ḃ,
///   f̈ = i(i−1) a^{i−2} b^m ȧ² + 2 i m a^{i−1} b^{m−1} ȧ ḃ + m(m−1) a^i b^{m−2} ḃ²
///       + i a^{i−1} b^m ä + m a^i b^{m−1} b̈.
DualQuaternionJet<double> homogeneousJet(const DualQuaternionPolynomiald& p,
                                         const HomogeneousParameterJet& ab) {
  const auto [a, da, dda] = ab.a;
  const auto [b, db, ddb] = ab.b;
  const int n = p.degree();
  DualQuaternionJet<double> q{DualQuaterniond::zero()};
  for (int i = 0; i <= n; ++i) {
    const int m = n - i;
    const double f = power(a, i) * power(b, m);
    const double df =
        i * power(a, i - 1) * power(b, m) * da + m * power(a, i) * power(b, m - 1) * db;
    const double ddf = i * (i - 1) * power(a, i - 2) * power(b, m) * da * da +
                       2.0 * i * m * power(a, i - 1) * power(b, m - 1) * da * db +
                       m * (m - 1) * power(a, i) * power(b, m - 2) * db * db +
                       i * power(a, i - 1) * power(b, m) * dda +
                       m * power(a, i) * power(b, m - 1) * ddb;
    const DualQuaterniond& c = p[static_cast<std::size_t>(i)];
    q.value += c * f;
    q.first += c * df;
    q.second += c * ddf;
  }
  return q;
}

}  // namespace

PoseDerivatives MotionPolynomialMotion::derivativesAtHomogeneous(
    const HomogeneousParameterJet& ab) const {
  DualQuaternionJet<double> q = homogeneousJet(p_, ab);
  DQANIM_ASSERT(q.value.primal().coefficients().cwiseAbs().maxCoeff() > 0.0,
                "dqanim::MotionPolynomialMotion::derivativesAtHomogeneous(): the primal part "
                "vanishes at this parameter");
  // The same power of two for all three, as unitPose() scales Q: X does not change.
  const int e = largestExponent(q.value);
  q = {scaledByPowerOfTwo(q.value, -e), scaledByPowerOfTwo(q.first, -e),
       scaledByPowerOfTwo(q.second, -e)};
  // n = g^{−1/2}, g = |Q1|²: ġ = 2⟨Q1, Q̇1⟩, g̈ = 2(|Q̇1|² + ⟨Q1, Q̈1⟩).
  const double g = q.value.primal().dot(q.value.primal());
  const double dg = 2.0 * q.value.primal().dot(q.first.primal());
  const double ddg =
      2.0 * (q.first.primal().dot(q.first.primal()) + q.value.primal().dot(q.second.primal()));
  const double n = 1.0 / std::sqrt(g);
  const double dn = -0.5 * dg * n / g;
  const double ddn = 0.75 * dg * dg * n / (g * g) - 0.5 * ddg * n / g;
  // X = Q n,  Ẋ = Q̇ n + Q ṅ,  Ẍ = Q̈ n + 2 Q̇ ṅ + Q n̈.
  PoseDerivatives d = fromPoseJet({q.value * n, q.first * n + q.value * dn,
                                   q.second * n + q.first * (2.0 * dn) + q.value * ddn});
  // The pose exactly as poseAt() evaluates it (Horner), not from the term-by-term Q.
  d.pose = unitPose(p_.evaluateHomogeneous(ab.a[0], ab.b[0]));
  return d;
}

PoseDerivatives MotionPolynomialMotion::derivativesAt(double time) const {
  if (parametrization_ == Parametrization::kParameter) {
    if (!std::isfinite(time)) return {poseAtInfinity()};
    // (t, 1), scaled by 2^{−k} for |t| > 1 like poseAtParameter(): d/dt of (2^{−k} t, 2^{−k}).
    const double scale = std::abs(time) > 1.0 ? std::ldexp(1.0, -(std::ilogb(time) + 1)) : 1.0;
    return derivativesAtHomogeneous({{time * scale, scale, 0.0}, {scale, 0.0, 0.0}});
  }
  double s = std::fmod(time / period_, 1.0);
  if (s < 0.0) s += 1.0;
  // (a, b) = (c sin πs − r cos πs, sin πs), s = time/period: derivatives by ω = π/period, and
  // each second derivative −ω² times its value.
  const double w = std::numbers::pi / period_;
  const double angle = std::numbers::pi * s;
  const double a = center_ * std::sin(angle) - radius_ * std::cos(angle);
  const double b = std::sin(angle);
  return derivativesAtHomogeneous(
      {{a, w * (center_ * std::cos(angle) + radius_ * std::sin(angle)), -w * w * a},
       {b, w * std::cos(angle), -w * w * b}});
}

}  // namespace dqanim
