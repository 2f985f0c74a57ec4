#pragma once
/// \file
/// The renderer's GLSL 3.30 core shaders (internal to the renderer) and a helper that compiles and
/// links a program, returning the driver's log on failure.
///
/// - mesh: Blinn–Phong with up to kMaxLights directional lights plus ambient, lit in linear RGB
///   (sRGB colours decoded with γ = 2.2 and encoded back, the encoding by a fitted approximation
///   within 0.11/255), two-sided normals, per-vertex colour
///   times the instance colour, opacity as alpha.
/// - line: constant-pixel-width segments (polylines, grids and the outlines, whose edges the
///   renderer selects on the CPU: creases, boundaries and silhouettes) as screen-aligned quads with
///   square caps, one instance per segment, clipped against the near plane.

#include <string>

#include "dqanim/common/result.hpp"
#include "gl_context.hpp"
#include "shader_limits.hpp"

namespace dqanim::shaders {

extern const char* const kMeshVertex;
/// Shininess below this uses the exact pow() for the specular term (see meshFragmentSource()).
inline constexpr float kMinFastShininess = 4.0f;

/// The mesh fragment shader for `light_count` (0 … kMaxLights) lights, with the exact specular
/// pow() (`exact_specular`, for shininess below kMinFastShininess) or its fast approximation.
std::string meshFragmentSource(int light_count, bool exact_specular);
extern const char* const kLineVertex;
extern const char* const kFlatFragment;

/// Compiles the two stages and links them; `name` labels errors ("mesh shader: 0:12(3): error …").
Result<GLuint> buildProgram(const GladGLContext& gl, const char* name, const char* vertex,
                            const char* fragment);

}  // namespace dqanim::shaders
