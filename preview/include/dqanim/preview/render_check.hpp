#pragma once
/// \file
/// Whether a folder holds a whole render: every frame of the manifest's scene and options
/// (render_manifest.hpp), each the bytes that were written (the SHA-256 each render job records,
/// frame_records.hpp) — what `dqanim verify` reports, after shards on several machines or a
/// killed task. No GL: a recorded frame is judged by its digest alone, so 10^4 frames take well
/// under a second. verifyByRendering() adds the check that no record can give: frames drawn
/// again compare byte for byte.
///
///   auto check = preview::checkRender("out/helix_cube");
///   if (check && !check->complete()) redo(check->toRedo());   // `render --resume` redoes them

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/preview/render_manifest.hpp"
#include "dqanim/scene/frame_range.hpp"

namespace dqanim::preview {

class SceneRenderer;

/// What checkRender() found. Frame lists are increasing frame numbers.
struct RenderCheck {
  RenderIdentity identity;  ///< the manifest's
  /// How the render that was expected differs from the manifest's (describeDifference()); then
  /// every frame there is foreign. Empty when none was expected or they are the same.
  std::string difference;
  int frames = 0;            ///< the render's frame count
  std::vector<int> missing;  ///< no file
  std::vector<int> damaged;  ///< bytes other than recorded, or not a complete PNG
  std::vector<int> foreign;  ///< of another render (another scene or options)
  int recorded = 0;          ///< good frames checked by their recorded SHA-256
  int unrecorded = 0;        ///< good frames with no record (a render killed before its end),
                             ///< checked by decoding
  int sampled = 0;           ///< frames drawn again and compared (checkRenderOf()'s `sample`)
  bool complete() const { return missing.empty() && damaged.empty() && foreign.empty(); }
  /// missing, damaged and foreign together, increasing.
  std::vector<int> toRedo() const;
};

/// Checks `directory` against its manifest and, when given, the identity of the render expected
/// there (renderIdentity() of a scene and options): each frame as checkFrame() judges it.
/// Errors (ErrorKind::kBadInput): "DIR: not a directory", "DIR: no render manifest
/// (.dqanim-render): not a folder dqanim rendered into", a manifest that cannot be read.
Result<RenderCheck> checkRender(const std::filesystem::path& directory,
                                const std::optional<RenderIdentity>& expected = std::nullopt);

/// What `dqanim verify DIR SCENE --sample K` checks: checkRender() of `directory` against the
/// render `renderer` makes (its identity(png)) and, when `sample` > 0 and the manifest is that
/// render's, spreadFrames(sample) of the sequence drawn again (verifyByRendering()): a frame whose
/// bytes differ from the new drawing is damaged, a missing one stays missing; `sampled` says how
/// many were drawn. Errors: checkRender()'s (kBadInput), the renderer's (identity(), drawing).
Result<RenderCheck> checkRenderOf(SceneRenderer& renderer, const std::filesystem::path& directory,
                                  image::PngCompressor png, int sample = 0);

/// `count` frames spread evenly over `range`, first and last included (one: the middle),
/// increasing, without repeats (all of them when count ≥ range.count()).
std::vector<int> spreadFrames(int count, scene::FrameRange range);

/// Draws each of `frames` again with `renderer` and compares its PNG (encoded with `png`) byte for
/// byte with the file in `directory`; returns the frames that differ. Errors: the renderer's.
Result<std::vector<int>> verifyByRendering(SceneRenderer& renderer,
                                           const std::filesystem::path& directory,
                                           const std::vector<int>& frames,
                                           image::PngCompressor png);

/// Increasing frame numbers as their runs of consecutive frames: {5, 6, 7, 20} → 5:7, 20:20.
std::vector<scene::FrameRange> frameRuns(const std::vector<int>& frames);

/// "5:9, 20, 30:31": frameRuns() as --frames-style ranges.
std::string frameRangesText(const std::vector<int>& frames);

}  // namespace dqanim::preview
