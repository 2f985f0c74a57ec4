#include "dqanim/kinematics/dual_number.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dqanim {
namespace {

using D = DualNumberd;

// f(a + εb) = f(a) + ε b f′(a): compare each function with a central difference of f.
template <class F, class G>
void expectDerivativeRule(F dual_f, G real_f, double a, double b) {
  const D y = dual_f(D(a, b));
  const double h = 1e-6;
  const double derivative = (real_f(a + h) - real_f(a - h)) / (2 * h);
  EXPECT_NEAR(y.real, real_f(a), 1e-15) << "at " << a;
  EXPECT_NEAR(y.dual, b * derivative, 1e-8) << "at " << a;
}

TEST(DualNumber, Arithmetic) {
  const D x(2, 3), y(-1, 0.5);
  EXPECT_EQ(x * y, D(-2, 1 - 3));
  EXPECT_EQ(D(0, 1) * D(0, 1), D(0, 0));  // ε² = 0
  const D q = x / y;
  EXPECT_EQ(q * y, x);
  EXPECT_EQ(x + y, D(1, 3.5));
  EXPECT_EQ(x - y, D(3, 2.5));
  EXPECT_EQ(x.conjugated(), D(2, -3));
}

TEST(DualNumber, FunctionsFollowTheDerivativeRule) {
  for (double a : {0.3, 1.0, 2.5}) {
    expectDerivativeRule([](D x) { return sqrt(x); }, [](double x) { return std::sqrt(x); }, a,
                         0.7);
    expectDerivativeRule([](D x) { return sin(x); }, [](double x) { return std::sin(x); }, a, -1.3);
    expectDerivativeRule([](D x) { return cos(x); }, [](double x) { return std::cos(x); }, a, 2.0);
    expectDerivativeRule([](D x) { return tan(x); }, [](double x) { return std::tan(x); }, a / 2,
                         0.4);
    expectDerivativeRule([](D x) { return exp(x); }, [](double x) { return std::exp(x); }, a, 0.9);
    expectDerivativeRule([](D x) { return log(x); }, [](double x) { return std::log(x); }, a, 0.9);
    expectDerivativeRule([](D x) { return atan2(x, D(0.8, 0)); },
                         [](double x) { return std::atan2(x, 0.8); }, a, 1.1);
    expectDerivativeRule([](D x) { return atan2(D(0.6, 0), x); },
                         [](double x) { return std::atan2(0.6, x); }, a, 1.1);
  }
  EXPECT_EQ(sqrt(D(0, 0)), D(0, 0));
}

TEST(DualNumberDeathTest, PreconditionMessages) {
  EXPECT_DEATH(D(1, 1) / D(0, 1),
               "dqanim::DualNumber::operator/\\(\\): the divisor's real part is zero");
  EXPECT_DEATH(sqrt(D(-1, 0)), "dqanim::sqrt\\(DualNumber\\): the real part is not positive");
}

}  // namespace
}  // namespace dqanim
