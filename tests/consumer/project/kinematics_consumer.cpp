// Uses the installed kinematics: the ScLerp half way between the identity and a screw pose, and
// the roots of a real polynomial (compiled into libdqanim_kinematics.a). Exit 0 when both are
// right, 1 otherwise.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <dqanim/kinematics/dual_quaternion.hpp>
#include <dqanim/kinematics/interpolation.hpp>
#include <dqanim/kinematics/polynomial/real_polynomial.hpp>
#include <dqanim/kinematics/quaternion.hpp>
#include <vector>

int main() {
  using dqanim::DualQuaterniond;
  using dqanim::Quaterniond;
  const double pi = std::acos(-1.0);
  // A quarter turn about z and a slide of 1 along it: half way is an eighth turn and a slide of ½.
  const DualQuaterniond start;
  const DualQuaterniond end = DualQuaterniond::fromRotationTranslation(
      Quaterniond::fromAxisAngle(Eigen::Vector3d(0, 0, 1), pi / 2), Eigen::Vector3d(0, 0, 1));
  const DualQuaterniond half = dqanim::sclerp(start, end, 0.5);
  const Eigen::Vector3d t = half.translation();
  const double w = half.primal().w();
  std::printf("sclerp(1, Q; 0.5): w = %.12f, translation = (%.12f, %.12f, %.12f)\n", w, t.x(),
              t.y(), t.z());
  bool ok =
      std::abs(w - std::cos(pi / 8)) < 1e-12 && (t - Eigen::Vector3d(0, 0, 0.5)).norm() < 1e-12;

  // t² − 3t + 2 = (t − 1)(t − 2).
  const dqanim::Result<std::vector<std::complex<double>>> found =
      dqanim::polynomialRoots(dqanim::RealPolynomiald({2.0, -3.0, 1.0}));
  if (!found) return 1;
  const std::vector<std::complex<double>>& roots = *found;
  double low = 10, high = -10;
  for (const std::complex<double>& z : roots) {
    low = std::min(low, z.real());
    high = std::max(high, z.real());
  }
  std::printf("roots of t^2 - 3t + 2: %.12f, %.12f\n", low, high);
  ok = ok && roots.size() == 2 && std::abs(low - 1) < 1e-12 && std::abs(high - 2) < 1e-12;
  return ok ? 0 : 1;
}
