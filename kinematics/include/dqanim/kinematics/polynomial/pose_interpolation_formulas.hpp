#pragma once
/// \file
/// The closed forms of rational motion design over any field of scalars T: double for
/// interpolatePoses() (pose_interpolation.hpp, which derives them and checks their inputs) and
/// GMP rationals for the exact design (kinematics/exact/exact_design.hpp). Only field operations
/// (+, −, ×, ÷) appear, so with T = mpq_class every result is exact. No checks: the callers
/// validate (distinct parameters, poses on the Study quadric, a vanishing Pfaffian).
///
/// Example:
///
///     // Used through pose_interpolation.hpp (interpolatePoses()); the formulas on their own:
///     // p: three poses, t: their parameters (BasicProjectiveParameter: t, or ∞)
///     const DualQuaternionPolynomiald c = quadraticThroughPoses(p, t);

#include <array>
#include <concepts>
#include <limits>
#include <utility>
#include <vector>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/polynomial/dual_quaternion_polynomial.hpp"

namespace dqanim {

/// A point t = a / b of the projective line over T; (1, 0) is t = ∞. (a, b) ≠ (0, 0).
template <class T>
struct BasicProjectiveParameter {
  T a = T(0);
  T b = T(1);

  static BasicProjectiveParameter finite(const T& t) { return {t, T(1)}; }
  static BasicProjectiveParameter infinity() { return {T(1), T(0)}; }
  bool isInfinite() const { return b == T(0); }
  /// a / b (+∞ for t = ∞); floating-point scalars only.
  T value() const requires std::floating_point<T> {
    return isInfinite() ? std::numeric_limits<T>::infinity() : a / b;
  }
};

/// B(X, Y) = ⟨X_1, Y_2⟩ + ⟨X_2, Y_1⟩: the polar form of the Study quadric's X_1·X_2 = 0.
template <class T>
T studyPolar(const DualQuaternion<T>& x, const DualQuaternion<T>& y) {
  return T(x.primal().dot(y.dual()) + x.dual().dot(y.primal()));
}

/// [i, j] = a_i b_j − a_j b_i: t_i − t_j for finite parameters, homogeneously.
template <class T>
T bracket(const BasicProjectiveParameter<T>& i, const BasicProjectiveParameter<T>& j) {
  return T(i.a * j.b - j.a * i.b);
}

/// C(t) = Σ_{(i,j,k) cyclic} B(P_i, P_j) / (t_j − t_i) · (t − t_i)(t − t_j) · P_k, ascending:
/// equation (1) of pose_interpolation.hpp, the conic through three poses. Distinct parameters.
template <class T>
DualQuaternionPolynomial<T> quadraticThroughPoses(
    const std::array<DualQuaternion<T>, 3>& p,
    const std::array<BasicProjectiveParameter<T>, 3>& t) {
  std::vector<DualQuaternion<T>> c(3, DualQuaternion<T>::zero());
  constexpr std::size_t kCyclic[3][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};
  for (const auto& [i, j, k] : kCyclic) {
    // B(P_i, P_j) / (t_j − t_i), homogeneously B / [j, i].
    const T w = studyPolar(p[i], p[j]) / bracket(t[j], t[i]);
    // (t − t_i)(t − t_j) ↦ (b_i t − a_i)(b_j t − a_j) = b_i b_j t² − (a_i b_j + a_j b_i) t + a_i a_j.
    const T l0 = t[i].a * t[j].a;
    const T l1 = -(t[i].a * t[j].b + t[j].a * t[i].b);
    const T l2 = t[i].b * t[j].b;
    c[0] += p[k] * T(w * l0);
    c[1] += p[k] * T(w * l1);
    c[2] += p[k] * T(w * l2);
  }
  return DualQuaternionPolynomial<T>(std::move(c));
}

/// A 4×4 matrix of scalars, row-major.
template <class T>
using Matrix4Of = std::array<std::array<T, 4>, 4>;

/// A_ij = B(P_i, P_j) / [i, j] (antisymmetric, zero diagonal): the matrix of the four-pose design.
template <class T>
Matrix4Of<T> pairMatrix(const std::array<DualQuaternion<T>, 4>& p,
                        const std::array<BasicProjectiveParameter<T>, 4>& t) {
  Matrix4Of<T> a;
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      a[i][j] = i == j ? T(0) : T(studyPolar(p[i], p[j]) / bracket(t[i], t[j]));
    }
  }
  return a;
}

/// Pf(A) = A_01 A_23 − A_02 A_13 + A_03 A_12: four poses lie on a cubic of the Study quadric at
/// these parameters exactly when it vanishes.
template <class T>
T pfaffian(const Matrix4Of<T>& a) {
  return T(a[0][1] * a[2][3] - a[0][2] * a[1][3] + a[0][3] * a[1][2]);
}

/// u = c Ã_{:,3} + s Ã_{:,0}, the kernel of A when its Pfaffian vanishes (μ = s / c).
template <class T>
std::array<T, 4> kernelVector(const Matrix4Of<T>& a, const T& c, const T& s) {
  return {T(c * a[1][2]), T(-c * a[0][2] - s * a[2][3]), T(c * a[0][1] + s * a[1][3]),
          T(-s * a[1][2])};
}

/// C(t) = Σ_k u_k Π_{m≠k} (t − t_m) P_k, ascending, with u = kernelVector(A, 1, μ): the cubic
/// through four poses at compatible parameters (pose_interpolation.hpp).
template <class T>
DualQuaternionPolynomial<T> cubicThroughPoses(const std::array<DualQuaternion<T>, 4>& p,
                                              const std::array<BasicProjectiveParameter<T>, 4>& t,
                                              const T& mu) {
  const std::array<T, 4> u = kernelVector(pairMatrix(p, t), T(1), mu);
  std::vector<DualQuaternion<T>> c(4, DualQuaternion<T>::zero());
  for (std::size_t k = 0; k < 4; ++k) {
    // Π_{m≠k} (b_m t − a_m), ascending: multiply in one linear factor at a time.
    std::array<T, 4> l = {T(1), T(0), T(0), T(0)};
    std::size_t degree = 0;
    for (std::size_t m = 0; m < 4; ++m) {
      if (m == k) continue;
      for (std::size_t i = degree + 2; i-- > 0;) {  // i = degree + 1, …, 0
        const T shifted = i > 0 ? T(t[m].b * l[i - 1]) : T(0);
        const T kept = i <= degree ? T(t[m].a * l[i]) : T(0);
        l[i] = shifted - kept;
      }
      ++degree;
    }
    for (std::size_t i = 0; i < 4; ++i) c[i] += p[k] * T(u[k] * l[i]);
  }
  return DualQuaternionPolynomial<T>(std::move(c));
}

/// The condition on the fourth parameter t_3 = a_3 / b_3 as a quadratic form α a_3² + β a_3 b_3 +
/// γ b_3²: Pf · [0,3][1,3][2,3] = A_01 B_23 [0,3][1,3] − A_02 B_13 [0,3][2,3] + A_12 B_03 [1,3][2,3]
/// with [i,3] = a_i b_3 − b_i a_3 (the first three parameters distinct).
template <class T>
struct FourthParameterCondition {
  T alpha = T(0);
  T beta = T(0);
  T gamma = T(0);
};

template <class T>
FourthParameterCondition<T> fourthParameterCondition(
    const std::array<DualQuaternion<T>, 4>& p,
    const std::array<BasicProjectiveParameter<T>, 3>& t) {
  const auto a = [&](std::size_t i, std::size_t j) {
    return T(studyPolar(p[i], p[j]) / bracket(t[i], t[j]));
  };
  const T w01 = a(0, 1) * studyPolar(p[2], p[3]);
  const T w02 = -a(0, 2) * studyPolar(p[1], p[3]);
  const T w12 = a(1, 2) * studyPolar(p[0], p[3]);
  FourthParameterCondition<T> q;
  const auto add = [&](const T& w, const BasicProjectiveParameter<T>& x,
                       const BasicProjectiveParameter<T>& y) {
    // w [x,3][y,3] = w (x_a b_3 − x_b a_3)(y_a b_3 − y_b a_3).
    q.alpha += w * x.b * y.b;
    q.beta -= w * (x.b * y.a + x.a * y.b);
    q.gamma += w * x.a * y.a;
  };
  add(w01, t[0], t[1]);
  add(w02, t[0], t[2]);
  add(w12, t[1], t[2]);
  return q;
}

}  // namespace dqanim
