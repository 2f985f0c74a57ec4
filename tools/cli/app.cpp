// The `dqanim` command line: parses arguments with CLI11 and dispatches to the subcommands.
#include "cli/app.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstring>
#include <iostream>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <string_view>

#include "cli/commands.hpp"
#include "cli/mesh_import_mode.hpp"
#include "cli/process_start.hpp"
#include "cli/scene_support.hpp"
#include "cli/standard_streams.hpp"

namespace dqanim::cli {

namespace {

policy::Policy g_policy;  // set once by runCommand(), before any command runs

// The buffers std::cout and std::cerr start with (static initialisation; <iostream> constructs
// the streams first). A caller that redirected them (a test capturing a command's output) keeps
// its buffers: StandardStreams writes to the descriptors themselves.
std::streambuf* const kInitialOut = std::cout.rdbuf();
std::streambuf* const kInitialErr = std::cerr.rdbuf();

/// Help that lists each subcommand by the first sentence of its description: the whole text is
/// the subcommand's own `--help` (a listing of every command's full description was pages long).
class BriefSubcommands : public CLI::Formatter {
 public:
  std::string make_subcommand(const CLI::App* sub) const override {
    std::string text = sub->get_description();
    text = text.substr(0, text.find("\n\n"));  // the first paragraph
    for (char& c : text) {
      if (c == '\n') c = ' ';
    }
    for (std::size_t at = text.find('.'); at != std::string::npos; at = text.find('.', at + 1)) {
      if (at + 1 == text.size() || text[at + 1] == ' ') {
        text.resize(at + 1);  // the first sentence
        break;
      }
    }
    if (text.size() > 90) {  // a long sentence: its main clause
      const std::size_t cut = std::min(text.find(": "), text.find(" ("));
      if (cut != std::string::npos) text.resize(cut);
    }
    std::stringstream out;
    CLI::detail::format_help(out, sub->get_display_name(true), text, column_width_);
    return out.str();
  }
};

int runCommand(int argc, char** argv) {
  // The user's resource policy (docs/robustness.md, "Resource policy").
  auto loaded = policy::loadPolicy(policy::processEnvironment());
  if (!loaded) {
    std::cerr << "dqanim: " << loaded.error().message << "\n";
    return kExitBadInput;
  }
  g_policy = *loaded;
  CLI::App app{
      "dqanim — rigid-body kinematics with quaternions and dual quaternions, rendered offscreen.\n"
      "Conventions: Hamilton product, scalar-first quaternions, poses Q = R + (e/2) T R as\n"
      "[w, x, y, z, dw, dx, dy, dz]; 4x4 matrices row-major [R t; 0 1].",
      "dqanim"};
  app.set_version_flag("--version", "dqanim " DQANIM_VERSION);
  app.formatter(std::make_shared<BriefSubcommands>());
  app.require_subcommand(0, 1);
  app.footer(
      "Run `dqanim COMMAND --help` for the options of a command. The docs that help texts\n"
      "and messages name (docs/NAME.md) are in " +
      docsLocation().string() + ".");

  int exit_code = kExitSuccess;
  // Subcommands register here, one line each.
  addDiffCommand(app, exit_code);
  addFactorCommand(app, exit_code);
  addDesignCommand(app, exit_code);
  addGoldenCommand(app, exit_code);
  addRenderCommand(app, exit_code);
  addVerifyCommand(app, exit_code);
  addStrobeCommand(app, exit_code);
  addPosesCommand(app, exit_code);
  addInfoCommand(app, exit_code);
  addExportCommand(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitSuccess : kExitBadInput;
  } catch (const std::bad_alloc& e) {
    // The commands bound what they allocate from their inputs; this is the last line, so that
    // running out of memory is a message and exit code 1, not an abort.
    std::cerr << "dqanim: out of memory: " << e.what() << "\n";
    return kExitFailure;
  }
  if (app.get_subcommands().empty()) {
    std::cerr << app.help();
    return kExitBadInput;
  }
  return exit_code;
}

}  // namespace

const policy::Policy& commandPolicy() { return g_policy; }

int run(int argc, char** argv) {
  noteProcessStart();
  // The child of an isolated mesh import (mesh_import_mode.hpp): answers on stdout, prints nothing.
  if (argc == 3 && std::string_view(argv[1]) == kMeshImportMode) {
    return renderer::serveMeshImport(argv[2]);
  }
  if (std::cout.rdbuf() != kInitialOut || std::cerr.rdbuf() != kInitialErr) {
    const int exit_code = runCommand(argc, argv);
    std::cout.flush();
    return !std::cout && exit_code == kExitSuccess ? kExitFailure : exit_code;
  }
  StandardStreams streams;
  int exit_code = runCommand(argc, argv);
  // Output that did not arrive is a failure of every command (help and --version included).
  if (const int error = streams.finishStandardOutput(); error != 0) {
    std::cerr << "dqanim: cannot write to standard output: " << std::strerror(error) << "\n";
    if (exit_code == kExitSuccess) exit_code = kExitFailure;
  }
  return exit_code;
}

}  // namespace dqanim::cli
