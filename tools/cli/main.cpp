// The `dqanim` command line: parses arguments with CLI11 and dispatches to the subcommands.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "dqanim — rigid-body kinematics with quaternions and dual quaternions, rendered offscreen.\n"
      "Conventions: Hamilton product, scalar-first quaternions, poses Q = R + (e/2) T R as\n"
      "[w, x, y, z, dw, dx, dy, dz]; 4x4 matrices row-major [R t; 0 1].",
      "dqanim"};
  app.set_version_flag("--version", "dqanim " DQANIM_VERSION);
  app.require_subcommand(0, 1);
  app.footer("Run `dqanim COMMAND --help` for the options of a command.");

  int exit_code = dqanim::cli::kExitSuccess;
  // Subcommands register here, one line each.
  dqanim::cli::addDiffCommand(app, exit_code);
  dqanim::cli::addFactorCommand(app, exit_code);
  dqanim::cli::addRenderCommand(app, exit_code);
  dqanim::cli::addStrobeCommand(app, exit_code);
  dqanim::cli::addPosesCommand(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? dqanim::cli::kExitSuccess : dqanim::cli::kExitBadInput;
  }
  if (app.get_subcommands().empty()) {
    std::cerr << app.help();
    return dqanim::cli::kExitBadInput;
  }
  return exit_code;
}
