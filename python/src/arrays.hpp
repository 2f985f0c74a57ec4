#pragma once
/// \file
/// numpy arrays in and out of the bindings: anything numpy.asarray takes, read as float64 rows of
/// a fixed width with its shape checked (a wrong shape is a dqanim.Error, a ValueError, naming the
/// argument and the shapes it takes), and new float64 arrays for results.
///
/// Poses are rows of 8 numbers [w, x, y, z, dw, dx, dy, dz]: the unit dual quaternion
/// Q = R + ε/2·T·R (Hamilton product, scalar-first), docs/conventions.md.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "dqanim/kinematics/dual_quaternion.hpp"

namespace dqanim::python {

namespace py = pybind11;

/// A C-contiguous float64 array, converted from anything numpy.asarray takes.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// How far from unit a pose given to the math functions may be: |Q1|² − 1 and the Study residual
/// 2⟨Q1, Q2⟩ (relative to max(1, |Q2|)) at most this. Poses read from files with 7 significant
/// digits pass; a pose that was never unit does not (dqanim.normalize() makes one unit).
inline constexpr double kPoseUnitTolerance = 1e-6;

/// Rows of `width` numbers: a (width,) array is one row that is not batched, an (N, width) array
/// is N rows. `array` keeps the data alive.
struct Rows {
  DoubleArray array;
  const double* data = nullptr;
  std::size_t count = 0;
  bool batched = false;
  const double* row(std::size_t i) const { return data + i * width; }
  std::size_t width = 0;
};

/// `value` as float64 (a dqanim.Error naming `name` when numpy cannot make numbers of it).
DoubleArray asDoubles(py::handle value, const std::string& name);
/// `value` as rows of `width` (shape (width,) or (N, width); else a dqanim.Error such as "a:
/// expected shape (8,) or (N, 8), got (3, 7)").
Rows asRows(py::handle value, std::size_t width, const std::string& name);
/// `value` as a number or a (N,) array of them: `values` and whether it was an array.
struct Values {
  DoubleArray array;
  const double* data = nullptr;
  std::size_t count = 0;
  bool batched = false;
};
Values asValues(py::handle value, const std::string& name);
/// A matrix of exactly rows × columns ("m: expected shape (4, 4), got (3, 4)").
DoubleArray asMatrix(py::handle value, py::ssize_t rows, py::ssize_t columns,
                     const std::string& name);

/// Raises "NAME[i]: …" when a row of `poses` is not a unit dual quaternion within
/// kPoseUnitTolerance or holds a number that is not finite ("NAME" alone for an unbatched one).
void checkUnitPoses(const Rows& poses, const std::string& name);
/// Whether row i of an 8-wide Rows is a unit dual quaternion within kPoseUnitTolerance with
/// finite numbers: the test of checkUnitPoses(), cheap enough to run inside a batch loop.
inline bool isUsablePose(const Rows& poses, std::size_t i) {
  const double* c = poses.row(i);
  const double p2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3];
  const double d2 = c[4] * c[4] + c[5] * c[5] + c[6] * c[6] + c[7] * c[7];
  const double study = 2 * (c[0] * c[4] + c[1] * c[5] + c[2] * c[6] + c[3] * c[7]);
  // NaN and infinities fail one of the comparisons
  return std::abs(p2 - 1) <= kPoseUnitTolerance && d2 < HUGE_VAL &&
         std::abs(study) <= kPoseUnitTolerance * std::max(1.0, std::sqrt(d2));
}
/// Raises when a value is not finite.
void checkFinite(const Values& values, const std::string& name);

/// Row i of an 8-wide Rows as a dual quaternion.
DualQuaterniond poseOf(const Rows& poses, std::size_t i);
/// A new float64 array of `count` rows of `width` (or one row of shape (width,) when not batched).
DoubleArray newRows(std::size_t count, std::size_t width, bool batched);
/// Writes `q` as row i of `out` (8 numbers at out + 8 i).
inline void storePose(double* out, std::size_t i, const DualQuaterniond& q) {
  const auto c = q.coefficients();
  for (int k = 0; k < 8; ++k) out[i * 8 + k] = c[k];
}
/// One pose as a (8,) array.
DoubleArray poseArray(const DualQuaterniond& q);
/// Poses as an (N, 8) array.
DoubleArray poseArray(const std::vector<DualQuaterniond>& poses);

/// "(3, 7)": the shape of `array` as numpy prints it.
std::string shapeText(const py::array& array);

}  // namespace dqanim::python
