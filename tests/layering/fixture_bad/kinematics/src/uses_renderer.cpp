// Layering fixture: the kinematics may not include the renderer, nor use GL.
#include "dqanim/kinematics/quaternion.hpp"
#include "dqanim/renderer/draw_list.hpp"
#include <glm/vec3.hpp>
