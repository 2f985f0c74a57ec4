// Layering fixture: the renderer may not include the scene module.
#pragma once
#include "dqanim/image/image.hpp"
#include "dqanim/scene/scene_file.hpp"
