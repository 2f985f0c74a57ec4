#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include "dqanim/common/assert.hpp"
#include "dqanim/kinematics/polynomial/motion_polynomial_motion.hpp"

// The three-pose design of pose_interpolation.hpp (equation (1) there) and the DH parameters of
// a closed loop of revolute axes.
namespace dqanim {

namespace {

using Vector3 = Eigen::Vector3d;

std::string number(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

std::string parameterText(const ProjectiveParameter& t) {
  return t.isInfinite() ? std::string("∞") : number(t.value());
}

/// The given pose k as a unit dual quaternion, or why it is none.
Result<DualQuaterniond> unitPose(const DualQuaterniond& given, std::size_t k, double tolerance) {
  const std::string which = "pose " + std::to_string(k);
  if (!given.coefficients().allFinite()) return Error{which + " has a non-finite entry"};
  const double primal = given.primal().coefficients().stableNorm();
  if (primal == 0.0) return Error{which + " has a zero primal part: it is no rigid transform"};
  const DualQuaterniond scaled = given / primal;
  const double dual = scaled.dual().coefficients().stableNorm();
  // The Study residual ⟨Q1, Q2⟩ relative to |Q1| |Q2| (the cosine of the angle between them).
  if (dual > 0.0 && std::abs(scaled.primal().dot(scaled.dual())) > tolerance * dual) {
    return Error{which + " is not on the Study quadric (⟨Q1, Q2⟩ / (|Q1| |Q2|) = " +
                 number(scaled.primal().dot(scaled.dual()) / dual) + "): it is no rigid transform"};
  }
  return scaled.normalized();
}

/// Distinct parameters and distinct poses (any count); empty when all is well.
std::string distinctness(std::span<const DualQuaterniond> p, std::span<const ProjectiveParameter> t,
                         const PoseInterpolationTolerances& tol) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (std::size_t j = i + 1; j < t.size(); ++j) {
      // Unit (a, b): |[i, j]| is the sine of their angle.
      if (std::abs(bracket(t[i], t[j])) <= 1e-12) {
        return "poses " + std::to_string(i) + " and " + std::to_string(j) +
               " have the same parameter t = " + parameterText(t[i]);
      }
    }
  }
  double length = 0.0;
  for (const DualQuaterniond& q : p) length = std::max(length, q.dual().norm());
  const double eq = tol.equal_poses * (1.0 + length);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double d = std::min((p[i].coefficients() - p[j].coefficients()).cwiseAbs().maxCoeff(),
                                (p[i].coefficients() + p[j].coefficients()).cwiseAbs().maxCoeff());
      if (d <= eq) {
        return "poses " + std::to_string(i) + " and " + std::to_string(j) + " are equal";
      }
    }
  }
  return {};
}

/// How to leave zero pitch for poses i, j (`pi`, `pj`, any non-zero multiples of unit poses):
/// world_T_j · world_T_i⁻¹ = R + ε/2 T R is a pure rotation (about a line off the origin when T
/// is perpendicular to the axis of R, the usual way a rotation "with a translation" is one) or a
/// pure translation (R = ±1); a translation along the axis, or a turn, gives it a pitch.
std::string zeroPitchFix(const DualQuaterniond& pi, const DualQuaterniond& pj, std::size_t j) {
  const Quaterniond r = pj.primal() * pi.primal().conjugated();
  const Vector3 axis = r.vec();
  const std::string pose = "pose " + std::to_string(j);
  // Below 1e-9 of |R| the turn is a rounding of none: a pure translation.
  if (axis.norm() <= 1e-9 * std::abs(r.norm())) {
    return "to design through them, also turn " + pose +
           " (two poses that differ by a pure translation have zero pitch)";
  }
  // + 0.0: no "-0" in the message.
  const Vector3 u = (r.w() < 0 ? -axis : axis).normalized() + Vector3::Zero();
  return "to design through them, add to " + pose +
         "'s translation a component along the axis of its rotation relative to the other, "
         "direction (" +
         number(u.x()) + ", " + number(u.y()) + ", " + number(u.z()) +
         ") in the world frame (a rotation whose translation is perpendicular to its axis is a "
         "pure rotation about a shifted axis)";
}

/// The checks of three poses against each other and of the parameters; empty when all is well.
std::string degeneracy(const std::array<DualQuaterniond, 3>& p,
                       const std::array<ProjectiveParameter, 3>& t,
                       const PoseInterpolationTolerances& tol) {
  if (std::string problem = distinctness(p, t, tol); !problem.empty()) return problem;
  double length = 0.0;
  for (const DualQuaterniond& q : p) length = std::max(length, q.dual().norm());
  int zero = 0;
  std::size_t first = 0, second = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i + 1; j < 3; ++j) {
      if (std::abs(studyPolar(p[i], p[j])) <= tol.polar * length) {
        ++zero;
        first = i;
        second = j;
      }
    }
  }
  if (zero == 3) {
    return "the plane of the three poses lies inside the Study quadric (each relative "
           "displacement is a pure rotation or a pure translation): the poses lie on "
           "infinitely many conics of it and no quadratic motion is singled out";
  }
  if (zero > 0) {
    return "poses " + std::to_string(first) + " and " + std::to_string(second) +
           " differ by a displacement of zero pitch (a pure rotation or translation): the line "
           "joining them lies in the Study quadric, the plane of the three poses meets it in two "
           "lines, and no conic passes through all three poses; " +
           zeroPitchFix(p[first], p[second], second);
  }
  return {};
}

/// The refusal for an analysis that is not factorizable.
Error analysisRefusal(const MotionPolynomialAnalysis<double>& a) {
  switch (a.status) {
    case MotionPolynomialStatus::kNotMotionPolynomial:
      return Error{"the conic through the poses is no motion polynomial: " + a.reason +
                   " (with parameters other than t = ∞ the conic may meet the poses whose primal "
                   "part vanishes there: choose other parameters)"};
    case MotionPolynomialStatus::kNotGeneric:
      return Error{
          "the conic through the poses has a real factor, which makes its linkage degenerate: " +
          a.reason};
    default:
      return Error{"the conic through the poses cannot be analysed in double precision: " +
                   a.reason};
  }
}

/// The component of v perpendicular to the unit u; when that is zero, a fixed perpendicular.
Vector3 perpendicular(const Vector3& v, const Vector3& u) {
  const Vector3 w = v - u * u.dot(v);
  if (w.norm() > 1e-12 * std::max(1.0, v.norm())) return w.normalized();
  Vector3 e = Vector3::Zero();
  Eigen::Index smallest = 0;
  u.cwiseAbs().minCoeff(&smallest);
  e[smallest] = 1.0;
  return u.cross(e).normalized();
}

double signedAngle(const Vector3& from, const Vector3& to, const Vector3& about) {
  return std::atan2(from.cross(to).dot(about), from.dot(to));
}

/// The weights w_k = u_k D_k = u_k Π_{m≠k} [k, m]: C(t_k) = w_k P_k.
Eigen::Vector4d poseWeights(const std::array<double, 4>& u,
                            const std::array<ProjectiveParameter, 4>& t) {
  Eigen::Vector4d w;
  for (std::size_t k = 0; k < 4; ++k) {
    double d = 1.0;
    for (std::size_t m = 0; m < 4; ++m) {
      if (m != k) d *= bracket(t[k], t[m]);
    }
    w[static_cast<Eigen::Index>(k)] = u[k] * d;
  }
  return w;
}

/// The representative (t, 1) of a finite parameter, (1, 0) of ∞.
ProjectiveParameter canonical(const ProjectiveParameter& t) {
  return t.isInfinite() ? ProjectiveParameter::infinity() : ProjectiveParameter::finite(t.value());
}

double weightBalance(const Eigen::Vector4d& w) {
  const Eigen::Vector4d m = w.cwiseAbs();
  return m.maxCoeff() > 0.0 ? m.minCoeff() / m.maxCoeff() : 0.0;
}

/// The default free parameter: the best balanced weights over 1440 angles φ ∈ [0, π).
double defaultFreeParameter(const Matrix4Of<double>& a,
                            const std::array<ProjectiveParameter, 4>& t) {
  double best = -1.0, best_phi = 0.25 * std::numbers::pi;
  for (int i = 0; i < 1440; ++i) {
    const double phi = std::numbers::pi * i / 1440.0;
    const double b = weightBalance(poseWeights(kernelVector(a, std::cos(phi), std::sin(phi)), t));
    if (b > best) {
      best = b;
      best_phi = phi;
    }
  }
  return std::tan(best_phi);
}

}  // namespace

std::vector<ProjectiveParameter> defaultDesignParameters(std::size_t count) {
  std::vector<ProjectiveParameter> t;
  for (std::size_t i = 0; i + 1 < count; ++i) t.push_back(ProjectiveParameter::finite(double(i)));
  if (count > 0) t.push_back(ProjectiveParameter::infinity());
  return t;
}

std::vector<DualQuaterniond> linkPosesAt(const DualQuaterniond& leading,
                                         const std::vector<DualQuaterniond>& factors,
                                         ProjectiveParameter t) {
  std::vector<DualQuaterniond> poses{MotionPolynomialMotion::unitPose(leading)};
  for (const DualQuaterniond& h : factors) {
    // (a − b H) = b (t − H): the same pose as the factor at t.
    const DualQuaterniond factor =
        DualQuaterniond(Quaterniond::real(t.a), Quaterniond::zero()) - h * t.b;
    poses.push_back((poses.back() * MotionPolynomialMotion::unitPose(factor)).normalized());
  }
  return poses;
}

std::vector<ProjectiveParameter> compatibleFourthParameters(
    const std::array<DualQuaterniond, 4>& p, const std::array<ProjectiveParameter, 3>& t) {
  const auto [alpha, beta, gamma] = fourthParameterCondition(p, t);
  const double scale = std::abs(alpha) + std::abs(beta) + std::abs(gamma);
  std::vector<ProjectiveParameter> roots;
  if (!(scale > 0.0)) return roots;
  const double disc = beta * beta - 4.0 * alpha * gamma;
  if (disc < 0.0) return roots;
  // z = a3 / b3: α z² + β z + γ = 0, the stable pair of formulas; α = 0 puts a root at ∞.
  const double q = -0.5 * (beta + std::copysign(std::sqrt(disc), beta));
  if (std::abs(alpha) <= 1e-14 * scale) {
    roots.push_back(ProjectiveParameter::finite(-gamma / beta));
    roots.push_back(ProjectiveParameter::infinity());
    return roots;
  }
  roots.push_back(ProjectiveParameter::finite(q / alpha));
  if (q != 0.0) roots.push_back(ProjectiveParameter::finite(gamma / q));
  std::sort(roots.begin(), roots.end(),
            [](const ProjectiveParameter& x, const ProjectiveParameter& y) {
              return x.value() < y.value();
            });
  return roots;
}

ClosedLoopParameters closedLoopParameters(const std::vector<Line<double>>& axes) {
  DQANIM_ASSERT(axes.size() >= 2, "dqanim::closedLoopParameters(): fewer than two axes");
  const std::size_t m = axes.size();
  ClosedLoopParameters loop;
  loop.axes = axes;
  // The common normal of link i: its feet on axes i and i + 1 and its direction n_i.
  std::vector<Vector3> normal(m);
  std::vector<double> foot_out(m), foot_in(m);  // λ on axis i of n_i, λ on axis i+1 of n_i
  for (std::size_t i = 0; i < m; ++i) {
    const Line<double>& a = axes[i];
    const Line<double>& b = axes[(i + 1) % m];
    foot_out[i] = a.footParameter(b);
    foot_in[i] = b.footParameter(a);
    const Vector3 from = a.point() + a.direction * foot_out[i];
    const Vector3 to = b.point() + b.direction * foot_in[i];
    const Vector3 cross = a.direction.cross(b.direction);
    const double length = (to - from).norm();
    // Meeting axes: the normal is u_i × u_{i+1}; parallel ones: the perpendicular of their offset.
    normal[i] = length > 1e-12 * (1.0 + from.norm()) ? perpendicular(to - from, a.direction)
                : cross.norm() > 1e-12               ? Vector3(cross.normalized())
                                                     : perpendicular(to - from, a.direction);
    loop.link_lengths.push_back(length);
    loop.twists.push_back(signedAngle(a.direction, b.direction, normal[i]));
  }
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t prev = (i + m - 1) % m;
    // Parallel neighbours have no unique feet: footParameter() gives 0 for both, offsets from the
    // axes' nearest points to the origin.
    loop.offsets.push_back(foot_out[i] - foot_in[prev]);
    loop.joint_angles.push_back(signedAngle(normal[prev], normal[i], axes[i].direction));
  }
  return loop;
}

namespace {

/// The loop of two factorizations' chains in the configuration of t_0: H_1…H_n, then K_n…K_1.
ClosedLoopParameters loopOf(const DualQuaterniond& leading, const std::vector<DualQuaterniond>& h,
                            const std::vector<DualQuaterniond>& k, ProjectiveParameter t0) {
  const std::vector<DualQuaterniond> lh = linkPosesAt(leading, h, t0);
  const std::vector<DualQuaterniond> lk = linkPosesAt(leading, k, t0);
  std::vector<Line<double>> axes;
  for (std::size_t i = 0; i < h.size(); ++i) axes.push_back(rotationAxis(h[i]).transformed(lh[i]));
  for (std::size_t i = k.size(); i-- > 0;) axes.push_back(rotationAxis(k[i]).transformed(lk[i]));
  return closedLoopParameters(axes);
}

/// The analysis, the factorizations and the loop of a designed curve C (scaled here).
Result<PoseInterpolation> finishDesign(DualQuaternionPolynomiald c,
                                       std::vector<ProjectiveParameter> parameters,
                                       const PoseInterpolationTolerances& tolerances) {
  const double lead = c.leading().primal().coefficients().stableNorm();
  if (lead > 0.0) c = c * (1.0 / lead);
  PoseInterpolation design;
  design.polynomial = c;
  design.parameters = std::move(parameters);
  design.analysis = analyzeMotionPolynomial(c, tolerances.factorization);
  if (design.analysis.status != MotionPolynomialStatus::kFactorizable) {
    return analysisRefusal(design.analysis);
  }
  const int n = design.analysis.degree();
  design.factorizations = factorizeAll(design.analysis, 6, tolerances.factorization);
  for (const Factorization<double>& f : design.factorizations) {
    for (const DualQuaterniond& h : f.factors) {
      if (!h.coefficients().allFinite() || !(h.primal().vec().norm() > 0.0)) {
        return Error{"the factorization of the curve through the poses failed numerically"};
      }
    }
  }
  // Two chains without a common axis: orders that differ at every position.
  const std::vector<int> first = n == 2 ? std::vector<int>{0, 1} : std::vector<int>{0, 1, 2};
  const std::vector<int> second = n == 2 ? std::vector<int>{1, 0} : std::vector<int>{1, 2, 0};
  bool found[2] = {false, false};
  for (std::size_t i = 0; i < design.factorizations.size(); ++i) {
    const std::vector<int>& order = design.factorizations[i].order;
    for (int j = 0; j < 2; ++j) {
      if (order == (j == 0 ? first : second)) {
        design.loop_factorizations[static_cast<std::size_t>(j)] = i;
        found[j] = true;
      }
    }
  }
  if (!found[0] || !found[1]) {
    return Error{"the curve through the poses has " + std::to_string(design.factorizations.size()) +
                 " factorization(s), too few for a closed linkage"};
  }
  design.linkage = loopOf(c.leading(), design.factorizations[design.loop_factorizations[0]].factors,
                          design.factorizations[design.loop_factorizations[1]].factors,
                          design.parameters.front());
  return design;
}

/// The cubic design: the fourth parameter, the free parameter, the curve.
Result<PoseInterpolation> designCubic(const std::vector<DualQuaterniond>& p,
                                      const std::vector<ProjectiveParameter>& given,
                                      const PoseInterpolationTolerances& tolerances,
                                      const CubicDesignOptions& options) {
  if (std::string problem = distinctness(p, given, tolerances); !problem.empty()) {
    return Error{problem};
  }
  Eigen::Matrix<double, 8, 4> m;
  for (int k = 0; k < 4; ++k) m.col(k) = p[static_cast<std::size_t>(k)].coefficients();
  const Eigen::JacobiSVD<Eigen::Matrix<double, 8, 4>> svd(m);
  if (svd.singularValues()[3] <= 1e-10 * svd.singularValues()[0]) {
    return Error{
        "the four poses span only a plane (each is a combination of the others): "
        "design the quadratic motion through three of them"};
  }
  const std::array<DualQuaterniond, 4> p4 = {p[0], p[1], p[2], p[3]};
  std::array<ProjectiveParameter, 4> t = {given[0], given[1], given[2], {}};
  const std::vector<ProjectiveParameter> compatible =
      compatibleFourthParameters(p4, {given[0], given[1], given[2]});
  std::string values;
  for (const ProjectiveParameter& c : compatible) {
    values += (values.empty() ? "" : " or ") + parameterText(c);
  }
  if (compatible.empty()) {
    return Error{
        "no cubic motion passes through the four poses: the quadric in which their "
        "3-space meets the Study quadric carries no real lines (the condition on t3 has no "
        "real root)"};
  }
  if (given.size() == 4) {
    const double norm = std::hypot(given[3].a, given[3].b);
    t[3] = {given[3].a / norm, given[3].b / norm};
    const Matrix4Of<double> a = pairMatrix(p4, t);
    const double pf = pfaffian(a);
    const double scale =
        std::abs(a[0][1] * a[2][3]) + std::abs(a[0][2] * a[1][3]) + std::abs(a[0][3] * a[1][2]);
    if (!(std::abs(pf) <= 1e-9 * scale)) {
      return Error{
          "the parameters of four poses are bound by one condition (the Pfaffian of "
          "B(P_i, P_j) / (t_i − t_j) vanishes): with t0, t1, t2 as given, t3 must be " +
          values};
    }
  } else {
    t[3] = compatible.front();
  }
  if (std::string problem = distinctness(p, t, tolerances); !problem.empty()) {
    return Error{problem + " (t3 from the condition on the parameters)"};
  }
  // μ is defined for the representatives (t, 1) and (1, 0) of the documented formulas; the unit
  // (a, b) above serve the scale-free checks. Exact designs use the same representatives.
  for (ProjectiveParameter& x : t) x = canonical(x);
  const Matrix4Of<double> a = pairMatrix(p4, t);
  const double mu =
      std::isnan(options.free_parameter) ? defaultFreeParameter(a, t) : options.free_parameter;
  if (!std::isfinite(mu)) return Error{"the free parameter is not a finite number"};
  const Eigen::Vector4d w = poseWeights(kernelVector(a, 1.0, mu), t);
  if (weightBalance(w) <= 1e-9) {
    Eigen::Index k = 0;
    w.cwiseAbs().minCoeff(&k);
    return Error{"the free parameter " + number(mu) + " drops pose " + std::to_string(k) +
                 " (its weight in the cubic is zero): choose another"};
  }
  Result<PoseInterpolation> design =
      finishDesign(cubicThroughPoses<double>(p4, t, mu), {t.begin(), t.end()}, tolerances);
  if (design) design->free_parameter = mu;
  return design;
}

}  // namespace

Result<PoseInterpolation> interpolatePoses(std::span<const DualQuaterniond> poses,
                                           std::span<const ProjectiveParameter> parameters,
                                           const PoseInterpolationTolerances& tolerances,
                                           const CubicDesignOptions& cubic) {
  const std::size_t n = poses.size();
  if (n != 3 && n != 4) {
    return Error{"expected 3 poses (a quadratic motion) or 4 (a cubic), got " + std::to_string(n)};
  }
  std::vector<ProjectiveParameter> given(parameters.begin(), parameters.end());
  if (given.empty()) given = defaultDesignParameters(3);
  if (given.size() != n && !(n == 4 && given.size() == 3)) {
    return Error{"expected one parameter per pose (" + std::to_string(n) + "), got " +
                 std::to_string(given.size())};
  }
  std::vector<DualQuaterniond> p;
  for (std::size_t k = 0; k < n; ++k) {
    Result<DualQuaterniond> unit = unitPose(poses[k], k, tolerances.study);
    if (!unit) return unit.error();
    p.push_back(*unit);
  }
  for (std::size_t k = 0; k < given.size(); ++k) {
    // Each parameter scaled to unit length: the formulas are homogeneous in (a, b).
    const double norm = std::hypot(given[k].a, given[k].b);
    if (!(norm > 0.0) || !std::isfinite(norm)) {
      return Error{"parameter " + std::to_string(k) + " is neither a finite number nor ∞"};
    }
    given[k] = {given[k].a / norm, given[k].b / norm};
  }
  if (n == 3) {
    const std::array<DualQuaterniond, 3> p3 = {p[0], p[1], p[2]};
    const std::array<ProjectiveParameter, 3> t3 = {given[0], given[1], given[2]};
    if (const std::string problem = degeneracy(p3, t3, tolerances); !problem.empty()) {
      return Error{problem};
    }
    Result<PoseInterpolation> design =
        finishDesign(quadraticThroughPoses<double>(p3, t3), given, tolerances);
    if (design) design->poses = p;
    return design;
  }
  Result<PoseInterpolation> design = designCubic(p, given, tolerances, cubic);
  if (design) design->poses = p;
  return design;
}

}  // namespace dqanim
