#pragma once
/// \file
/// The revolute linkages of factorized motion polynomials (thesis §6, the linkage meaning of
/// Theorem 6.15; the Bennett loop of a quadratic motion polynomial).
///
/// P = (t − H_1)⋯(t − H_n) is the end-effector motion of an open chain of n revolute joints: link 0
/// is fixed, link i is moved by the pose of (t − H_1)⋯(t − H_i), and joint i (between link i−1 and
/// link i) turns about the axis of H_i carried along by link i−1, i.e. rotationAxis(H_i) moved by
/// (t − H_1)⋯(t − H_{i−1}). At t = ∞ every factor is the identity pose: the home configuration.
/// Two factorizations (t − H_1)(t − H_2) = (t − K_1)(t − K_2) of a quadratic motion polynomial
/// share the fixed link and the end effector: the four joints close a spatial four-bar loop,
/// the Bennett linkage, in cyclic order H_1, H_2, K_2, K_1.
///
/// Example:
///
///     const std::vector<DualQuaterniond> links = linkPoses(factorization.factors, 0.5);  // t = ½
///     const std::vector<Lined> axes = jointAxes(factorization.factors, 0.5);

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "dqanim/kinematics/polynomial/line.hpp"

namespace dqanim {

/// The unit pose of the linear factor (t − H) at a real t: (t − H) normalized (Study projection).
/// Precondition: H's primal vector part is non-zero (then t − H_1 ≠ 0 for every real t).
template <class T>
DualQuaternion<T> linearFactorPose(const DualQuaternion<T>& h, T t) {
  return (DualQuaternion<T>(Quaternion<T>::real(t), Quaternion<T>::zero()) - h).normalized();
}

/// The poses of links 0…n at parameter t: link 0 is the identity, link i is
/// (t − H_1)⋯(t − H_i) normalized (so link n carries the end effector, pose of P(t)).
template <class T>
std::vector<DualQuaternion<T>> linkPoses(const std::vector<DualQuaternion<T>>& factors, T t) {
  std::vector<DualQuaternion<T>> poses{DualQuaternion<T>()};
  for (const DualQuaternion<T>& h : factors) {
    poses.push_back((poses.back() * linearFactorPose(h, t)).normalized());
  }
  return poses;
}

/// The joint axes of the open chain at parameter t: joint i's axis is rotationAxis(H_i) moved by
/// (t − H_1)⋯(t − H_{i−1}) (the pose of link i − 1). Index 0 is joint 1 (fixed in space).
template <class T>
std::vector<Line<T>> jointAxes(const std::vector<DualQuaternion<T>>& factors, T t) {
  const std::vector<DualQuaternion<T>> poses = linkPoses(factors, t);
  std::vector<Line<T>> axes;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    axes.push_back(rotationAxis(factors[i]).transformed(poses[i]));
  }
  return axes;
}

/// The joint axes at t = ∞ (home configuration): the axes of H_1, …, H_n themselves.
template <class T>
std::vector<Line<T>> jointAxesAtInfinity(const std::vector<DualQuaternion<T>>& factors) {
  std::vector<Line<T>> axes;
  for (const DualQuaternion<T>& h : factors) axes.push_back(rotationAxis(h));
  return axes;
}

/// A closed spatial four-bar loop and its Denavit–Hartenberg-like parameters.
///
/// axes[i] in cyclic order; link i joins axes[i] and axes[(i+1) % 4]. link_lengths[i] is the
/// distance between those axes, twists[i] the undirected angle between them (in [0, π/2]),
/// offsets[i] the distance along axes[i] between the feet of its common normals with its two
/// neighbours axes[i−1] and axes[i+1].
template <class T>
struct FourBarLoop {
  std::array<Line<T>, 4> axes;
  std::array<T, 4> link_lengths{};
  std::array<T, 4> twists{};
  std::array<T, 4> offsets{};

  /// How far the loop is from a Bennett linkage: the largest of the offsets, the differences of
  /// opposite link lengths and of opposite twists, and the difference of the Bennett ratios
  /// sin(α)/a of the two link pairs (skipped when a length is below 1e-12).
  T bennettDefect() const {
    using std::abs;
    using std::max;
    using std::sin;
    T d(0);
    for (T o : offsets) d = max(d, abs(o));
    d = max(d, abs(link_lengths[0] - link_lengths[2]));
    d = max(d, abs(link_lengths[1] - link_lengths[3]));
    d = max(d, abs(twists[0] - twists[2]));
    d = max(d, abs(twists[1] - twists[3]));
    if (link_lengths[0] > T(1e-12) && link_lengths[1] > T(1e-12)) {
      d = max(d, abs(sin(twists[0]) / link_lengths[0] - sin(twists[1]) / link_lengths[1]));
    }
    return d;
  }
};

/// The loop through four axes in the given cyclic order, with its parameters computed.
template <class T>
FourBarLoop<T> fourBarLoop(const std::array<Line<T>, 4>& axes) {
  FourBarLoop<T> loop;
  loop.axes = axes;
  for (std::size_t i = 0; i < 4; ++i) {
    const Line<T>& a = axes[i];
    const Line<T>& b = axes[(i + 1) % 4];
    loop.link_lengths[i] = a.distanceTo(b);
    loop.twists[i] = a.undirectedAngleTo(b);
    const Line<T>& prev = axes[(i + 3) % 4];
    loop.offsets[i] = a.footParameter(b) - a.footParameter(prev);
  }
  return loop;
}

/// The Bennett loop of two factorizations (t − H_1)(t − H_2) = (t − K_1)(t − K_2) of a quadratic
/// motion polynomial at parameter t: axes in cyclic order H_1 (fixed), H_2 (moved by t − H_1),
/// K_2 (moved by t − K_1), K_1 (fixed). Preconditions: both have two factors.
template <class T>
FourBarLoop<T> bennettLoop(const std::vector<DualQuaternion<T>>& h,
                           const std::vector<DualQuaternion<T>>& k, T t) {
  DQANIM_ASSERT(h.size() == 2 && k.size() == 2,
                "dqanim::bennettLoop(): both factorizations need exactly two factors");
  const std::vector<Line<T>> a = jointAxes(h, t);
  const std::vector<Line<T>> b = jointAxes(k, t);
  return fourBarLoop<T>({a[0], a[1], b[1], b[0]});
}

/// The Bennett loop at t = ∞ (home configuration): the four factor axes themselves.
template <class T>
FourBarLoop<T> bennettLoopAtInfinity(const std::vector<DualQuaternion<T>>& h,
                                     const std::vector<DualQuaternion<T>>& k) {
  DQANIM_ASSERT(h.size() == 2 && k.size() == 2,
                "dqanim::bennettLoopAtInfinity(): both factorizations need exactly two factors");
  return fourBarLoop<T>(
      {rotationAxis(h[0]), rotationAxis(h[1]), rotationAxis(k[1]), rotationAxis(k[0])});
}

}  // namespace dqanim
