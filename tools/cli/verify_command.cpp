// `dqanim verify DIR [SCENE]`: whether a folder holds a whole render, after shards or a lost task.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/scene_support.hpp"
#include "dqanim/preview/frame_set.hpp"
#include "dqanim/preview/render_check.hpp"
#include "dqanim/preview/scene_renderer.hpp"

namespace dqanim::cli {
namespace {

namespace fs = std::filesystem;

struct VerifyArguments {
  std::string directory;
  std::string scene;
  std::string size;
  int samples = 0;
  std::string png = "fast";
  std::string gl;
  int sample = 0;
  bool quiet = false;
};

constexpr const char* kVerifyDescription =
    "Check that DIR holds a whole render: every frame of the render its manifest\n"
    "(DIR/.dqanim-render) names, each with the bytes that were written. Every render job records\n"
    "the SHA-256 of the frames it writes (DIR/.dqanim-render.frames.FIRST-LAST, one file per run,\n"
    "so shards on several machines never write the same file); verify compares each frame file\n"
    "with its record and renders nothing, so 10000 frames take a fraction of a second. A frame\n"
    "without a record (its render was killed before it ended) is checked by decoding it.\n"
    "\n"
    "With SCENE (and the --size, --samples and --png the render was given), the manifest must\n"
    "also be that scene's and those options': frames of another scene or options are foreign.\n"
    "--sample K draws K frames spread over the sequence again and compares their bytes (needs\n"
    "SCENE and GL): what a record cannot show, e.g. a render by a broken build.\n"
    "\n"
    "Output: on stdout, one line when complete; otherwise the missing, damaged and foreign\n"
    "frames by number and file, and the command that redoes exactly those:\n"
    "  dqanim render SCENE -o DIR --resume --frames A:B\n"
    "(--resume keeps every frame whose bytes match its record and renders the others).\n"
    "\n"
    "Exit status: 0 complete, 1 frames missing, damaged or foreign (named), 2 unusable input\n"
    "(DIR not a folder dqanim rendered into, a bad scene or option).\n"
    "\n"
    "Examples:\n"
    "  dqanim verify out/helix_cube\n"
    "  dqanim verify out/helix_cube scenes/helix_cube.json --sample 3";

/// "frame_0005.png … frame_0009.png, frame_0020.png": the files of `frames` by their runs.
std::string fileRangesText(const std::vector<int>& frames, int frame_count) {
  std::string text;
  for (const scene::FrameRange run : preview::frameRuns(frames)) {
    text += (text.empty() ? "" : ", ") + preview::framePath("", run.first, frame_count).string();
    if (run.last > run.first)
      text += " … " + preview::framePath("", run.last, frame_count).string();
  }
  return text;
}

/// The command line that renders `check`'s frames again: over a manifest of another render, the
/// expected one from scratch (the options given); else --resume of the range from the first to
/// the last frame to redo, with the manifest's options (--resume keeps the good frames in it).
std::string redoCommand(const VerifyArguments& args, const preview::RenderCheck& check) {
  std::string command =
      "dqanim render " + (args.scene.empty() ? "SCENE" : args.scene) + " -o " + args.directory;
  if (!check.difference.empty()) {
    if (!args.size.empty()) command += " --size " + args.size;
    if (args.samples > 0) command += " --samples " + std::to_string(args.samples);
    if (args.png != "fast") command += " --png " + args.png;
    return command + " --force";
  }
  const preview::RenderIdentity& id = check.identity;
  command += " --size " + std::to_string(id.width) + "x" + std::to_string(id.height) +
             " --samples " + std::to_string(id.samples) +
             (id.png == "fast" ? "" : " --png " + id.png) + " --resume";
  const std::vector<int> redo = check.toRedo();
  if (redo.front() != 0 || redo.back() != check.frames - 1) {
    command += " --frames " + std::to_string(redo.front()) + ":" + std::to_string(redo.back());
  }
  return command;
}

void printProblems(const char* what, const std::vector<int>& frames, int frame_count) {
  if (frames.empty()) return;
  std::cout << "  " << what << " (" << frames.size() << "): " << preview::frameRangesText(frames)
            << " (" << fileRangesText(frames, frame_count) << ")\n";
}

/// The report on stdout; the exit code.
int report(const VerifyArguments& args, const preview::RenderCheck& check) {
  const std::string unrecorded = check.unrecorded == 0
                                     ? ""
                                     : " (" + std::to_string(check.unrecorded) +
                                           " without a recorded SHA-256, checked by decoding)";
  if (check.complete()) {
    if (!args.quiet) {
      std::cout << args.directory << ": complete, all " << check.frames << " frames"
                << (check.sampled > 0 ? ", " + std::to_string(check.sampled) + " rendered again"
                                      : "")
                << unrecorded << "\n";
    }
    return kExitSuccess;
  }
  const std::size_t bad = check.toRedo().size();
  std::cout << args.directory << ": incomplete, " << bad << " of " << check.frames << " frames "
            << (bad == 1 ? "needs" : "need") << " rendering" << unrecorded << "\n";
  if (!check.difference.empty()) {
    std::cout << "  the manifest is of another render: " << check.difference << "\n";
  }
  printProblems("missing", check.missing, check.frames);
  printProblems("damaged", check.damaged, check.frames);
  printProblems("foreign", check.foreign, check.frames);
  std::cout << "redo them with: " << redoCommand(args, check) << "\n";
  return kExitFailure;
}

/// The scene's renderer with the command's options, or nothing after the error (exit 2).
std::optional<preview::SceneRenderer> openScene(const VerifyArguments& args) {
  auto input = loadSceneInput(args.scene);
  if (!input) return std::nullopt;
  if (!applyOutputOptions(input->scene, args.size, args.samples)) return std::nullopt;
  return openSceneRenderer(*input, args.gl);
}

int runVerify(const VerifyArguments& args) {
  if (args.sample > 0 && args.scene.empty()) {
    std::cerr << "dqanim: --sample renders frames again: it needs SCENE\n";
    return kExitBadInput;
  }
  if (args.scene.empty()) {
    auto check = preview::checkRender(args.directory);
    if (!check) return reportRendererError(check.error());
    return report(args, *check);
  }
  std::optional<preview::SceneRenderer> renderer = openScene(args);
  if (!renderer) return kExitBadInput;
  const image::PngCompressor png =
      args.png == "small" ? image::PngCompressor::kZlib : image::PngCompressor::kRuns;
  auto check = preview::checkRenderOf(*renderer, args.directory, png, args.sample);
  if (!check) return reportRendererError(check.error());
  return report(args, *check);
}

}  // namespace

void addVerifyCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<VerifyArguments>();
  CLI::App* sub = app.add_subcommand("verify", kVerifyDescription);
  sub->add_option("DIR", args->directory, "the frame directory a render wrote")->required();
  sub->add_option("SCENE", args->scene,
                  "the scene file the frames must be of (with --size, --samples, --png as "
                  "rendered)");
  sub->add_option("--size", args->size, "the image size WxH the render was given");
  sub->add_option("--samples", args->samples, "the --samples the render was given")
      ->check(CLI::IsMember({1, 4}));
  sub->add_option("--png", args->png, "the --png the render was given: fast (default) or small")
      ->check(CLI::IsMember({"fast", "small"}));
  sub->add_option("--gl", args->gl, "GL backend for --sample: osmesa or egl")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}));
  sub->add_option("--sample", args->sample,
                  "also render K frames spread over the sequence again and compare their bytes "
                  "(needs SCENE)")
      ->check(CLI::Range(1, 1000000));
  sub->add_flag("-q,--quiet", args->quiet, "print nothing when the render is complete");
  sub->callback([args, &exit_code] { exit_code = runVerify(*args); });
}

}  // namespace dqanim::cli
