#pragma once
/// \file
/// Golden manifests: the list of scenes, frames, sizes and bounds that a golden suite
/// (golden_suite.hpp; `dqanim golden check` and `dqanim golden update`) works through
/// (docs/golden.md). Two forms:
///
/// Plain lines, one entry per line (`#` starts a comment, blank lines are skipped):
///
///     scenes/helix_cube.json  0,59,119  --size 160x120 --threshold 2 --max-pixels 0.25%
///
/// the scene file, the frames (numbers and A:B ranges separated by commas), then options: `--size
/// WxH` (the scene's size otherwise), `--name NAME` (the entry's folder of golden frames; the
/// scene file's stem otherwise) and the bounds of `dqanim diff` (image/bound_options.hpp), with which
/// no bound at all means an exact comparison.
///
/// JSON (a file whose first non-blank character is `{`; comments allowed):
///
///     {"golden": "golden", "size": "160x120",
///      "entries": [{"scene": "scenes/helix_cube.json", "frames": [0, 59, 119],
///                   "bounds": {"threshold": 2, "max_pixels": "0.25%"}}]}
///
/// with, per entry, `scene` (required), `frames` (required: an array of numbers or a string as
/// above), `name`, `size` and `bounds` (the keys of `dqanim diff --json`'s "options": max_delta,
/// mean_delta, max_pixels, threshold, ignore_aa, metric, min_ssim); the top-level `size` and
/// `bounds` are the entries' defaults, `golden` the folder of golden frames.
///
/// Paths are relative to the manifest's folder. The golden frames of an entry are
/// GOLDEN/NAME/frame_NNNN.png, numbered as `dqanim render` numbers them; GOLDEN is the manifest's
/// folder unless `golden` (or the command's --golden) says otherwise.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image_compare.hpp"

namespace dqanim::preview {

struct GoldenEntry {
  std::string where;  ///< for messages: "MANIFEST:12" (plain) or "MANIFEST: /entries/3" (JSON)
  std::string name;   ///< the folder of its golden frames under GOLDEN
  std::filesystem::path scene;
  std::vector<int> frames;  ///< increasing, each once
  std::string size;         ///< "WxH", or empty for the scene's own
  image::CompareOptions bounds;
  std::string bounds_text;  ///< the bounds as `dqanim diff` options, e.g. "--threshold 2"
};

struct GoldenManifest {
  std::filesystem::path path;
  std::filesystem::path golden_dir;
  std::vector<GoldenEntry> entries;
};

/// The largest manifest read (the resource policy's limit for scene files would do as well; a
/// manifest of 100,000 entries is about 8 MB).
inline constexpr std::uintmax_t kMaxManifestBytes = std::uintmax_t{64} << 20;

/// Reads the manifest at `path` (see the file comment). Errors name the file and the line or
/// JSON pointer: "suite.txt:4: frames \"0,x\": \"x\" is not a frame number", "suite.json:
/// /entries/1/bounds/treshold: unknown key (did you mean threshold?)", an entry without frames,
/// two entries with the same name, no entry at all.
Result<GoldenManifest> readGoldenManifest(const std::filesystem::path& path);

/// Parses a frame list: numbers and A:B ranges (both included) separated by commas, e.g.
/// "0,59,119" or "0:3,10"; the result sorted, each frame once. Errors: an empty list, a piece
/// that is not a number 0–10^9 or a range with A > B.
Result<std::vector<int>> parseFrameList(const std::string& text);

}  // namespace dqanim::preview
