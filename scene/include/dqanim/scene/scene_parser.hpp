#pragma once
/// \file
/// Reading and validating scene files (docs/scene-format.md) into a Scene (scene_file.hpp).
///
/// Every problem is an Error whose message starts with the file's display name and, for problems
/// in the content, the JSON pointer of the offending value:
///   "scenes/a.json: /bodies/0/color: expected an array of 3 numbers in [0, 1], got \"red\""
///   "scenes/a.json:12:5: syntax error: unexpected ','; expected ':' (in /output/width)"
///   "scenes/a.json: /bodies/0/colr: unknown key 'colr' — did you mean 'color'?"
/// Only the first problem is reported. Warnings (e.g. a quaternion that needed normalizing) have
/// the same shape. The functions are total: they never throw and never abort, whatever the bytes.
///
/// Example:
///
///     auto loaded = scene::loadSceneFile("scenes/helix_cube.json");
///     if (!loaded) return loaded.error();  // "scenes/helix_cube.json: /bodies/0/…: …"
///     for (const std::string& warning : loaded->warnings) note(warning);

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/policy/policy.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::scene {

/// Largest scene file read, in bytes (a scene is a few kilobytes; this refuses a wrong path to a
/// huge file before reading it).
inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{64} << 20;
/// Limits that keep absurd values from turning into huge allocations or loops later.
inline constexpr int kMaxFrames = 1'000'000;
inline constexpr int kMaxGhosts = 1000;
inline constexpr std::size_t kMaxBodies = 10'000;
inline constexpr std::size_t kMaxLights = 8;
inline constexpr std::size_t kMaxKeys = 100'000;
/// How far a given quaternion's norm may be from 1 before normalizing it draws a warning, how
/// far a given dual quaternion may be from unit (|Q1|² − 1 and its Study residual), and how close
/// a given 3×3 block must be to a rotation (max |RᵀR − I|), and a matrix4's last row to
/// [0, 0, 0, 1]: numbers typed with 7 significant digits pass.
inline constexpr double kUnitTolerance = 1e-6;

/// A parsed scene and the warnings found on the way.
struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;
};

/// Parses and validates scene JSON text.
///
/// `display_name` starts every message (normally the path as the user typed it); mesh paths are
/// resolved against `base_dir` (the scene file's directory; a relative base_dir is taken relative
/// to the current directory) and must name existing, non-empty, readable regular files.
///
/// The resource policy (dqanim/policy/policy.hpp) bounds what the scene asks for: "output"'s
/// width × height × samples (`image_pixels`), the mesh draws of one frame, Σ over the bodies of
/// 1 + ghosts (`draws_per_frame`), a motion polynomial's degree (`polynomial_degree`) and a
/// trajectory file's size and rows (`trajectory_file_bytes`, `trajectory_rows`); beyond a limit
/// the error names the pointer ("/output", "/bodies", "/bodies/0/motion/coefficients"), the value,
/// the limit and how to raise it.
///
/// A "trajectory" motion's file (trajectory_file.hpp) is resolved against `base_dir` like a mesh
/// and read while parsing; its rows become a KeyframesSpec. Its problems read
/// "scenes/a.json: /bodies/0/motion/file: run.txt:17: time 3.2 is not after …".
Result<LoadedScene> parseScene(std::string_view text, std::string_view display_name,
                               const std::filesystem::path& base_dir,
                               const policy::Policy& policy = {});

/// Reads the file at `path` with readFileBounded() (at most kMaxSceneFileBytes) and parses it
/// with parseScene(text, path.string(), directory of path). Errors for the file itself read
/// "scenes/a.json: cannot open: No such file or directory", "scenes/a.json: is a directory, not a
/// scene file", "... is larger than 64 MiB (N bytes), the limit for a scene file".
Result<LoadedScene> loadSceneFile(const std::filesystem::path& path,
                                  const policy::Policy& policy = {});

}  // namespace dqanim::scene
