// libFuzzer harness for the polynomial input of `dqanim factor`: parsing and the job
// (dqanim/mechanism: the analysis and a bounded factorization) must accept or refuse any byte
// string with a message, never crash, abort or hang, and what they report must be finite where
// documented. Built by the
// `fuzz` preset; tools/fuzz.sh seeds it with tests/polynomial/data and tests/bad_inputs/factor.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "dqanim/mechanism/factor_report.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const dqanim::Result<dqanim::mechanism::FactorInput> input =
      dqanim::mechanism::parseFactorInput(text, "fuzz.json");
  if (!input.ok()) {
    // "fuzz.json: /pointer: …" or "fuzz.json:LINE:COL: syntax error: …".
    if (input.error().message.rfind("fuzz.json:", 0) != 0) std::abort();
    return 0;
  }
  const dqanim::mechanism::FactorOutcome outcome =
      dqanim::mechanism::factorMotionPolynomial(*input, {.limit = 4});
  const dqanim::Result<dqanim::mechanism::FactorReport>& report = outcome.report;
  if (!report.ok()) {
    // An analysis that cannot be factored names the input and says why.
    if (report.error().message.rfind("fuzz.json: ", 0) != 0) std::abort();
    return 0;
  }
  for (const auto& f : report->factorizations) {
    if (f.factors.size() != static_cast<std::size_t>(report->analysis.degree())) std::abort();
    // A factorization is reported with its backward error; NaN there would be garbage printed
    // silently.
    if (std::isnan(f.backward_error)) std::abort();
  }
  if (dqanim::mechanism::formatFactorJson(*report).empty()) std::abort();
  if (dqanim::mechanism::formatFactorText(*report).empty()) std::abort();
  return 0;
}
