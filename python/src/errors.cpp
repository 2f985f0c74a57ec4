// dqanim's errors as Python exceptions (see errors.hpp).
#include "errors.hpp"

namespace dqanim::python {

namespace py = pybind11;

void bindErrors(py::module_& module) {
  static py::exception<BadInput> bad_input(module, "Error", PyExc_ValueError);
  static py::exception<NotGeneric> not_generic(module, "NotGenericError", bad_input.ptr());
  static py::exception<Failure> failure(module, "RenderError", PyExc_RuntimeError);
  bad_input.attr("__doc__") =
      "Bad input: a scene, document, image or argument that cannot be used. The message is the "
      "command line's (file, JSON pointer, did-you-mean); a ValueError.";
  not_generic.attr("__doc__") =
      "A motion polynomial that is not generic: it has no factorization into rotations, or "
      "infinitely many (`dqanim factor` exits 3 for it). A dqanim.Error.";
  failure.attr("__doc__") =
      "A failure while running: no GL context, a draw that failed, a file that cannot be "
      "written (a full disk). A RuntimeError.";
  // The most derived type first: a NotGeneric is reported as itself, not as its base.
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const NotGeneric& e) {
      not_generic(e.what());
    } catch (const BadInput& e) {
      bad_input(e.what());
    } catch (const Failure& e) {
      failure(e.what());
    }
  });
}

void raise(const Error& error) {
  if (error.kind == ErrorKind::kBadInput) throw BadInput(error.message);
  throw Failure(error.message);
}

}  // namespace dqanim::python
