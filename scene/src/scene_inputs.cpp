// The files a scene reads (see scene_inputs.hpp).
#include "dqanim/scene/scene_inputs.hpp"

#include <variant>

#include "dqanim/common/output_path.hpp"

namespace dqanim::scene {

namespace fs = std::filesystem;

std::vector<InputFile> sceneInputFiles(const Scene& scene, const fs::path& scene_file) {
  std::vector<InputFile> inputs;
  if (!scene_file.empty()) inputs.push_back({scene_file, "the scene file"});
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    if (const auto* file = std::get_if<FileMesh>(&scene.bodies[i].mesh)) {
      inputs.push_back({file->path, "the mesh file of /bodies/" + std::to_string(i)});
    }
    if (const auto* visuals = std::get_if<UrdfVisualsMesh>(&scene.bodies[i].mesh)) {
      for (const UrdfVisual& visual : visuals->visuals) {
        if (const auto* file = std::get_if<FileMesh>(&visual.shape)) {
          inputs.push_back(
              {file->path, "a visual mesh of robot link '" + scene.bodies[i].name + "'"});
        }
      }
    }
    if (const auto* gltf = std::get_if<GltfSpec>(&scene.bodies[i].motion)) {
      inputs.push_back({gltf->file, "the glTF file of /bodies/" + std::to_string(i) + "/motion"});
    }
  }
  for (const RobotSpec& robot : scene.robots) {
    inputs.push_back({robot.urdf, "the URDF file of robot '" + robot.name + "'"});
  }
  if (scene.camera.motion) {
    if (const auto* gltf = std::get_if<GltfSpec>(&*scene.camera.motion)) {
      inputs.push_back({gltf->file, "the glTF file of /camera/motion"});
    }
  }
  return inputs;
}

const InputFile* inputNamed(const std::vector<InputFile>& inputs, const fs::path& output) {
  for (const InputFile& input : inputs) {
    if (sameFile(output, input.path)) return &input;
  }
  return nullptr;
}

std::string outputIsInputMessage(const std::string& what, const fs::path& output,
                                 const InputFile& input, const std::string& detail) {
  return what + " " + output.string() + ": " + (detail.empty() ? "is" : detail) + " " + input.what +
         " (" + input.path.string() + "); an output never replaces an input";
}

Result<void> checkOutputIsNoInput(const std::string& what, const fs::path& output,
                                  const std::vector<InputFile>& inputs) {
  if (const InputFile* input = inputNamed(inputs, output)) {
    return Error{outputIsInputMessage(what, output, *input), ErrorKind::kBadInput};
  }
  return {};
}

}  // namespace dqanim::scene
