// `dqanim golden check|update MANIFEST`: a whole golden suite in one process (docs/golden.md).
// The suite is the library's (preview/golden_suite.hpp: the manifest read, the entries rendered
// on shared pools, compared, kept, written); this file has the options, the words, the JSON and
// the exit codes.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/mesh_import_mode.hpp"
#include "cli/scene_support.hpp"
#include "dqanim/common/message_text.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/preview/comparison_json.hpp"
#include "dqanim/preview/golden_suite.hpp"
#include "dqanim/renderer/render_pool.hpp"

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

/// The suite of the manifest with its entries loaded, or nothing (the problem printed).
std::optional<preview::GoldenSuite> openSuite(const GoldenArguments& args,
                                              renderer::GlBackend backend) {
  auto manifest = preview::readGoldenManifest(args.manifest);
  if (!manifest) {
    std::cerr << "dqanim golden: " << manifest.error().message << "\n";
    return std::nullopt;
  }
  preview::GoldenSuiteOptions options;
  options.golden_dir = args.golden;
  options.renderers = args.jobs;
  options.backend = backend;
  options.policy = commandPolicy();
  options.mesh_import = isolatedMeshImport();
  options.warning = [](const std::string& warning) { std::cerr << "dqanim: " << warning << "\n"; };
  auto suite = preview::GoldenSuite::open(std::move(*manifest), std::move(options));
  if (!suite) {
    std::cerr << "dqanim: " << suite.error().message << "\n";
    return std::nullopt;
  }
  return std::move(*suite);
}

// ---------------------------------------------------------------------------------------------
// check

/// An entry's lines: each failure as `dqanim diff` words it, and the paths of the kept files.
std::vector<std::string> failureLines(const preview::GoldenEntryCheck& entry) {
  std::vector<std::string> lines;
  for (const preview::GoldenFrameCheck& r : entry.frames) {
    const std::string file = r.golden.filename().string();
    if (r.missing) {
      lines.push_back(file + ": no golden frame " + r.golden.string() +
                      " (dqanim golden update renders it)");
      continue;
    }
    for (const std::string& f : r.comparison.failures) lines.push_back(file + ": " + f);
    if (!r.comparison.passed() && r.actual_path) {
      lines.push_back("  actual: " + r.actual_path->string());
    }
    if (!r.comparison.passed() && r.diff_path) {
      lines.push_back("  diff image: " + r.diff_path->string());
    }
  }
  return lines;
}

/// The entry's block of the text output: unless it passed (without --verbose).
void printEntry(const GoldenArguments& args, const preview::GoldenEntryCheck& entry) {
  const preview::GoldenEntry& g = *entry.entry;
  const bool ok = entry.passed();
  if (args.json || (ok && !args.verbose)) return;
  // The name and the paths come from the manifest: escaped, so that they stay one line each.
  std::cout << nameForMessage(g.name) << ": " << (ok ? "ok" : "DIFFERENT") << " ("
            << countText(entry.frames.size(), "frame") << ", "
            << sanitizeForMessage(g.scene.string())
            << (g.bounds_text.empty() ? ", exact" : ", " + g.bounds_text) << ")\n";
  for (const std::string& line : failureLines(entry)) {
    std::cout << "  " << sanitizeForMessage(line) << "\n";
  }
}

/// An entry in the --json output.
json entryJson(const preview::GoldenEntryCheck& entry) {
  const preview::GoldenEntry& g = *entry.entry;
  json j{{"name", g.name}, {"scene", g.scene.string()}, {"bounds", g.bounds_text}};
  j["images"] = json::array();
  j["missing"] = json::array();
  for (const preview::GoldenFrameCheck& r : entry.frames) {
    if (r.missing) {
      j["missing"].push_back(r.golden.string());
      continue;
    }
    json image = preview::comparisonJson(r.golden.filename().string(), r.golden,
                                         r.actual_path.value_or(fs::path()), r.comparison, g.bounds,
                                         r.diff_path);
    if (!r.actual_path) image["actual"] = nullptr;  // kept only with --out, when failing
    j["images"].push_back(std::move(image));
  }
  j["result"] = entry.passed() ? "pass" : "different";
  return j;
}

/// The --json output of the whole check.
json checkJson(const GoldenArguments& args, const preview::GoldenSuite& suite,
               const preview::GoldenCheck& check) {
  json out;
  out["report"] = check.report ? json(check.report->string()) : json(nullptr);
  out["manifest"] = args.manifest;
  out["golden"] = suite.manifest().golden_dir.string();
  out["entries"] = json::array();
  out["failures"] = json::array();
  for (const preview::GoldenEntryCheck& entry : check.entries) {
    out["entries"].push_back(entryJson(entry));
    for (const std::string& line : failureLines(entry)) {
      if (line.rfind("  ", 0) != 0) out["failures"].push_back(entry.entry->name + ": " + line);
    }
  }
  out["result"] = check.passed() ? "pass" : "different";
  out["exit_code"] = check.passed() ? kExitSuccess : kExitFailure;
  return out;
}

/// The summary line (or the JSON) and the exit code.
int finishCheck(const GoldenArguments& args, const preview::GoldenSuite& suite,
                const preview::GoldenCheck& check, double seconds) {
  const bool ok = check.passed();
  const int code = ok ? kExitSuccess : kExitFailure;
  if (args.json) {
    std::cout << checkJson(args, suite, check).dump(2) << "\n";
    return code;
  }
  if (check.report) std::cout << "report: " << check.report->string() << "\n";
  const std::size_t failed = check.failedEntries();
  std::cout << "dqanim golden: " << countText(check.entries.size(), "entry", "entries") << ", "
            << countText(check.frameCount(), "frame") << ": ";
  if (ok) {
    std::cout << "all within their bounds";
  } else {
    std::cout << failed << (failed == 1 ? " entry differs" : " entries differ") << " ("
              << countText(check.failedFrames(), "frame") << ") — DIFFERENT";
  }
  std::cout << " (" << formatSeconds(seconds, 2) << ")\n";
  if (!ok && args.out.empty() && args.report.empty()) {  // --report keeps them under DIR/frames
    std::cout << "  --out DIR keeps the actual frames and diff images of the failing frames\n";
  }
  return code;
}

/// Refuses an --out or --report folder that is the golden folder or one above it: the actual
/// frames written under it would replace golden frames. (The library then checks every entry
/// folder and frame under it: preview::GoldenSuite::check().)
bool outputsUsable(const GoldenArguments& args, const fs::path& golden) {
  for (const auto& [option, dir] : {std::pair{"--out", args.out}, {"--report", args.report}}) {
    if (dir.empty() || !isSameOrAncestor(dir, golden)) continue;
    std::cerr << "dqanim golden: " << option << " " << dir << ": is or contains the golden folder "
              << golden.string() << "; an output never replaces an input\n";
    return false;
  }
  return true;
}

int runCheck(const GoldenArguments& args) {
  const auto start = std::chrono::steady_clock::now();
  const std::optional<renderer::GlBackend> backend = glBackendOption(args.gl);
  if (!backend) return kExitBadInput;
  std::optional<preview::GoldenSuite> suite = openSuite(args, *backend);
  if (!suite) return kExitBadInput;
  if (!outputsUsable(args, suite->manifest().golden_dir)) return kExitBadInput;
  preview::GoldenCheckOptions options;
  options.keep_failures = args.out;
  options.report = args.report;
  preview::GoldenCallbacks callbacks;
  callbacks.entry_checked = [&args](const preview::GoldenEntryCheck& e) { printEntry(args, e); };
  // SIGINT/SIGTERM: the entry rendering is finished, then the check ends with exit 1 (every
  // frame kept under --out is complete; no report is written).
  const InterruptGuard guard;
  callbacks.stop = interrupted;
  auto check = suite->check(options, callbacks);
  if (!check && interrupted()) return reportInterrupted("no report written", "golden");
  if (!check) {
    std::cerr << "dqanim golden: " << check.error().message << "\n";
    return kExitBadInput;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return finishCheck(args, *suite, *check, seconds);
}

// ---------------------------------------------------------------------------------------------
// update

int runUpdate(const GoldenArguments& args) {
  const std::optional<renderer::GlBackend> backend = glBackendOption(args.gl);
  if (!backend) return kExitBadInput;
  std::optional<preview::GoldenSuite> suite = openSuite(args, *backend);
  if (!suite) return kExitBadInput;
  preview::GoldenCallbacks callbacks;
  callbacks.file_changed = [](const preview::GoldenFileChange& file) {
    using Kind = preview::GoldenFileChange::Kind;
    const char* what = file.kind == Kind::kAdded     ? "added:   "
                       : file.kind == Kind::kChanged ? "changed: "
                                                     : "removed: ";
    std::cout << what << sanitizeForMessage(file.path.string()) << "\n";
  };
  // SIGINT/SIGTERM: the golden files written so far are complete, the rest keep their old
  // content, and the exit status is 1.
  const InterruptGuard guard;
  callbacks.stop = interrupted;
  auto update = suite->update(callbacks);
  if (interrupted() && (!update || update->write_error)) {
    return reportInterrupted("the goldens written before it are complete, the others unchanged",
                             "golden");
  }
  if (!update) {
    std::cerr << "dqanim golden: " << update.error().message << "\n";
    return kExitBadInput;
  }
  if (update->write_error) {
    std::cerr << "dqanim golden: " << update->write_error->message << "\n";
    return kExitFailure;
  }
  std::cout << "dqanim golden: " << update->added << " added, " << update->changed << " changed, "
            << update->removed << " removed, " << update->unchanged << " unchanged\n";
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
