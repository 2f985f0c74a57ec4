// Rational motion design in exact arithmetic (see exact_design.hpp).
#include "dqanim/kinematics/exact/exact_design.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "dqanim/kinematics/polynomial/pose_interpolation_formulas.hpp"

namespace dqanim {
namespace {

using RDQ = RationalDualQuaternion;
using RPoly = RationalDualQuaternionPolynomial;
using RQ = RationalQuaternion;

/// √x when x is the square of a rational, std::nullopt otherwise (x ≥ 0, canonical).
std::optional<mpq_class> exactSquareRoot(const mpq_class& x) {
  if (sgn(x) < 0) return std::nullopt;
  if (mpz_perfect_square_p(x.get_num_mpz_t()) == 0 || mpz_perfect_square_p(x.get_den_mpz_t()) == 0)
    return std::nullopt;
  mpz_class num, den;
  mpz_sqrt(num.get_mpz_t(), x.get_num_mpz_t());
  mpz_sqrt(den.get_mpz_t(), x.get_den_mpz_t());
  mpq_class r(num, den);
  r.canonicalize();
  return r;
}

/// The reason pose k is no exact pose, or empty.
std::string poseProblem(const RDQ& q, std::size_t k) {
  const std::string which = "pose " + std::to_string(k);
  if (q.primal() == RQ::zero()) return which + " has a zero primal part";
  const mpq_class residual = q.primal().dot(q.dual());
  if (residual != 0) {
    return which + " is not exactly on the Study quadric (⟨Q1, Q2⟩ = " + residual.get_str() +
           "; an angle or a rounded number only approximates a rational pose)";
  }
  return {};
}

std::vector<RationalParameter> defaultParameters() {
  return {RationalParameter::finite(0), RationalParameter::finite(1),
          RationalParameter::infinity()};
}

/// Whether two parameters are the same point of the projective line, exactly.
bool sameParameter(const RationalParameter& x, const RationalParameter& y) {
  return bracket(x, y) == 0;
}

/// The roots of α a² + β a b + γ b² = 0 as points (a, b), when they are rational.
std::optional<std::vector<RationalParameter>> rationalRoots(
    const FourthParameterCondition<mpq_class>& q) {
  if (q.alpha == 0) {
    // b (β a + γ b) = 0: t = ∞ and, when β ≠ 0, t = −γ/β.
    std::vector<RationalParameter> roots{RationalParameter::infinity()};
    if (q.beta != 0) roots.push_back(RationalParameter::finite(mpq_class(-q.gamma / q.beta)));
    return roots;
  }
  const std::optional<mpq_class> root =
      exactSquareRoot(mpq_class(q.beta * q.beta - 4 * q.alpha * q.gamma));
  if (!root) return std::nullopt;
  return std::vector<RationalParameter>{
      RationalParameter::finite(mpq_class((-q.beta - *root) / (2 * q.alpha))),
      RationalParameter::finite(mpq_class((-q.beta + *root) / (2 * q.alpha)))};
}

/// The candidate nearest to the floating t (the sine of the angle between unit (a, b) vectors).
RationalParameter nearestTo(const std::vector<RationalParameter>& candidates,
                            const ProjectiveParameter& t) {
  const double tn = std::hypot(t.a, t.b);
  double best = INFINITY;
  RationalParameter chosen = candidates.front();
  for (const RationalParameter& c : candidates) {
    const double a = c.a.get_d(), b = c.b.get_d(), n = std::hypot(a, b);
    const double distance = std::abs(a * t.b - b * t.a) / (n * tn);
    if (distance < best) {
      best = distance;
      chosen = c;
    }
  }
  return chosen;
}

/// t_3 exactly: the given one if it satisfies the condition exactly, else the rational root of
/// the condition nearest the floating design's; an empty reason when found.
std::string fourthParameter(const std::array<RDQ, 4>& p, std::vector<RationalParameter>& t,
                            const PoseInterpolation& floating) {
  const std::array<RationalParameter, 3> first = {t[0], t[1], t[2]};
  const FourthParameterCondition<mpq_class> q = fourthParameterCondition(p, first);
  const std::string condition = "the condition on t3, (" + q.alpha.get_str() + ") t3^2 + (" +
                                q.beta.get_str() + ") t3 + (" + q.gamma.get_str() + ") = 0";
  if (t.size() == 4) {
    const std::array<RationalParameter, 4> all = {t[0], t[1], t[2], t[3]};
    for (std::size_t i = 0; i < 3; ++i) {
      if (sameParameter(t[i], t[3])) return "t3 equals t" + std::to_string(i);
    }
    if (pfaffian(pairMatrix(p, all)) != 0)
      return "the given t3 does not satisfy " + condition + " exactly";
    return {};
  }
  const std::optional<std::vector<RationalParameter>> roots = rationalRoots(q);
  if (!roots) return condition + " has irrational roots (its discriminant is no rational square)";
  t.push_back(nearestTo(*roots, floating.parameters[3]));
  return {};
}

/// c scaled by the positive rational that makes its coefficients coprime integers.
RPoly primitive(const RPoly& c) {
  mpz_class lcm = 1, gcd = 0;
  for (const RDQ& q : c.coefficients()) {
    for (int i = 0; i < 8; ++i)
      mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), q.coefficients()[i].get_den_mpz_t());
  }
  for (const RDQ& q : c.coefficients()) {
    for (int i = 0; i < 8; ++i) {
      const mpq_class x = q.coefficients()[i] * mpq_class(lcm);
      mpz_gcd(gcd.get_mpz_t(), gcd.get_mpz_t(), x.get_num_mpz_t());
    }
  }
  if (gcd == 0) return c;
  const mpq_class scale(lcm, gcd);
  std::vector<RDQ> scaled;
  for (const RDQ& q : c.coefficients()) scaled.push_back(q * scale);
  return RPoly(std::move(scaled));
}

/// |P_k,1|², exactly.
mpq_class primalSquaredNorm(const RDQ& q) { return q.primal().dot(q.primal()); }

/// μ^P for the exact poses: the caller's, or κ times the document's when κ is rational.
std::string poseFreeParameter(const ExactDesignInput& input, const PoseInterpolation& floating,
                              std::optional<mpq_class>& mu) {
  if (input.pose_free_parameter) {
    mu = *input.pose_free_parameter;
    return {};
  }
  if (!input.free_parameter) return "no rational free parameter was chosen";
  const std::optional<mpq_class> magnitude = exactSquareRoot(
      mpq_class(primalSquaredNorm(input.poses[0]) / primalSquaredNorm(input.poses[3])));
  if (!magnitude) {
    return "the free parameter refers to unit poses, and |P0| / |P3| is irrational for these "
           "rational poses, so no rational cubic has it: leave \"free_parameter\" out to take "
           "the fraction nearest the default";
  }
  const double sign = freeParameterScale(input, floating) < 0.0 ? -1.0 : 1.0;
  mu = mpq_class(*input.free_parameter * *magnitude * mpq_class(sign));
  return {};
}

/// The curve through the poses at the parameters (three, or four when t_3 and μ are known).
std::string exactCurve(const ExactDesignInput& input, const PoseInterpolation& floating,
                       ExactPoseInterpolation& out) {
  const std::vector<RDQ>& p = input.poses;
  std::vector<RationalParameter>& t = out.parameters;
  t = input.parameters.empty() ? defaultParameters() : input.parameters;
  if (p.size() == 3) {
    out.polynomial = quadraticThroughPoses<mpq_class>({p[0], p[1], p[2]}, {t[0], t[1], t[2]});
    return {};
  }
  const std::array<RDQ, 4> p4 = {p[0], p[1], p[2], p[3]};
  if (std::string problem = fourthParameter(p4, t, floating); !problem.empty()) return problem;
  if (std::string problem = poseFreeParameter(input, floating, out.free_parameter);
      !problem.empty()) {
    return problem;
  }
  out.polynomial = cubicThroughPoses<mpq_class>(p4, {t[0], t[1], t[2], t[3]}, *out.free_parameter);
  return {};
}

/// The checks that precede the formulas: exact poses, parameters as many as the floating design
/// took, all distinct (the formulas divide by their brackets).
std::string inputProblem(const ExactDesignInput& input, const PoseInterpolation& floating) {
  const std::size_t n = input.poses.size();
  const std::size_t given = input.parameters.size();
  if (n != floating.parameters.size() || !(given == 0 || given == n || (n == 4 && given == 3))) {
    return "the exact and the floating-point inputs differ";
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (std::string problem = poseProblem(input.poses[k], k); !problem.empty()) return problem;
  }
  const std::vector<RationalParameter> t =
      input.parameters.empty() ? defaultParameters() : input.parameters;
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (std::size_t j = i + 1; j < t.size(); ++j) {
      if (sameParameter(t[i], t[j])) {
        return "poses " + std::to_string(i) + " and " + std::to_string(j) +
               " have the same parameter";
      }
    }
  }
  return {};
}

/// m[i][j] as a rational of its row-major 3×3 array.
const mpq_class& at(const RationalMatrix3& m, int i, int j) {
  return m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
}

}  // namespace

ExactPoseInterpolation designExactly(const ExactDesignInput& input,
                                     const PoseInterpolation& floating) {
  ExactPoseInterpolation out;
  out.reason = inputProblem(input, floating);
  if (out.reason.empty()) out.reason = exactCurve(input, floating, out);
  if (!out.reason.empty()) return out;
  out.polynomial = primitive(out.polynomial);
  out.curve_exact = true;
  out.analysis = analyzeExactly(out.polynomial, floating.analysis);
  if (!out.analysis.split) {
    out.reason = out.analysis.reason;
    return out;
  }
  for (const Factorization<double>& f : floating.factorizations) {
    Result<ExactFactorization> x = factorizeExactlyInOrder(out.analysis, f.order);
    if (!x) {
      out.reason = "the exact factorization failed: " + x.error().message;
      out.factorizations.clear();
      return out;
    }
    out.factorizations.push_back(std::move(x).value());
  }
  out.exact = true;
  return out;
}

RationalDualQuaternion exactPose(const RationalQuaternion& rotation,
                                 const RationalVector3& translation) {
  // Q = R + ε/2·T·R, T the pure quaternion of the translation.
  const RQ t(mpq_class(0), translation[0], translation[1], translation[2]);
  return RDQ(rotation, t * rotation * mpq_class(1, 2));
}

std::optional<RationalQuaternion> exactQuarterTurns(const RationalVector3& u, long quarter_turns) {
  const mpq_class squared = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  if (squared == 0) return std::nullopt;
  const long k = ((quarter_turns % 4) + 4) % 4;
  if (k == 0) return RQ(mpq_class(1), mpq_class(0), mpq_class(0), mpq_class(0));
  if (k == 2) return RQ(mpq_class(0), u[0], u[1], u[2]);
  // cos 45° = sin 45° and cos 135° = −sin 135°: (±|u|, u) up to the factor sin(θ/2) / |u|.
  const std::optional<mpq_class> length = exactSquareRoot(squared);
  if (!length) return std::nullopt;
  return RQ(k == 1 ? *length : mpq_class(-*length), u[0], u[1], u[2]);
}

std::optional<RationalQuaternion> exactRotationFromMatrix(const RationalMatrix3& m) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const mpq_class dot =
          at(m, i, 0) * at(m, j, 0) + at(m, i, 1) * at(m, j, 1) + at(m, i, 2) * at(m, j, 2);
      if (dot != (i == j ? 1 : 0)) return std::nullopt;
    }
  }
  const mpq_class det = at(m, 0, 0) * (at(m, 1, 1) * at(m, 2, 2) - at(m, 1, 2) * at(m, 2, 1)) -
                        at(m, 0, 1) * (at(m, 1, 0) * at(m, 2, 2) - at(m, 1, 2) * at(m, 2, 0)) +
                        at(m, 0, 2) * (at(m, 1, 0) * at(m, 2, 1) - at(m, 1, 1) * at(m, 2, 0));
  if (det != 1) return std::nullopt;
  const mpq_class trace = at(m, 0, 0) + at(m, 1, 1) + at(m, 2, 2);
  // 4w·q, 4x·q, 4y·q, 4z·q: the one with the largest leading term (4w², 4x², 4y², 4z²) is non-zero.
  const std::array<RQ, 4> candidates = {
      RQ(mpq_class(1 + trace), mpq_class(at(m, 2, 1) - at(m, 1, 2)),
         mpq_class(at(m, 0, 2) - at(m, 2, 0)), mpq_class(at(m, 1, 0) - at(m, 0, 1))),
      RQ(mpq_class(at(m, 2, 1) - at(m, 1, 2)),
         mpq_class(1 + at(m, 0, 0) - at(m, 1, 1) - at(m, 2, 2)),
         mpq_class(at(m, 0, 1) + at(m, 1, 0)), mpq_class(at(m, 0, 2) + at(m, 2, 0))),
      RQ(mpq_class(at(m, 0, 2) - at(m, 2, 0)), mpq_class(at(m, 0, 1) + at(m, 1, 0)),
         mpq_class(1 - at(m, 0, 0) + at(m, 1, 1) - at(m, 2, 2)),
         mpq_class(at(m, 1, 2) + at(m, 2, 1))),
      RQ(mpq_class(at(m, 1, 0) - at(m, 0, 1)), mpq_class(at(m, 0, 2) + at(m, 2, 0)),
         mpq_class(at(m, 1, 2) + at(m, 2, 1)),
         mpq_class(1 - at(m, 0, 0) - at(m, 1, 1) + at(m, 2, 2)))};
  const std::array<mpq_class, 4> leading = {candidates[0].w(), candidates[1].vec()[0],
                                            candidates[2].vec()[1], candidates[3].vec()[2]};
  std::size_t best = 0;
  for (std::size_t i = 1; i < 4; ++i) {
    if (leading[i] > leading[best]) best = i;
  }
  return candidates[best];
}

mpq_class simplestRationalBetween(const mpq_class& lo, const mpq_class& hi) {
  if (lo > hi) return simplestRationalBetween(hi, lo);
  if (sgn(lo) <= 0 && sgn(hi) >= 0) return mpq_class(0);
  if (sgn(hi) < 0) return mpq_class(-simplestRationalBetween(mpq_class(-hi), mpq_class(-lo)));
  // 0 < lo ≤ hi: the smallest integer ≥ lo if it is ≤ hi, else fl + 1 / (the simplest in the
  // reciprocal interval of the fractional parts).
  mpz_class ceiling;
  mpz_cdiv_q(ceiling.get_mpz_t(), lo.get_num_mpz_t(), lo.get_den_mpz_t());
  if (mpq_class(ceiling) <= hi) return mpq_class(ceiling);
  const mpq_class floor(ceiling - 1);
  const mpq_class inner =
      simplestRationalBetween(mpq_class(1 / (hi - floor)), mpq_class(1 / (lo - floor)));
  return mpq_class(floor + 1 / inner);
}

double freeParameterScale(const ExactDesignInput& input, const PoseInterpolation& floating) {
  const double ratio = std::sqrt(
      mpq_class(primalSquaredNorm(input.poses[0]) / primalSquaredNorm(input.poses[3])).get_d());
  const double sign0 =
      toDouble(input.poses[0]).coefficients().dot(floating.poses[0].coefficients());
  const double sign3 =
      toDouble(input.poses[3]).coefficients().dot(floating.poses[3].coefficients());
  return (sign0 < 0.0) == (sign3 < 0.0) ? ratio : -ratio;
}

mpq_class simpleFreeParameter(double mu, double kappa) {
  // The default searches φ = atan μ in steps of π/1440; half a step either side.
  constexpr double kHalfStep = std::numbers::pi / 2880.0;
  constexpr double kQuarterTurn = 0.5 * std::numbers::pi;
  const double phi = std::atan(mu);
  if (phi + kHalfStep >= kQuarterTurn || phi - kHalfStep <= -kQuarterTurn) {
    // Beyond tan(π/2 − π/2880) ≈ 917: the integer nearest.
    return mpq_class(std::nearbyint(mu * kappa));
  }
  double lo = std::tan(phi - kHalfStep) * kappa, hi = std::tan(phi + kHalfStep) * kappa;
  if (lo > hi) std::swap(lo, hi);
  return simplestRationalBetween(mpq_class(lo), mpq_class(hi));
}

}  // namespace dqanim
