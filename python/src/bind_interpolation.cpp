// dqanim.sclerp, dqanim.slerp and dqanim.normalize, vectorised over numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "arrays.hpp"
#include "batch.hpp"
#include "bindings.hpp"
#include "dqanim/kinematics/interpolation.hpp"
#include "dqanim/kinematics/screw.hpp"
#include "errors.hpp"

namespace dqanim::python {
namespace {

/// The batch size of a call: the common N of every batched argument (each of `counts` whose
/// `batched` is set), 1 when none is batched; a dqanim.Error naming the two that differ.
struct BatchArgument {
  const char* name;
  std::size_t count;
  bool batched;
};
std::size_t batchSize(std::initializer_list<BatchArgument> arguments) {
  const BatchArgument* first = nullptr;
  for (const BatchArgument& a : arguments) {
    if (!a.batched) continue;
    if (first == nullptr) {
      first = &a;
    } else if (a.count != first->count) {
      throw BadInput(std::string(first->name) + " has " + std::to_string(first->count) +
                     " rows but " + a.name + " has " + std::to_string(a.count) +
                     "; batched arguments must have the same length N");
    }
  }
  return first == nullptr ? 1 : first->count;
}

bool anyBatched(std::initializer_list<bool> flags) {
  return std::any_of(flags.begin(), flags.end(), [](bool b) { return b; });
}

DoubleArray sclerpArrays(py::handle a, py::handle b, py::handle t, bool shortest_path) {
  const Rows p = asRows(a, 8, "a");
  const Rows q = asRows(b, 8, "b");
  const Values s = asValues(t, "t");
  const std::size_t n =
      batchSize({{"a", p.count, p.batched}, {"b", q.count, q.batched}, {"t", s.count, s.batched}});
  DoubleArray out = newRows(n, 8, anyBatched({p.batched, q.batched, s.batched}));
  double* result = out.mutable_data();
  if (!p.batched && !q.batched) {
    checkUnitPoses(p, "a");
    checkUnitPoses(q, "b");
    checkFinite(s, "t");
    // One curve sampled at many t: the relative logarithm once, then per t exactly what
    // sclerp() computes, P · exp(t log(P* Q)) with |t A| = |t| |A| (screw.hpp's pow()).
    const DualQuaterniond start = poseOf(p, 0);
    const DualQuaterniond end0 = poseOf(q, 0);
    const DualQuaterniond end =
        shortest_path && start.primal().dot(end0.primal()) < 0 ? -end0 : end0;
    double half_angle = 0;
    const DualVector<double> log = detail::logAndHalfAngle(start.conjugated() * end, half_angle);
    forEachChunk(n, [&](std::size_t begin, std::size_t stop) {
      for (std::size_t i = begin; i < stop; ++i) {
        const double ti = s.data[s.batched ? i : 0];
        storePose(result, i, start * detail::expWithHalfAngle(log * ti, std::abs(ti) * half_angle));
      }
    });
    return out;
  }
  // The inputs are checked inside the loop (one pass over memory, on both threads); a chunk
  // that meets a bad row stops, and the checks then run in order for the message.
  std::atomic<bool> bad{false};
  forEachChunk(n, [&](std::size_t begin, std::size_t stop) {
    for (std::size_t i = begin; i < stop; ++i) {
      const std::size_t pa = p.batched ? i : 0, qb = q.batched ? i : 0;
      const double ti = s.data[s.batched ? i : 0];
      if (!isUsablePose(p, pa) || !isUsablePose(q, qb) || !std::isfinite(ti)) {
        bad = true;
        return;
      }
      const DualQuaterniond pi = poseOf(p, pa);
      const DualQuaterniond qi = poseOf(q, qb);
      storePose(result, i, shortest_path ? sclerpShortestPath(pi, qi, ti) : sclerp(pi, qi, ti));
    }
  });
  if (bad) {
    checkUnitPoses(p, "a");
    checkUnitPoses(q, "b");
    checkFinite(s, "t");
  }
  return out;
}

/// Raises when a row of `rotations` is no unit quaternion within kPoseUnitTolerance.
void checkUnitQuaternions(const Rows& rotations, const std::string& name) {
  for (std::size_t i = 0; i < rotations.count; ++i) {
    const double* c = rotations.row(i);
    const double n2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3];
    if (std::isfinite(n2) && std::abs(n2 - 1) <= kPoseUnitTolerance) continue;
    const std::string where = rotations.batched ? name + "[" + std::to_string(i) + "]" : name;
    throw BadInput(where + ": not a unit quaternion (|q|² = " + std::to_string(n2) +
                   "); dqanim.normalize() gives the nearest unit one");
  }
}

DoubleArray slerpArrays(py::handle a, py::handle b, py::handle t, bool shortest_path) {
  const Rows p = asRows(a, 4, "qa");
  const Rows q = asRows(b, 4, "qb");
  const Values s = asValues(t, "t");
  const std::size_t n = batchSize(
      {{"qa", p.count, p.batched}, {"qb", q.count, q.batched}, {"t", s.count, s.batched}});
  checkUnitQuaternions(p, "qa");
  checkUnitQuaternions(q, "qb");
  checkFinite(s, "t");
  DoubleArray out = newRows(n, 4, anyBatched({p.batched, q.batched, s.batched}));
  double* result = out.mutable_data();
  forEachChunk(n, [&](std::size_t begin, std::size_t stop) {
    for (std::size_t i = begin; i < stop; ++i) {
      const double* pc = p.row(p.batched ? i : 0);
      const double* qc = q.row(q.batched ? i : 0);
      const Quaterniond pi(pc[0], pc[1], pc[2], pc[3]);
      const Quaterniond qi(qc[0], qc[1], qc[2], qc[3]);
      const double ti = s.data[s.batched ? i : 0];
      const Quaterniond r = shortest_path ? slerpShortestPath(pi, qi, ti) : slerp(pi, qi, ti);
      const auto c = r.coefficients();
      for (int k = 0; k < 4; ++k) result[i * 4 + k] = c[k];
    }
  });
  return out;
}

DoubleArray normalizeArrays(py::handle poses) {
  const Rows p = asRows(poses, 8, "poses");
  for (std::size_t i = 0; i < p.count; ++i) {
    const double* c = p.row(i);
    const double n2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3];
    if (!(n2 > 0) || !std::isfinite(n2) || !poseOf(p, i).coefficients().allFinite()) {
      throw BadInput((p.batched ? "poses[" + std::to_string(i) + "]" : std::string("poses")) +
                     ": the primal part is zero or not finite; no pose is near it");
    }
  }
  DoubleArray out = newRows(p.count, 8, p.batched);
  double* result = out.mutable_data();
  forEachChunk(p.count, [&](std::size_t begin, std::size_t stop) {
    for (std::size_t i = begin; i < stop; ++i) storePose(result, i, poseOf(p, i).normalized());
  });
  return out;
}

}  // namespace

void bindInterpolation(py::module_& m) {
  m.def(
      "sclerp", &sclerpArrays, py::arg("a"), py::arg("b"), py::arg("t"),
      py::arg("shortest_path") = false,
      R"(ScLerp(A, B; t) = A (A* B)^t, the screw motion from pose A to pose B (thesis Trditev 5.35).

The body turns about one fixed axis and slides along it, angle and slide both linear in t:
t = 0 gives A, t = 1 gives B, other t extrapolate along the same screw.

a, b: poses [w, x, y, z, dw, dx, dy, dz], shape (8,) or (N, 8); unit dual quaternions
    Q = R + ε/2·T·R (within 1e-6; dqanim.normalize() makes poses unit).
t: a number or shape (N,).
shortest_path: replace B by -B (the same pose) where <A1, B1> < 0, so that the relative rotation
    is at most π; False follows the coefficients as given, like the C++ dqanim::sclerp().
Returns float64 of shape (8,), or (N, 8) when any argument has N rows. A pure translation is
exactly the straight line; nearly equal poses keep full accuracy (series for sinc).)");
  m.def("slerp", &slerpArrays, py::arg("qa"), py::arg("qb"), py::arg("t"),
        py::arg("shortest_path") = false,
        R"(Slerp(qa, qb; t) = qa (qa* qb)^t, the great-circle arc between unit quaternions.

qa, qb: rotations [w, x, y, z] (scalar first, Hamilton product), shape (4,) or (N, 4), unit
    within 1e-6. t: a number or shape (N,). shortest_path: use -qb where <qa, qb> < 0 (at most
    a half-turn); False follows the coefficients as given (thesis §5.2).
Returns float64 of shape (4,) or (N, 4); constant angular speed, exact at antipodal keys.)");
  m.def("normalize", &normalizeArrays, py::arg("poses"),
        R"(The nearest unit dual quaternions: Q divided by its dual norm |Q1| + ε<Q1, Q2>/|Q1|.

The result has |Q1| = 1 and satisfies the Study condition <Q1, Q2> = 0 to rounding (a plain
division by |Q1| would leave a pose that shears points). poses: shape (8,) or (N, 8).)");
}

}  // namespace dqanim::python
