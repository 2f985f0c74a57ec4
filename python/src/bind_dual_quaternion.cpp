// dqanim.DualQuaternion: one dual quaternion Q = Q1 + εQ2 as a Python value.
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "arrays.hpp"
#include "bindings.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/homogeneous_matrix.hpp"
#include "dqanim/kinematics/screw.hpp"
#include "errors.hpp"

namespace dqanim::python {
namespace {

using DQ = DualQuaterniond;

DQ fromCoefficients(py::handle coefficients) {
  const Rows rows = asRows(coefficients, 8, "coefficients");
  if (rows.batched) {
    throw BadInput("coefficients: expected shape (8,), got " + shapeText(rows.array) +
                   " (one DualQuaternion holds one pose; arrays of poses go to the functions)");
  }
  return poseOf(rows, 0);
}

/// A unit quaternion from [w, x, y, z] or a 3×3 rotation matrix.
Quaterniond rotationOf(py::handle rotation) {
  DoubleArray r = asDoubles(rotation, "rotation");
  if (r.ndim() == 2 && r.shape(0) == 3 && r.shape(1) == 3) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = r.at(i, j);
    if (!m.allFinite() || !isRotationMatrix(m, 1e-6)) {
      throw BadInput("rotation: not a rotation matrix (RᵀR = I and det R = 1 within 1e-6)");
    }
    return Quaterniond::fromRotationMatrix(m);
  }
  if (r.ndim() != 1 || r.shape(0) != 4) {
    throw BadInput(
        "rotation: expected a quaternion [w, x, y, z] of shape (4,) or a rotation "
        "matrix of shape (3, 3), got " +
        shapeText(r));
  }
  const Quaterniond q(r.at(0), r.at(1), r.at(2), r.at(3));
  if (!q.coefficients().allFinite() || std::abs(q.squaredNorm() - 1) > kPoseUnitTolerance) {
    throw BadInput("rotation: not a unit quaternion (|q|² = " + std::to_string(q.squaredNorm()) +
                   ")");
  }
  return q;
}

Eigen::Vector3d vector3Of(py::handle value, const std::string& name) {
  DoubleArray v = asDoubles(value, name);
  if (v.ndim() != 1 || v.shape(0) != 3) {
    throw BadInput(name + ": expected shape (3,), got " + shapeText(v));
  }
  const Eigen::Vector3d x(v.at(0), v.at(1), v.at(2));
  if (!x.allFinite()) throw BadInput(name + ": a number that is not finite");
  return x;
}

DQ fromMatrix(py::handle matrix) {
  DoubleArray a = asMatrix(matrix, 4, 4, "matrix");
  Eigen::Matrix4d m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m(i, j) = a.at(i, j);
  if (!m.allFinite()) throw BadInput("matrix: a number that is not finite");
  if (!isRotationMatrix(m.topLeftCorner<3, 3>(), 1e-6)) {
    throw BadInput(
        "matrix: the upper-left 3×3 block is not a rotation (RᵀR = I and det R = 1 "
        "within 1e-6)");
  }
  if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw BadInput("matrix: the last row is not [0, 0, 0, 1] (a rigid transform [R t; 0 1])");
  }
  return fromGraphicsMatrix(m);
}

/// Raises unless `q` is a unit dual quaternion (within kPoseUnitTolerance): what log, pow, the
/// matrix and the translation need.
void requireUnit(const DQ& q, const char* what) {
  if (q.coefficients().allFinite() && q.isUnitRelative(kPoseUnitTolerance)) return;
  throw BadInput(std::string(what) + " needs a unit dual quaternion; this one has |Q1|² = " +
                 std::to_string(q.squaredNorm().real) + " and Study residual " +
                 std::to_string(q.studyResidual()) + " (normalized() gives the nearest unit one)");
}

void requirePrimal(const DQ& q, const char* what) {
  if (q.primal().squaredNorm() > 0) return;
  throw BadInput(std::string(what) + ": the primal part is zero");
}

DoubleArray matrixArray(const Eigen::Matrix4d& m) {
  DoubleArray out({4, 4});
  auto view = out.mutable_unchecked<2>();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) view(i, j) = m(i, j);
  return out;
}

DoubleArray vectorArray(const Eigen::VectorXd& v) {
  DoubleArray out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out.mutable_data()[i] = v[i];
  return out;
}

/// Points (3,) or (N, 3) mapped by v ↦ R v + t, the vector part of Q (1 + εv) Q̄.
DoubleArray transformPoints(const DQ& q, py::handle points) {
  requireUnit(q, "transform()");
  const Rows p = asRows(points, 3, "points");
  DoubleArray out = newRows(p.count, 3, p.batched);
  double* result = out.mutable_data();
  for (std::size_t i = 0; i < p.count; ++i) {
    const double* c = p.row(i);
    const Eigen::Vector3d v = q.transformPoint(Eigen::Vector3d(c[0], c[1], c[2]));
    for (int k = 0; k < 3; ++k) result[i * 3 + k] = v[k];
  }
  return out;
}

std::string reprOf(const DQ& q) {
  std::string text = "DualQuaternion([";
  const auto c = q.coefficients();
  for (int i = 0; i < 8; ++i) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", c[i]);
    if (i > 0) text += ", ";
    text += buffer;
  }
  return text + "])";
}

py::dict screwDict(const DQ& q) {
  requireUnit(q, "screw()");
  const Screw<double> s = toScrew(q);
  py::dict d;
  d["direction"] = vectorArray(s.direction);
  d["moment"] = vectorArray(s.moment);
  d["point"] = vectorArray(s.pointOnAxis());
  d["angle"] = s.angle;
  d["slide"] = s.slide;
  return d;
}

/// The constructors and factories: coefficients, rotation and translation, matrix, exp.
void defineConstruction(py::class_<DQ>& cls) {
  cls.def(py::init([](py::handle c) { return fromCoefficients(c); }), py::arg("coefficients"),
          "From 8 numbers [w, x, y, z, dw, dx, dy, dz].")
      .def(py::init<>(), "The identity 1 + ε0.")
      .def_static("identity", &DQ::identity, "The identity 1 + ε0.")
      .def_static(
          "from_rotation_translation",
          [](py::handle rotation, py::handle translation) {
            return DQ::fromRotationTranslation(rotationOf(rotation),
                                               vector3Of(translation, "translation"));
          },
          py::arg("rotation"), py::arg("translation"),
          "v ↦ R v + t (rotate, then translate): R + ε/2·T·R (eq. 3). rotation: a unit "
          "quaternion [w, x, y, z] or a 3×3 rotation matrix; translation: 3 numbers.")
      .def_static(
          "from_translation",
          [](py::handle t) { return DQ::fromTranslation(vector3Of(t, "translation")); },
          py::arg("translation"), "The pure translation 1 + ε/2·T.")
      .def_static("from_matrix", &fromMatrix, py::arg("matrix"),
                  "From a 4×4 rigid transform [R t; 0 1] (translation in the last column, acting "
                  "on column vectors). Half-turns included (largest-pivot method).")
      .def_static(
          "exp",
          [](py::handle v) {
            const Rows r = asRows(v, 6, "log");
            if (r.batched) throw BadInput("log: expected shape (6,), got " + shapeText(r.array));
            const double* c = r.row(0);
            return exp(DualVector<double>{{c[0], c[1], c[2]}, {c[3], c[4], c[5]}});
          },
          py::arg("log"),
          "exp(A + εB) for the dual vector [Ax, Ay, Az, Bx, By, Bz]: the unit dual "
          "quaternion of the screw with θ/2 = |A| (thesis Trditev 5.32). Inverse of log().");
}

/// The parts, the conversions and the operations of the thesis: conjugates, inverse, log, powers,
/// the point map.
void defineAlgebra(py::class_<DQ>& cls) {
  cls.def_property_readonly(
         "coefficients", [](const DQ& q) { return poseArray(q); },
         "[w, x, y, z, dw, dx, dy, dz] as a new (8,) array.")
      .def_property_readonly(
          "primal", [](const DQ& q) { return vectorArray(q.primal().coefficients()); },
          "Q1 = [w, x, y, z].")
      .def_property_readonly(
          "dual", [](const DQ& q) { return vectorArray(q.dual().coefficients()); },
          "Q2 = [dw, dx, dy, dz].")
      .def_property_readonly(
          "rotation", [](const DQ& q) { return vectorArray(q.rotation().coefficients()); },
          "The rotation R = Q1 of a unit dual quaternion, [w, x, y, z].")
      .def_property_readonly(
          "translation",
          [](const DQ& q) {
            requireUnit(q, "translation");
            return vectorArray(q.translation());
          },
          "t from T = 2 Q2 Q1* (thesis §4.3) of a unit dual quaternion.")
      .def(
          "matrix",
          [](const DQ& q) {
            requireUnit(q, "matrix()");
            return matrixArray(toGraphicsMatrix(q));
          },
          "The 4×4 rigid transform [R t; 0 1] of a unit dual quaternion.")
      .def("conjugated", &DQ::conjugated,
           "Type I conjugate Q* = Q1* + εQ2* (Def. 4.2): (QP)* = P*Q*; QQ* is the norm.")
      .def("fully_conjugated", &DQ::fullyConjugated,
           "Type II conjugate Q̄ = Q1* − εQ2* (Def. 4.3): the one of the point map Q(1 + εv)Q̄.")
      .def(
          "inverted",
          [](const DQ& q) {
            requirePrimal(q, "inverted()");
            return q.inverted();
          },
          "Q⁻¹ = Q1⁻¹ − ε Q1⁻¹ Q2 Q1⁻¹ (Trditev 4.5); for unit Q equal to conjugated().")
      .def(
          "normalized",
          [](const DQ& q) {
            requirePrimal(q, "normalized()");
            if (!q.coefficients().allFinite())
              throw BadInput("normalized(): a number that is not finite");
            return q.normalized();
          },
          "The nearest unit dual quaternion: Q divided by its dual norm (the Study condition "
          "holds to rounding).")
      .def(
          "log",
          [](const DQ& q) {
            requireUnit(q, "log()");
            const DualVector<double> l = log(q);
            Eigen::VectorXd v(6);
            v << l.primal, l.dual;
            return vectorArray(v);
          },
          "log Q = (θ̂/2)Û = A + εB of a unit dual quaternion as [Ax, Ay, Az, Bx, By, Bz] "
          "(thesis Trditev 5.32): A = (θ/2) u, B = (d/2) u + (θ/2) m.")
      .def(
          "__pow__",
          [](const DQ& q, double t) {
            requireUnit(q, "Q ** t");
            if (!std::isfinite(t)) throw BadInput("Q ** t: t is not finite");
            return pow(q, t);
          },
          "Q^t = exp(t log Q): the same screw, t times the angle and the slide (Trditev 5.35).")
      .def("screw", &screwDict,
           "The screw of a unit dual quaternion: direction u, moment m, point (u × m, the axis' "
           "point nearest the origin), angle θ ∈ [0, 2π] and slide d (Chasles, Trditev 5.32).")
      .def("transform", &transformPoints, py::arg("points"),
           "Points of shape (3,) or (N, 3) mapped by v ↦ R v + t, the vector part of "
           "Q(1 + εv)Q̄ (Example 4.7).")
      .def(
          "is_unit", [](const DQ& q, double tolerance) { return q.isUnitRelative(tolerance); },
          py::arg("tolerance") = 1e-9,
          "Whether |Q1|² − 1 and the Study residual 2⟨Q1, Q2⟩ (relative to max(1, |Q2|)) are "
          "within tolerance.")
      .def(
          "is_same_pose", [](const DQ& q, const DQ& o, double tol) { return q.isSamePose(o, tol); },
          py::arg("other"), py::arg("tolerance") = 1e-9,
          "Whether Q and other are the same rigid transform: Q ≈ other or Q ≈ −other.");
}

/// Python's operators, sequence, repr, numpy and pickle protocols.
void defineProtocols(py::class_<DQ>& cls) {
  cls.def(py::self * py::self)
      .def(py::self * double())
      .def(double() * py::self)
      .def(py::self + py::self)
      .def(py::self - py::self)
      .def(-py::self)
      .def(py::self == py::self)
      .def("__truediv__", [](const DQ& q, double s) { return q / s; })
      // A sequence of its 8 numbers, so that numpy makes an (N, 8) array of a list of them.
      .def("__len__", [](const DQ&) { return 8; })
      .def("__getitem__",
           [](const DQ& q, int i) {
             if (i < -8 || i >= 8) throw py::index_error("DualQuaternion index out of range");
             return q.coefficients()[i < 0 ? i + 8 : i];
           })
      .def("__repr__", &reprOf)
      .def(
          "__array__",
          [](const DQ& q, py::object dtype, py::object /*copy*/) {
            py::array a = poseArray(q);
            return dtype.is_none() ? a : py::array(a.attr("astype")(dtype));
          },
          py::arg("dtype") = py::none(), py::arg("copy") = py::none())
      .def(py::pickle([](const DQ& q) { return py::make_tuple(poseArray(q)); },
                      [](py::tuple state) { return fromCoefficients(state[0]); }));
}
}  // namespace

void bindDualQuaternion(py::module_& m) {
  py::class_<DQ> cls(m, "DualQuaternion",
                     R"(A dual quaternion Q = Q1 + εQ2 (thesis §4), a rigid transform when unit.

Conventions (as everywhere in dqanim, docs/conventions.md): 8 numbers [w, x, y, z, dw, dx, dy, dz],
primal part first, scalar first; the Hamilton product; the transform v ↦ R v + t is
Q = R + ε/2·T·R with T = (0, t) (eq. 3), points map by Q(1 + εv)Q̄, and applying A then B is B * A.

    >>> q = dqanim.DualQuaternion.from_rotation_translation([0, 0, 0, 1], [1, 2, 3])
    >>> q.transform([1, 0, 0])           # a half-turn about z, then the translation
    array([0., 2., 3.])
    >>> np.asarray(q)                      # the 8 numbers)");
  defineConstruction(cls);
  defineAlgebra(cls);
  defineProtocols(cls);
}

}  // namespace dqanim::python
