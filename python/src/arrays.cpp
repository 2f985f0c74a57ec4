// numpy arrays in and out of the bindings (see arrays.hpp).
#include "arrays.hpp"

#include <cmath>
#include <cstdio>

#include "errors.hpp"

namespace dqanim::python {

std::string shapeText(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i) {
    if (i > 0) text += ", ";
    text += std::to_string(array.shape(i));
  }
  if (array.ndim() == 1) text += ",";
  return text + ")";
}

DoubleArray asDoubles(py::handle value, const std::string& name) {
  if (value.is_none()) throw BadInput(name + ": expected numbers, got None");
  try {
    // numpy's own conversion, so that lists, tuples, other dtypes and array-likes all work
    py::array converted = py::module_::import("numpy").attr("asarray")(value, "float64");
    return DoubleArray::ensure(converted);
  } catch (const py::error_already_set& e) {
    throw BadInput(name + ": expected numbers (anything numpy.asarray takes), got " +
                   std::string(py::str(value.get_type().attr("__name__"))));
  }
}

Rows asRows(py::handle value, std::size_t width, const std::string& name) {
  Rows rows;
  // The common case first, with no numpy call: already a float64 C-contiguous array.
  if (DoubleArray::check_(value)) {
    rows.array = py::reinterpret_borrow<DoubleArray>(value);
  } else {
    rows.array = asDoubles(value, name);
  }
  const py::ssize_t w = static_cast<py::ssize_t>(width);
  const py::ssize_t ndim = rows.array.ndim();
  if (!((ndim == 1 && rows.array.shape(0) == w) || (ndim == 2 && rows.array.shape(1) == w))) {
    throw BadInput(name + ": expected shape (" + std::to_string(width) + ",) or (N, " +
                   std::to_string(width) + "), got " + shapeText(rows.array));
  }
  rows.batched = ndim == 2;
  rows.count = rows.batched ? static_cast<std::size_t>(rows.array.shape(0)) : 1;
  rows.data = rows.array.data();
  rows.width = width;
  return rows;
}

Values asValues(py::handle value, const std::string& name) {
  Values values;
  if (PyFloat_Check(value.ptr())) {
    // One number: no array at all (the per-call cost of a one-pose evaluation).
    values.array = DoubleArray(1);
    *values.array.mutable_data() = PyFloat_AS_DOUBLE(value.ptr());
  } else {
    values.array = DoubleArray::check_(value) ? py::reinterpret_borrow<DoubleArray>(value)
                                              : asDoubles(value, name);
  }
  const py::ssize_t ndim = values.array.ndim();
  if (ndim > 1) {
    throw BadInput(name + ": expected a number or shape (N,), got " + shapeText(values.array));
  }
  values.batched = ndim == 1 && !PyFloat_Check(value.ptr());
  values.count = values.batched ? static_cast<std::size_t>(values.array.shape(0)) : 1;
  values.data = values.array.data();
  return values;
}

DoubleArray asMatrix(py::handle value, py::ssize_t rows, py::ssize_t columns,
                     const std::string& name) {
  DoubleArray m = asDoubles(value, name);
  if (m.ndim() != 2 || m.shape(0) != rows || m.shape(1) != columns) {
    throw BadInput(name + ": expected shape (" + std::to_string(rows) + ", " +
                   std::to_string(columns) + "), got " + shapeText(m));
  }
  return m;
}

namespace {

std::string rowName(const std::string& name, const Rows& rows, std::size_t i) {
  return rows.batched ? name + "[" + std::to_string(i) + "]" : name;
}

std::string numberText(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

}  // namespace

void checkUnitPoses(const Rows& poses, const std::string& name) {
  for (std::size_t i = 0; i < poses.count; ++i) {
    const DualQuaterniond q = poseOf(poses, i);
    const auto c = q.coefficients();
    if (!c.allFinite()) {
      throw BadInput(rowName(name, poses, i) + ": a number that is not finite");
    }
    if (!q.isUnitRelative(kPoseUnitTolerance)) {
      const DualNumber<double> n = q.squaredNorm();
      throw BadInput(rowName(name, poses, i) + ": not a unit dual quaternion (|Q1|² − 1 = " +
                     numberText(n.real - 1) + ", Study residual 2⟨Q1, Q2⟩ = " + numberText(n.dual) +
                     "; at most 1e-06 each); dqanim.normalize() gives the nearest unit one");
    }
  }
}

void checkFinite(const Values& values, const std::string& name) {
  for (std::size_t i = 0; i < values.count; ++i) {
    if (!std::isfinite(values.data[i])) {
      throw BadInput((values.batched ? name + "[" + std::to_string(i) + "]" : name) +
                     ": not a finite number");
    }
  }
}

DualQuaterniond poseOf(const Rows& poses, std::size_t i) {
  const double* c = poses.row(i);
  return DualQuaterniond(Quaterniond(c[0], c[1], c[2], c[3]), Quaterniond(c[4], c[5], c[6], c[7]));
}

DoubleArray newRows(std::size_t count, std::size_t width, bool batched) {
  if (!batched) return DoubleArray(static_cast<py::ssize_t>(width));
  return DoubleArray({static_cast<py::ssize_t>(count), static_cast<py::ssize_t>(width)});
}

DoubleArray poseArray(const DualQuaterniond& q) {
  DoubleArray out(8);
  storePose(out.mutable_data(), 0, q);
  return out;
}

DoubleArray poseArray(const std::vector<DualQuaterniond>& poses) {
  DoubleArray out = newRows(poses.size(), 8, true);
  double* data = out.mutable_data();
  for (std::size_t i = 0; i < poses.size(); ++i) storePose(data, i, poses[i]);
  return out;
}

}  // namespace dqanim::python
