#include "dqanim/preview/scene_info.hpp"

#include <variant>

#include "dqanim/common/message_text.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/preview/scene_meshes.hpp"
#include "dqanim/preview/scene_view.hpp"

namespace dqanim::preview {
namespace {

using nlohmann::ordered_json;

std::string describeMesh(const scene::MeshSpec& mesh) {
  struct Describe {
    std::string operator()(const scene::CubeMesh& m) const {
      return "cube " + formatShortest(m.size);
    }
    std::string operator()(const scene::BoxMesh& m) const {
      return "box " + formatShortest(m.size.x()) + " × " + formatShortest(m.size.y()) + " × " +
             formatShortest(m.size.z());
    }
    std::string operator()(const scene::SphereMesh& m) const {
      return "sphere r " + formatShortest(m.radius);
    }
    std::string operator()(const scene::CylinderMesh& m) const {
      return "cylinder r " + formatShortest(m.radius) + " h " + formatShortest(m.height);
    }
    std::string operator()(const scene::ConeMesh& m) const {
      return "cone r " + formatShortest(m.radius) + " h " + formatShortest(m.height);
    }
    std::string operator()(const scene::ArrowMesh& m) const {
      return "arrow " + formatShortest(m.length);
    }
    std::string operator()(const scene::PlaneMesh& m) const {
      return "plane " + formatShortest(m.size.x()) + " × " + formatShortest(m.size.y());
    }
    std::string operator()(const scene::UrdfVisualsMesh& m) const {
      return "URDF link visuals: " + countText(m.visuals.size(), "visual");
    }
    std::string operator()(const scene::FileMesh& m) const {
      std::string text = sanitizeForMessage(m.path.string());
      if (!m.node.empty()) text += " node " + nameForMessage(m.node);
      if (m.scale != 1) text += " scale " + formatShortest(m.scale);
      return text;
    }
  };
  return std::visit(Describe{}, mesh);
}

std::size_t keyCount(const scene::MotionSpec& motion) {
  if (const auto* keys = std::get_if<scene::KeyframesSpec>(&motion))
    return keys->keyframes().size();
  if (const auto* gltf = std::get_if<scene::GltfSpec>(&motion); gltf && gltf->animation) {
    return gltf->animation->keyTimes().size();
  }
  if (const auto* joint = std::get_if<scene::RobotJointSpec>(&motion); joint && joint->value) {
    return joint->value->times().size();
  }
  return 0;
}

BodyInfo bodyInfo(const scene::BodySpec& body) {
  return BodyInfo{.name = body.name,
                  .parent = body.parent,
                  .motion = scene::motionTypeName(body.motion),
                  .span = scene::motionTimeSpan(body.motion),
                  .keys = keyCount(body.motion),
                  .mesh = describeMesh(body.mesh)};
}

/// The bounds the camera framing fits: SceneView's, computed from the meshes' own bounds. The
/// view needs a handle per body only to draw; no frame is drawn here, so numbering them is enough.
Result<renderer::Bounds> motionBounds(const scene::Scene& scene, const scene::SceneMotion& motion,
                                      const renderer::MeshImportOptions& import) {
  if (scene.bodies.empty()) return renderer::Bounds{};
  auto meshes = buildSceneMeshes(scene, import);
  if (!meshes) return meshes.error();
  std::vector<renderer::MeshHandle> handles;
  std::vector<renderer::Bounds> bounds;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const std::size_t m = meshes->of_body[i];
    handles.push_back(renderer::MeshHandle{static_cast<std::uint32_t>(m + 1)});
    bounds.push_back(meshes->meshes[m].bounds());
  }
  const double aspect = static_cast<double>(scene.output.width) / scene.output.height;
  const SceneView view(scene, motion, std::move(handles), std::move(bounds), aspect);
  return view.motionBounds();
}

const char* timeSourceName(scene::TimeSource source) {
  switch (source) {
    case scene::TimeSource::kFile:
      return "file";
    case scene::TimeSource::kMotions:
      return "motions";
    case scene::TimeSource::kDefault:
      break;
  }
  return "default";
}

ordered_json vectorJson(const glm::vec3& v) { return ordered_json::array({v.x, v.y, v.z}); }

// Bounds are floats (the renderer's): 6 significant digits, not a double's 17 of noise.
std::string vectorText(const glm::vec3& v) {
  return "(" + formatSignificant(v.x, 6) + ", " + formatSignificant(v.y, 6) + ", " +
         formatSignificant(v.z, 6) + ")";
}

std::string spanText(const std::optional<scene::TimeRange>& span) {
  if (!span) return "any time";
  return formatShortest(span->start) + " … " + formatShortest(span->end) + " s";
}

}  // namespace

Result<SceneInfo> sceneInfo(const scene::Scene& scene, const scene::SceneMotion& motion,
                            const renderer::MeshImportOptions& import) {
  SceneInfo info;
  for (const scene::BodySpec& body : scene.bodies) info.bodies.push_back(bodyInfo(body));
  info.time = scene.time;
  info.time_source = scene.time_source;
  info.frames = scene.output.frames;
  info.frame_step = info.frames > 1 ? (scene.time.end - scene.time.start) / (info.frames - 1) : 0.0;
  info.fps = scene.output.fps;
  info.width = scene.output.width;
  info.height = scene.output.height;
  info.samples = scene.output.samples;
  auto bounds = motionBounds(scene, motion, import);
  if (!bounds) return bounds.error();
  info.bounds = *bounds;
  return info;
}

ordered_json sceneInfoJson(const SceneInfo& info) {
  ordered_json out;
  out["frames"] = info.frames;
  out["time"] = {{"start", info.time.start},
                 {"end", info.time.end},
                 {"step", info.frame_step},
                 {"source", timeSourceName(info.time_source)}};
  out["fps"] = info.fps;
  out["size"] = ordered_json::array({info.width, info.height});
  out["samples"] = info.samples;
  out["bounds"] = info.bounds.empty() ? ordered_json(nullptr)
                                      : ordered_json{{"min", vectorJson(info.bounds.min)},
                                                     {"max", vectorJson(info.bounds.max)}};
  out["bodies"] = ordered_json::array();
  for (const BodyInfo& body : info.bodies) {
    ordered_json b;
    b["name"] = body.name;
    b["parent"] = body.parent.empty() ? ordered_json(nullptr) : ordered_json(body.parent);
    b["motion"] = body.motion;
    b["span"] =
        body.span ? ordered_json::array({body.span->start, body.span->end}) : ordered_json(nullptr);
    b["keys"] = body.keys;
    b["mesh"] = body.mesh;
    out["bodies"].push_back(std::move(b));
  }
  return out;
}

std::string sceneInfoText(const SceneInfo& info) {
  std::string text = countText(static_cast<std::uint64_t>(info.frames), "frame") + ", " +
                     std::to_string(info.width) + "×" + std::to_string(info.height) + " at " +
                     std::to_string(info.samples) + (info.samples == 1 ? " sample" : " samples") +
                     ", " + formatShortest(info.fps) + " fps\n";
  text += "time " + formatShortest(info.time.start) + " … " + formatShortest(info.time.end) +
          " s, " + formatSignificant(info.frame_step, 6) + " s per frame (";
  switch (info.time_source) {
    case scene::TimeSource::kFile:
      text += "the scene's \"time\")\n";
      break;
    case scene::TimeSource::kMotions:
      text += "no \"time\": the span of the motions)\n";
      break;
    case scene::TimeSource::kDefault:
      text += "no \"time\" and no motion with a span: the default)\n";
      break;
  }
  if (!info.bounds.empty()) {
    text += "bounds " + vectorText(info.bounds.min) + " … " + vectorText(info.bounds.max) + "\n";
  }
  text += countText(info.bodies.size(), "body", "bodies") + ":\n";
  for (const BodyInfo& body : info.bodies) {
    text += "  " + nameForMessage(body.name);
    if (!body.parent.empty()) text += " (child of " + nameForMessage(body.parent) + ")";
    text += ": " + body.motion + ", " + spanText(body.span);
    if (body.keys > 0) text += ", " + std::to_string(body.keys) + " keys";
    text += "; " + body.mesh + "\n";
  }
  return text;
}

}  // namespace dqanim::preview
