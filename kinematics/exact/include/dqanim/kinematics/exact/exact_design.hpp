#pragma once
/// \file
/// Rational motion design in exact arithmetic: the motion polynomial through rational poses at
/// rational parameters and its factorizations over ℚ (`dqanim design --exact`).
///
/// The design's closed forms (pose_interpolation_formulas.hpp) use only field operations, so for
/// poses with rational Study numbers and rational parameters the quadratic through three poses is
/// rational, and so is the cubic through four when t_3 and the free parameter μ are. The exact
/// curve is then factored by exact_factorization.hpp, which succeeds when its norm polynomial
/// splits into quadratics over ℚ. The floating-point design of the same input
/// (interpolatePoses()) guides it: its analysis gives the quadratic factors to round, its orders
/// the factorizations to compute, its t_3 the root of the condition to take.
///
/// Rational poses: every pose form of a scene has an exact rational Study-number form when its
/// numbers are rational and its rotation is one of
///  - a quaternion [w, x, y, z] (used as given: a multiple of the unit one is the same pose);
///  - a rotation matrix that is exactly orthogonal: R ∝ (1 + tr, r₃₂ − r₂₃, r₁₃ − r₃₁, r₂₁ − r₁₂)
///    (4w·(w, x, y, z)), or for a half-turn the row of the largest diagonal entry;
///  - a turn by a multiple of 90° about an axis u whose length |u| is rational: (|u|, u) for 90°,
///    (0, u) for 180°, (−|u|, u) for 270° (cos and sin of 45° are equal, so their ratio is 1).
/// The pose is Q = R + ε/2·T·R with the unnormalized R (a non-zero multiple of the unit pose).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/kinematics/exact/exact_factorization.hpp"
#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"

namespace dqanim {

using RationalQuaternion = Quaternion<mpq_class>;
using RationalParameter = BasicProjectiveParameter<mpq_class>;
using RationalVector3 = std::array<mpq_class, 3>;
using RationalMatrix3 = std::array<std::array<mpq_class, 3>, 3>;

/// The exact inputs of a design: the poses (any non-zero multiples of poses) and what was given of
/// the parameters (none, three, or all of them) and of μ (four poses).
///
/// μ depends on the scale of the poses: for poses P_k = σ_k U_k (U_k the unit poses of the
/// floating design, σ_k = ±|P_k,1|) the kernel vectors are related by u^U = σ∘u^P, so
/// μ^P = κ μ^U with κ = σ_0 / σ_3 (freeParameterScale()). The curve is the same.
struct ExactDesignInput {
  std::vector<RationalDualQuaternion> poses;
  std::vector<RationalParameter> parameters;
  /// μ as the floating design and the input document define it (for unit poses), exactly as
  /// written; exact only when κ is rational.
  std::optional<mpq_class> free_parameter;
  /// μ^P for `poses` themselves, when the caller chose it (see simpleFreeParameter()); it takes
  /// precedence over free_parameter.
  std::optional<mpq_class> pose_free_parameter;
};

/// The exact design, or why there is none.
struct ExactPoseInterpolation {
  /// Whether the whole design is exact: curve, analysis split over ℚ, every factorization.
  bool exact = false;
  /// Why not, when !exact: a sentence fragment ("pose 1 is not exactly on the Study quadric …").
  std::string reason;
  /// Whether `polynomial`, `parameters` and `free_parameter` are exact (true as well when only the
  /// factorization failed, e.g. a norm polynomial that does not split over ℚ).
  bool curve_exact = false;
  /// C(t) exactly, ascending: the formula's curve times the positive rational that makes its
  /// coefficients coprime integers (C(t_k) is then an integer multiple of pose k).
  RationalDualQuaternionPolynomial polynomial;
  /// The parameter of each pose, exactly (t_3 from the condition when it was not given).
  std::vector<RationalParameter> parameters;
  /// μ^P of a four-pose design, for the poses as given exactly (see ExactDesignInput).
  std::optional<mpq_class> free_parameter;
  /// The exact analysis of `polynomial` (split when exact; its norm is set whenever the curve is
  /// exact and on the Study quadric).
  ExactMotionPolynomialAnalysis analysis;
  /// One per factorization of the floating design, in its orders.
  std::vector<ExactFactorization> factorizations;
};

/// The exact design of `input`, guided by `floating`, the successful floating-point design of the
/// same poses and parameters (interpolatePoses()). Never throws; `exact` false with the reason
/// when a pose is not exactly on the Study quadric, the condition on t_3 has irrational roots or
/// fails for the given t_3, or the norm polynomial does not split over ℚ.
ExactPoseInterpolation designExactly(const ExactDesignInput& input,
                                     const PoseInterpolation& floating);

/// Q = R + ε/2·T·R for a rational (unnormalized) rotation quaternion R and translation T.
RationalDualQuaternion exactPose(const RationalQuaternion& rotation,
                                 const RationalVector3& translation);

/// The rational quaternion of a rotation by `quarter_turns` × 90° about `axis` (see the file
/// comment); std::nullopt when |axis| is irrational and the turn is an odd number of quarters,
/// or the axis is zero.
std::optional<RationalQuaternion> exactQuarterTurns(const RationalVector3& axis,
                                                    long quarter_turns);

/// The rational quaternion of a rotation matrix (see the file comment); std::nullopt unless
/// RᵀR = I and det R = 1 exactly.
std::optional<RationalQuaternion> exactRotationFromMatrix(const RationalMatrix3& m);

/// κ = σ_0 / σ_3 of four exact poses against the floating design's unit poses (see
/// ExactDesignInput), in double precision: ±√(|P_0,1|² / |P_3,1|²), the sign that of
/// ⟨P_0, U_0⟩ ⟨P_3, U_3⟩.
double freeParameterScale(const ExactDesignInput& input, const PoseInterpolation& floating);

/// The simplest fraction (smallest denominator, then numerator) μ^P = κ μ^U for μ^U within half
/// of the default free parameter's search step (π/2880 in φ = atan μ^U) of `mu`: the default's
/// accuracy, so a four-pose design keeps its balance while its curve becomes rational. Finite μ,
/// κ ≠ 0.
mpq_class simpleFreeParameter(double mu, double kappa = 1.0);

/// The simplest fraction in the closed interval between lo and hi (either order), by continued
/// fractions.
mpq_class simplestRationalBetween(const mpq_class& lo, const mpq_class& hi);

}  // namespace dqanim
