#pragma once
/// \file
/// GMP rationals (mpq_class) as the scalar of dqanim's kinematics templates.
///
/// Quaternion<T>, DualQuaternion<T> and DualQuaternionPolynomial<T> keep their coefficients in
/// Eigen vectors; Eigen accepts a custom scalar once NumTraits describes it. With mpq_class every
/// field operation (+, −, ×, ÷) is exact, so products, conjugates, norm polynomials, right division
/// and right evaluation are exact too. Functions that need square roots, logarithms or
/// ldexp/ilogb (norm(), normalized(), monic(), the root finders) do not compile for mpq_class;
/// exact_factorization.hpp gives the exact replacements the factorization needs.
///
/// This header (and its target dqanim::kinematics_exact) is separate from dqanim::kinematics so
/// that users of the floating-point library need no GMP.

#include <gmpxx.h>

#include <Eigen/Core>

namespace Eigen {

/// Eigen's description of mpq_class: a signed, non-integer, exact field. epsilon() and
/// dummy_precision() are 0 (exact comparisons); the costs only steer Eigen's unrolling.
template <>
struct NumTraits<mpq_class> : GenericNumTraits<mpq_class> {
  using Real = mpq_class;
  using NonInteger = mpq_class;
  using Nested = mpq_class;
  using Literal = mpq_class;
  enum {
    IsInteger = 0,
    IsSigned = 1,
    IsComplex = 0,
    RequireInitialization = 1,
    ReadCost = 6,
    AddCost = 150,
    MulCost = 100
  };
  static inline Real epsilon() { return Real(0); }
  static inline Real dummy_precision() { return Real(0); }
  static inline int digits10() { return 0; }
};

}  // namespace Eigen
