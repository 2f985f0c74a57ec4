#pragma once
/// \file
/// The Lagrange interpolation polynomial of a translation curve through key points at arbitrary
/// distinct key times (Def. 5.2, Trditev 5.6; the thesis takes equidistant times, we do not
/// need to).
///
/// Evaluated in the second (true) barycentric form, which is backward stable for interpolation
/// (Higham 2004) and costs O(n) per point after an O(n²) set-up:
///   γ(t) = Σ_j (w_j / (t − t_j)) x_j  /  Σ_j (w_j / (t − t_j)),   w_j = 1 / Π_{k≠j} (t_j − t_k),
/// with γ(t_j) = x_j exactly. The weights are scaled by a common factor (which cancels) so that
/// they neither overflow nor underflow for many keys.
///
/// Caution (Runge's phenomenon, Opomba 5.7): a polynomial of degree n through n + 1 keys
/// oscillates between them, wildly so near the ends of the interval for many equidistant keys.
/// It is one translation curve among others; KeyframeTrack also offers piecewise linear.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace dqanim {

class LagrangeCurve {
 public:
  /// The polynomial of degree ≤ n through (times[j], points[j]), j = 0 … n.
  ///
  /// Preconditions: at least one key; as many times as points; the times finite and pairwise
  /// distinct (in any order). One key gives the constant curve.
  LagrangeCurve(std::vector<double> times, std::vector<Eigen::Vector3d> points);

  /// γ(t) for any real t (outside the key times it extrapolates, and a polynomial of high degree
  /// grows fast there). Returns the key point itself at a key time.
  Eigen::Vector3d operator()(double t) const;

  std::size_t size() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  /// The barycentric weights w_j, up to the common scale factor.
  const std::vector<double>& weights() const { return weights_; }

 private:
  std::vector<double> times_;
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> weights_;
};

}  // namespace dqanim
