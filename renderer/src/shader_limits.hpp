#pragma once
/// \file
/// The mesh shader's fixed sizes, apart from shaders.hpp so that GL-free code (frame_plan.hpp)
/// can size its uniform data without the GL headers.

namespace dqanim::shaders {

/// The most directional lights the mesh shader takes; a frame's further lights are ignored.
inline constexpr int kMaxLights = 4;

}  // namespace dqanim::shaders
