#include "dqanim/kinematics/lagrange.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dqanim/common/assert.hpp"

namespace dqanim {

LagrangeCurve::LagrangeCurve(std::vector<double> times, std::vector<Eigen::Vector3d> points)
    : times_(std::move(times)), points_(std::move(points)) {
  DQANIM_ASSERT(!times_.empty(), "dqanim::LagrangeCurve::LagrangeCurve(): no keys");
  DQANIM_ASSERT(times_.size() == points_.size(),
                "dqanim::LagrangeCurve::LagrangeCurve(): as many times as points are needed");
  for (double t : times_) {
    DQANIM_ASSERT(std::isfinite(t),
                  "dqanim::LagrangeCurve::LagrangeCurve(): key times must be finite");
  }
  const std::size_t n = times_.size();
  const auto [lo, hi] = std::minmax_element(times_.begin(), times_.end());
  // Each factor (t_j − t_k) / c is O(1) when c is a quarter of the span (the capacity of an
  // interval), which keeps Π over n keys representable; c cancels in the quotient.
  const double c = n > 1 ? (*hi - *lo) / 4.0 : 1.0;
  weights_.assign(n, 1.0);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t k = 0; k < n; ++k) {
      if (k == j) continue;
      const double diff = times_[j] - times_[k];
      DQANIM_ASSERT(diff != 0.0,
                    "dqanim::LagrangeCurve::LagrangeCurve(): key times must be distinct");
      // w_j = 1 / Π_{k≠j} (t_j − t_k)  (scaled)
      weights_[j] /= diff / c;
    }
  }
}

Eigen::Vector3d LagrangeCurve::operator()(double t) const {
  // γ(t) = Σ (w_j/(t − t_j)) x_j / Σ (w_j/(t − t_j))
  Eigen::Vector3d numerator = Eigen::Vector3d::Zero();
  double denominator = 0.0;
  for (std::size_t j = 0; j < times_.size(); ++j) {
    const double diff = t - times_[j];
    if (diff == 0.0) return points_[j];
    const double term = weights_[j] / diff;
    // So close to a key that w_j/(t − t_j) overflows: the key's point is the answer to rounding.
    if (!std::isfinite(term)) return points_[j];
    numerator += term * points_[j];
    denominator += term;
  }
  return numerator / denominator;
}

namespace {

/// γ, γ′, γ″ at the key k (see LagrangeCurve::derivatives()).
std::array<Eigen::Vector3d, 3> derivativesAtKey(const std::vector<double>& times,
                                                const std::vector<Eigen::Vector3d>& points,
                                                const std::vector<double>& weights, std::size_t k) {
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < times.size(); ++j) {
    if (j == k) continue;
    // γ′(t_k) = Σ (w_j/w_k) (x_j − x_k)/(t_k − t_j)
    first += (weights[j] / weights[k]) * (points[j] - points[k]) / (times[k] - times[j]);
  }
  Eigen::Vector3d second = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < times.size(); ++j) {
    if (j == k) continue;
    // γ″(t_k) = 2 Σ (w_j/w_k) (r_j − γ′)/(t_k − t_j),  r_j = (x_j − x_k)/(t_j − t_k)
    const Eigen::Vector3d r = (points[j] - points[k]) / (times[j] - times[k]);
    second += (weights[j] / weights[k]) * (r - first) / (times[k] - times[j]);
  }
  return {points[k], first, 2.0 * second};
}

}  // namespace

std::array<Eigen::Vector3d, 3> LagrangeCurve::derivatives(double t) const {
  const std::size_t n = times_.size();
  for (std::size_t j = 0; j < n; ++j) {
    const double diff = t - times_[j];
    if (diff == 0.0 || !std::isfinite(weights_[j] / diff)) {
      return derivativesAtKey(times_, points_, weights_, j);
    }
  }
  const Eigen::Vector3d value = (*this)(t);
  double denominator = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < n; ++j) {
    // λ_j = w_j/(t − t_j),  r_j = (γ(t) − x_j)/(t − t_j)
    const double lambda = weights_[j] / (t - times_[j]);
    first += lambda * (value - points_[j]) / (t - times_[j]);
    denominator += lambda;
  }
  first /= denominator;
  Eigen::Vector3d second = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < n; ++j) {
    const double lambda = weights_[j] / (t - times_[j]);
    const Eigen::Vector3d r = (value - points_[j]) / (t - times_[j]);
    second += lambda * (r - first) / (times_[j] - t);
  }
  return {value, first, 2.0 * second / denominator};
}

}  // namespace dqanim
