#pragma once
/// \file
/// The cumulative cubic B-spline of unit dual quaternions (KeyframeInterpolation::kBSpline).
///
/// Kim, Kim & Shin, "A general construction scheme for unit quaternion curves with simple high
/// order derivatives", SIGGRAPH 1995 (the cumulative form with the cubic B-spline basis), carried from unit
/// quaternions to unit dual quaternions (the same form as Sophus' and basalt's SE(3) splines).
/// On the segment between control poses C_i and C_{i+1}, u ∈ [0, 1]:
///   X(u) = C_{i−1} exp(B̃1(u) Ω_i) exp(B̃2(u) Ω_{i+1}) exp(B̃3(u) Ω_{i+2}),
///   Ω_j = log(C_{j−1}* C_j),
///   B̃1 = (5 + 3u − 3u² + u³)/6,  B̃2 = (1 + 3u + 3u² − 2u³)/6,  B̃3 = u³/6,
/// the cumulative sums of the uniform cubic B-spline basis. The curve is C² in u, approximating
/// (it passes near, not through, the control poses: at u = 0 it is the Lie-group analogue of
/// (C_{i−1} + 4 C_i + C_{i+1})/6) and uniform: every segment has the same parameter length.
/// Unit everywhere (products of exps).

#include <cmath>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/screw.hpp"
#include "dqanim/kinematics/screw_derivatives.hpp"

namespace dqanim {

/// B̃1, B̃2, B̃3 at u (index 0, 1, 2) with their first and second u-derivatives.
template <class T>
struct CumulativeCubicBasis {
  Jet2<T> b[3];
};

/// The cumulative cubic basis at u (see the file comment).
template <class T>
CumulativeCubicBasis<T> cumulativeCubicBasis(T u) {
  const T u2 = u * u, u3 = u2 * u;
  CumulativeCubicBasis<T> basis;
  // B̃1 = (5 + 3u − 3u² + u³)/6, B̃1′ = (3 − 6u + 3u²)/6, B̃1″ = (−6 + 6u)/6
  basis.b[0] = {(T(5) + T(3) * u - T(3) * u2 + u3) / T(6), (T(3) - T(6) * u + T(3) * u2) / T(6),
                u - T(1)};
  // B̃2 = (1 + 3u + 3u² − 2u³)/6, B̃2′ = (3 + 6u − 6u²)/6, B̃2″ = (6 − 12u)/6
  basis.b[1] = {(T(1) + T(3) * u + T(3) * u2 - T(2) * u3) / T(6),
                (T(3) + T(6) * u - T(6) * u2) / T(6), T(1) - T(2) * u};
  // B̃3 = u³/6, B̃3′ = u²/2, B̃3″ = u
  basis.b[2] = {u3 / T(6), u2 / T(2), u};
  return basis;
}

/// X(u) = c exp(B̃1(u) Ω1) exp(B̃2(u) Ω2) exp(B̃3(u) Ω3) for the segment's first control pose c =
/// C_{i−1} and its three relative logarithms. Precondition: c unit.
template <class T>
DualQuaternion<T> cumulativeBSpline(const DualQuaternion<T>& c, const DualVector<T>& omega1,
                                    const DualVector<T>& omega2, const DualVector<T>& omega3, T u) {
  const CumulativeCubicBasis<T> basis = cumulativeCubicBasis(u);
  return c * exp(omega1 * basis.b[0].value) * exp(omega2 * basis.b[1].value) *
         exp(omega3 * basis.b[2].value);
}

/// X, dX/dt, d²X/dt² of cumulativeBSpline() for t = t_i + u h, inverse_duration = 1/h: each factor
/// E_j = exp(β_j Ω_j) by expWithDerivatives(), then the product rule
///   (E1 E2 E3)″ = Σ E_j″ (others) + 2 Σ_{j<k} E_j′ E_k′ (others).
template <class T>
DualQuaternionJet<T> cumulativeBSplineWithDerivatives(const DualQuaternion<T>& c,
                                                      const DualVector<T>& omega1,
                                                      const DualVector<T>& omega2,
                                                      const DualVector<T>& omega3, T u,
                                                      T inverse_duration) {
  const CumulativeCubicBasis<T> basis = cumulativeCubicBasis(u);
  const DualVector<T>* omega[3] = {&omega1, &omega2, &omega3};
  DualQuaternionJet<T> x{c};
  for (int j = 0; j < 3; ++j) {
    const Jet2<T>& beta = basis.b[j];
    const T k1 = beta.first * inverse_duration;
    const T k2 = beta.second * inverse_duration * inverse_duration;
    const DualQuaternionJet<T> e =
        expWithDerivatives<T>({*omega[j] * beta.value, *omega[j] * k1, *omega[j] * k2});
    // (X E)′ = X′ E + X E′,  (X E)″ = X″ E + 2 X′ E′ + X E″
    x = {x.value * e.value, x.first * e.value + x.value * e.first,
         x.second * e.value + x.first * e.first * T(2) + x.value * e.second};
  }
  return x;
}

}  // namespace dqanim
