// `dqanim info SCENE [--json]`: what a scene holds — its bodies with their motions and the time
// spans those know, the frames and their times, the world bounds the camera frames.
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/mesh_import_mode.hpp"
#include "cli/scene_support.hpp"
#include "dqanim/preview/scene_info.hpp"

namespace dqanim::cli {
namespace {

struct InfoArguments {
  std::string scene;
  std::string size;
  bool json = false;
};

constexpr const char* kInfoDescription =
    "Print what a scene holds: the frames and the scene time they sample (and where that range\n"
    "came from: the file's \"time\", or without one the span of the motions that know theirs -\n"
    "keyframes, trajectories, glTF animations - or the default 0 ... 1), the world bounds of "
    "every\n"
    "mesh over the whole motion (the box the default camera frames), and one line per body: its\n"
    "parent, motion type, the time span its motion covers, its keys and its mesh. Nothing is\n"
    "drawn; mesh files are read for their bounds only.\n"
    "\n"
    "With --json the same as one JSON object:\n"
    "  {\"frames\": 120, \"time\": {\"start\": 0, \"end\": 10, \"step\": 0.084,\n"
    "   \"source\": \"file\" | \"motions\" | \"default\"}, \"fps\": 30, \"size\": [640, 480],\n"
    "   \"samples\": 4, \"bounds\": {\"min\": [x, y, z], \"max\": [x, y, z]} (null without "
    "bodies),\n"
    "   \"bodies\": [{\"name\": \"arm\", \"parent\": null, \"motion\": \"trajectory\",\n"
    "     \"span\": [0, 10] (null for helix, static, motion polynomials), \"keys\": 1001,\n"
    "     \"mesh\": \"box 1 × 0.2 × 0.2\"}]}\n"
    "\n"
    "Exit status: 0 success, 1 standard output cannot be written, 2 bad input (unreadable or\n"
    "invalid scene, a mesh that cannot be read).\n"
    "\n"
    "Examples:\n"
    "  dqanim info scenes/helix_cube.json\n"
    "  dqanim info scenes/gltf_node.json --json | jq '.time'";

int runInfo(const InfoArguments& args) {
  auto input = loadSceneInput(args.scene);
  if (!input) return kExitBadInput;
  if (!applySizeOptions(input->scene, args.size, 0)) return kExitBadInput;
  auto motion = buildSceneMotion(*input);
  if (!motion) return kExitBadInput;
  auto info = preview::sceneInfo(input->scene, *motion, isolatedMeshImport());
  if (!info) return reportSceneError(*input, info.error());
  if (args.json) {
    std::cout << preview::sceneInfoJson(*info).dump(2) << "\n";
  } else {
    std::cout << input->name << ": " << preview::sceneInfoText(*info);
  }
  std::cout.flush();
  // A failed write is reported once, by cli::run() (standard_streams.hpp).
  return std::cout ? kExitSuccess : kExitFailure;
}

}  // namespace

void addInfoCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<InfoArguments>();
  CLI::App* sub = app.add_subcommand("info", kInfoDescription);
  sub->add_option("SCENE", args->scene,
                  "scene file (JSON, docs/scene-format.md); - reads it from standard input")
      ->required();
  sub->add_option("--size", args->size,
                  "the image size WxH the bounds are framed for (default the scene's)");
  sub->add_flag("--json", args->json, "print one JSON object instead of text");
  sub->callback([args, &exit_code] { exit_code = runInfo(*args); });
}

}  // namespace dqanim::cli
