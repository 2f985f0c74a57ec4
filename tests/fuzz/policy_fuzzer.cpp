// libFuzzer harness for the resource policy file (policy/policy.hpp): any text must be read as a
// policy or refused with a message of one line that starts with the file name and is short
// (values are described in a bounded way: 10^5 nested arrays once overflowed the stack), never
// crash, abort or hang; a policy read keeps every limit within 0 … 2^63. Built by the `fuzz`
// preset (clang); tools/fuzz.sh runs it with the seeds tests/fuzz/seeds/policy.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "dqanim/policy/policy.hpp"
#include "fuzz_scratch.hpp"

namespace {

/// A refusal names the file, a key cut at 40 bytes, a value of at most about 120 bytes and the
/// limit's hint: a few hundred bytes, never the input itself.
constexpr std::size_t kMaxMessageBytes = 1024;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto policy = dqanim::policy::parsePolicyFile(text, "fuzz.json");
  if (!policy.ok()) {
    const std::string& message = policy.error().message;
    if (message.rfind("fuzz.json: ", 0) != 0 || !dqanim::fuzz::isOneCleanLine(message)) {
      std::abort();
    }
    // nlohmann's syntax errors quote a little of the text ("last read: …"); anything else is
    // bounded as above.
    if (message.find("not valid JSON") == std::string::npos && message.size() > kMaxMessageBytes) {
      std::abort();
    }
    return 0;
  }
  for (const dqanim::policy::LimitInfo& info : dqanim::policy::kLimits) {
    if (policy->get(info.limit) > (std::uint64_t{1} << 63)) std::abort();
  }
  return 0;
}
