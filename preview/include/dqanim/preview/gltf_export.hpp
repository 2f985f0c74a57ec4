#pragma once
/// \file
/// A scene as a glTF 2.0 file (`dqanim export`, docs/gltf.md): its meshes, hierarchy, motions and
/// camera, for Blender or any glTF viewer. No GL.
///
/// Layout:
/// - one root node "dqanim" turning dqanim's +Z up onto glTF's +Y up (gltfYUpToZUp()⁻¹, −90°
///   about x); under it each body is a node named after the body, children under their parent
///   body's node, and the camera's node;
/// - a node's translation / rotation are the body's parent_T_body at the scene's start time,
///   its mesh the body's mesh (mesh_offset applied) with one material of the body's colour and
///   opacity (sRGB turned into glTF's linear baseColorFactor);
/// - every motion is in the first (and only) animation, "dqanim": a keyframe track with "slerp"
///   and "linear" translation is glTF's LINEAR exactly, so its keys are written as they are;
///   every other moving motion (ScLerp, NLerp, Lagrange, helices, polynomials, glTF nodes) is
///   sampled at the scene's frame times as LINEAR keys (at the frame times rounded to float, the
///   key times the file holds, so the curve is exact there); static bodies have no channels;
/// - key times are scene times, shifted to start at 0 when the earliest key is before 0 (glTF
///   allows no negative key times); the animation's extras.scene_time_offset then holds the
///   scene time of key time 0;
/// - the camera is a glTF camera (perspective yfov or orthographic xmag / ymag, aspect of the
///   output size) whose node looks down its −Z with +Y up, placed as the frames place it
///   (SceneView::cameraAt()), sampled at the frame times when it moves.
/// glTF stores floats: positions and key values round to 24 bits (a relative 6e-8).

#include <cstdint>
#include <filesystem>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/policy/policy.hpp"
#include "dqanim/preview/scene_meshes.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_motion.hpp"

namespace dqanim::preview {

/// The file's container: GLB (binary) or .gltf with the buffer embedded as base64.
enum class GltfContainer { kGlb, kEmbeddedJson };

/// The container a path's extension names: .glb is GLB, .gltf embedded JSON; empty for others.
std::optional<GltfContainer> gltfContainerOf(const std::filesystem::path& path);

/// Whether `scene` can be exported within `policy`, before anything is sampled: the keys the
/// animation holds (key times × animated nodes: each moving body's track keys or the frame
/// times, and the moving camera's) at most `export_keys`; and every channel's key times distinct
/// once rounded to float (glTF key times are 32-bit floats: frame times near 1e8, 8 s apart as
/// floats, would collide and make an invalid file). Errors (kBadInput): "the animation of 1000
/// moving bodies is 10000000 keys …, above the limit …", "body 'b': the key times 100000000
/// and 100000000.04 are one key time in glTF, 100000000 (…)". Precondition: `motion` was built
/// from `scene`.
Result<void> checkSceneGltfExport(const scene::Scene& scene, const scene::SceneMotion& motion,
                                  const policy::Policy& policy = {});

/// The glTF file of `scene` moving by `motion` with the bodies' `meshes` (buildSceneMeshes()),
/// as bytes of the container. Preconditions: `motion` and `meshes` were built from `scene`;
/// checkSceneGltfExport() passed (else the file may be too large or invalid).
std::vector<std::uint8_t> exportSceneGltf(const scene::Scene& scene,
                                          const scene::SceneMotion& motion,
                                          const SceneMeshes& meshes, GltfContainer container);

/// The name of the exporter's root node, and of the camera's node.
inline constexpr const char* kGltfRootName = "dqanim";
inline constexpr const char* kGltfCameraName = "camera";

}  // namespace dqanim::preview
