#pragma once
/// \file
/// Shared inputs of the motion polynomial tests: random rotation quaternions (seeded, printed),
/// Example 6.24 of the thesis, and polynomials built from factors.

#include <vector>

#include "dqanim/kinematics/polynomial/dual_quaternion_polynomial.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim::test {

/// A random rotation quaternion H = h0 + h + ε (c × h): real part h0 ∈ [−1, 1], vector part h with
/// |h| ∈ [0.3, 1.5] in a random direction, axis through a random point c ∈ [−1, 1]³ (so d0 = 0 and
/// h·d = 0: H + H* and HH* are real, the definition of a rotation quaternion).
inline DualQuaterniond randomRotationQuaternion(SeededRandom& random) {
  const double h0 = random.uniform(-1.0, 1.0);
  const Eigen::Vector3d h = random.rotation().vec().normalized() * random.uniform(0.3, 1.5);
  const Eigen::Vector3d c = random.vector(1.0);
  return DualQuaterniond(Quaterniond(h0, h), Quaterniond::pure(c.cross(h)));
}

inline std::vector<DualQuaterniond> randomRotationQuaternions(SeededRandom& random, int n) {
  std::vector<DualQuaterniond> h;
  for (int i = 0; i < n; ++i) h.push_back(randomRotationQuaternion(random));
  return h;
}

inline DualQuaterniond dq(double w, double x, double y, double z, double dw, double dx, double dy,
                          double dz) {
  return DualQuaterniond(Quaterniond(w, x, y, z), Quaterniond(dw, dx, dy, dz));
}

/// Example 6.24: P = t² − t(1 + (ε − 1)i + (1 − ε)j + 2(1 + ε)k) − 1 − 2ε + i − εj + (2 − ε)k.
inline DualQuaternionPolynomiald example624() {
  return DualQuaternionPolynomiald({dq(-1, 1, 0, 2, -2, 0, -1, -1), dq(-1, 1, -1, -2, 0, -1, 1, -2),
                                    dq(1, 0, 0, 0, 0, 0, 0, 0)});
}

}  // namespace dqanim::test
