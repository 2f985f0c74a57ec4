// `dqanim golden check|update MANIFEST`: a whole golden suite in one process (docs/golden.md).
// The manifest is read by golden_manifest.hpp, the frames rendered by golden_render.hpp on shared
// pools, compared by the diff library (image/image_compare.hpp); this file prints and writes.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/comparison_output.hpp"
#include "cli/golden_manifest.hpp"
#include "cli/golden_render.hpp"
#include "cli/scene_support.hpp"
#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/image/diff_report.hpp"
#include "dqanim/image/png.hpp"

namespace dqanim::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct GoldenArguments {
  std::string manifest;
  std::string golden;  // empty: the manifest's
  std::string out;     // check: where actual frames and diff images of failing frames go
  std::string report;  // check: the HTML report's folder
  bool json = false;
  bool verbose = false;
  int jobs = 0;
  std::string gl;
};

constexpr const char* kCheckDescription =
    "Render every entry of a golden manifest in this process and compare each frame with its\n"
    "golden image.\n"
    "\n"
    "MANIFEST lists scenes, frames, sizes and bounds, as plain lines\n"
    "  scenes/helix_cube.json  0,59,119  --size 160x120 --threshold 2 --max-pixels 0.25%\n"
    "or as JSON ({\"entries\": [{\"scene\", \"frames\", \"size\", \"bounds\", \"name\"}]});\n"
    "docs/golden.md has both. The bounds are those of `dqanim diff`; none is an exact\n"
    "comparison. Entry NAME's golden frames are GOLDEN/NAME/frame_NNNN.png (GOLDEN: the\n"
    "manifest's folder, or --golden), named as `dqanim render` names them.\n"
    "\n"
    "All entries share one render pool per image size: the GL library, the contexts and the\n"
    "compiled programs are made once, so a suite costs its frames, not one start-up per frame.\n"
    "\n"
    "Output: one block per entry with a failing frame (the failures, and with --out the paths of\n"
    "the actual frame and its diff image), then a summary line; --verbose adds the passing\n"
    "entries; --json prints one JSON object instead (result, exit_code, manifest, golden,\n"
    "entries [{name, scene, result, images [as dqanim diff --json], missing}], failures,\n"
    "report). --report DIR writes a page to look at, DIR/index.html: every frame in a table,\n"
    "worst first, and each failing one's golden, actual and diff image side by side with a\n"
    "slider between golden and actual (docs/diff.md, \"Report\"); the failing frames are kept\n"
    "under DIR/frames/ unless --out says where.\n"
    "\n"
    "Exit status: 0 every frame within its bounds, 1 some frame different or its golden missing\n"
    "(`dqanim golden update MANIFEST` renders it), 2 unusable input (a bad manifest or scene, a\n"
    "golden that is not a readable PNG) or no GL.\n"
    "\n"
    "Examples:\n"
    "  dqanim golden check tests/golden/manifest.txt\n"
    "  dqanim golden check suite.json --out /tmp/golden-out --json";

constexpr const char* kUpdateDescription =
    "Render every entry of a golden manifest and write its golden frames, GOLDEN/NAME/\n"
    "frame_NNNN.png (PNG with zlib, as `dqanim render --png small`). A file is rewritten only\n"
    "when its bytes change; golden frames of an entry that the manifest no longer lists are\n"
    "removed. Every frame added, changed or removed is printed, then a summary.\n"
    "\n"
    "Exit status: 0 done, 1 a write failed, 2 unusable input or no GL.\n"
    "\n"
    "Example:\n"
    "  dqanim golden update tests/golden/manifest.txt";

/// A manifest's entries loaded, or the exit code of the failure (already reported).
struct Suite {
  GoldenManifest manifest;
  std::vector<LoadedEntry> entries;
};

std::optional<Suite> loadSuite(const GoldenArguments& args) {
  auto manifest = readGoldenManifest(args.manifest);
  if (!manifest) {
    std::cerr << "dqanim golden: " << manifest.error().message << "\n";
    return std::nullopt;
  }
  if (!args.golden.empty()) manifest->golden_dir = args.golden;
  auto entries = loadEntries(*manifest, manifest->golden_dir);
  if (!entries) return std::nullopt;
  return Suite{std::move(*manifest), std::move(*entries)};
}

/// One entry's frames, or the exit code of a failure (reported).
Result<std::vector<image::Image>> renderOrReport(LoadedEntry& entry, ScenePools& pools) {
  auto frames = renderEntry(entry, pools);
  if (!frames) {
    std::cerr << "dqanim golden: " << entry.entry->where << ": " << frames.error().message << "\n";
  }
  return frames;
}

// ---------------------------------------------------------------------------------------------
// check

/// One compared frame of an entry.
struct FrameResult {
  int frame = 0;
  fs::path golden;
  image::ImageComparison comparison;
  bool missing = false;  ///< no golden file
  std::optional<fs::path> actual_path, diff_path;
};

/// Compares a rendered frame with its golden. Errors: a golden that exists but cannot be read.
Result<FrameResult> compareFrame(const LoadedEntry& entry, int frame, const image::Image& actual) {
  FrameResult result;
  result.frame = frame;
  result.golden = entry.goldenPath(frame);
  std::error_code ec;
  if (!fs::exists(result.golden, ec)) {
    result.missing = true;
    return result;
  }
  auto golden = image::readPng(result.golden, commandPolicy());
  if (!golden) return golden.error();
  result.comparison =
      image::compareImages(*golden, actual, entry.entry->bounds, image::DiffImageRequest::kMake);
  return result;
}

/// Writes the actual frame and the diff image of a failing frame under OUT/NAME/.
Result<void> keepFailure(const fs::path& out, const LoadedEntry& entry, const image::Image& actual,
                         FrameResult& result) {
  const fs::path dir = out / entry.entry->name;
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

bool passed(const FrameResult& r) { return !r.missing && r.comparison.passed(); }

/// The check's outcome, printed as text or JSON at the end.
class CheckReport {
 public:
  explicit CheckReport(const GoldenArguments& args, const Suite& suite) : args_(args) {
    page_.title = "dqanim golden check";
    page_.description =
        "manifest " + args.manifest + "\ngolden frames " + suite.manifest.golden_dir.string();
    out_["report"] = nullptr;
    out_["manifest"] = args.manifest;
    out_["golden"] = suite.manifest.golden_dir.string();
    out_["entries"] = json::array();
    out_["failures"] = json::array();
  }

  void entry(const LoadedEntry& e, const std::vector<FrameResult>& results) {
    const GoldenEntry& g = *e.entry;
    json j{{"name", g.name}, {"scene", g.scene.string()}, {"bounds", g.bounds_text}};
    j["images"] = json::array();
    j["missing"] = json::array();
    bool ok = true;
    std::vector<std::string> lines;
    for (const FrameResult& r : results) {
      ++frames_;
      const std::string file = r.golden.filename().string();
      addToPage(g, r, file);
      if (r.missing) {
        j["missing"].push_back(r.golden.string());
        lines.push_back(file + ": no golden frame " + r.golden.string() +
                        " (dqanim golden update renders it)");
      } else {
        json image = imageJson(file, r.golden, r.actual_path.value_or(fs::path()), r.comparison,
                               g.bounds, r.diff_path);
        if (!r.actual_path) image["actual"] = nullptr;  // kept only with --out, when failing
        j["images"].push_back(std::move(image));
        for (const std::string& f : r.comparison.failures) lines.push_back(file + ": " + f);
        if (!r.comparison.passed() && r.actual_path) {
          lines.push_back("  actual: " + r.actual_path->string());
        }
        if (!r.comparison.passed() && r.diff_path) {
          lines.push_back("  diff image: " + r.diff_path->string());
        }
      }
      if (!passed(r)) {
        ok = false;
        ++failed_frames_;
      }
    }
    j["result"] = ok ? "pass" : "different";
    for (const std::string& line : lines) {
      if (line.rfind("  ", 0) != 0) out_["failures"].push_back(g.name + ": " + line);
    }
    out_["entries"].push_back(std::move(j));
    if (!ok) ++failed_entries_;
    if (args_.json || (ok && !args_.verbose)) return;
    std::cout << g.name << ": " << (ok ? "ok" : "DIFFERENT") << " ("
              << countText(results.size(), "frame") << ", " << g.scene.string()
              << (g.bounds_text.empty() ? ", exact" : ", " + g.bounds_text) << ")\n";
    for (const std::string& line : lines) std::cout << "  " << line << "\n";
  }

  /// Writes the --report page. Errors: it cannot be written (nothing of it is left).
  Result<void> writePage() {
    const fs::path dir(args_.report);
    if (auto ok = image::writeDiffReport(dir, page_, commandPolicy()); !ok) return ok;
    out_["report"] = (dir / "index.html").string();
    if (!args_.json) std::cout << "report: " << (dir / "index.html").string() << "\n";
    return {};
  }

  int finish(std::size_t entries, double seconds) {
    const bool ok = failed_entries_ == 0;
    const int code = ok ? kExitSuccess : kExitFailure;
    if (args_.json) {
      out_["result"] = ok ? "pass" : "different";
      out_["exit_code"] = code;
      std::cout << out_.dump(2) << "\n";
      return code;
    }
    std::cout << "dqanim golden: " << countText(entries, "entry", "entries") << ", "
              << countText(frames_, "frame") << ": ";
    if (ok) {
      std::cout << "all within their bounds";
    } else {
      std::cout << failed_entries_ << (failed_entries_ == 1 ? " entry differs" : " entries differ")
                << " (" << countText(failed_frames_, "frame") << ") — DIFFERENT";
    }
    std::cout << " (" << formatSeconds(seconds, 2) << ")\n";
    if (!ok && args_.out.empty()) {
      std::cout << "  --out DIR keeps the actual frames and diff images of the failing frames\n";
    }
    return code;
  }

 private:
  void addToPage(const GoldenEntry& g, const FrameResult& r, const std::string& file) {
    if (args_.report.empty()) return;
    if (r.missing) {
      page_.missing.push_back({g.name, file});
      return;
    }
    image::ReportEntry e;
    e.group = g.name;
    e.name = file;
    e.expected_path = r.golden;
    e.actual_path = r.actual_path.value_or(fs::path());
    e.comparison = r.comparison;
    e.diff_path = r.diff_path;
    e.bounds = g.bounds_text.empty() ? "exact" : g.bounds_text;
    page_.entries.push_back(std::move(e));
  }

  const GoldenArguments& args_;
  image::DiffReport page_;
  json out_;
  std::size_t frames_ = 0, failed_frames_ = 0, failed_entries_ = 0;
};

/// Compares every frame of one entry (writing the failing ones under --out).
Result<std::vector<FrameResult>> checkEntry(const GoldenArguments& args, const LoadedEntry& entry,
                                            const std::vector<image::Image>& frames) {
  std::vector<FrameResult> results;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    auto result = compareFrame(entry, entry.entry->frames[k], frames[k]);
    if (!result) return result.error();
    if (!passed(*result) && !args.out.empty() && !result->missing) {
      if (auto ok = keepFailure(args.out, entry, frames[k], *result); !ok) return ok.error();
    }
    result->comparison.diff_image.reset();
    results.push_back(std::move(*result));
  }
  return results;
}

/// Refuses an --out or --report folder that is the golden folder or one above it: the actual
/// frames written under it would replace golden frames.
bool outputsUsable(const GoldenArguments& args, const fs::path& golden) {
  for (const auto& [option, dir] : {std::pair{"--out", args.out}, {"--report", args.report}}) {
    if (dir.empty() || !isSameOrAncestor(dir, golden)) continue;
    std::cerr << "dqanim golden: " << option << " " << dir << ": is or contains the golden folder "
              << golden.string() << "; an output never replaces an input\n";
    return false;
  }
  return true;
}

int runCheck(GoldenArguments args) {
  const auto start = std::chrono::steady_clock::now();
  auto suite = loadSuite(args);
  if (!suite) return kExitBadInput;
  if (!outputsUsable(args, suite->manifest.golden_dir)) return kExitBadInput;
  if (!args.report.empty() && args.out.empty()) {
    args.out = (fs::path(args.report) / "frames").string();
  }
  const std::optional<renderer::GlBackend> backend = glBackendOption(args.gl);
  if (!backend) return kExitBadInput;
  ScenePools pools = suitePools(suite->entries, args.jobs, *backend);
  CheckReport report(args, *suite);
  for (LoadedEntry& entry : suite->entries) {
    auto frames = renderOrReport(entry, pools);
    if (!frames) return kExitBadInput;
    auto results = checkEntry(args, entry, *frames);
    if (!results) {
      std::cerr << "dqanim golden: " << results.error().message << "\n";
      return kExitBadInput;
    }
    report.entry(entry, *results);
  }
  if (!args.report.empty()) {
    if (auto ok = report.writePage(); !ok) {
      std::cerr << "dqanim golden: " << ok.error().message << "\n";
      return kExitBadInput;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report.finish(suite->entries.size(), seconds);
}

// ---------------------------------------------------------------------------------------------
// update

struct UpdateCounts {
  int added = 0, changed = 0, unchanged = 0, removed = 0;
};

/// Writes one golden frame when its bytes change.
Result<void> updateFrame(const fs::path& path, const image::Image& frame, UpdateCounts& counts) {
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
      ++counts.unchanged;
      return {};
    }
  }
  if (auto ok = writeFileAtomically(path, *bytes); !ok) return ok;
  std::cout << (existed ? "changed: " : "added:   ") << path.string() << "\n";
  ++(existed ? counts.changed : counts.added);
  return {};
}

/// Removes the golden frames of the entry's folder that it no longer lists.
void removeUnlisted(const LoadedEntry& entry, UpdateCounts& counts) {
  std::set<fs::path> listed;
  for (const int frame : entry.entry->frames) listed.insert(entry.goldenPath(frame));
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(entry.golden_dir, ec)) {
    const fs::path path = item.path();
    const std::string name = path.filename().string();
    if (name.rfind("frame_", 0) != 0 || path.extension() != ".png" || listed.count(path)) continue;
    if (fs::remove(path, ec)) {
      std::cout << "removed: " << path.string() << "\n";
      ++counts.removed;
    }
  }
}

int runUpdate(const GoldenArguments& args) {
  auto suite = loadSuite(args);
  if (!suite) return kExitBadInput;
  const std::optional<renderer::GlBackend> backend = glBackendOption(args.gl);
  if (!backend) return kExitBadInput;
  ScenePools pools = suitePools(suite->entries, args.jobs, *backend);
  UpdateCounts counts;
  for (LoadedEntry& entry : suite->entries) {
    auto frames = renderOrReport(entry, pools);
    if (!frames) return kExitBadInput;
    std::error_code ec;
    fs::create_directories(entry.golden_dir, ec);
    for (std::size_t k = 0; k < frames->size(); ++k) {
      if (auto ok = updateFrame(entry.goldenPath(entry.entry->frames[k]), (*frames)[k], counts);
          !ok) {
        std::cerr << "dqanim golden: " << ok.error().message << "\n";
        return kExitFailure;
      }
    }
    removeUnlisted(entry, counts);
  }
  std::cout << "dqanim golden: " << counts.added << " added, " << counts.changed << " changed, "
            << counts.removed << " removed, " << counts.unchanged << " unchanged\n";
  return kExitSuccess;
}

void addSharedOptions(CLI::App& sub, GoldenArguments& args) {
  sub.add_option("MANIFEST", args.manifest, "the suite: plain lines or JSON (docs/golden.md)")
      ->required();
  sub.add_option("--golden", args.golden,
                 "folder of the golden frames (default: the manifest's, or its \"golden\")");
  sub.add_option("-j,--jobs", args.jobs,
                 "renderers drawing at once (default: as many as the suite can use)")
      ->check(CLI::Range(1, renderer::kMaxRenderPoolSize));
  sub.add_option("--gl", args.gl, "GL backend: osmesa or egl (default: OSMesa, else EGL)")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}));
}

}  // namespace

void addGoldenCommand(CLI::App& app, int& exit_code) {
  CLI::App* golden = app.add_subcommand(
      "golden", "Check or update a whole suite of golden frames in one process (docs/golden.md).");
  golden->require_subcommand(1);
  auto check_args = std::make_shared<GoldenArguments>();
  CLI::App* check = golden->add_subcommand("check", kCheckDescription);
  addSharedOptions(*check, *check_args);
  check->add_option("--out", check_args->out,
                    "write the actual frame and diff image of each failing frame under DIR/NAME/");
  check->add_option("--report", check_args->report,
                    "write an HTML report to look at, DIR/index.html (docs/diff.md, \"Report\")");
  check->add_flag("--json", check_args->json, "print the outcome as one JSON object on stdout");
  check->add_flag("--verbose", check_args->verbose, "also print the entries within their bounds");
  check->callback([check_args, &exit_code] { exit_code = runCheck(*check_args); });
  auto update_args = std::make_shared<GoldenArguments>();
  CLI::App* update = golden->add_subcommand("update", kUpdateDescription);
  addSharedOptions(*update, *update_args);
  update->callback([update_args, &exit_code] { exit_code = runUpdate(*update_args); });
}

}  // namespace dqanim::cli
