#pragma once
/// \file
/// The parts of the extension module dqanim._core, each defined in its own bind_*.cpp.

#include <pybind11/pybind11.h>

namespace dqanim::python {

namespace py = pybind11;

void bindDualQuaternion(py::module_& m);
void bindInterpolation(py::module_& m);
void bindMotions(py::module_& m);
void bindMechanism(py::module_& m);
void bindImages(py::module_& m);
void bindScene(py::module_& m);
void bindRenderCheck(py::module_& m);

}  // namespace dqanim::python
