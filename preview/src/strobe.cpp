// The strobe still (see strobe.hpp).
#include "dqanim/preview/strobe.hpp"

#include "dqanim/preview/frame_budget.hpp"
#include "dqanim/preview/frame_label.hpp"
#include "dqanim/preview/scene_gl.hpp"
#include "dqanim/preview/scene_view.hpp"

namespace dqanim::preview {

Result<image::Image> renderStrobe(const scene::Scene& scene, const scene::SceneMotion& motion,
                                  int count, renderer::GlBackend backend,
                                  const renderer::MeshImportOptions& import,
                                  const policy::Policy& policy) {
  if (auto ok = checkFrameBudget(scene, policy, count); !ok) return ok.error();
  auto gl = createSceneGl(scene, backend, import);
  if (!gl) return gl.error();
  const SceneView view(scene, motion, gl->meshes.handles, gl->meshes.bounds,
                       static_cast<double>(scene.output.width) / scene.output.height);
  auto image = gl->renderer.render(view.strobe(count));
  if (image && scene.label) {
    const FrameLabel label(scene);
    label.draw(*image, label.strobeLines(count));
  }
  return image;
}

}  // namespace dqanim::preview
