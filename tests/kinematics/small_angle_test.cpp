#include "dqanim/kinematics/small_angle.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dqanim {
namespace {

using LD = long double;

// Reference values in long double away from the cancellation (direct formula) and by a long
// series near 0.
LD referenceSinc(LD x) { return x == 0 ? 1.0L : std::sin(x) / x; }
LD referenceCosMinusSinc(LD x) {
  if (std::fabs(x) > 0.5L) return (std::cos(x) - std::sin(x) / x) / (x * x);
  LD sum = 0, term = 1, x2 = x * x;
  for (int k = 1; k < 15; ++k) {
    // (−1)^k 2k / (2k+1)! x^{2k−2}
    LD fact = 1;
    for (int i = 2; i <= 2 * k + 1; ++i) fact *= i;
    term = (k % 2 ? -1.0L : 1.0L) * 2 * k / fact * std::pow(x2, k - 1);
    sum += term;
  }
  return sum;
}

TEST(SmallAngle, SincAcrossTheThreshold) {
  for (double x : {0.0, 1e-12, 1e-6, 9.999e-3, 1e-2, 1.0001e-2, 0.3, 1.0, 3.0}) {
    EXPECT_NEAR(sinc(x), static_cast<double>(referenceSinc(x)), 2.3e-16) << x;
  }
}

TEST(SmallAngle, CosMinusSincAcrossTheThreshold) {
  for (double x : {0.0, 1e-12, 1e-5, 0.05, 0.0999, 0.1, 0.1001, 0.4, 1.0, 3.0}) {
    const double ref = static_cast<double>(referenceCosMinusSinc(x));
    EXPECT_NEAR(cosMinusSincOverX2(x), ref, 1e-13 * std::fabs(ref)) << x;
  }
  EXPECT_EQ(cosMinusSincOverX2(0.0), -1.0 / 3.0);
}

}  // namespace
}  // namespace dqanim
