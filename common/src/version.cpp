// The version of the build (see version.hpp); DQANIM_VERSION comes from CMake's project().
#include "dqanim/common/version.hpp"

namespace dqanim {

const char* version() { return DQANIM_VERSION; }

}  // namespace dqanim
