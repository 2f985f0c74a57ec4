#pragma once
/// \file
/// How subcommands plug into the `dqanim` command line.
///
/// Each subcommand has one `add<Name>Command(CLI::App& app, int& exit_code)` that adds its
/// CLI11 subcommand to `app` and, in the subcommand's callback, runs and stores the process exit
/// code in `exit_code`. Exit codes: 0 success, 1 a failure while running, 2 unusable input (bad
/// arguments, bad files), others as a subcommand documents (e.g. `factor` uses 3).

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "dqanim/policy/policy.hpp"

namespace dqanim::cli {

/// Exit codes shared by every subcommand.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

/// The resource policy of this run: the built-in defaults, then DQANIM_POLICY and the
/// DQANIM_LIMIT_ variables (policy::loadPolicy(), read by cli::run() before the command line is
/// parsed; a bad policy is exit 2 naming the file or variable).
const policy::Policy& commandPolicy();

/// "a.urdf, b.urdf": paths for a message.
inline std::string pathList(const std::vector<std::filesystem::path>& paths) {
  std::string list;
  for (const auto& path : paths) list += (list.empty() ? "" : ", ") + path.string();
  return list;
}

/// `dqanim diff EXPECTED ACTUAL`: compares PNG files or directories of frames (docs/diff.md).
/// Exit 0 within tolerance, 1 different, 2 unusable input.
void addDiffCommand(CLI::App& app, int& exit_code);

/// `dqanim golden check|update MANIFEST`: a golden suite in one process (docs/golden.md). check:
/// exit 0 within bounds, 1 different, 2 unusable input.
void addGoldenCommand(CLI::App& app, int& exit_code);

/// `dqanim factor`: factorizations of motion polynomials into linear rotation factors.
void addFactorCommand(CLI::App& app, int& exit_code);

/// `dqanim design POSES`: the motion polynomial through three poses and its Bennett linkage.
void addDesignCommand(CLI::App& app, int& exit_code);

/// `dqanim render [SCENE]`: the scene's PNG frame sequence (docs/cli.md). Exit 0 success, 1 a
/// failure while running (GL, writes, ffmpeg, interrupted), 2 bad input.
void addRenderCommand(CLI::App& app, int& exit_code);

/// `dqanim verify DIR [SCENE]`: whether DIR holds every frame of its render, each with its recorded
/// SHA-256 (docs/cli.md). Exit 0 complete, 1 frames missing, damaged or foreign, 2 unusable input.
void addVerifyCommand(CLI::App& app, int& exit_code);

/// `dqanim strobe [SCENE]`: one still with N evenly spaced poses and the trails.
void addStrobeCommand(CLI::App& app, int& exit_code);

/// `dqanim poses SCENE`: every body's world pose at every frame as JSON on stdout.
void addPosesCommand(CLI::App& app, int& exit_code);

/// `dqanim info SCENE`: the scene's bodies, motions and their time spans, frames and bounds.
void addInfoCommand(CLI::App& app, int& exit_code);

/// `dqanim export SCENE -o FILE`: the scene as a glTF 2.0 file (.glb or .gltf, docs/gltf.md).
/// Exit 0 written, 1 the file cannot be written, 2 bad input.
void addExportCommand(CLI::App& app, int& exit_code);

}  // namespace dqanim::cli
