#pragma once
/// \file
/// The files a command reads, and the one check every output makes against them before it is
/// written, so that no output ever replaces an input: a scene and everything it reads
/// (scene/scene_inputs.hpp), the input of `dqanim design` and `factor` (their --urdf files), the
/// golden frames of a golden check, the images a report compares.
///
///   const std::vector<dqanim::InputFile> inputs = {{"poses.json", "the input file"}};
///   if (auto ok = dqanim::checkOutputIsNoInput("--urdf", "poses-1.json", inputs); !ok) …
///
/// Identity, not spelling: two paths name the same file when stat(2) gives both the same st_dev
/// and st_ino (symbolic links followed, hard links are one file); when either does not exist,
/// when their absolute, lexically normal forms with the links of their existing parents resolved
/// are equal (so an output under a symbolically linked folder is seen where it lands).

#include <filesystem>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"

namespace dqanim {

/// One file a command reads (a scene, a mesh, a trajectory, a golden frame, an image to compare):
/// what every output of the command is checked against, so that no output ever replaces it.
struct InputFile {
  std::filesystem::path path;
  std::string what;  ///< "the scene file", "the mesh file of /bodies/2", "EXPECTED"
};

/// The input that `output` names (sameFile(): through symbolic and hard links and symbolically
/// linked parent folders), or null.
const InputFile* inputNamed(const std::vector<InputFile>& inputs,
                            const std::filesystem::path& output);

/// "WHAT PATH: is INPUT (FILE); an output never replaces an input", `what` being how the caller
/// names the output ("-o", "frame 3's file"), `detail` replacing "is" when given ("its frame
/// out/frame_0000.png would replace").
std::string outputIsInputMessage(const std::string& what, const std::filesystem::path& output,
                                 const InputFile& input, const std::string& detail = "");

/// The one check of an output against the inputs, which every command and library call that
/// writes a file makes before it writes: refuses an `output` that is one of `inputs`
/// (ErrorKind::kBadInput, outputIsInputMessage()).
Result<void> checkOutputIsNoInput(const std::string& what, const std::filesystem::path& output,
                                  const std::vector<InputFile>& inputs);

/// The same check for an output folder that files are written into: refuses `directory` when it
/// is `input_dir`, lies above it (writing into its tree may reach the inputs) or inside it (the
/// files written there would lie among the inputs), by identity (isSameOrAncestor() both ways,
/// so a symbolic link to or into `input_dir` is seen through). "WHAT DIR: is or contains INPUT
/// (INPUT_DIR); an output never replaces an input", or "WHAT DIR: lies in INPUT (INPUT_DIR); …"
/// (ErrorKind::kBadInput).
Result<void> checkOutputFolderApart(const std::string& what, const std::filesystem::path& directory,
                                    const InputFile& input_dir);

}  // namespace dqanim
