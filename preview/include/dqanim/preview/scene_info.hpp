#pragma once
/// \file
/// What a scene holds, as numbers and text: `dqanim info SCENE` (text, or `--json`).
///
/// For each body its parent, motion type, the time span its motion knows (keyframes,
/// trajectories, glTF animations) and its mesh; for the scene its frames and their times (and
/// where the time range came from: the file's "time", the motions' spans, or the default 0 … 1),
/// and the world bounds the camera frames: every body's mesh over the whole time range, the box
/// SceneView::motionBounds() fits the default camera to. No GL is needed: meshes are read (with
/// `import`'s isolation and limits) only for their bounds.
///
/// \code
///   auto loaded = dqanim::scene::loadSceneFile("scenes/helix_cube.json");
///   auto motion = dqanim::scene::SceneMotion::build(loaded->scene);
///   auto info = dqanim::preview::sceneInfo(loaded->scene, *motion);
///   std::cout << dqanim::preview::sceneInfoText(*info);
/// \endcode

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/mesh.hpp"
#include "dqanim/renderer/mesh_loader.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_motion.hpp"

namespace dqanim::preview {

/// One body of a SceneInfo.
struct BodyInfo {
  std::string name;
  std::string parent;  ///< empty: the world
  std::string motion;  ///< scene::motionTypeName(): "helix", "keyframes", "trajectory", …
  /// scene::motionTimeSpan(): the times the motion knows it covers; none for motions defined at
  /// every time (helix, static, motion polynomials).
  std::optional<scene::TimeRange> span;
  /// The motion's keys: a keyframe track's or trajectory's rows, a glTF chain's distinct key
  /// times; 0 for the others.
  std::size_t keys = 0;
  std::string mesh;  ///< "cube 2", "box 1 × 2 × 3", … or the mesh file's path (and node)
};

/// A scene's contents (sceneInfo()).
struct SceneInfo {
  std::vector<BodyInfo> bodies;
  scene::TimeRange time;
  scene::TimeSource time_source = scene::TimeSource::kDefault;
  int frames = 0;
  double frame_step = 0;  ///< scene time between frames, (end − start)/(N − 1); 0 for one frame
  double fps = 0;
  int width = 0;
  int height = 0;
  int samples = 0;
  /// World bounds of every body's mesh over the whole time range (empty without bodies).
  renderer::Bounds bounds;
};

/// The contents of `scene`, whose motion is `motion` (SceneMotion::build() of it). Errors: a mesh
/// that cannot be read (ErrorKind::kBadInput, naming the body and the file).
Result<SceneInfo> sceneInfo(const scene::Scene& scene, const scene::SceneMotion& motion,
                            const renderer::MeshImportOptions& import = {});

/// The JSON of `dqanim info --json` (docs/cli.md, "info"): {"frames", "time": {"start", "end",
/// "step", "source": "file" | "motions" | "default"}, "fps", "size": [w, h], "samples",
/// "bounds": {"min", "max"} or null, "bodies": [{"name", "parent" (null for the world), "motion",
/// "span": [start, end] or null, "keys", "mesh"}]}.
nlohmann::ordered_json sceneInfoJson(const SceneInfo& info);

/// The text of `dqanim info`: a header with the frames and times, then one line per body.
std::string sceneInfoText(const SceneInfo& info);

}  // namespace dqanim::preview
