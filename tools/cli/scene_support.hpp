#pragma once
/// \file
/// What `render`, `strobe` and `poses` share: finding and loading the scene file, the output
/// size and GL options, interrupt handling, progress reporting, peak memory. (The GL set-up
/// itself is the preview library's: preview/scene_gl.hpp.)

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/frame_range.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/preview/scene_renderer.hpp"
#include "dqanim/renderer/gl_backend.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_inputs.hpp"
#include "dqanim/scene/scene_motion.hpp"

namespace dqanim::cli {

/// The scene used when a command is given none.
inline constexpr const char* kDefaultScene = "scenes/helix_cube.json";

/// The SCENE argument that reads the scene from standard input.
inline constexpr const char* kStandardInputScene = "-";

/// A loaded scene as a command needs it.
struct SceneInput {
  /// As found (relative to the current directory or absolute); empty for standard input.
  std::filesystem::path path;
  std::string name;  ///< for messages: the path as found, or "<stdin>"
  std::string stem;  ///< the file name without extension, e.g. "helix_cube"; "stdin"
  /// The scene's JSON when it came from standard input (what its fingerprint reads), else empty.
  std::string text;
  scene::Scene scene;

  /// What the scene renderer names in messages and fingerprints: the file, or the text.
  preview::SceneSource source() const { return {name, path, text}; }
};

/// Finds and loads the scene: `given` as typed; "-" (kStandardInputScene) reads it from standard
/// input, its relative paths resolved against the current directory; when empty, kDefaultScene
/// relative to the current directory or, if it is not there, in the installed data beside the
/// executable (<prefix>/share/dqanim for <prefix>/bin/dqanim) or else in the source tree dqanim
/// was built from. Prints the parser's warnings and, on failure, its error ("dqanim: " + message)
/// on stderr and returns nothing (the caller exits with kExitBadInput).
std::optional<SceneInput> loadSceneInput(const std::string& given);

/// Where the docs that messages name as "docs/NAME.md" are: <prefix>/share/doc/dqanim for an
/// installed <prefix>/bin/dqanim (README.md and docs/ are installed there), else the source tree
/// dqanim was built from.
std::filesystem::path docsLocation();

/// The files `input` reads (scene::sceneInputFiles(): the scene file first).
std::vector<scene::InputFile> sceneInputFiles(const SceneInput& input);

/// Checks `-o FILE` of a command that writes one file (creating its parents) before any work:
/// it must pass checkOutputFile() and be none of `inputs`. Prints "dqanim: …" and returns false
/// otherwise (the caller exits with kExitBadInput).
bool outputFileUsable(const std::filesystem::path& file,
                      const std::vector<scene::InputFile>& inputs);

/// The frames `--frames` selects (`text` as typed; all frames when empty). Prints the error and
/// returns nothing on a bad range.
std::optional<scene::FrameRange> selectFrames(const std::string& text, int frame_count);

/// Builds the scene's motions; on failure prints "dqanim: FILE: message" and returns nothing.
std::optional<scene::SceneMotion> buildSceneMotion(const SceneInput& input);

/// Applies `--size WxH` (when non-empty) and `--samples` (when > 0) to the scene's output
/// settings. Prints the error and returns false on a bad size.
/// Then, when either was given, checks width × height × samples against the resource policy's
/// `image_pixels`, naming the options ("dqanim: --size 16384x4096: 16384×4096 at 4 samples is …").
bool applyOutputOptions(scene::Scene& scene, const std::string& size, int samples);
/// applyOutputOptions() without the policy check.
bool applySizeOptions(scene::Scene& scene, const std::string& size, int samples);

/// `--gl` (`gl` = "", "auto", "osmesa" or "egl") as a backend; prints "dqanim: --gl: message" and
/// returns nothing on a bad value (the caller exits with kExitBadInput).
std::optional<renderer::GlBackend> glBackendOption(const std::string& gl);

/// Prints an error of the scene's GL set-up or rendering (preview/scene_gl.hpp) and returns the
/// exit code: an ErrorKind::kBadInput error (a mesh) is about the scene file, "dqanim: FILE:
/// message" and kExitBadInput; any other is "dqanim: message" and kExitFailure.
int reportSceneError(const SceneInput& input, const Error& error);
/// Prints an error of the scene renderer (its message names the scene) and returns the exit
/// code: kExitBadInput for the caller's input, kExitFailure for a failure while running.
int reportRendererError(const Error& error);
/// The scene renderer of a command: its --gl backend, the isolated mesh import, the policy.
/// Prints the error (which names the scene) and returns nothing when it cannot be opened; every
/// such error is the input's (exit kExitBadInput).
std::optional<preview::SceneRenderer> openSceneRenderer(SceneInput& input, const std::string& gl);

/// SIGINT and SIGTERM set a flag instead of killing the process while a guard lives, so that a
/// render finishes (or drops) the frame in flight and leaves only complete files. A second signal
/// of the same kind gets the default action (the process ends at once; atomic writes still leave
/// no partial frame under its final name).
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  /// The signal received (SIGINT or SIGTERM), or 0.
  static int signal();
};

/// "SIGINT" or "SIGTERM" (InterruptGuard::signal()'s values), for messages.
const char* signalName(int sig);

/// Whether a signal arrived while an InterruptGuard lives: the commands that write (render,
/// strobe, poses, export, diff, golden) ask at each step and stop before the next write.
inline bool interrupted() { return InterruptGuard::signal() != 0; }

/// Prints "dqanim: interrupted by SIGINT; WHAT" (`command` after "dqanim" when given: "dqanim
/// golden: …") and returns kExitFailure, the exit status docs/cli.md gives an interrupted command
/// (the temporaries of its writes are gone and no output is partial: atomic files).
int reportInterrupted(const std::string& what, const std::string& command = "");

/// A progress bar on stderr when it is a terminal (frames, frames/s, ETA), redrawn at most ten
/// times a second; nothing otherwise (the caller prints one summary line instead).
class Progress {
 public:
  Progress(int total, bool enabled);
  void update(int done);
  /// Ends the bar's line.
  void finish();
  bool active() const { return active_; }

 private:
  int total_;
  bool active_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

/// The process's peak resident set size in bytes (getrusage ru_maxrss).
long long peakRssBytes();

/// Seconds as "1.234 s" style text with `digits` decimals.
std::string formatSeconds(double seconds, int digits = 3);

}  // namespace dqanim::cli
