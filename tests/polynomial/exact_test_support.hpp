#pragma once
// Helpers of the exact-arithmetic tests (exact_factorization_test.cpp, exact_design_test.cpp).

#include <cmath>
#include <string>
#include <vector>

#include "dqanim/kinematics/exact/exact_factorization.hpp"
#include "polynomial/polynomial_test_support.hpp"

namespace dqanim::test {

using Q = mpq_class;
using RDQ = RationalDualQuaternion;
using RPoly = RationalDualQuaternionPolynomial;

inline RDQ rdq(const std::vector<std::string>& c) {
  return RDQ(Quaternion<Q>(Q(c[0]), Q(c[1]), Q(c[2]), Q(c[3])),
             Quaternion<Q>(Q(c[4]), Q(c[5]), Q(c[6]), Q(c[7])));
}

inline RPoly exactOf(const DualQuaternionPolynomiald& p) {
  std::vector<RDQ> c;
  for (const DualQuaterniond& a : p.coefficients()) {
    Eigen::Matrix<Q, 8, 1> e;
    for (int i = 0; i < 8; ++i) e[i] = exactRational(a.coefficients()[i]);
    c.push_back(RDQ::fromCoefficients(e));
  }
  return RPoly(std::move(c));
}

inline std::string text(const RDQ& q) {
  std::string s;
  for (int i = 0; i < 8; ++i) {
    if (i) s += ' ';
    s += q.coefficients()[i].get_str();
  }
  return s;
}

/// A rotation quaternion with small rational coefficients: h0 + h + ε (c × h), h and c with
/// entries k/den for k ∈ [−3, 3] (d0 = 0 and h·d = 0 exactly).
inline RDQ randomRationalRotationQuaternion(SeededRandom& random, int den) {
  const auto r = [&]() {
    Q q(static_cast<long>(std::lround(random.uniform(-3.0, 3.0))), den);
    q.canonicalize();  // GMP's arithmetic needs lowest terms
    return q;
  };
  Eigen::Matrix<Q, 3, 1> h(r(), r(), r());
  while (h == Eigen::Matrix<Q, 3, 1>::Zero()) h = Eigen::Matrix<Q, 3, 1>(r(), r(), Q(1));
  const Eigen::Matrix<Q, 3, 1> c(r(), r(), r());
  return RDQ(Quaternion<Q>(r(), h), Quaternion<Q>::pure(c.cross(h)));
}

}  // namespace dqanim::test
