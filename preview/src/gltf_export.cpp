// A scene as a glTF 2.0 document (gltf_export.hpp).
#include "dqanim/preview/gltf_export.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "dqanim/common/number_format.hpp"
#include "dqanim/kinematics/keyframe_track.hpp"
#include "dqanim/kinematics/pose_derivatives.hpp"
#include "dqanim/preview/gltf_builder.hpp"
#include "dqanim/preview/scene_view.hpp"
#include "dqanim/scene/gltf_animation.hpp"
#include "dqanim/scene/json_document.hpp"

namespace dqanim::preview {

namespace {

using nlohmann::ordered_json;

/// sRGB → linear (IEC 61966-2-1), for glTF's linear baseColorFactor and COLOR_0.
double linearFromSrgb(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

/// `base`, or `base.1`, `base.2`, … when a body has that name (node names stay unique).
std::string uniqueName(const std::string& base, const scene::Scene& scene) {
  const auto taken = [&](const std::string& name) {
    return std::any_of(scene.bodies.begin(), scene.bodies.end(),
                       [&](const scene::BodySpec& b) { return b.name == name; });
  };
  std::string name = base;
  for (int i = 1; taken(name); ++i) name = base + "." + std::to_string(i);
  return name;
}

ordered_json xyzw(const Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
ordered_json vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// A node's translation and rotation from a pose.
void setPose(ordered_json& node, const DualQuaterniond& pose) {
  node["translation"] = vec3(pose.translation());
  node["rotation"] = xyzw(pose.primal().normalized());
}

/// Key times and poses of one node's channels.
struct Keys {
  std::vector<double> times;
  std::vector<DualQuaterniond> poses;
  /// Body twists (ω, v) at the keys: written as CUBICSPLINE with these tangents; empty: LINEAR.
  std::vector<Vector6d> twists;
};

/// Whether the track is glTF's LINEAR exactly: Slerp on the shorter arc with linear translation.
bool isGltfLinear(const KeyframeTrack& track) {
  const KeyframeTrackOptions& o = track.options();
  if (o.interpolation != KeyframeInterpolation::kSlerp ||
      o.translation != TranslationInterpolation::kLinear) {
    return false;
  }
  if (o.shortest_path) return true;
  // Without shortest_path the keys' coefficients are followed: the same only when no segment
  // takes the longer arc.
  const std::vector<Keyframe>& keys = track.keys();
  for (std::size_t k = 1; k < keys.size(); ++k) {
    if (keys[k - 1].pose.primal().dot(keys[k].pose.primal()) < 0) return false;
  }
  return true;
}

/// The file's clock. glTF refuses negative key times (the validator's
/// ACCESSOR_ANIMATION_INPUT_NEGATIVE), so a scene with keys before 0 (a time range starting below
/// 0, a trajectory whose time_origin is after its first row) is shifted to start at 0: key time =
/// scene time − shift, with shift the earliest key time when that is negative, else 0 (the
/// animation's extras record it, docs/gltf.md).
struct KeyClock {
  double shift = 0;

  /// The key time the file holds for scene time t: t − shift rounded to float.
  float keyTime(double t) const { return static_cast<float>(t - shift); }
  /// The scene time of that key. A sampled motion is sampled at this time, not at t, so that the
  /// file's LINEAR curve passes through the motion's pose at the key time it holds: evaluated at
  /// t again it is off by the motion's second-order change over |t − float(t)| ≤ 2⁻²⁵ t, not by
  /// its velocity times that gap (a body moving 50 units/s, the marker of
  /// scenes/parent_child.json, was off by 1.5e-6 at the frame times).
  double storedTime(double t) const { return static_cast<double>(keyTime(t)) + shift; }
};

/// The scene's distinct frame times.
std::vector<double> frameTimes(const scene::Scene& scene) {
  std::vector<double> times;
  for (int i = 0; i < scene.output.frames; ++i) {
    const double t = scene::frameTime(scene, i);
    if (times.empty() || t > times.back()) times.push_back(t);
  }
  return times;
}

/// The glTF tangents (per second) of key k: d/dt of the parent-frame translation, R v, and of the
/// rotation quaternion q (x, y, z, w), ½ q (0, ω), for the body twist (ω, v).
void appendTangents(const Quaterniond& q, const Vector6d& twist, std::vector<float>& translations,
                    std::vector<float>& rotations) {
  const Eigen::Vector3d velocity = q.toRotationMatrix() * Eigen::Vector3d(twist.tail<3>());
  const Quaterniond dq = (q * Quaterniond(0.0, twist[0], twist[1], twist[2])) * 0.5;
  for (int c = 0; c < 3; ++c) translations.push_back(static_cast<float>(velocity[c]));
  for (const double v : {dq.x(), dq.y(), dq.z(), dq.w()})
    rotations.push_back(static_cast<float>(v));
}

/// Writes the translation and rotation channels of `node` (rotations sign-adjusted to the
/// previous key, the shorter arc glTF takes anyway): LINEAR, or CUBICSPLINE when the keys carry
/// twists (in-tangent, value, out-tangent per key; the same tangent on both sides).
void addChannels(GltfBuilder& builder, ordered_json& animation, int node, const Keys& keys,
                 const KeyClock& clock) {
  const bool cubic = !keys.twists.empty();
  std::vector<float> times;
  std::vector<float> translations;
  std::vector<float> rotations;
  Quaterniond previous;
  for (std::size_t k = 0; k < keys.times.size(); ++k) {
    times.push_back(clock.keyTime(keys.times[k]));
    const Eigen::Vector3d t = keys.poses[k].translation();
    Quaterniond q = keys.poses[k].primal().normalized();
    if (k > 0 && q.dot(previous) < 0) q = -q;
    previous = q;
    if (cubic) appendTangents(q, keys.twists[k], translations, rotations);
    for (int c = 0; c < 3; ++c) translations.push_back(static_cast<float>(t[c]));
    for (const double v : {q.x(), q.y(), q.z(), q.w()}) rotations.push_back(static_cast<float>(v));
    if (cubic) appendTangents(q, keys.twists[k], translations, rotations);
  }
  const int input = builder.addFloats(times, "SCALAR", /*bounds=*/true);
  const int translation_output = builder.addFloats(translations, "VEC3", false);
  const int rotation_output = builder.addFloats(rotations, "VEC4", false);
  for (const auto& [output, path] :
       {std::pair{translation_output, "translation"}, std::pair{rotation_output, "rotation"}}) {
    animation["samplers"].push_back({{"input", input},
                                     {"interpolation", cubic ? "CUBICSPLINE" : "LINEAR"},
                                     {"output", output}});
    animation["channels"].push_back({{"sampler", animation["samplers"].size() - 1},
                                     {"target", {{"node", node}, {"path", path}}}});
  }
}

/// The keys of body i: its track's own keys when glTF's LINEAR is the same curve, else its local
/// motion sampled at the frame times; none for a static body.
std::optional<Keys> bodyKeys(const scene::Scene& scene, const scene::SceneMotion& motion,
                             std::size_t i, const std::vector<double>& frame_times,
                             const KeyClock& clock) {
  if (std::holds_alternative<scene::StaticSpec>(scene.bodies[i].motion)) return std::nullopt;
  Keys keys;
  if (const KeyframeTrack* track = motion.keyframeTrack(i); track && isGltfLinear(*track)) {
    // origin · key: a constant on the left keeps glTF's LINEAR (lerp of the translation, slerp
    // of the rotation) the same curve.
    const DualQuaterniond origin = motion.parentTMotion(i);
    for (const Keyframe& key : track->keys()) {
      keys.times.push_back(key.time);
      keys.poses.push_back(scene.bodies[i].origin ? origin * key.pose : key.pose);
    }
    return keys;
  }
  // The smooth interpolations are written with their tangents, so that a viewer's curve between
  // the frame times follows the spline to second order instead of cutting its chords.
  const KeyframeTrack* track = motion.keyframeTrack(i);
  const bool smooth =
      track != nullptr && (track->options().interpolation == KeyframeInterpolation::kSpline ||
                           track->options().interpolation == KeyframeInterpolation::kBSpline);
  for (const double t : frame_times) {
    keys.times.push_back(t);
    keys.poses.push_back(motion.parentTBody(i, clock.storedTime(t)));
    if (smooth)
      keys.twists.push_back(motion.localMotion(i).derivativesAt(clock.storedTime(t)).body_twist);
  }
  return keys;
}

/// The clock of the file: the earliest key is the first frame time or the first key of a track
/// written as its keys (bodyKeys()).
KeyClock keyClock(const scene::Scene& scene, const scene::SceneMotion& motion,
                  const std::vector<double>& frame_times) {
  double earliest = frame_times.front();
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    if (std::holds_alternative<scene::StaticSpec>(scene.bodies[i].motion)) continue;
    if (const KeyframeTrack* track = motion.keyframeTrack(i); track && isGltfLinear(*track)) {
      earliest = std::min(earliest, track->keys().front().time);
    }
  }
  return KeyClock{std::min(earliest, 0.0)};
}

/// A glTF mesh of `mesh` named `name` with material `material`; the accessors of
/// meshes.meshes[mesh_index] are written once and shared by the bodies that use it.
int addMesh(GltfBuilder& builder, const std::string& name, const renderer::Mesh& mesh, int material,
            std::vector<int>& position_accessor, std::size_t mesh_index) {
  ordered_json& doc = builder.document();
  if (position_accessor[mesh_index] < 0) {
    std::vector<float> positions;
    std::vector<float> normals;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      for (int c = 0; c < 3; ++c) positions.push_back(mesh.positions[v][c]);
      for (int c = 0; c < 3; ++c) normals.push_back(mesh.normals[v][c]);
    }
    position_accessor[mesh_index] = builder.addFloats(positions, "VEC3", true, kGltfArrayBuffer);
    builder.addFloats(normals, "VEC3", false, kGltfArrayBuffer);
    if (!mesh.colours.empty()) {
      std::vector<float> colours;
      for (const glm::vec3& c : mesh.colours) {
        for (int k = 0; k < 3; ++k) colours.push_back(static_cast<float>(linearFromSrgb(c[k])));
      }
      builder.addFloats(colours, "VEC3", false, kGltfArrayBuffer);
    }
    builder.addIndices(mesh.indices);
  }
  // The accessors follow each other: POSITION, NORMAL, [COLOR_0], indices.
  const int p = position_accessor[mesh_index];
  ordered_json attributes = {{"POSITION", p}, {"NORMAL", p + 1}};
  if (!mesh.colours.empty()) attributes["COLOR_0"] = p + 2;
  ordered_json primitive = {{"attributes", attributes},
                            {"indices", p + (mesh.colours.empty() ? 2 : 3)},
                            {"material", material}};
  doc["meshes"].push_back({{"name", name}, {"primitives", ordered_json::array({primitive})}});
  return static_cast<int>(doc["meshes"].size() - 1);
}

ordered_json material(const scene::BodySpec& body) {
  ordered_json m = {{"name", body.name},
                    {"pbrMetallicRoughness",
                     {{"baseColorFactor",
                       {linearFromSrgb(body.color[0]), linearFromSrgb(body.color[1]),
                        linearFromSrgb(body.color[2]), body.opacity}},
                      {"metallicFactor", 0.0},
                      {"roughnessFactor", 1.0 - 0.5 * body.specular.value_or(0.25)}}}};
  if (body.opacity < 1) m["alphaMode"] = "BLEND";
  return m;
}

/// The pose of a glTF camera (looking down its −Z, +Y up) at a renderer camera, world frame:
/// columns right, up, back.
DualQuaterniond cameraPose(const renderer::Camera& camera) {
  const Eigen::Vector3d eye(camera.position.x, camera.position.y, camera.position.z);
  const Eigen::Vector3d target(camera.target.x, camera.target.y, camera.target.z);
  const Eigen::Vector3d up(camera.up.x, camera.up.y, camera.up.z);
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  Eigen::Matrix3d r;
  r.col(0) = right;
  r.col(1) = right.cross(forward);
  r.col(2) = -forward;
  return DualQuaterniond::fromRotationTranslation(Quaterniond::fromRotationMatrix(r), eye);
}

ordered_json gltfCamera(const renderer::Camera& camera, double aspect) {
  const Eigen::Vector3d eye(camera.position.x, camera.position.y, camera.position.z);
  const Eigen::Vector3d target(camera.target.x, camera.target.y, camera.target.z);
  const double distance = std::max((target - eye).norm(), 1e-3);
  if (camera.projection == renderer::Camera::Projection::kOrthographic) {
    const double half = camera.ortho_height / 2;
    return {{"type", "orthographic"},
            {"orthographic",
             {{"xmag", half * aspect}, {"ymag", half}, {"znear", 0.0}, {"zfar", 1000 * distance}}}};
  }
  return {{"type", "perspective"},
          {"perspective",
           {{"aspectRatio", aspect},
            {"yfov", camera.fov_deg * 3.14159265358979323846 / 180},
            {"znear", 1e-3 * distance}}}};
}

/// Adds the camera node (a child of the root) with its channels when it moves.
void addCamera(GltfBuilder& builder, ordered_json& animation, const scene::Scene& scene,
               const scene::SceneMotion& motion, const SceneMeshes& meshes,
               const std::vector<double>& frame_times, const KeyClock& clock) {
  std::vector<renderer::MeshHandle> handles;
  std::vector<renderer::Bounds> bounds;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    handles.push_back({static_cast<std::uint32_t>(meshes.of_body[i] + 1)});
    bounds.push_back(meshes.meshes[meshes.of_body[i]].bounds());
  }
  const double aspect = static_cast<double>(scene.output.width) / scene.output.height;
  const SceneView view(scene, motion, handles, bounds, aspect);
  ordered_json& doc = builder.document();
  doc["cameras"] = ordered_json::array({gltfCamera(view.camera(), aspect)});
  ordered_json node = {{"name", uniqueName(kGltfCameraName, scene)}, {"camera", 0}};
  setPose(node,
          cameraPose(view.cameraAt(frame_times.front(), motion.worldPoses(frame_times.front()))));
  doc["nodes"].push_back(std::move(node));
  const int index = static_cast<int>(doc["nodes"].size() - 1);
  doc["nodes"][0]["children"].push_back(index);
  if (!scene.camera.moves()) return;
  Keys keys;
  for (const double t : frame_times) {
    const double stored = clock.storedTime(t);
    keys.times.push_back(t);
    keys.poses.push_back(cameraPose(view.cameraAt(stored, motion.worldPoses(stored))));
  }
  addChannels(builder, animation, index, keys, clock);
}

/// A channel's key times in the file's clock: its scene times must stay distinct as floats.
/// Empty: they do; else the two scene times that round to one float key time.
std::optional<std::pair<double, double>> collidingKeyTimes(const std::vector<double>& times,
                                                           const KeyClock& clock) {
  for (std::size_t k = 1; k < times.size(); ++k) {
    // Rounding to float is monotonic: increasing times collide only as neighbours.
    if (!(clock.keyTime(times[k]) > clock.keyTime(times[k - 1]))) {
      return std::pair{times[k - 1], times[k]};
    }
  }
  return std::nullopt;
}

/// The scene times of body i's keys (bodyKeys() without the poses); empty for a static body.
std::vector<double> bodyKeyTimes(const scene::Scene& scene, const scene::SceneMotion& motion,
                                 std::size_t i, const std::vector<double>& frame_times) {
  if (std::holds_alternative<scene::StaticSpec>(scene.bodies[i].motion)) return {};
  if (const KeyframeTrack* track = motion.keyframeTrack(i); track && isGltfLinear(*track)) {
    std::vector<double> times;
    for (const Keyframe& key : track->keys()) times.push_back(key.time);
    return times;
  }
  return frame_times;
}

}  // namespace

Result<void> checkSceneGltfExport(const scene::Scene& scene, const scene::SceneMotion& motion,
                                  const policy::Policy& policy) {
  const std::vector<double> frame_times = frameTimes(scene);
  const KeyClock clock = keyClock(scene, motion, frame_times);
  std::uint64_t keys = 0;
  std::size_t moving = 0;
  // The counts first (no key time is formed for a scene far beyond the limit).
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    if (std::holds_alternative<scene::StaticSpec>(scene.bodies[i].motion)) continue;
    const KeyframeTrack* track = motion.keyframeTrack(i);
    keys += track && isGltfLinear(*track) ? track->keys().size() : frame_times.size();
    ++moving;
  }
  const bool camera = scene.camera.moves();
  if (camera) keys += frame_times.size();
  const std::string nodes =
      countText(moving, "moving body", "moving bodies") + (camera ? " and the moving camera" : "");
  if (auto ok = policy.check(policy::Limit::kExportKeys, keys, "the animation of " + nodes); !ok) {
    return ok.error();
  }
  const auto collision = [&](const std::string& node, const std::vector<double>& times) {
    const auto pair = collidingKeyTimes(times, clock);
    if (!pair) return Result<void>();
    return Result<void>(Error{
        node + ": the key times " + formatShortest(pair->first) + " and " +
            formatShortest(pair->second) + " are one key time in glTF, " +
            formatShortest(clock.keyTime(pair->first)) +
            " (glTF key times are 32-bit floats, 24 significant bits: the file would be invalid); "
            "export a time range nearer 0 (the scene's \"time\", a trajectory's \"time_origin\")",
        ErrorKind::kBadInput});
  };
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    auto ok = collision("body '" + nameForMessage(scene.bodies[i].name) + "'",
                        bodyKeyTimes(scene, motion, i, frame_times));
    if (!ok) return ok;
  }
  if (camera) return collision("the camera", frame_times);
  return {};
}

std::optional<GltfContainer> gltfContainerOf(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".glb") return GltfContainer::kGlb;
  if (extension == ".gltf") return GltfContainer::kEmbeddedJson;
  return std::nullopt;
}

std::vector<std::uint8_t> exportSceneGltf(const scene::Scene& scene,
                                          const scene::SceneMotion& motion,
                                          const SceneMeshes& meshes, GltfContainer container) {
  GltfBuilder builder;
  ordered_json& doc = builder.document();
  doc["scene"] = 0;
  doc["scenes"] = ordered_json::array({{{"name", "dqanim"}, {"nodes", {0}}}});
  // dqanim's z-up world in glTF's y-up one.
  ordered_json root = {{"name", uniqueName(kGltfRootName, scene)},
                       {"rotation", xyzw(scene::gltfYUpToZUp().primal().conjugated())},
                       {"children", ordered_json::array()}};
  doc["nodes"] = ordered_json::array({root});
  ordered_json animation = {
      {"name", "dqanim"}, {"channels", ordered_json::array()}, {"samplers", ordered_json::array()}};
  const std::vector<double> frame_times = frameTimes(scene);
  const KeyClock clock = keyClock(scene, motion, frame_times);
  std::vector<int> position_accessor(meshes.meshes.size(), -1);
  // Body i is node i + 1.
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const scene::BodySpec& body = scene.bodies[i];
    doc["materials"].push_back(material(body));
    ordered_json node = {{"name", body.name}};
    // A robot link without visuals is a node without a mesh (glTF has no empty meshes).
    if (const renderer::Mesh& m = meshes.meshes[meshes.of_body[i]]; !m.indices.empty()) {
      node["mesh"] =
          addMesh(builder, body.name, m, static_cast<int>(i), position_accessor, meshes.of_body[i]);
    }
    setPose(node, motion.parentTBody(i, scene.time.start));
    doc["nodes"].push_back(std::move(node));
  }
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const long parent = motion.parentIndex(i);
    const int node = static_cast<int>(i + 1);
    doc["nodes"][static_cast<std::size_t>(parent < 0 ? 0 : parent + 1)]["children"].push_back(node);
    if (const std::optional<Keys> keys = bodyKeys(scene, motion, i, frame_times, clock)) {
      addChannels(builder, animation, node, *keys, clock);
    }
  }
  addCamera(builder, animation, scene, motion, meshes, frame_times, clock);
  if (clock.shift != 0) animation["extras"] = {{"scene_time_offset", clock.shift}};
  if (!animation["channels"].empty()) doc["animations"] = ordered_json::array({animation});
  if (container == GltfContainer::kGlb) return builder.glb();
  const std::string text = builder.embeddedJson();
  return std::vector<std::uint8_t>(text.begin(), text.end());
}

}  // namespace dqanim::preview
