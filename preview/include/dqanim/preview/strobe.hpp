#pragma once
/// \file
/// The strobe still of a scene (SceneView::strobe()) rendered once: what `dqanim strobe` writes.
///
/// Example:
///
///     auto still = preview::renderStrobe(scene, motion, 7);  // 7 evenly spaced poses of each body
///     if (still) image::writePng("helix.png", *still);

#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/policy/policy.hpp"
#include "dqanim/renderer/gl_backend.hpp"
#include "dqanim/renderer/mesh_loader.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_motion.hpp"

namespace dqanim::preview {

/// One still of `scene` moving by `motion` with `count` evenly spaced poses of every body
/// (SceneView::strobe()) and the scene's label (FrameLabel::strobeLines(): the title, the time
/// span, the pose count), at the scene's output size and samples, drawn by a renderer of
/// `backend`, its meshes imported as `import` says (createSceneGl()). Errors: as createSceneGl() (ErrorKind::kBadInput for a mesh,
/// kFailure for GL), the frame beyond `policy` (checkFrameBudget() with the strobe's count:
/// kBadInput, before GL starts), and the render's own failure (kFailure). Preconditions: count ≥ 1; motion is
/// SceneMotion::build(scene).
Result<image::Image> renderStrobe(const scene::Scene& scene, const scene::SceneMotion& motion,
                                  int count,
                                  renderer::GlBackend backend = renderer::GlBackend::kAuto,
                                  const renderer::MeshImportOptions& import = {},
                                  const policy::Policy& policy = {});

}  // namespace dqanim::preview
