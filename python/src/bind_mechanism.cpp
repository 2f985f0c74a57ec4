// dqanim.factor and dqanim.design: the jobs of `dqanim factor` and `dqanim design`, their JSON
// output as text (python/dqanim/_mechanism.py turns documents into input and output into dicts).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "dqanim/mechanism/design_report.hpp"
#include "dqanim/mechanism/factor_input.hpp"
#include "dqanim/mechanism/factor_report.hpp"
#include "errors.hpp"
#include "session_policy.hpp"

namespace dqanim::python {
namespace {

std::string factorJson(const std::string& document, const std::string& name,
                       const std::optional<std::vector<int>>& order,
                       const std::optional<long long>& limit, bool exact) {
  const policy::Policy& policy = sessionPolicy();
  mechanism::FactorOptions options;
  if (order) options.order = *order;
  if (limit) {
    if (*limit < 1)
      throw BadInput("limit: expected a positive number, got " + std::to_string(*limit));
    options.limit = static_cast<std::size_t>(*limit);
  }
  options.exact = exact;
  py::gil_scoped_release release;
  const mechanism::FactorInput input =
      unwrapInput(mechanism::parseFactorInput(document, name, policy));
  mechanism::FactorOutcome outcome = mechanism::factorMotionPolynomial(input, options, policy);
  if (!outcome.report) {
    if (outcome.not_generic) throw NotGeneric(outcome.report.error().message);
    raise(outcome.report.error());
  }
  return mechanism::formatFactorJson(*outcome.report);
}

std::string designJson(const std::string& document, const std::string& name, bool exact) {
  const policy::Policy& policy = sessionPolicy();
  py::gil_scoped_release release;
  const mechanism::DesignInput input =
      unwrapInput(mechanism::parseDesignInput(document, name, policy));
  return mechanism::formatDesignJson(unwrap(mechanism::designMotion(input, {.exact = exact})));
}

}  // namespace

void bindMechanism(py::module_& m) {
  m.def("_factor_json", &factorJson, py::arg("document"), py::arg("name"), py::arg("order"),
        py::arg("limit"), py::arg("exact"),
        "`dqanim factor --format json` of a factor input document (JSON text).");
  m.def("_design_json", &designJson, py::arg("document"), py::arg("name"), py::arg("exact"),
        "`dqanim design --format json` of a design input document (JSON text).");
}

}  // namespace dqanim::python
