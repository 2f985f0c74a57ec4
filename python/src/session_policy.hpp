#pragma once
/// \file
/// The resource policy of the Python session: read from the environment (DQANIM_POLICY=FILE,
/// DQANIM_LIMIT_<NAME>=N, docs/robustness.md) on first use, as `dqanim` reads it per process.

#include "dqanim/policy/policy.hpp"

namespace dqanim::python {

/// The policy; a dqanim.Error with policy::loadPolicy()'s message when the environment names a
/// bad one (asked again on the next call, so that fixing the environment helps).
const policy::Policy& sessionPolicy();

}  // namespace dqanim::python
