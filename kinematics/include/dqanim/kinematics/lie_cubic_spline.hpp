#pragma once
/// \file
/// The C² interpolating spline of poses in the screw logarithm: one cubic of relative twists per
/// segment, the velocity and acceleration continuous at every key (KeyframeInterpolation::kSpline).
///
/// Construction (the "cubic in the Lie algebra" of Park & Ravani, "Smooth invariant
/// interpolation of rotations", ACM TOG 16(3), 1997, carried from SO(3) to SE(3) with unit
/// dual quaternions): on segment i, t = t_i + s h_i, s ∈ [0, 1],
///   X_i(s) = P_i exp ξ_i(s),   ξ_i(s) = c_i s + b_i s² + a_i s³,   ξ_i(1) = L_i = log(P_i* P_{i+1}),
/// so X_i passes through P_i at s = 0 and P_{i+1} at s = 1 exactly. The cubic is the Hermite
/// cubic of its end slopes m0 = ξ′(0), m1 = ξ′(1): c = m0, b = 3L − 2m0 − m1, a = m0 + m1 − 2L.
/// With w_k the body half-twist X* Ẋ at key k and J(L) the right Jacobian of exp at L
/// (X* X′ = J(ξ) ξ′), the slopes are m0_i = h_i w_i, m1_i = h_i J(L_i)⁻¹ w_{i+1}: the velocity is
/// continuous by construction. The acceleration at the end of segment i is
/// (J(L_i) ξ″(1) + Q_i) / h_i², Q_i = (dJ(ξ)/dσ along m1_i) m1_i, and at the start of segment i+1
/// it is 2 b_{i+1} / h_{i+1}². Equating them at every interior key (using J(L) L = L) gives the
/// block tridiagonal system (6×6 blocks; for J = I, Q = 0 the classical cubic spline's):
///   (2/h_{k−1}) J_{k−1} w_{k−1} + (4/h_{k−1} + 4/h_k) w_k + (2/h_k) J_k⁻¹ w_{k+1}
///       = 6 L_{k−1}/h_{k−1}² + 6 L_k/h_k² − Q_{k−1}/h_{k−1}².
/// End conditions: natural (zero body acceleration at the first and the last key), the first and
/// last rows keep only their segment's terms. Q depends on w (quadratically), so the system is
/// solved by fixed-point iteration on Q: the matrix is factored once (block Thomas algorithm),
/// each iteration is one O(n) substitution, until Q stops changing (kLieSplineTolerance).
///
/// Properties: two keys give ScLerp exactly (w = L/h solves the system with Q = 0); keys sampled
/// from one screw motion at equal spacing (a helix) give that screw motion (the same w); left
/// and right multiplication of all keys by fixed poses moves the curve the same way (only
/// logarithms of relative poses and Ad-equivariant maps enter).
/// Limits: J(L) is singular for a relative rotation of 2π (|A| = π), so the keys are taken
/// shortest path (relative rotations ≤ π); the fixed-point iteration converges when the
/// velocities times the relative rotations are moderate — for keys a half-turn apart with
/// long translations it may stop at kLieSplineMaxIterations with a small acceleration jump
/// (iterations() and residual() say so). Where it diverges — a large turn in a segment much
/// shorter than its neighbours, e.g. 170° in 1 ms beside 1 s segments — the best iterate is
/// kept: the curve still passes through every key and is C¹ (finite, never NaN), but its
/// acceleration jumps at the keys and the velocities the short segment forces swing the
/// neighbouring segments round many times; residual() is then of order 1. ScLerp suits such
/// keys better. Memory and set-up are O(n) (about 1 kB per key).
///
/// Example:
///
///     // A KeyframeTrack with KeyframeInterpolation::kSpline builds and evaluates one:
///     const std::vector<double> times = {0.0, 1.0, 2.0};
///     const std::vector<DualVector<double>> logs = {log(p0), log(p1), log(p2)};
///     const LieCubicSpline spline(times, logs);

#include <cstddef>
#include <span>
#include <vector>

#include "dqanim/kinematics/screw.hpp"
#include "dqanim/kinematics/screw_derivatives.hpp"

namespace dqanim {

/// The fixed-point iteration stops when no Q_i changed by more than this times (1 + max |Q|):
/// the acceleration mismatch it leaves is then at rounding level.
inline constexpr double kLieSplineTolerance = 1e-15;
/// At most this many fixed-point iterations (typical keys need 5 to 30).
inline constexpr int kLieSplineMaxIterations = 200;

/// ξ(s) = c s + b s² + a s³, a cubic of dual vectors through ξ(0) = 0.
struct LieCubic {
  DualVector<double> c, b, a;
  /// ξ(s) (Horner).
  DualVector<double> operator()(double s) const;
  /// ξ(s), dξ/dt, d²ξ/dt² for t = t_i + s h with inverse_duration = 1/h.
  DualVectorJet<double> jet(double s, double inverse_duration) const;
};

/// The solved spline: one cubic per segment.
class LieCubicSpline {
 public:
  /// Solves for the C² spline through keys at `times` whose consecutive relative logarithms
  /// log(P_i* P_{i+1}) are `logs`. Preconditions: times.size() = logs.size() + 1 ≥ 2, strictly
  /// increasing, every |logs[i].primal| < π.
  LieCubicSpline(std::span<const double> times, std::span<const DualVector<double>> logs);

  const LieCubic& segment(std::size_t i) const { return segments_[i]; }
  std::size_t size() const { return segments_.size(); }
  /// How many fixed-point iterations the solve took.
  int iterations() const { return iterations_; }
  /// The last change of Q (relative); ≤ kLieSplineTolerance when converged.
  double residual() const { return residual_; }

 private:
  std::vector<LieCubic> segments_;
  int iterations_ = 0;
  double residual_ = 0.0;
};

/// The right Jacobian of exp at L as a 6×6 matrix on (A, B): X* X′ = J(L) m for X(σ) = exp(L + σm)
/// (6-vectors (primal, dual)).
Eigen::Matrix<double, 6, 6> expRightJacobian(const DualVector<double>& l);

}  // namespace dqanim
