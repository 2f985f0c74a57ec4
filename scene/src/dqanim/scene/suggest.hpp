#pragma once
/// \file
/// "Did you mean …?" for misspelt keys and names, under the scene module's names: the functions
/// are common's (dqanim/common/suggest.hpp), shared with the resource policy.

#include "dqanim/common/suggest.hpp"

namespace dqanim::scene {

using dqanim::closestMatch;
using dqanim::editDistance;

}  // namespace dqanim::scene
