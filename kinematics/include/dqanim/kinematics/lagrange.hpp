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
///
/// Example:
///
///     const LagrangeCurve curve({0.0, 1.0, 2.0}, {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}});
///     const Eigen::Vector3d p = curve(0.5);  // on the parabola through the three points

#include <Eigen/Core>
#include <array>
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

  /// γ(t), γ′(t), γ″(t), exactly up to rounding, in O(n) (Schneider & Werner, "Some new aspects
  /// of rational interpolation", Math. Comp. 47, 1986): the divided difference p[t, s] is a
  /// polynomial of degree n − 1 in s, so the barycentric formula reproduces it, giving
  ///   γ′(t) = Σ λ_j r_j / Σ λ_j,   γ″(t) = 2 Σ λ_j (r_j − γ′)/(t_j − t) / Σ λ_j,
  /// with λ_j = w_j/(t − t_j), r_j = (γ(t) − x_j)/(t − t_j). At a key t = t_k (or so near that
  /// λ_k overflows) the same idea at the node:
  ///   γ′(t_k) = Σ_{j≠k} (w_j/w_k) (x_j − x_k)/(t_k − t_j),
  ///   γ″(t_k) = 2 Σ_{j≠k} (w_j/w_k) (r_j − γ′(t_k))/(t_k − t_j),  r_j = (x_j − x_k)/(t_j − t_k).
  /// Very near (not at) a key r_k cancels: the derivatives lose digits like 1/|t − t_k|.
  std::array<Eigen::Vector3d, 3> derivatives(double t) const;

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
