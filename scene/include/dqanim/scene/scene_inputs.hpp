#pragma once
/// \file
/// The files a scene reads — the scene file itself, every body's mesh file, the glTF files of
/// "gltf" motions — so that no output of a command or of the library ever replaces one of them.
///
///   const auto inputs = sceneInputFiles(scene, "scenes/robot.json");
///   if (auto ok = checkOutputIsNoInput("-o", "out/robot.glb", inputs); !ok) return ok.error();

#include <filesystem>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::scene {

/// One file a scene reads.
struct InputFile {
  std::filesystem::path path;
  std::string what;  ///< "the scene file", "the mesh file of /bodies/2"
};

/// The files `scene` reads, in this order: `scene_file` (when not empty), then per body its mesh
/// file and the glTF file of its motion, then the glTF file of the camera's motion.
std::vector<InputFile> sceneInputFiles(const Scene& scene,
                                       const std::filesystem::path& scene_file = {});

/// The input that `output` names (common/output_path.hpp: sameFile()), or null.
const InputFile* inputNamed(const std::vector<InputFile>& inputs,
                            const std::filesystem::path& output);

/// "WHAT PATH: is INPUT (FILE); an output never replaces an input", `what` being how the caller
/// names the output ("-o", "frame 3's file"), `detail` replacing "is" when given ("its frame
/// out/frame_0000.png would replace").
std::string outputIsInputMessage(const std::string& what, const std::filesystem::path& output,
                                 const InputFile& input, const std::string& detail = "");

/// Refuses an `output` that is one of `inputs` (ErrorKind::kBadInput, outputIsInputMessage()).
Result<void> checkOutputIsNoInput(const std::string& what, const std::filesystem::path& output,
                                  const std::vector<InputFile>& inputs);

}  // namespace dqanim::scene
