#pragma once
/// \file
/// What one frame of a scene will hold, judged by the resource policy before anything is drawn
/// (docs/robustness.md, "Resource policy"): the pixels it draws, its mesh draws and its trail
/// points.

#include <cstdint>
#include <optional>

#include "dqanim/common/result.hpp"
#include "dqanim/policy/policy.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::preview {

/// The mesh draws of one frame: Σ over the bodies of 1 + ghosts, or bodies × `strobe_count` for
/// a strobe still (which draws no ghosts). Saturates.
std::uint64_t meshDraws(const scene::Scene& scene, std::optional<int> strobe_count = {});
/// The trail points of one frame: kTrailSamples + 2 (the travelled and the coming part meet at
/// the current point) per body with a trail.
std::uint64_t trailPoints(const scene::Scene& scene);

/// Checks the scene's output (width × height × samples, `image_pixels`), meshDraws()
/// (`draws_per_frame`) and trailPoints() (`trail_points`) against `policy`. Errors (kind
/// kBadInput) start with the pointer of what is too large, for the caller to prefix with the
/// scene file: "/output: 16384×4096 at 16 samples is …", "/bodies: 10000 bodies × 1000 poses is …".
Result<void> checkFrameBudget(const scene::Scene& scene, const policy::Policy& policy,
                              std::optional<int> strobe_count = {});

}  // namespace dqanim::preview
