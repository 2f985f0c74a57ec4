#include "dqanim/kinematics/lie_cubic_spline.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "dqanim/common/assert.hpp"

namespace dqanim {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

Vector6 toVector(const DualVector<double>& x) {
  Vector6 v;
  v << x.primal, x.dual;
  return v;
}

DualVector<double> toDualVector(const Vector6& v) { return {v.head<3>(), v.tail<3>()}; }

Vector6 pureVector(const DualQuaterniond& q) {
  Vector6 v;
  v << q.primal().vec(), q.dual().vec();
  return v;
}

/// Q = (d/dσ X* X′) for X(σ) = exp(L + σ m): the part of the acceleration at the end of a
/// segment that is quadratic in its end slope m (ξ″ = 0 in the jet).
Vector6 quadraticAcceleration(const DualVector<double>& l, const Vector6& m) {
  const DualQuaternionJet<double> x = expWithDerivatives<double>({l, toDualVector(m), {}});
  // d/dσ (X* X′) = X′* X′ + X* X″
  return pureVector(x.first.conjugated() * x.first + x.value.conjugated() * x.second);
}

/// The block tridiagonal system of the file comment, factored once (block Thomas algorithm).
struct BlockSystem {
  std::vector<double> h;
  std::vector<Matrix6> jacobian, inverse_jacobian;
  std::vector<Matrix6> pivot_inverse;     // (D_k − Lower_k C′_{k−1})⁻¹
  std::vector<Matrix6> eliminated_upper;  // C′_k = pivot_inverse_k Upper_k
  std::vector<Vector6> base_rhs;          // the right-hand side without the Q terms

  Matrix6 lower(std::size_t k) const { return (2.0 / h[k - 1]) * jacobian[k - 1]; }
  Matrix6 upper(std::size_t k) const { return (2.0 / h[k]) * inverse_jacobian[k]; }

  BlockSystem(std::span<const double> times, std::span<const DualVector<double>> logs) {
    const std::size_t segments = logs.size();
    const std::size_t n = segments + 1;
    for (std::size_t i = 0; i < segments; ++i) {
      h.push_back(times[i + 1] - times[i]);
      jacobian.push_back(expRightJacobian(logs[i]));
      inverse_jacobian.push_back(jacobian.back().partialPivLu().inverse());
    }
    for (std::size_t k = 0; k < n; ++k) {
      // diagonal (4/h_{k−1} + 4/h_k) I; rhs 6 L_{k−1}/h_{k−1}² + 6 L_k/h_k²
      double diagonal = 0.0;
      Vector6 rhs = Vector6::Zero();
      if (k > 0) {
        diagonal += 4.0 / h[k - 1];
        rhs += (6.0 / (h[k - 1] * h[k - 1])) * toVector(logs[k - 1]);
      }
      if (k < segments) {
        diagonal += 4.0 / h[k];
        rhs += (6.0 / (h[k] * h[k])) * toVector(logs[k]);
      }
      base_rhs.push_back(rhs);
      Matrix6 pivot = diagonal * Matrix6::Identity();
      if (k > 0) pivot -= lower(k) * eliminated_upper[k - 1];
      pivot_inverse.push_back(pivot.partialPivLu().inverse());
      if (k < segments) eliminated_upper.push_back(pivot_inverse.back() * upper(k));
    }
  }

  /// The knot half-twists w for the given Q terms.
  std::vector<Vector6> solve(const std::vector<Vector6>& q) const {
    const std::size_t n = base_rhs.size();
    std::vector<Vector6> y(n);
    for (std::size_t k = 0; k < n; ++k) {
      Vector6 r = base_rhs[k];
      if (k > 0) r -= q[k - 1] / (h[k - 1] * h[k - 1]) + lower(k) * y[k - 1];
      y[k] = pivot_inverse[k] * r;
    }
    for (std::size_t k = n - 1; k-- > 0;) y[k] -= eliminated_upper[k] * y[k + 1];
    return y;
  }
};

}  // namespace

Eigen::Matrix<double, 6, 6> expRightJacobian(const DualVector<double>& l) {
  Matrix6 j;
  for (int k = 0; k < 6; ++k) {
    const DualQuaternionJet<double> x =
        expWithDerivatives<double>({l, toDualVector(Vector6::Unit(k)), {}});
    j.col(k) = pureVector(x.value.conjugated() * x.first);  // X* X′
  }
  return j;
}

DualVector<double> LieCubic::operator()(double s) const {
  // ((a s + b) s + c) s
  return {((a.primal * s + b.primal) * s + c.primal) * s, ((a.dual * s + b.dual) * s + c.dual) * s};
}

DualVectorJet<double> LieCubic::jet(double s, double inverse_duration) const {
  const double k1 = inverse_duration, k2 = inverse_duration * inverse_duration;
  // ξ′ = c + 2b s + 3a s²,  ξ″ = 2b + 6a s, then d/dt = (1/h) d/ds
  const auto first = [&](const Eigen::Vector3d& cc, const Eigen::Vector3d& bb,
                         const Eigen::Vector3d& aa) -> Eigen::Vector3d {
    return (cc + (2.0 * bb + 3.0 * aa * s) * s) * k1;
  };
  const auto second = [&](const Eigen::Vector3d& bb, const Eigen::Vector3d& aa) -> Eigen::Vector3d {
    return (2.0 * bb + 6.0 * aa * s) * k2;
  };
  return {(*this)(s),
          {first(c.primal, b.primal, a.primal), first(c.dual, b.dual, a.dual)},
          {second(b.primal, a.primal), second(b.dual, a.dual)}};
}

LieCubicSpline::LieCubicSpline(std::span<const double> times,
                               std::span<const DualVector<double>> logs) {
  DQANIM_ASSERT(!logs.empty() && times.size() == logs.size() + 1,
                "dqanim::LieCubicSpline::LieCubicSpline(): need n >= 2 times and n - 1 logs");
  const BlockSystem system(times, logs);
  const std::size_t segments = logs.size();
  std::vector<Vector6> q(segments, Vector6::Zero());
  std::vector<Vector6> w = system.solve(q);
  const auto end_slope = [&](std::size_t i) -> Vector6 {
    return system.h[i] * (system.inverse_jacobian[i] * w[i + 1]);  // m1 = h J⁻¹ w_{i+1}
  };
  // The velocities w of the best iterate so far. Every iterate gives a C¹ interpolating curve
  // (w_k is the one velocity at key k of both its segments); only the acceleration match needs
  // the fixed point. Where the iteration diverges (a large turn in a short segment next to long
  // ones) the best iterate is kept instead of one that grows to infinity.
  std::vector<Vector6> best = w;
  double best_residual = std::numeric_limits<double>::infinity();
  for (iterations_ = 1; iterations_ <= kLieSplineMaxIterations; ++iterations_) {
    double change = 0.0, size = 0.0;
    bool finite = true;
    for (std::size_t i = 0; i < segments; ++i) {
      const Vector6 next = quadraticAcceleration(logs[i], end_slope(i));
      finite = finite && next.allFinite();  // (std::max would hide a NaN)
      change = std::max(change, (next - q[i]).cwiseAbs().maxCoeff());
      size = std::max(size, next.cwiseAbs().maxCoeff());
      q[i] = next;
    }
    residual_ = finite ? change / (1.0 + size) : std::numeric_limits<double>::infinity();
    if (!(residual_ < best_residual)) {
      if (!finite || residual_ > 1e3 * best_residual) break;  // diverging
    } else {
      best_residual = residual_;
      best = w;
    }
    w = system.solve(q);
    if (residual_ <= kLieSplineTolerance) {
      if (std::all_of(w.begin(), w.end(), [](const Vector6& x) { return x.allFinite(); })) best = w;
      break;
    }
  }
  w = std::move(best);
  residual_ = best_residual;
  iterations_ = std::min(iterations_, kLieSplineMaxIterations);
  segments_.reserve(segments);
  for (std::size_t i = 0; i < segments; ++i) {
    // Hermite: c = m0, b = 3L − 2m0 − m1, a = m0 + m1 − 2L
    const Vector6 l = toVector(logs[i]);
    const Vector6 m0 = system.h[i] * w[i];
    const Vector6 m1 = end_slope(i);
    segments_.push_back(
        {toDualVector(m0), toDualVector(3.0 * l - 2.0 * m0 - m1), toDualVector(m0 + m1 - 2.0 * l)});
  }
}

}  // namespace dqanim
