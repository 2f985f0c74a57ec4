#pragma once
/// \file
/// The frames of a golden manifest's entries, rendered in this process on shared render pools
/// (scene_pools.hpp): one pool per image size and sample count, kept for the whole suite, so that the GL library,
/// the contexts and the compiled programs are made once instead of once per scene or frame
/// (`dqanim golden check` and `update`; docs/golden.md). The frames are those of `dqanim render
/// SCENE --size WxH --frames i:i`, byte for byte (the same RenderJob draws them).

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "cli/golden_manifest.hpp"
#include "cli/scene_pools.hpp"
#include "cli/scene_support.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/preview/scene_renderer.hpp"
#include "dqanim/renderer/gl_backend.hpp"
#include "dqanim/renderer/render_pool.hpp"

namespace dqanim::cli {

/// An entry with its scene read, sized and checked, its motion built.
struct LoadedEntry {
  const GoldenEntry* entry = nullptr;
  preview::SceneRenderer renderer;
  std::filesystem::path golden_dir;  ///< GOLDEN/NAME
  /// The golden file of frame `index` of the entry (named as `dqanim render` names it).
  std::filesystem::path goldenPath(int frame) const;
};

/// Loads every entry (before anything is rendered, so that a bad entry costs no rendering).
/// Prints the problem ("dqanim: ENTRY: …", or the scene's own message) and returns nothing on
/// the first entry whose scene cannot be read, whose size is bad or whose frames are beyond the
/// scene's.
std::optional<std::vector<LoadedEntry>> loadEntries(const GoldenManifest& manifest,
                                                    const std::filesystem::path& golden_dir);

/// The pools for the entries (their frames announced to each size's pool).
ScenePools suitePools(const std::vector<LoadedEntry>& entries, int jobs,
                      renderer::GlBackend backend);

/// The entry's frames, in the entry's order. Errors: as `dqanim render` (a mesh, no GL);
/// ErrorKind tells which.
Result<std::vector<image::Image>> renderEntry(LoadedEntry& loaded, ScenePools& pools);

}  // namespace dqanim::cli
