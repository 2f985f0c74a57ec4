#pragma once
/// \file
/// The text of an errno value ("No such file or directory"), for messages.
#include <cstring>
#include <string>

namespace dqanim {

inline std::string errnoText(int error_number) { return std::strerror(error_number); }

}  // namespace dqanim
