// A scene's renderer frames (see scene_view.hpp): construction, the frame at a time and the
// strobe still. The parts: the motion's bounds (scene_view_bounds.cpp), the camera
// (scene_view_camera.cpp, scene_framing.cpp), the overlays (scene_view_overlays.cpp,
// scene_view_linkage.cpp) and their look (overlay_style.hpp).
#include "dqanim/preview/scene_view.hpp"

#include <optional>

#include "dqanim/common/assert.hpp"
#include "dqanim/preview/pose_conversion.hpp"
#include "scene_view_support.hpp"

namespace dqanim::preview {

using detail::colour;

SceneView::SceneView(const scene::Scene& scene, const scene::SceneMotion& motion,
                     std::vector<renderer::MeshHandle> mesh_handles,
                     std::vector<renderer::Bounds> mesh_bounds, double aspect)
    : scene_(scene),
      motion_(motion),
      handles_(std::move(mesh_handles)),
      mesh_bounds_(std::move(mesh_bounds)) {
  const std::size_t n = scene.bodies.size();
  DQANIM_ASSERT(handles_.size() == n && mesh_bounds_.size() == n && motion.bodyCount() == n,
                "dqanim::scene::SceneView::SceneView(): one mesh and one motion per body");
  DQANIM_ASSERT(aspect > 0, "dqanim::scene::SceneView::SceneView(): the aspect must be > 0");
  // In this order: the arrows are sized to the meshes' and trails' bounds and then grow them,
  // the framing takes in everything drawn, and the grid is laid under the grown bounds.
  const std::vector<double> bound_times = detail::timesOver(scene.time, kBoundsSamples);
  boundMotion(bound_times);
  fitAxes(bound_times);
  frameCamera(framedPoints(bound_times), aspect);
  layGroundGrid();
}

renderer::DrawList SceneView::frameAt(double t) const { return frameAt(t, motion_.worldPoses(t)); }

renderer::DrawList SceneView::frameAt(double t, const std::vector<DualQuaterniond>& poses) const {
  renderer::DrawList f = baseFrame(cameraAt(t, poses));
  const std::vector<std::vector<DualQuaterniond>> ghost_poses = ghostPoses(t);
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
    addGhosts(f, i, ghost_poses[i]);
    addBody(f, i, poses[i], static_cast<float>(scene_.bodies[i].opacity));
    addLinkage(f, i, t, poses);
    const glm::vec3 here = toVec3(poses[i].translation());
    addTrail(f, i, t, here);
    addCurrentScrewAxis(f, i, t, here);
  }
  return f;
}

renderer::DrawList SceneView::strobe(int count) const {
  DQANIM_ASSERT(count >= 1, "dqanim::scene::SceneView::strobe(): the count must be >= 1");
  renderer::DrawList f = baseFrame(strobe_camera_);
  const std::vector<double> times =
      count == 1 ? std::vector<double>{scene_.time.start} : detail::timesOver(scene_.time, count);
  // Every body at every strobe time, except where it has not moved since the previous one (a
  // static body is drawn once: copies of a translucent body at one pose would add up to an opaque
  // one). Each linkage only once, at the first time: a linkage at every pose is a thicket of rods,
  // and the bodies it carries show the motion.
  std::vector<std::optional<glm::mat4>> previous(scene_.bodies.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::vector<DualQuaterniond> poses = motion_.worldPoses(times[k]);
    for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
      const glm::mat4 world_from_body = toGlm(poses[i]);
      if (previous[i] != world_from_body) {
        addBody(f, i, poses[i], static_cast<float>(scene_.bodies[i].opacity));
      }
      previous[i] = world_from_body;
      if (k == 0) addLinkage(f, i, times[k], poses);
    }
  }
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
    addWholeTrail(f, i);
    addScrewAxesOfAllSegments(f, i);
  }
  return f;
}

renderer::DrawList SceneView::baseFrame(const renderer::Camera& camera) const {
  renderer::DrawList f;
  f.camera = camera;
  f.lights.clear();
  if (scene_.lights.empty() && scene_.default_lights) f.lights = renderer::defaultLights();
  for (const scene::Light& light : scene_.lights) {
    renderer::DirectionalLight l;
    l.direction = toVec3(light.direction);
    l.intensity = static_cast<float>(light.intensity);
    l.colour = colour(light.color);
    l.camera_space = light.camera_space;
    f.lights.push_back(l);
  }
  const float ambient = static_cast<float>(scene_.ambient);
  f.ambient = {ambient, ambient, ambient};
  f.background = glm::vec4(colour(scene_.output.background), 1.0f);
  addGroundAndWorldAxes(f);
  return f;
}

}  // namespace dqanim::preview
