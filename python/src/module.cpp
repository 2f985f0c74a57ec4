// dqanim._core, the extension module behind the `dqanim` package (python/dqanim/__init__.py
// re-exports it with the parts written in Python).
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "dqanim/common/version.hpp"
#include "errors.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "dqanim's C++ library: kinematics, motion polynomials, scenes and the renderer.";
  m.attr("__version__") = dqanim::version();
  dqanim::python::bindErrors(m);
  dqanim::python::bindDualQuaternion(m);
  dqanim::python::bindInterpolation(m);
  dqanim::python::bindMotions(m);
  dqanim::python::bindMechanism(m);
  dqanim::python::bindImages(m);
  dqanim::python::bindScene(m);
  dqanim::python::bindRenderCheck(m);
}
