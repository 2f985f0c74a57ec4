// libFuzzer harness for the polynomial input of `dqanim factor`: parsing (factor_io), the
// analysis and a bounded factorization must accept or refuse any byte string with a message,
// never crash, abort or hang, and what they report must be finite where documented. Built by the
// `fuzz` preset; tools/fuzz.sh seeds it with tests/polynomial/data and tests/bad_inputs/factor.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli/factor_io.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const dqanim::Result<dqanim::cli::FactorInput> input =
      dqanim::cli::parseFactorInput(text, "fuzz.json");
  if (!input.ok()) {
    // "fuzz.json: /pointer: …" or "fuzz.json:LINE:COL: syntax error: …".
    if (input.error().message.rfind("fuzz.json:", 0) != 0) std::abort();
    return 0;
  }
  const dqanim::MotionPolynomialAnalysis<double> analysis =
      dqanim::analyzeMotionPolynomial(input->polynomial);
  if (analysis.status != dqanim::MotionPolynomialStatus::kFactorizable) {
    if (analysis.reason.empty()) std::abort();
    return 0;
  }
  dqanim::cli::FactorReport report;
  report.analysis = &analysis;
  report.ordering_count = analysis.orderingCount();
  report.factorizations = dqanim::factorizeAll(analysis, 4);
  for (const auto& f : report.factorizations) {
    if (f.factors.size() != static_cast<std::size_t>(analysis.degree())) std::abort();
    // A factorization is reported with its backward error; NaN there would be garbage printed
    // silently.
    if (std::isnan(f.backward_error)) std::abort();
  }
  if (dqanim::cli::formatFactorJson(report).empty()) std::abort();
  if (dqanim::cli::formatFactorText(report).empty()) std::abort();
  return 0;
}
