#pragma once
// A public header that includes an internal one (check_installed_headers.py names it).

#include "dqanim/image/detail.hpp"
