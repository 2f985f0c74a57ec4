// `dqanim export SCENE -o FILE`: the scene's meshes, hierarchy, motions and camera as glTF 2.0
// (preview/gltf_export.hpp; docs/gltf.md documents every mapping).
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/mesh_import_mode.hpp"
#include "cli/scene_support.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/preview/gltf_export.hpp"
#include "dqanim/preview/scene_renderer.hpp"

namespace dqanim::cli {
namespace {

namespace fs = std::filesystem;

struct ExportArguments {
  std::string scene;
  std::string output;
  bool quiet = false;
};

constexpr const char* kExportDescription =
    "Write the scene as a glTF 2.0 file for Blender or any glTF viewer: every body a node named\n"
    "after the body (children under their parent body), its mesh with a material of its colour,\n"
    "all motions in the first animation, and the camera as a glTF camera. FILE's extension picks\n"
    "the container: .glb (binary) or .gltf (JSON with the buffer embedded as base64).\n"
    "\n"
    "Motions: a keyframes motion with \"slerp\" and \"linear\" translation is written as its keys\n"
    "(glTF LINEAR is the same curve); every other moving motion is sampled at the scene's frame\n"
    "times (LINEAR keys, exact there; \"spline\" and \"bspline\" as CUBICSPLINE keys with\n"
    "their tangents). A root node \"dqanim\" turns dqanim's +Z up onto glTF's\n"
    "+Y up, so importers that convert back (Blender) show the scene upright. A scene body\n"
    "{\"motion\": {\"type\": \"gltf\", \"file\": FILE, \"node\": NAME}} plays a body back.\n"
    "Details and a Blender walk-through: docs/gltf.md.\n"
    "\n"
    "Exit status: 0 written, 1 the file could not be written, 2 bad input (unreadable or\n"
    "invalid scene, a mesh that cannot be imported, an -o that is not .glb / .gltf or names an\n"
    "input).\n"
    "\n"
    "Examples:\n"
    "  dqanim export scenes/parent_child.json -o out/parent_child.glb\n"
    "  dqanim export scenes/helix_cube.json -o out/helix_cube.gltf";

int runExport(const ExportArguments& args) {
  const fs::path file = args.output;
  const std::optional<preview::GltfContainer> container = preview::gltfContainerOf(file);
  if (!container) {
    std::cerr << "dqanim: -o " << args.output
              << ": expected a file ending in .glb (binary glTF) or .gltf (glTF JSON)\n";
    return kExitBadInput;
  }
  auto input = loadSceneInput(args.scene);
  if (!input) return kExitBadInput;
  preview::SceneRendererOptions options;
  options.mesh_import = isolatedMeshImport();
  options.policy = commandPolicy();
  const std::size_t bodies = input->scene.bodies.size();
  auto renderer = preview::SceneRenderer::open(std::move(input->scene), options, input->source());
  if (!renderer) {
    std::cerr << "dqanim: " << renderer.error().message << "\n";
    return kExitBadInput;
  }
  if (!outputFileUsable(file, renderer->inputFiles())) return kExitBadInput;
  // SIGINT/SIGTERM: the glTF is built, not written, and the exit status is 1.
  const InterruptGuard guard;
  if (auto ok = renderer->exportGltf(file, interrupted); !ok) {
    if (interrupted()) return reportInterrupted("nothing written");
    std::cerr << "dqanim: " << ok.error().message << "\n";
    return ok.error().kind == ErrorKind::kBadInput ? kExitBadInput : kExitFailure;
  }
  if (!args.quiet) {
    std::error_code ec;
    std::cerr << "dqanim: wrote " << file.string() << " (" << countText(bodies, "body", "bodies")
              << ", " << countText(fs::file_size(file, ec), "byte") << ")\n";
  }
  return kExitSuccess;
}

}  // namespace

void addExportCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ExportArguments>();
  CLI::App* sub = app.add_subcommand("export", kExportDescription);
  sub->add_option("SCENE", args->scene,
                  "scene file (JSON, docs/scene-format.md); - reads it from standard input")
      ->required();
  sub->add_option("-o,--output", args->output, "the glTF file to write: FILE.glb or FILE.gltf")
      ->required();
  sub->add_flag("-q,--quiet", args->quiet, "no summary line on stderr");
  sub->callback([args, &exit_code] { exit_code = runExport(*args); });
}

}  // namespace dqanim::cli
