// Rendering a golden manifest's entries on shared pools (see golden_render.hpp).
#include "cli/golden_render.hpp"

#include <iostream>

#include "cli/commands.hpp"
#include "cli/mesh_import_mode.hpp"
#include "dqanim/preview/frame_set.hpp"

namespace dqanim::cli {
namespace {

namespace fs = std::filesystem;

/// Loads one entry; prints the problem and returns nothing.
std::optional<LoadedEntry> loadEntry(const GoldenEntry& entry, const fs::path& golden_dir) {
  auto input = loadSceneInput(entry.scene.string());
  if (!input) return std::nullopt;
  if (!applyOutputOptions(input->scene, entry.size, 0)) return std::nullopt;
  const int frame_count = input->scene.output.frames;
  if (entry.frames.back() >= frame_count) {
    std::cerr << "dqanim: " << entry.where << ": frame " << entry.frames.back() << " is beyond "
              << entry.scene.string() << "'s frames 0:" << frame_count - 1 << "\n";
    return std::nullopt;
  }
  preview::SceneRendererOptions options;
  options.mesh_import = isolatedMeshImport();
  options.policy = commandPolicy();
  auto renderer =
      preview::SceneRenderer::open(std::move(input->scene), options,
                                   preview::SceneSource{input->path.string(), input->path, {}});
  if (!renderer) {
    std::cerr << "dqanim: " << renderer.error().message << "\n";
    return std::nullopt;
  }
  return LoadedEntry{&entry, std::move(*renderer), golden_dir / entry.name};
}

}  // namespace

fs::path LoadedEntry::goldenPath(int frame) const {
  return preview::framePath(golden_dir, frame, renderer.frameCount());
}

std::optional<std::vector<LoadedEntry>> loadEntries(const GoldenManifest& manifest,
                                                    const fs::path& golden_dir) {
  std::vector<LoadedEntry> loaded;
  for (const GoldenEntry& entry : manifest.entries) {
    auto one = loadEntry(entry, golden_dir);
    if (!one) return std::nullopt;
    loaded.push_back(std::move(*one));
  }
  return loaded;
}

ScenePools suitePools(const std::vector<LoadedEntry>& entries, int jobs,
                      renderer::GlBackend backend) {
  ScenePools pools(jobs, backend);
  for (const LoadedEntry& e : entries) {
    pools.expectFrames(e.renderer.scene().output, static_cast<int>(e.entry->frames.size()));
  }
  return pools;
}

Result<std::vector<image::Image>> renderEntry(LoadedEntry& loaded, ScenePools& pools) {
  auto pool = pools.poolFor(loaded.renderer.scene().output);
  if (!pool) return pool.error();
  preview::FrameFilesOptions files;
  files.write = false;
  files.frame_list = loaded.entry->frames;
  files.pool = *pool;
  std::vector<image::Image> frames;
  preview::RenderJobCallbacks callbacks;
  callbacks.frame_sink = [&frames](const image::Image& frame) {
    frames.push_back(frame);
    return Result<void>();
  };
  if (auto ran = loaded.renderer.render(files, callbacks); !ran) return ran.error();
  return frames;
}

}  // namespace dqanim::cli
