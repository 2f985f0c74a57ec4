#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"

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

/// B(X, Y) = ⟨X_1, Y_2⟩ + ⟨X_2, Y_1⟩: the polar form of the Study quadric's X_1·X_2 = 0.
double studyPolar(const DualQuaterniond& x, const DualQuaterniond& y) {
  return x.primal().dot(y.dual()) + x.dual().dot(y.primal());
}

/// [i, j] = a_i b_j − a_j b_i: t_i − t_j for finite parameters, homogeneously.
double bracket(const ProjectiveParameter& i, const ProjectiveParameter& j) {
  return i.a * j.b - j.a * i.b;
}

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
                 number(scaled.primal().dot(scaled.dual()) / dual) +
                 "): it is no rigid transform"};
  }
  return scaled.normalized();
}

/// The checks of the poses against each other and of the parameters; empty when all is well.
std::string degeneracy(const std::array<DualQuaterniond, 3>& p,
                       const std::array<ProjectiveParameter, 3>& t,
                       const PoseInterpolationTolerances& tol) {
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i + 1; j < 3; ++j) {
      const double scale = std::hypot(t[i].a, t[i].b) * std::hypot(t[j].a, t[j].b);
      if (std::abs(bracket(t[i], t[j])) <= 1e-12 * scale) {
        return "poses " + std::to_string(i) + " and " + std::to_string(j) +
               " have the same parameter t = " + parameterText(t[i]);
      }
    }
  }
  double length = 0.0;
  for (const DualQuaterniond& q : p) length = std::max(length, q.dual().norm());
  const double eq = tol.equal_poses * (1.0 + length);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i + 1; j < 3; ++j) {
      const double d = std::min((p[i].coefficients() - p[j].coefficients()).cwiseAbs().maxCoeff(),
                                (p[i].coefficients() + p[j].coefficients()).cwiseAbs().maxCoeff());
      if (d <= eq) {
        return "poses " + std::to_string(i) + " and " + std::to_string(j) + " are equal";
      }
    }
  }
  int zero = 0;
  std::string pair;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i + 1; j < 3; ++j) {
      if (std::abs(studyPolar(p[i], p[j])) <= tol.polar * length) {
        ++zero;
        pair = std::to_string(i) + " and " + std::to_string(j);
      }
    }
  }
  if (zero == 3) {
    return "the plane of the three poses lies inside the Study quadric (each relative "
           "displacement is a pure rotation or a pure translation): the poses lie on "
           "infinitely many conics of it and no quadratic motion is singled out";
  }
  if (zero > 0) {
    return "poses " + pair +
           " differ by a displacement of zero pitch (a pure rotation or translation): the line "
           "joining them lies in the Study quadric, the plane of the three poses meets it in two "
           "lines, and no conic passes through all three poses";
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

}  // namespace

std::vector<ProjectiveParameter> defaultDesignParameters(std::size_t count) {
  std::vector<ProjectiveParameter> t;
  for (std::size_t i = 0; i + 1 < count; ++i) t.push_back(ProjectiveParameter::finite(double(i)));
  if (count > 0) t.push_back(ProjectiveParameter::infinity());
  return t;
}

DualQuaternionPolynomiald quadraticThroughPoses(const std::array<DualQuaterniond, 3>& p,
                                                const std::array<ProjectiveParameter, 3>& t) {
  std::vector<DualQuaterniond> c(3, DualQuaterniond::zero());
  constexpr std::size_t kCyclic[3][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};
  for (const auto& [i, j, k] : kCyclic) {
    // B(P_i, P_j) / (t_j − t_i), homogeneously B / [j, i].
    const double w = studyPolar(p[i], p[j]) / bracket(t[j], t[i]);
    // (t − t_i)(t − t_j) ↦ (b_i t − a_i)(b_j t − a_j) = b_i b_j t² − (a_i b_j + a_j b_i) t + a_i a_j.
    const double l0 = t[i].a * t[j].a;
    const double l1 = -(t[i].a * t[j].b + t[j].a * t[i].b);
    const double l2 = t[i].b * t[j].b;
    c[0] += p[k] * (w * l0);
    c[1] += p[k] * (w * l1);
    c[2] += p[k] * (w * l2);
  }
  return DualQuaternionPolynomiald(std::move(c));
}

std::vector<DualQuaterniond> linkPosesAt(const DualQuaterniond& leading,
                                         const std::vector<DualQuaterniond>& factors,
                                         ProjectiveParameter t) {
  std::vector<DualQuaterniond> poses{MotionPolynomialMotion::unitPose(leading)};
  for (const DualQuaterniond& h : factors) {
    // (a − b H) = b (t − H): the same pose as the factor at t.
    const DualQuaterniond factor = DualQuaterniond(Quaterniond::real(t.a), Quaterniond::zero()) -
                                   h * t.b;
    poses.push_back((poses.back() * MotionPolynomialMotion::unitPose(factor)).normalized());
  }
  return poses;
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
                : cross.norm() > 1e-12                ? Vector3(cross.normalized())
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

Result<PoseInterpolation> interpolatePoses(std::span<const DualQuaterniond> poses,
                                           std::span<const ProjectiveParameter> parameters,
                                           const PoseInterpolationTolerances& tolerances) {
  if (poses.size() != 3) {
    return Error{"expected 3 poses (a quadratic motion), got " + std::to_string(poses.size())};
  }
  std::vector<ProjectiveParameter> given(parameters.begin(), parameters.end());
  if (given.empty()) given = defaultDesignParameters(poses.size());
  if (given.size() != poses.size()) {
    return Error{"expected one parameter per pose (" + std::to_string(poses.size()) + "), got " +
                 std::to_string(given.size())};
  }
  std::array<DualQuaterniond, 3> p;
  std::array<ProjectiveParameter, 3> t;
  for (std::size_t k = 0; k < 3; ++k) {
    Result<DualQuaterniond> unit = unitPose(poses[k], k, tolerances.study);
    if (!unit) return unit.error();
    p[k] = *unit;
    // Each parameter scaled to unit length: the formula is homogeneous in (a, b).
    const double n = std::hypot(given[k].a, given[k].b);
    if (!(n > 0.0) || !std::isfinite(n)) {
      return Error{"parameter " + std::to_string(k) + " is neither a finite number nor ∞"};
    }
    t[k] = {given[k].a / n, given[k].b / n};
  }
  if (const std::string problem = degeneracy(p, t, tolerances); !problem.empty()) {
    return Error{problem};
  }
  DualQuaternionPolynomiald c = quadraticThroughPoses(p, t);
  const double lead = c.leading().primal().coefficients().stableNorm();
  if (lead > 0.0) c = c * (1.0 / lead);
  PoseInterpolation design;
  design.polynomial = c;
  for (std::size_t k = 0; k < 3; ++k) design.parameters.push_back(given[k]);
  design.analysis = analyzeMotionPolynomial(c, tolerances.factorization);
  if (design.analysis.status != MotionPolynomialStatus::kFactorizable) {
    return analysisRefusal(design.analysis);
  }
  design.factorizations = factorizeAll(design.analysis, 2, tolerances.factorization);
  for (const Factorization<double>& f : design.factorizations) {
    for (const DualQuaterniond& h : f.factors) {
      if (!h.coefficients().allFinite() || !(h.primal().vec().norm() > 0.0)) {
        return Error{"the factorization of the conic through the poses failed numerically"};
      }
    }
  }
  if (design.factorizations.size() != 2) {
    return Error{"the conic through the poses has " +
                 std::to_string(design.factorizations.size()) +
                 " factorization(s), not the two of a Bennett linkage"};
  }
  // The loop H_1, H_2, K_2, K_1 in the configuration of the first pose.
  const auto& h = design.factorizations[0].factors;
  const auto& k = design.factorizations[1].factors;
  const std::vector<DualQuaterniond> lh = linkPosesAt(c.leading(), h, t[0]);
  const std::vector<DualQuaterniond> lk = linkPosesAt(c.leading(), k, t[0]);
  design.linkage = closedLoopParameters({rotationAxis(h[0]).transformed(lh[0]),
                                         rotationAxis(h[1]).transformed(lh[1]),
                                         rotationAxis(k[1]).transformed(lk[1]),
                                         rotationAxis(k[0]).transformed(lk[0])});
  return design;
}

}  // namespace dqanim
