// A golden manifest's entries rendered on shared pools and compared or written (see
// golden_suite.hpp).
#include "dqanim/preview/golden_suite.hpp"

#include <algorithm>
#include <functional>
#include <optional>
#include <set>
#include <utility>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/image/diff_report.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/preview/frame_set.hpp"
#include "dqanim/preview/render_pool_cache.hpp"
#include "dqanim/preview/scene_renderer.hpp"
#include "dqanim/scene/image_size.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace dqanim::preview {

namespace fs = std::filesystem;

namespace {

/// An entry with its scene read, sized and checked, its motion built.
struct LoadedEntry {
  const GoldenEntry* entry = nullptr;
  SceneRenderer renderer;
  fs::path golden_dir;  ///< GOLDEN/NAME
  fs::path goldenPath(int frame) const {
    return framePath(golden_dir, frame, renderer.frameCount());
  }
};

Error badInput(std::string message) { return Error{std::move(message), ErrorKind::kBadInput}; }

/// The entry's --size over the scene's output, checked against the policy.
Result<void> applySize(const GoldenEntry& entry, scene::Scene& scene,
                       const policy::Policy& policy) {
  if (entry.size.empty()) return {};
  auto size = scene::parseImageSize(entry.size);
  if (!size) return badInput(entry.where + ": " + size.error().message);
  scene::OutputSettings& out = scene.output;
  out.width = size->width;
  out.height = size->height;
  auto ok = scene::checkImagePixels(out.width, out.height, out.samples, policy);
  if (!ok) return badInput(entry.where + ": --size " + entry.size + ": " + ok.error().message);
  return {};
}

/// Loads one entry (see GoldenSuite::open()).
Result<LoadedEntry> loadEntry(const GoldenEntry& entry, const fs::path& golden_dir,
                              const GoldenSuiteOptions& options) {
  auto loaded = scene::loadSceneFile(entry.scene, options.policy);
  if (!loaded) return badInput(loaded.error().message);
  if (options.warning) {
    for (const std::string& warning : loaded->warnings) options.warning(warning);
  }
  scene::Scene& scene = loaded->scene;
  if (auto ok = applySize(entry, scene, options.policy); !ok) return ok.error();
  const int frame_count = scene.output.frames;
  if (entry.frames.back() >= frame_count) {
    return badInput(entry.where + ": frame " + std::to_string(entry.frames.back()) + " is beyond " +
                    entry.scene.string() + "'s frames 0:" + std::to_string(frame_count - 1));
  }
  SceneRendererOptions renderer_options;
  renderer_options.mesh_import = options.mesh_import;
  renderer_options.policy = options.policy;
  auto renderer = SceneRenderer::open(std::move(scene), renderer_options,
                                      SceneSource{entry.scene.string(), entry.scene, {}});
  if (!renderer) return renderer.error();
  return LoadedEntry{&entry, std::move(*renderer), golden_dir / entry.name};
}

/// Compares a rendered frame with its golden. Errors: a golden that exists but cannot be read.
Result<GoldenFrameCheck> compareFrame(const LoadedEntry& entry, int frame,
                                      const image::Image& actual, const policy::Policy& policy) {
  GoldenFrameCheck result;
  result.frame = frame;
  result.golden = entry.goldenPath(frame);
  std::error_code ec;
  if (!fs::exists(result.golden, ec)) {
    result.missing = true;
    return result;
  }
  auto golden = image::readPng(result.golden, policy);
  if (!golden) return golden.error();
  result.comparison =
      image::compareImages(*golden, actual, entry.entry->bounds, image::DiffImageRequest::kMake);
  return result;
}

/// Writes the actual frame and the diff image of a failing frame under KEEP/NAME/.
Result<void> keepFailure(const fs::path& keep, const LoadedEntry& entry, const image::Image& actual,
                         GoldenFrameCheck& result) {
  const fs::path dir = keep / entry.entry->name;
  std::error_code ec;
  fs::create_directories(dir / "diff", ec);
  if (ec) return Error{(dir / "diff").string() + ": cannot create: " + ec.message()};
  const fs::path name = result.golden.filename();
  if (auto ok = image::writePng(dir / name, actual); !ok) return ok;
  result.actual_path = dir / name;
  if (result.comparison.diff_image) {
    if (auto ok = image::writePng(dir / "diff" / name, *result.comparison.diff_image); !ok) {
      return ok;
    }
    result.diff_path = dir / "diff" / name;
  }
  return {};
}

/// The report page's entry of one compared frame.
image::ReportEntry reportEntry(const GoldenEntry& g, const GoldenFrameCheck& r) {
  image::ReportEntry e;
  e.group = g.name;
  e.name = r.golden.filename().string();
  e.expected_path = r.golden;
  e.actual_path = r.actual_path.value_or(fs::path());
  e.comparison = r.comparison;
  e.diff_path = r.diff_path;
  e.bounds = g.bounds_text.empty() ? "exact" : g.bounds_text;
  return e;
}

/// The report of `check`, written to REPORT/index.html.
Result<fs::path> writeReport(const fs::path& dir, const GoldenManifest& manifest,
                             const GoldenCheck& check, const policy::Policy& policy) {
  image::DiffReport page;
  page.title = "dqanim golden check";
  page.description =
      "manifest " + manifest.path.string() + "\ngolden frames " + manifest.golden_dir.string();
  for (const GoldenEntryCheck& entry : check.entries) {
    for (const GoldenFrameCheck& frame : entry.frames) {
      if (frame.missing) {
        page.missing.push_back({entry.entry->name, frame.golden.filename().string()});
      } else {
        page.entries.push_back(reportEntry(*entry.entry, frame));
      }
    }
  }
  if (auto ok = image::writeDiffReport(dir, page, policy); !ok) return ok.error();
  return dir / "index.html";
}

/// Refuses a folder of check()'s outputs that is the golden folder or one above it.
Result<void> outputUsable(const fs::path& dir, const fs::path& golden) {
  if (dir.empty() || !isSameOrAncestor(dir, golden)) return {};
  return badInput(dir.string() + ": is or contains the golden folder " + golden.string() +
                  "; an output never replaces an input");
}

/// The inputs of a check: every entry's golden frames and its scene's files.
std::vector<InputFile> checkInputs(const std::vector<LoadedEntry>& entries) {
  std::vector<InputFile> inputs;
  for (const LoadedEntry& entry : entries) {
    for (const int frame : entry.entry->frames) {
      inputs.push_back({entry.goldenPath(frame), "a golden frame of " + entry.entry->name});
    }
    for (InputFile& file : entry.renderer.inputFiles()) inputs.push_back(std::move(file));
  }
  return inputs;
}

/// Every folder and file keepFailure() may write under `keep`, checked before any rendering:
/// KEEP/NAME and KEEP/NAME/diff neither the golden folder nor above it, nor an entry's golden
/// folder, above or in one (checkOutputFolderApart(): through links), and each frame file there
/// none of the inputs (a link to a golden frame or a scene is refused, not replaced).
Result<void> keptFilesUsable(const fs::path& keep, const fs::path& golden,
                             const std::vector<LoadedEntry>& entries) {
  if (keep.empty()) return {};
  const std::vector<InputFile> inputs = checkInputs(entries);
  for (const LoadedEntry& entry : entries) {
    const fs::path dir = keep / entry.entry->name;
    for (const fs::path& folder : {dir, dir / "diff"}) {
      if (auto ok = outputUsable(folder, golden); !ok) return ok.error();
      // Not an entry's golden folder, above or in one (OUT/NAME a link to GOLDEN/NAME).
      for (const LoadedEntry& other : entries) {
        const InputFile goldens{other.golden_dir, "the golden folder of " + other.entry->name};
        if (auto ok = checkOutputFolderApart("", folder, goldens); !ok) {
          return badInput(ok.error().message.substr(1));
        }
      }
      for (const int frame : entry.entry->frames) {
        const fs::path file = folder / entry.goldenPath(frame).filename();
        if (auto ok = checkOutputIsNoInput("", file, inputs); !ok) {
          return badInput(ok.error().message.substr(1));
        }
      }
    }
  }
  return {};
}

/// The temporaries a killed run left in `folder` of the entry's frame names (writeFileAtomically()'s
/// ".frame_NNNN.png.PID.N.tmp" whose PID is gone: removeStaleAtomicTemporaries()).
Result<int> removeStaleFrameTemporaries(const fs::path& folder, const LoadedEntry& entry) {
  std::set<std::string> names;
  for (const int frame : entry.entry->frames) {
    names.insert(entry.goldenPath(frame).filename().string());
  }
  return removeStaleAtomicTemporaries(
      folder, [&names](const std::string& destination) { return names.contains(destination); });
}

Error interrupted() { return Error{"interrupted", ErrorKind::kFailure}; }

/// Writes one golden frame when its bytes change; counts it either way.
Result<void> updateFrame(const fs::path& path, const image::Image& frame, GoldenUpdate& update,
                         const GoldenCallbacks& callbacks) {
  image::PngEncodeOptions png;
  png.compressor = image::PngCompressor::kZlib;  // as `dqanim render --png small`
  auto bytes = image::encodePng(frame, png);
  if (!bytes) return bytes.error();
  std::error_code ec;
  const bool existed = fs::exists(path, ec);
  if (existed) {
    // A golden larger than the new encoding differs from it, so reading past that size is never
    // needed: the bound is the new frame's own size (a larger file fails the read: "changed").
    auto old = readFileBounded(path, bytes->size() + 1, "a golden frame");
    if (old && old->size() == bytes->size() &&
        std::equal(old->begin(), old->end(), bytes->begin(),
                   [](char a, std::uint8_t b) { return static_cast<std::uint8_t>(a) == b; })) {
      ++update.unchanged;
      return {};
    }
  }
  if (auto ok = writeFileAtomically(path, *bytes); !ok) return ok;
  using Kind = GoldenFileChange::Kind;
  update.files.push_back({path, existed ? Kind::kChanged : Kind::kAdded});
  ++(existed ? update.changed : update.added);
  if (callbacks.file_changed) callbacks.file_changed(update.files.back());
  return {};
}

/// Removes the golden frames of the entry's folder that it no longer lists.
void removeUnlisted(const LoadedEntry& entry, GoldenUpdate& update,
                    const GoldenCallbacks& callbacks) {
  std::set<fs::path> listed;
  for (const int frame : entry.entry->frames) listed.insert(entry.goldenPath(frame));
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(entry.golden_dir, ec)) {
    const fs::path path = item.path();
    const std::string name = path.filename().string();
    if (name.rfind("frame_", 0) != 0 || path.extension() != ".png" || listed.count(path)) continue;
    if (fs::remove(path, ec)) {
      update.files.push_back({path, GoldenFileChange::Kind::kRemoved});
      ++update.removed;
      if (callbacks.file_changed) callbacks.file_changed(update.files.back());
    }
  }
}

}  // namespace

struct GoldenSuite::Impl {
  GoldenManifest manifest;
  GoldenSuiteOptions options;
  std::vector<LoadedEntry> entries;
  RenderPoolCache pools;

  Impl(GoldenManifest m, GoldenSuiteOptions o)
      : manifest(std::move(m)), options(std::move(o)), pools(options.renderers, options.backend) {}

  /// Renders entry `index` and gives each frame to `each` as it comes (with its place k in the
  /// entry's list), so that an entry's frames are never all held: a long entry costs one frame
  /// at a time, not all of them (2000 frames of 1024×768 were 3.3 GB). An error of `each` ends
  /// the render and is returned as it is; the render's own errors carry the entry's location.
  Result<void> renderEach(
      std::size_t index, const std::function<Result<void>(std::size_t, const image::Image&)>& each);
  /// Compares every frame of one entry (keeping the failing ones under `keep`).
  Result<GoldenEntryCheck> checkEntry(std::size_t index, const fs::path& keep);
};

bool GoldenEntryCheck::passed() const { return failedFrames() == 0; }

std::size_t GoldenEntryCheck::failedFrames() const {
  return static_cast<std::size_t>(std::count_if(
      frames.begin(), frames.end(), [](const GoldenFrameCheck& f) { return !f.passed(); }));
}

bool GoldenCheck::passed() const { return failedEntries() == 0; }

std::size_t GoldenCheck::frameCount() const {
  std::size_t count = 0;
  for (const GoldenEntryCheck& entry : entries) count += entry.frames.size();
  return count;
}

std::size_t GoldenCheck::failedFrames() const {
  std::size_t count = 0;
  for (const GoldenEntryCheck& entry : entries) count += entry.failedFrames();
  return count;
}

std::size_t GoldenCheck::failedEntries() const {
  return static_cast<std::size_t>(std::count_if(
      entries.begin(), entries.end(), [](const GoldenEntryCheck& e) { return !e.passed(); }));
}

Result<GoldenSuite> GoldenSuite::open(const fs::path& manifest, GoldenSuiteOptions options) {
  auto read = readGoldenManifest(manifest);
  if (!read) return badInput(read.error().message);
  return open(std::move(*read), std::move(options));
}

Result<GoldenSuite> GoldenSuite::open(GoldenManifest manifest, GoldenSuiteOptions options) {
  if (!options.golden_dir.empty()) manifest.golden_dir = options.golden_dir;
  auto impl = std::make_unique<Impl>(std::move(manifest), std::move(options));
  for (const GoldenEntry& entry : impl->manifest.entries) {
    auto loaded = loadEntry(entry, impl->manifest.golden_dir, impl->options);
    if (!loaded) return loaded.error();
    impl->pools.expectFrames(loaded->renderer.scene().output,
                             static_cast<int>(entry.frames.size()));
    impl->entries.push_back(std::move(*loaded));
  }
  return GoldenSuite(std::move(impl));
}

GoldenSuite::GoldenSuite(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GoldenSuite::GoldenSuite(GoldenSuite&&) noexcept = default;
GoldenSuite& GoldenSuite::operator=(GoldenSuite&&) noexcept = default;
GoldenSuite::~GoldenSuite() = default;

const GoldenManifest& GoldenSuite::manifest() const { return impl_->manifest; }

fs::path GoldenSuite::goldenPath(std::size_t entry, int frame) const {
  DQANIM_ASSERT(entry < impl_->entries.size(),
                "dqanim::preview::GoldenSuite::goldenPath(): no such entry");
  return impl_->entries[entry].goldenPath(frame);
}

Result<std::vector<image::Image>> GoldenSuite::render(std::size_t index) {
  DQANIM_ASSERT(index < impl_->entries.size(),
                "dqanim::preview::GoldenSuite::render(): no such entry");
  std::vector<image::Image> frames;
  auto ran = impl_->renderEach(index, [&frames](std::size_t, const image::Image& frame) {
    frames.push_back(frame);
    return Result<void>();
  });
  if (!ran) return ran.error();
  return frames;
}

Result<void> GoldenSuite::Impl::renderEach(
    std::size_t index, const std::function<Result<void>(std::size_t, const image::Image&)>& each) {
  LoadedEntry& loaded = entries[index];
  const std::string where = loaded.entry->where + ": ";
  auto pool = pools.poolFor(loaded.renderer.scene().output);
  if (!pool) return Error{where + pool.error().message, pool.error().kind};
  FrameFilesOptions files;
  files.write = false;
  files.frame_list = loaded.entry->frames;
  files.pool = *pool;
  std::size_t k = 0;
  std::optional<Error> failed;  // each's error, returned without the entry's location
  RenderJobCallbacks callbacks;
  callbacks.frame_sink = [&](const image::Image& frame) -> Result<void> {
    auto ok = each(k++, frame);
    if (!ok) failed = ok.error();
    return ok;
  };
  auto ran = loaded.renderer.render(files, callbacks);
  if (failed) return *failed;
  if (!ran) return Error{where + ran.error().message, ran.error().kind};
  return {};
}

Result<GoldenEntryCheck> GoldenSuite::Impl::checkEntry(std::size_t index, const fs::path& keep) {
  const LoadedEntry& entry = entries[index];
  GoldenEntryCheck check;
  check.entry = entry.entry;
  auto ran = renderEach(index, [&](std::size_t k, const image::Image& frame) -> Result<void> {
    auto result = compareFrame(entry, entry.entry->frames[k], frame, options.policy);
    if (!result) return result.error();
    if (!result->passed() && !keep.empty() && !result->missing) {
      if (auto ok = keepFailure(keep, entry, frame, *result); !ok) return ok.error();
    }
    result->comparison.diff_image.reset();
    check.frames.push_back(std::move(*result));
    return {};
  });
  if (!ran) return ran.error();
  return check;
}

Result<GoldenCheck> GoldenSuite::check(const GoldenCheckOptions& options,
                                       const GoldenCallbacks& callbacks) {
  const fs::path& golden = impl_->manifest.golden_dir;
  for (const fs::path& dir : {options.keep_failures, options.report}) {
    if (auto ok = outputUsable(dir, golden); !ok) return ok.error();
  }
  fs::path keep = options.keep_failures;
  if (keep.empty() && !options.report.empty()) keep = options.report / "frames";
  if (auto ok = keptFilesUsable(keep, golden, impl_->entries); !ok) return ok.error();
  if (!keep.empty()) {
    for (const LoadedEntry& entry : impl_->entries) {
      const fs::path dir = keep / entry.entry->name;
      for (const fs::path& folder : {dir, dir / "diff"}) {
        if (auto removed = removeStaleFrameTemporaries(folder, entry); !removed) {
          return removed.error();
        }
      }
    }
  }
  GoldenCheck check;
  for (std::size_t k = 0; k < impl_->entries.size(); ++k) {
    if (callbacks.stop && callbacks.stop()) return interrupted();
    if (callbacks.entry_started) callbacks.entry_started(k);
    auto entry = impl_->checkEntry(k, keep);
    if (!entry) return entry.error();
    check.entries.push_back(std::move(*entry));
    if (callbacks.entry_checked) callbacks.entry_checked(check.entries.back());
  }
  if (!options.report.empty()) {
    auto page = writeReport(options.report, impl_->manifest, check, impl_->options.policy);
    if (!page) return page.error();
    check.report = *page;
  }
  return check;
}

Result<GoldenUpdate> GoldenSuite::update(const GoldenCallbacks& callbacks) {
  GoldenUpdate update;
  for (std::size_t k = 0; k < impl_->entries.size(); ++k) {
    if (callbacks.stop && callbacks.stop()) {
      update.write_error = interrupted();
      return update;
    }
    if (callbacks.entry_started) callbacks.entry_started(k);
    const LoadedEntry& entry = impl_->entries[k];
    std::error_code ec;
    fs::create_directories(entry.golden_dir, ec);
    if (auto removed = removeStaleFrameTemporaries(entry.golden_dir, entry); !removed) {
      update.write_error = removed.error();
      return update;
    }
    // Each frame is written as it comes (never all of an entry's frames at once); a write that
    // fails, or a signal, ends the update with the frames before it written, as an entry's
    // failure leaves the entries before it.
    std::optional<Error> write_error;
    auto ran = impl_->renderEach(k, [&](std::size_t i, const image::Image& frame) -> Result<void> {
      if (callbacks.stop && callbacks.stop()) {
        write_error = interrupted();
        return *write_error;
      }
      auto ok = updateFrame(entry.goldenPath(entry.entry->frames[i]), frame, update, callbacks);
      if (!ok) write_error = ok.error();
      return ok;
    });
    if (write_error) {
      update.write_error = *write_error;
      return update;
    }
    if (!ran) return ran.error();
    removeUnlisted(entry, update, callbacks);
  }
  return update;
}

}  // namespace dqanim::preview
