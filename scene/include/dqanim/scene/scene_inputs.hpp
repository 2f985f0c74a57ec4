#pragma once
/// \file
/// The files a scene reads — the scene file itself, every body's mesh file, the trajectory files,
/// the glTF files of "gltf" motions, the buffers and images glTF files name — so that no output
/// of a command or of the library ever replaces one of them.
///
///   const auto inputs = sceneInputFiles(scene, "scenes/robot.json");
///   if (auto ok = checkOutputIsNoInput("-o", "out/robot.glb", inputs); !ok) return ok.error();

#include <filesystem>
#include <string>
#include <vector>

#include "dqanim/common/input_file.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::scene {

/// One file a scene reads (common/output_path.hpp, where every output is checked against them).
using dqanim::checkOutputIsNoInput;
using dqanim::InputFile;
using dqanim::inputNamed;
using dqanim::outputIsInputMessage;

/// The files `scene` reads, in this order: `scene_file` (when not empty), then per body its mesh
/// file with the files a glTF mesh's URIs name (external buffers and images), the trajectory
/// file or the glTF file of its motion with the files that glTF file's URIs name, then the same
/// for the camera's motion. A glTF file that cannot be read or parsed adds only itself (its
/// reader refuses it with the reason); data: URIs name no file.
std::vector<InputFile> sceneInputFiles(const Scene& scene,
                                       const std::filesystem::path& scene_file = {});

}  // namespace dqanim::scene
