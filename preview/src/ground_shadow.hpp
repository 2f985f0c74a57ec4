#pragma once
/// \file
/// A body's contact shadow on the ground plane (scene key `"ground_shadow"`): the body's mesh
/// squashed straight down onto the plane z = ground_z and drawn unlit in the background darkened
/// by kShadowDarkening. Straight down, so the shadow lies under the body whatever the lights
/// are and a body that touches the ground touches its shadow. Opaque and of one colour, so where
/// shadows overlap (a strobe's poses, two bodies) they merge instead of darkening each other,
/// and just below the ground grid, so the grid's lines stay drawn over it.

#include <glm/vec3.hpp>

#include "dqanim/renderer/draw_list.hpp"

namespace dqanim::preview {

/// How much of a shadow's height survives the projection. Not zero: the renderer maps normals by
/// the inverse transpose of the mesh's transform, which must stay invertible (an unlit draw does
/// not use them).
inline constexpr float kShadowFlattening = 1e-4f;

/// The share of the background's brightness a shadow takes away (sRGB components).
inline constexpr float kShadowDarkening = 0.3f;

/// The shadow of `body` on the plane z = ground_z, `drop` scene units (> 0) below it, over a
/// background of sRGB colour `background`.
renderer::MeshInstance groundShadow(const renderer::MeshInstance& body, float ground_z, float drop,
                                    const glm::vec3& background);

}  // namespace dqanim::preview
