#pragma once
/// \file
/// A golden suite: the entries of a golden manifest (golden_manifest.hpp) rendered in this
/// process and compared with, or written as, their golden frames (docs/golden.md). What `dqanim
/// golden check` and `dqanim golden update` run; the command line adds only its options, its
/// words and its exit codes.
///
///   auto suite = dqanim::preview::GoldenSuite::open("tests/golden/manifest.txt");
///   if (!suite) return fail(suite.error().message);  // the manifest's line, or the scene's error
///   auto check = suite->check({.keep_failures = "out"});
///   if (check && !check->passed()) …                 // per entry, per frame: the comparison
///
/// Every entry is loaded by open() — the scene read, sized, its frames checked against the
/// scene's, its motion built — before anything renders, so that a bad entry anywhere costs no
/// rendering. The entries share one render pool per image size and sample count
/// (render_pool_cache.hpp), made on first use and kept for the suite's life: the GL library, the
/// contexts and the compiled programs are made once, not once per scene or frame, and a second
/// check() starts warm. Each entry's meshes are uploaded before its frames and removed after
/// them. The frames are those of `dqanim render SCENE --size WxH --frames i:i`, byte for byte
/// (the same render job draws them, SceneRenderer::render()).
///
/// Entry NAME's golden frame i is GOLDEN/NAME/frame_NNNN.png, numbered as `dqanim render`
/// numbers it (framePath()); GOLDEN is the manifest's golden_dir unless the options give one.
///
/// Threading: one thread at a time (check() and update() draw on the shared pools).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/image/image_compare.hpp"
#include "dqanim/policy/policy.hpp"
#include "dqanim/preview/golden_manifest.hpp"
#include "dqanim/renderer/gl_backend.hpp"
#include "dqanim/renderer/mesh_loader.hpp"

namespace dqanim::preview {

/// How a suite loads and draws its entries.
struct GoldenSuiteOptions {
  /// The folder of golden frames; empty: the manifest's (its folder, or its "golden").
  std::filesystem::path golden_dir;
  /// Renderers per pool; 0: as many as the suite's frames of that size can use (a suite of small
  /// frames gets one: starting a second renderer costs more than it would save).
  int renderers = 0;
  renderer::GlBackend backend = renderer::GlBackend::kAuto;
  /// The resource limits the scenes, their frames and the golden files are judged by.
  policy::Policy policy;
  /// How mesh files are imported (renderer/mesh_loader.hpp): in this process by default.
  renderer::MeshImportOptions mesh_import;
  /// Called with each scene parser warning (e.g. a quaternion normalized) as its entry loads.
  std::function<void(const std::string&)> warning;
};

/// One frame of an entry compared with its golden frame.
struct GoldenFrameCheck {
  int frame = 0;                 ///< the frame number in the scene
  std::filesystem::path golden;  ///< its golden file
  bool missing = false;          ///< no golden file: a failure (update() makes it)
  /// The comparison under the entry's bounds (none when missing); its diff image dropped.
  image::ImageComparison comparison;
  /// The failing frame as rendered and its diff image, when kept (GoldenCheckOptions).
  std::optional<std::filesystem::path> actual_path;
  std::optional<std::filesystem::path> diff_path;
  bool passed() const { return !missing && comparison.passed(); }
};

/// One entry's frames compared, in the entry's order.
struct GoldenEntryCheck {
  const GoldenEntry* entry = nullptr;  ///< the manifest's entry (valid while the suite lives)
  std::vector<GoldenFrameCheck> frames;
  bool passed() const;
  std::size_t failedFrames() const;
};

/// What check() found.
struct GoldenCheck {
  std::vector<GoldenEntryCheck> entries;  ///< in the manifest's order
  /// The report page written (REPORT/index.html), when asked for.
  std::optional<std::filesystem::path> report;
  bool passed() const;
  std::size_t frameCount() const;
  std::size_t failedFrames() const;
  std::size_t failedEntries() const;
};

/// What check() writes beside comparing.
struct GoldenCheckOptions {
  /// When set, each failing frame (not a missing one) is written under KEEP/NAME/frame_NNNN.png
  /// and its diff image under KEEP/NAME/diff/frame_NNNN.png (as image::writePng()).
  std::filesystem::path keep_failures;
  /// When set, the HTML report of `dqanim diff --report` (image/diff_report.hpp) of every frame,
  /// grouped by entry, is written to REPORT/index.html after the last entry; the failing frames
  /// are then kept under REPORT/frames unless keep_failures says where.
  std::filesystem::path report;
};

/// A golden file update() wrote or removed.
struct GoldenFileChange {
  enum class Kind { kAdded, kChanged, kRemoved };
  std::filesystem::path path;
  Kind kind = Kind::kAdded;
};

/// What update() did.
struct GoldenUpdate {
  int added = 0;
  int changed = 0;
  int removed = 0;
  int unchanged = 0;
  std::vector<GoldenFileChange> files;  ///< every file added, changed or removed, in order
  /// Set when a golden frame could not be written: the update stopped there, and the counts and
  /// files are what it did before (nothing is left half-written: each write is atomic).
  std::optional<Error> write_error;
};

/// Called while check() or update() runs, on the calling thread.
struct GoldenCallbacks {
  /// An entry is about to render (its index in the manifest): progress.
  std::function<void(std::size_t)> entry_started;
  /// check(): an entry's frames compared (and kept), before the next entry renders.
  std::function<void(const GoldenEntryCheck&)> entry_checked;
  /// update(): a golden file added, changed or removed, as it happens.
  std::function<void(const GoldenFileChange&)> file_changed;
  /// Asked before each entry renders and, by update(), before each golden file it writes: when
  /// it says true, the run ends there with the error "interrupted" (ErrorKind::kFailure; update()
  /// as its write_error), every file written so far complete (SIGINT to `dqanim golden`).
  std::function<bool()> stop;
};

class GoldenSuite {
 public:
  /// Reads the manifest at `manifest` (readGoldenManifest(): errors name its line or JSON
  /// pointer), then open(GoldenManifest).
  static Result<GoldenSuite> open(const std::filesystem::path& manifest,
                                  GoldenSuiteOptions options = {});
  /// Loads every entry of `manifest`: its scene read (scene::loadSceneFile(): its own message),
  /// its size applied ("--size 'abc': expected WxH, e.g. 640x480"; "--size 16384x16384: … above
  /// the limit …"), its frames within the scene's ("MANIFEST:3: frame 120 is beyond
  /// scenes/a.json's frames 0:119"), its SceneRenderer opened. Errors: the first entry's that
  /// fails (ErrorKind::kBadInput). No GL starts yet.
  static Result<GoldenSuite> open(GoldenManifest manifest, GoldenSuiteOptions options = {});

  GoldenSuite(GoldenSuite&&) noexcept;
  GoldenSuite& operator=(GoldenSuite&&) noexcept;
  ~GoldenSuite();

  /// The manifest as read, its golden_dir the one in effect (the options' when given).
  const GoldenManifest& manifest() const;
  /// The golden file of frame `frame` of entry `entry` (an index into manifest().entries).
  /// Precondition: entry < manifest().entries.size().
  std::filesystem::path goldenPath(std::size_t entry, int frame) const;

  /// The frames of entry `entry`, in the entry's order, drawn on the shared pool of its size.
  /// Errors: SceneRenderer::render()'s (a mesh: kBadInput; no GL: kFailure), the entry's
  /// location first ("MANIFEST:3: …"). Precondition: entry < manifest().entries.size().
  /// Holds all of the entry's frames; check() and update() take each frame as it is drawn and
  /// hold one at a time.
  Result<std::vector<image::Image>> render(std::size_t entry);

  /// Renders every entry and compares each frame with its golden under the entry's bounds
  /// (image::compareImages(), as `dqanim diff`); a missing golden is a failure, not an error.
  /// Errors (nothing more is compared): render()'s; a golden that exists but is not a readable
  /// PNG; a failing frame or the report that cannot be written (the report leaves nothing
  /// behind); a keep_failures or report folder that is the golden folder or one above it
  /// (ErrorKind::kBadInput: its files would replace golden frames).
  Result<GoldenCheck> check(const GoldenCheckOptions& options = {},
                            const GoldenCallbacks& callbacks = {});

  /// Renders every entry and writes its golden frames as PNG with zlib (as `dqanim render --png
  /// small`), each atomically and only when its bytes change; golden frames in an entry's folder
  /// (frame_*.png) that the entry no longer lists are removed. Each frame is written as it is
  /// drawn (one frame held at a time). Errors: render()'s (what was written before it stays:
  /// the entries before it and the entry's frames before it); a write that fails is
  /// GoldenUpdate::write_error.
  Result<GoldenUpdate> update(const GoldenCallbacks& callbacks = {});

 private:
  struct Impl;
  explicit GoldenSuite(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace dqanim::preview
