// `dqanim strobe [SCENE] [-n N] [-o FILE.png]`: one still with N evenly spaced poses of every
// body and the whole trails (for the default scene, the thesis's Figure 1); with `--sheet CxR`,
// a contact sheet of C x R frames instead.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/scene_support.hpp"
#include "cli/sheet_option.hpp"
#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/preview/contact_sheet.hpp"
#include "dqanim/preview/frame_budget.hpp"
#include "dqanim/preview/scene_renderer.hpp"

namespace dqanim::cli {
namespace {

namespace fs = std::filesystem;

struct StrobeArguments {
  std::string scene;
  int count = 7;
  std::string output;
  std::string size;
  int samples = 0;
  std::string gl;
  std::string sheet;
  bool quiet = false;
};

constexpr const char* kStrobeDescription =
    "Render one still of a scene with N evenly spaced poses of every body over the scene's time\n"
    "range (times start + k*(end - start)/(N - 1), k = 0..N-1), the whole trails of bodies with\n"
    "\"trail\", the moving frames of bodies with \"axes\" at every pose, the screw axis of\n"
    "every ScLerp segment of bodies with \"screw_axis\", and the linkage of bodies with\n"
    "\"linkage\" once, at the first pose. A body that has not moved since the previous pose is\n"
    "not drawn again (a static body appears once). Ghosts are not drawn. For the default scene\n"
    "(Example 2.7) this is the thesis's Figure 1.\n"
    "\n"
    "SCENE defaults to scenes/helix_cube.json (current directory, then PREFIX/share/dqanim for\n"
    "an installed PREFIX/bin/dqanim, then the source tree dqanim was built from); - reads it\n"
    "from standard input; FILE defaults to out/<scene file stem>_strobe.png (for -,\n"
    "out/stdin_strobe.png). The PNG is written atomically and\n"
    "replaces an existing file, but never the scene file or one of its mesh files; FILE is\n"
    "checked (not a directory, its parent a directory or creatable) before rendering starts.\n"
    "A scene's \"label\" is drawn with its title, the time span (\"time\") and the pose count\n"
    "(\"frame\").\n"
    "\n"
    "--sheet CxR writes a contact sheet instead: C x R frames evenly spaced over the scene's\n"
    "frames (the first and the last included; at most as many as the scene has), left to right\n"
    "and top to bottom, each with its frame number and time under it and the label's title on\n"
    "top. Tiles are rendered as `dqanim render` renders those frames, at --size WxH (the tile\n"
    "size) or by default at the scene's size made smaller so that the sheet is at most 1920\n"
    "pixels wide; the sheet is C*w + 6*(C+1) pixels wide. FILE defaults to\n"
    "out/<scene file stem>_sheet.png. C and R are 1 to 100; the sheet's pixels count against\n"
    "image_pixels and png_pixels.\n"
    "\n"
    "Limits: bodies x N at most 1000000 mesh draws, width x height x samples at most\n"
    "268435456 pixels (DQANIM_POLICY=FILE or DQANIM_LIMIT_<NAME>=N raise them;\n"
    "docs/robustness.md, \"Resource policy\").\n"
    "\n"
    "Exit status: 0 success, 1 a failure while running (no GL context, a write error), 2 bad\n"
    "input (including a FILE that is an input, a directory, or under a file).\n"
    "\n"
    "Examples:\n"
    "  dqanim strobe                          Figure 1 to out/helix_cube_strobe.png\n"
    "  dqanim strobe scenes/sclerp_keyframes.json -n 9 -o keys.png --size 1200x900\n"
    "  dqanim strobe --sheet 4x3              12 frames to out/helix_cube_sheet.png";

/// Writes the still or sheet to `file` (creating its parents) unless a signal came while it was
/// drawn; the exit code.
int writeImage(const fs::path& file, const image::Image& image) {
  if (interrupted()) return reportInterrupted("nothing written");
  std::error_code ec;
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  if (auto removed = removeStaleTemporariesOf(file); !removed) {
    std::cerr << "dqanim: " << removed.error().message << "\n";
    return kExitFailure;
  }
  if (auto ok = image::writePng(file, image); !ok) {
    std::cerr << "dqanim: " << ok.error().message << "\n";
    return kExitFailure;
  }
  return kExitSuccess;
}

/// The tile size (--size, else defaultSheetTile()) into the scene, and the sheet checked against
/// the frames and the policy. Prints the error and returns false.
bool planTiles(scene::Scene& s, const StrobeArguments& args, preview::SheetGrid grid) {
  if (!applyOutputOptions(s, args.size, args.samples)) return false;
  if (args.size.empty()) {
    const preview::TileSize tile = preview::defaultSheetTile(grid, s.output.width, s.output.height);
    s.output.width = tile.width;
    s.output.height = tile.height;
  }
  if (auto ok = preview::planContactSheet(s, grid, commandPolicy()); !ok) {
    std::cerr << "dqanim: --sheet " << args.sheet << ": " << ok.error().message << "\n";
    return false;
  }
  return true;
}

/// -o FILE, else out/<stem><suffix>, checked against the scene's own files. Prints the error and
/// returns nothing on bad input.
std::optional<fs::path> imageTarget(const StrobeArguments& args, const SceneInput& input,
                                    const preview::SceneRenderer& renderer, const char* suffix) {
  const fs::path file =
      args.output.empty() ? fs::path("out") / (input.stem + suffix) : fs::path(args.output);
  if (!outputFileUsable(file, renderer.inputFiles())) return std::nullopt;
  return file;
}

int runSheet(const StrobeArguments& args) {
  auto grid = parseSheetGrid(args.sheet);
  if (!grid) {
    std::cerr << "dqanim: " << grid.error().message << "\n";
    return kExitBadInput;
  }
  auto input = loadSceneInput(args.scene);
  if (!input || !planTiles(input->scene, args, *grid)) return kExitBadInput;
  const InterruptGuard guard;  // SIGINT/SIGTERM: the sheet is finished and dropped, exit 1
  std::optional<preview::SceneRenderer> renderer = openSceneRenderer(*input, args.gl);
  if (!renderer) return kExitBadInput;
  const std::optional<fs::path> file = imageTarget(args, *input, *renderer, "_sheet.png");
  if (!file) return kExitBadInput;
  // The scene is at the tile size already (planTiles()).
  const scene::OutputSettings& tile = renderer->scene().output;
  auto sheet = renderer->sheet(grid->columns, grid->rows, tile.width, tile.height);
  if (!sheet) return reportRendererError(sheet.error());
  if (const int code = writeImage(*file, *sheet); code != kExitSuccess) return code;
  if (!args.quiet) {
    std::cerr << "dqanim: wrote " << file->string() << " (" << grid->columns << "x" << grid->rows
              << " frames, " << sheet->width << "x" << sheet->height << ")\n";
  }
  return kExitSuccess;
}

int runStrobe(const StrobeArguments& args) {
  if (!args.sheet.empty()) return runSheet(args);
  auto input = loadSceneInput(args.scene);
  if (!input) return kExitBadInput;
  scene::Scene& s = input->scene;
  if (!applyOutputOptions(s, args.size, args.samples)) return kExitBadInput;
  if (auto ok = commandPolicy().check(
          policy::Limit::kDrawsPerFrame, preview::meshDraws(s, args.count),
          std::to_string(s.bodies.size()) + " bodies × " + std::to_string(args.count) + " poses");
      !ok) {
    std::cerr << "dqanim: " << input->name << ": -n " << args.count << ": " << ok.error().message
              << "\n";
    return kExitBadInput;
  }
  const InterruptGuard guard;  // SIGINT/SIGTERM: the still is finished and dropped, exit 1
  std::optional<preview::SceneRenderer> renderer = openSceneRenderer(*input, args.gl);
  if (!renderer) return kExitBadInput;
  const std::optional<fs::path> file = imageTarget(args, *input, *renderer, "_strobe.png");
  if (!file) return kExitBadInput;
  auto image = renderer->strobe(args.count);
  if (!image) return reportRendererError(image.error());
  if (const int code = writeImage(*file, *image); code != kExitSuccess) return code;
  if (!args.quiet) {
    const scene::OutputSettings& out = renderer->scene().output;
    std::cerr << "dqanim: wrote " << file->string() << " ("
              << countText(static_cast<std::uint64_t>(args.count), "pose") << ", " << out.width
              << "x" << out.height << ")\n";
  }
  return kExitSuccess;
}

}  // namespace

void addStrobeCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<StrobeArguments>();
  CLI::App* sub = app.add_subcommand("strobe", kStrobeDescription);
  sub->add_option("SCENE", args->scene, "scene file (default scenes/helix_cube.json)");
  CLI::Option* count = sub->add_option("-n,--count", args->count, "number of poses N (default 7)")
                           ->check(CLI::Range(1, 1000));
  sub->add_option("-o,--output", args->output,
                  "PNG file (default out/<scene stem>_strobe.png, or _sheet.png with --sheet)");
  sub->add_option("--size", args->size,
                  "image size WxH (default: the scene's); with --sheet, the tile size");
  sub->add_option("--sheet", args->sheet,
                  "a contact sheet of C x R frames (CxR, e.g. 4x3) instead of the still")
      ->excludes(count);
  sub->add_option("--samples", args->samples, "multisampling: 1 (off) or 4 (default: the scene's)")
      ->check(CLI::IsMember({1, 4}));
  sub->add_option("--gl", args->gl, "GL backend: osmesa or egl (default: OSMesa, else EGL)")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}));
  sub->add_flag("-q,--quiet", args->quiet, "print nothing but errors");
  sub->callback([args, &exit_code] { exit_code = runStrobe(*args); });
}

}  // namespace dqanim::cli
