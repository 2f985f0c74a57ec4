// The resource policy of the Python session (see session_policy.hpp).
#include "session_policy.hpp"

#include <mutex>
#include <optional>

#include "errors.hpp"

namespace dqanim::python {

const policy::Policy& sessionPolicy() {
  static std::mutex mutex;
  static std::optional<policy::Policy> loaded;
  std::lock_guard lock(mutex);
  if (!loaded) {
    Result<policy::Policy> policy = policy::loadPolicy(policy::processEnvironment());
    if (!policy) throw BadInput(policy.error().message);
    loaded = std::move(*policy);
  }
  return *loaded;
}

}  // namespace dqanim::python
