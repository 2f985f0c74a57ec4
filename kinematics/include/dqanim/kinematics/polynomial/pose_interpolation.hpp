#pragma once
/// \file
/// Rational motion design: the motion polynomial through given poses and the linkage that
/// performs it (Brunnthaler, Schröcker, Husty 2005, "A new method for the synthesis of Bennett
/// mechanisms"; the quadratic case).
///
/// Three poses P_0, P_1, P_2 (points of the Study quadric S, any non-zero multiples) at distinct
/// parameters t_0, t_1, t_2 of the projective line (t = ∞ allowed) span a plane that meets S in a
/// conic; the quadratic C(t) parametrizing that conic with C(t_k) ∝ P_k is
///
///   C(t) = Σ_{(i,j,k) cyclic} B(P_i, P_j) / (t_j − t_i) · (t − t_i)(t − t_j) · P_k,        (1)
///
/// B(X, Y) = ⟨X_1, Y_2⟩ + ⟨X_2, Y_1⟩ the polar form of the Study quadric (B(X, X) = 0 on S). Why:
/// C(t) = Σ w_k ℓ_i ℓ_j P_k (ℓ_i = t − t_i) meets the three poses for any weights w_k; on S it
/// must satisfy Σ_{i<j} w_i w_j B_ij L_iL_j = 0, where the quartics L_iL_j all contain
/// (t − t_0)(t − t_1)(t − t_2) and obey the one relation (t_1 − t_0)ℓ_2 + (t_2 − t_1)ℓ_0 +
/// (t_0 − t_2)ℓ_1 = 0, which fixes the weights up to a factor to those of (1). Homogeneously, with
/// t = a/b: t − t_i ↦ b_i a − a_i b and t_j − t_i ↦ a_j b_i − a_i b_j, so t_i = ∞ = (1, 0) needs no
/// special case. The two factorizations C = A_2 (t − H_1)(t − H_2) = A_2 (t − K_1)(t − K_2) of the
/// monic A_2⁻¹ C give the Bennett linkage (linkage.hpp).
///
/// Four poses P_0…P_3 → a cubic (Hegedüs, Schicho, Schröcker 2015, "Four-pose synthesis of
/// angle-symmetric 6R linkages"; derived here in the same terms). Every cubic through the poses at
/// t_0…t_3 is C(t) = Σ_k u_k Π_{m≠k} (t − t_m) P_k; on S it needs Q(t) = Σ_{i<j} u_i u_j B_ij
/// Π_{m∉{i,j}} (t − t_m) ≡ 0, a quadratic with Q(t_k) = u_k D_k (A u)_k, D_k = Π_{m≠k} (t_k − t_m),
/// A_kj = B_kj / (t_k − t_j) antisymmetric. So A u = 0 with every u_k ≠ 0: A must be singular,
/// i.e. its Pfaffian A_01 A_23 − A_02 A_13 + A_03 A_12 vanishes (one condition on the parameters,
/// quadratic in t_3: the two real roots exist exactly when the quadric S ∩ span(P_0…P_3) carries
/// real lines), and then ker A is two-dimensional: u = (A_12, −A_02 − μ A_23, A_01 + μ A_13,
/// −μ A_12), the columns 3 and 0 of A's adjugate-Pfaffian matrix (A Ã = Pf·I). μ is the free
/// parameter of the cubic (μ = −u_3/u_0; 0, ∞, −A_02/A_23 and −A_01/A_13 drop a pose).
/// Two factorizations whose quadratic factors are deranged (orders (0, 1, 2) and (1, 2, 0)) share
/// no axis and close the 6R linkage H_1, H_2, H_3, K_3, K_2, K_1.
///
/// Refused, with the reason: fewer than three or more than four poses, a zero primal part, a pose off the
/// Study quadric, equal parameters, two equal poses, B(P_i, P_j) = 0 for a pair (their relative
/// displacement has zero pitch: the line P_iP_j lies in S, the plane meets S in two lines and no
/// conic passes through all three poses), B = 0 for every pair (the plane lies inside S), and a
/// curve that is not a factorizable motion polynomial (a pose at t = ∞ that is no rigid transform,
/// a real factor of the primal part, which makes the linkage degenerate).

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/polynomial/dual_quaternion_polynomial.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "dqanim/kinematics/polynomial/line.hpp"
#include "dqanim/kinematics/polynomial/linkage.hpp"
#include "dqanim/kinematics/polynomial/pose_interpolation_formulas.hpp"

namespace dqanim {

/// A point t = a / b of the projective line ℝ ∪ {∞}; (1, 0) is t = ∞ (pose_interpolation_formulas.hpp).
using ProjectiveParameter = BasicProjectiveParameter<double>;

/// The thresholds of the design, each with its reason.
struct PoseInterpolationTolerances {
  /// A given pose is refused when its Study residual 2⟨Q1, Q2⟩ / (|Q1| |Q2|) exceeds this (unit
  /// poses typed with 7 significant digits pass; the scene's pose forms give residuals ~1e-16).
  double study = 1e-6;
  /// Two unit poses P, Q (signs aligned) are equal when max|P − Q| ≤ this: they then span no line.
  double equal_poses = 1e-12;
  /// B(P_i, P_j) counts as zero when |B| ≤ this · max_k |P_k,2| (the scene's length scale, unit
  /// poses): 1e-12 of it is rounding, anything above gives a curve that still passes the poses.
  double polar = 1e-12;
  /// The analysis and factorization thresholds (factorization.hpp).
  FactorizationTolerances<double> factorization = {};
};

/// A closed loop of revolute axes and its Denavit–Hartenberg parameters, link i joining axes[i]
/// and axes[(i + 1) % m]. n_i is the common normal of link i, directed from axes[i] to axes[i+1]
/// (u_i × u_{i+1} when they meet; any perpendicular of u_i when they coincide).
struct ClosedLoopParameters {
  std::vector<Line<double>> axes;
  std::vector<double> link_lengths;  ///< a_i: the distance between axes[i] and axes[i + 1]
  std::vector<double> twists;        ///< α_i: the angle from u_i to u_{i+1} about n_i, (−π, π]
  std::vector<double> offsets;       ///< d_i: from the foot of n_{i−1} to that of n_i along u_i
  std::vector<double> joint_angles;  ///< θ_i: the angle from n_{i−1} to n_i about u_i, (−π, π]
};

/// The DH parameters of the closed loop through `axes` (at least 2) in cyclic order.
ClosedLoopParameters closedLoopParameters(const std::vector<Line<double>>& axes);

/// The design through given poses: the curve, its factorizations and its closed linkage.
struct PoseInterpolation {
  /// C(t) of (1), ascending, scaled so that its leading coefficient has a unit primal part.
  DualQuaternionPolynomiald polynomial;
  /// The parameter of each given pose (the defaults when none were given).
  std::vector<ProjectiveParameter> parameters;
  /// The given poses as unit dual quaternions (each divided by the norm of its primal part, its
  /// sign kept): the poses the free parameter μ of a cubic refers to.
  std::vector<DualQuaterniond> poses;
  /// analyzeMotionPolynomial(polynomial): status kFactorizable.
  MotionPolynomialAnalysis<double> analysis;
  /// Every factorization of the monic A_n⁻¹ C (two for three poses, six for four), as
  /// factorizeAll() gives them.
  std::vector<Factorization<double>> factorizations;
  /// The indices in `factorizations` of the two chains of the closed loop: 0 and 1 for three
  /// poses, orders (0, 1, 2) and (1, 2, 0) for four.
  std::array<std::size_t, 2> loop_factorizations{0, 1};
  /// The closed loop in the world frame in the configuration of the first pose (t = t_0):
  /// axes H_1…H_n of the first loop factorization, then K_n…K_1 of the second, link 0 being A_n.
  ClosedLoopParameters linkage;
  /// Four poses: the free parameter μ used (see the file doc); NaN for three.
  double free_parameter = std::numeric_limits<double>::quiet_NaN();
};

/// What a four-pose design may choose (ignored for three poses).
struct CubicDesignOptions {
  /// μ; NaN for the default: the μ (over 1440 equally spaced angles φ, μ = tan φ) that maximizes
  /// the smallest of the weights |u_k D_k| ‖P_k‖ relative to the largest, i.e. keeps the cubic
  /// farthest from dropping a pose.
  double free_parameter = std::numeric_limits<double>::quiet_NaN();
};

/// The values of t_3 for which four poses at t_0, t_1, t_2 lie on a cubic of S (the real roots of
/// the Pfaffian condition, ascending, ∞ last; empty when there is none). Unit poses.
std::vector<ProjectiveParameter> compatibleFourthParameters(
    const std::array<DualQuaterniond, 4>& poses, const std::array<ProjectiveParameter, 3>& t);

/// The default parameters of three poses: 0, 1, ∞ (the last pose is then the leading coefficient,
/// the linkage's home configuration). For four poses 0, 1, ∞ and t_3 the smaller finite
/// compatible value (compatibleFourthParameters()); this returns the first three.
std::vector<ProjectiveParameter> defaultDesignParameters(std::size_t count = 3);

/// The motion polynomial of (1) through three poses at the given parameters (the defaults when
/// `parameters` is empty), with both factorizations and the Bennett linkage, or the cubic
/// through four poses with its 6R linkage (`parameters`: none, the first three, or all four
/// compatible ones); an Error naming the reason otherwise (see the file doc). The poses may be
/// any non-zero multiples of unit poses.
Result<PoseInterpolation> interpolatePoses(std::span<const DualQuaterniond> poses,
                                           std::span<const ProjectiveParameter> parameters = {},
                                           const PoseInterpolationTolerances& tolerances = {},
                                           const CubicDesignOptions& cubic = {});

// quadraticThroughPoses() and cubicThroughPoses(), the formulas alone without checks, are
// templates over the scalar in pose_interpolation_formulas.hpp (the CLI and the tests call
// interpolatePoses()).

/// The parameter at which the joint of the factor (t − H) has turned by θ (radians) from its
/// home position t = ∞: t(θ) = h0 + |h| cot(θ/2), H = h0 + h + ε…, returned homogeneously as
/// (h0 sin(θ/2) + |h| cos(θ/2), sin(θ/2)), which is t = ∞ = (±|h|, 0) at θ ≡ 0 (mod 2π) and smooth
/// in θ. It inverts rotationAngle() (factorization.hpp): the relative pose of the two links of
/// the joint, (t − H) normalized, is the rotation by θ about rotationAxis(H). Precondition: h ≠ 0.
inline ProjectiveParameter parameterOfJointAngle(const DualQuaterniond& h, double theta) {
  const double half = 0.5 * theta;
  const double hv = h.primal().vec().norm();
  return {h.primal().w() * std::sin(half) + hv * std::cos(half), std::sin(half)};
}

/// The joint angle θ ∈ [0, 2π) of the factor (t − H) at t = a/b: 2 atan2(|h| b, a − h0 b) with
/// (a, b) taken with b ≥ 0 (the same point of the projective line); 0 at t = ∞. The inverse of
/// parameterOfJointAngle(). Precondition: h ≠ 0.
inline double jointAngleOfParameter(const DualQuaterniond& h, ProjectiveParameter t) {
  if (t.b < 0.0 || (t.b == 0.0 && t.a < 0.0)) t = {-t.a, -t.b};
  const double theta = 2.0 * std::atan2(h.primal().vec().norm() * t.b, t.a - h.primal().w() * t.b);
  return theta < 0.0 ? theta + 2.0 * std::numbers::pi : theta;
}

/// The poses of links 0…n of P = A (t − H_1)⋯(t − H_n) at t = a / b: link 0 is A normalized,
/// link i = link_{i−1} · (a − b H_i) normalized (b = 0 is t = ∞, every factor the identity).
std::vector<DualQuaterniond> linkPosesAt(const DualQuaterniond& leading,
                                         const std::vector<DualQuaterniond>& factors,
                                         ProjectiveParameter t);

}  // namespace dqanim
