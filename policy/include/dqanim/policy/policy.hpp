#pragma once
/// \file
/// The resource policy: every limit dqanim puts on what one input may make it allocate or
/// compute, with its default and the reason for the number (docs/robustness.md, "Resource
/// policy"), in one place.
///
/// A limit bounds a count that is known before anything is allocated for it — the pixels a frame
/// draws, the mesh draws of one frame, the bytes a PNG comparison holds — so that a small file
/// asking for gigabytes is refused with a message instead of ending in std::bad_alloc. The
/// defaults fit the machines dqanim runs on (a few GiB for one command); a user who needs more
/// raises a limit, like ImageMagick's policy.xml:
///
///     DQANIM_POLICY=policy.json dqanim render big.json     {"limits": {"image_pixels": 1e9}}
///     DQANIM_LIMIT_IMAGE_PIXELS=1e9 dqanim render big.json
///
/// The libraries take a Policy (its default constructor gives the built-in defaults), so a program
/// sets limits in code; the command line builds its Policy with loadPolicy() from the environment.
///
/// Limits that are part of a format rather than a resource (an image side of at most 16384 pixels,
/// at most 10,000 bodies, 64 levels of JSON nesting) stay with their parsers; they are documented
/// in docs/scene-format.md.
///
/// Example:
///
///     policy::Policy limits;  // the built-in defaults
///     limits.set(policy::Limit::kImagePixels, 100'000'000);
///     auto loaded = scene::loadSceneFile("big.json", limits);

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/common/result.hpp"

namespace dqanim::policy {

/// The limits, one per resource.
enum class Limit : std::size_t {
  kImagePixels,          ///< width × height × samples of one frame (render, strobe)
  kDrawsPerFrame,        ///< mesh draws in one frame: bodies and their ghosts, or a strobe's poses
  kTrailPoints,          ///< trail points in one frame (bodies with a trail × points per trail)
  kPoses,                ///< frames × bodies printed by `poses`
  kMeshFileBytes,        ///< bytes of one mesh file (and of every file it references)
  kMeshElements,         ///< elements one PLY element or one OFF count may declare
  kPngPixels,            ///< pixels of one decoded PNG
  kDiffBytes,            ///< bytes one image comparison holds (both images decoded, widened, diff)
  kPolynomialDegree,     ///< degree of a motion polynomial (factor input, a scene's polynomial)
  kFactorsComputed,      ///< factors computed by one `factor` run (orderings × degree)
  kTrajectoryFileBytes,  ///< bytes of one trajectory file (a scene's "trajectory" motion)
  kTrajectoryRows,       ///< poses one trajectory file may hold
  kGltfBytes,            ///< bytes of a glTF file and all the buffer files it references
  kGltfJsonBytes,        ///< bytes of a glTF file's JSON (its data: URIs included)
  kGltfMeshElements,     ///< vertices and indices of one glTF node's mesh
  kSplineKeys,           ///< keys of one "spline" keyframe track (keyframes, trajectory, glTF)
  kExportKeys,           ///< keys `export` writes: key times × animated nodes
};

/// How many limits there are.
inline constexpr std::size_t kLimitCount = 17;

/// A limit's name (in policy files and after DQANIM_LIMIT_ in upper case), its built-in default,
/// what it counts, and why the default is that number.
struct LimitInfo {
  Limit limit;
  std::string_view name;
  std::uint64_t default_value;
  std::string_view counts;  ///< the unit, e.g. "pixels to draw"
  std::string_view reason;
};

/// Every limit, in the order of Limit. docs/robustness.md repeats this table (the test
/// `Policy.TheDocumentationListsEveryLimit` keeps the two in step).
inline constexpr std::array<LimitInfo, kLimitCount> kLimits{{
    {Limit::kImagePixels, "image_pixels", std::uint64_t{1} << 28, "pixels to draw",
     "width × height × samples per pixel (4 = 2 × 2 supersampling). 2^28: 8192 × 8192 at 4 "
     "samples or 16384 × 4096 at 4, as before. A frame drawn whole (GL multisampling when 2 × "
     "the width exceeds GL's renderbuffer size) keeps 8 bytes a sample, 2 GiB at the limit, in "
     "each renderer"},
    {Limit::kDrawsPerFrame, "draws_per_frame", 1'000'000, "mesh draws in one frame",
     "every draw is a mesh instance (~100 bytes) in the frame, in each renderer's plan and a "
     "draw call per band, ~3.4 KB a draw with llvmpipe's state (measured, strobe -n 100: 1,000 "
     "bodies peaked at 0.79 GB, 10,000 bodies, a million draws, at 3.9 GB and 10 minutes on a "
     "loaded machine); 10,000 bodies × 1,000 ghosts (10^7) took gigabytes before the first frame"},
    {Limit::kTrailPoints, "trail_points", 3'000'000, "trail points in one frame",
     "each point is copied into the frame and becomes a line segment of several vertices in each "
     "renderer: 3 million (5,000 bodies with trails of 600 points) is ~0.5 GB per frame"},
    {Limit::kPoses, "poses", 100'000'000, "poses (frames × bodies)",
     "`poses` prints ~400 bytes a pose (measured): 10^8 poses are ~40 GB of JSON and minutes of "
     "work; "
     "10,000 bodies × 10^6 frames (10^10) would be terabytes"},
    {Limit::kMeshFileBytes, "mesh_file_bytes", std::uint64_t{1} << 30, "bytes",
     "a binary STL of 1 GiB has 21 million triangles; assimp needs about 25 bytes of address "
     "space per byte of it, so a larger file cannot import within the 4 GiB import memory limit"},
    {Limit::kMeshElements, "mesh_elements", 50'000'000, "elements declared",
     "assimp allocates for a PLY/OFF header's counts before reading, dozens of bytes per vertex: "
     "50 million already exceed the import memory limit; a 188-byte PLY declaring 10^8 vertices "
     "took 1.25 GB"},
    {Limit::kPngPixels, "png_pixels", std::uint64_t{1} << 28, "pixels",
     "2^28 (16384 × 16384) pixels are 1 GiB as RGBA; the header is judged before the pixel "
     "buffer is allocated"},
    {Limit::kDiffBytes, "diff_bytes", std::uint64_t{1} << 31, "bytes to compare",
     "a comparison holds both decoded images, both widened to RGBA and the diff image: 8192 × "
     "8192 RGBA with a diff image is 1.2 GiB; two 1 MB PNGs of 16384² RGBA needed 4 GiB and "
     "32768 × 8192 grey pairs 3.25 GiB"},
    {Limit::kPolynomialDegree, "polynomial_degree", 64, "degree",
     "the roots come from a dense eigenvalue problem of twice the degree (cubic cost): degree 64 "
     "takes milliseconds, and more than 64 factors cannot be told apart in double anyway"},
    {Limit::kFactorsComputed, "factors_computed", 350'000, "factors computed",
     "one factor is ~1.5 KB while a run's factorizations are kept: 350,000 is ~0.5 GB; `factor "
     "--limit 10000000` on 12 factors took 16 GB"},
    {Limit::kTrajectoryFileBytes, "trajectory_file_bytes", std::uint64_t{1} << 30, "bytes",
     "the file is held in memory while it is parsed: 1 GiB is ~10^7 TUM rows written with 17 "
     "significant digits, more than trajectory_rows allows"},
    {Limit::kTrajectoryRows, "trajectory_rows", 5'000'000, "rows",
     "each row becomes a key of a keyframe track, ~450 bytes with its segment (measured): 5 "
     "million rows (14 hours at 100 Hz) are ~2.3 GB"},
    {Limit::kGltfBytes, "gltf_bytes", std::uint64_t{1} << 30, "bytes",
     "a glTF file and its buffers are read whole in dqanim's process (motions, node meshes) and "
     "tinygltf copies a GLB's BIN chunk once more: twice the bytes are resident while the file "
     "is read (measured, tests/benchmarks/memory_cases.py: a 400 MB GLB peaks at 0.8 GB; a 2.5 "
     "GB buffer is refused from its size, unread)"},
    {Limit::kGltfJsonBytes, "gltf_json_bytes", std::uint64_t{1} << 27, "bytes of JSON",
     "tinygltf parses the JSON into a document and copies and decodes each data: URI: about 5× "
     "the text is resident (measured: a 120 MB data: URI peaked at 0.61 GB, 300 MB at 1.46 GB); "
     "a .gltf above the limit is refused from its size, unread"},
    {Limit::kGltfMeshElements, "gltf_mesh_elements", 10'000'000, "elements (vertices and indices)",
     "a node's mesh is read in dqanim's process, not in the import child, and copied into the "
     "renderer's mesh: `export` of 10 million (5 million vertices, their indices made) peaked "
     "at 0.57 GB; a 400 MB GLB of 33 million vertices took 3.7 GB"},
    {Limit::kSplineKeys, "spline_keys", 100'000, "keys",
     "the C² solve of a \"spline\" track holds ~2 KB a key while it runs (measured: 100,000 "
     "keys peaked at 0.23 GB, 2 million took 4 GB); longer recordings are dense enough for "
     "\"sclerp\" or \"bspline\""},
    {Limit::kExportKeys, "export_keys", 10'000'000, "keys (key times × animated nodes)",
     "each key is held as a pose, as floats in the buffer and in the file being assembled: "
     "~100 bytes a key (measured: 1,000 bodies × 10,000 frames, 10^7 keys, peaked at 0.98 GB "
     "and wrote 321 MB)"},
}};

/// The information of `limit`.
constexpr const LimitInfo& limitInfo(Limit limit) {
  return kLimits[static_cast<std::size_t>(limit)];
}
/// The built-in default of `limit`.
constexpr std::uint64_t defaultLimit(Limit limit) { return limitInfo(limit).default_value; }

/// The limit called `name` (as in a policy file: "image_pixels"); empty for an unknown name.
std::optional<Limit> limitNamed(std::string_view name);
/// Every limit's name, in the order of Limit (for did-you-mean).
std::vector<std::string> limitNames();

/// a · b, or UINT64_MAX when the product does not fit (for counts compared with a limit).
constexpr std::uint64_t saturatingProduct(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > UINT64_MAX / a) return UINT64_MAX;
  return a * b;
}

/// A set of limits: each one its built-in default until set().
///
/// Copyable value; a library function takes one by const reference (default argument Policy{}).
class Policy {
 public:
  /// Every limit at its built-in default.
  Policy();

  /// The value of `limit`.
  std::uint64_t get(Limit limit) const { return values_[static_cast<std::size_t>(limit)]; }
  /// Sets `limit` to `value` (raising or lowering it; 0 refuses every use). Returns *this.
  Policy& set(Limit limit, std::uint64_t value);

  /// Whether `value` is within `limit`: an error (kind kBadInput) reading
  ///   "WHAT is VALUE COUNTS, above the limit of LIMIT (NAME); raise it with DQANIM_POLICY or
  ///   DQANIM_LIMIT_NAME (docs/robustness.md, \"Resource policy\")"
  /// when value > get(limit); callers put the file or option in front of it.
  /// `what` describes the value ("16384×4096 at 4 samples").
  Result<void> check(Limit limit, std::uint64_t value, std::string_view what) const;

  friend bool operator==(const Policy&, const Policy&) = default;

 private:
  std::array<std::uint64_t, kLimitCount> values_{};
};

/// The sentence of Policy::check() for a value above the limit (exposed for callers that report
/// the refusal themselves).
std::string limitExceeded(Limit limit, std::uint64_t value, std::uint64_t maximum,
                          std::string_view what);

/// "raise it with DQANIM_POLICY or DQANIM_LIMIT_NAME (docs/robustness.md, \"Resource policy\")":
/// how a refusal tells the user to raise `limit`.
std::string raiseHint(Limit limit);

/// The environment variable naming a policy file.
inline constexpr const char* kPolicyFileVariable = "DQANIM_POLICY";
/// The prefix of the variables that set one limit each: DQANIM_LIMIT_IMAGE_PIXELS=1e9.
inline constexpr std::string_view kLimitVariablePrefix = "DQANIM_LIMIT_";

/// Reads a limit's value: a non-negative whole number up to 2^63, written as an integer or in
/// exponent form ("268435456", "2.5e8", "1e9"). Errors (a sentence without location): "expected a
/// whole number ≥ 0, got \"x\"", "… got -1", "… got 2.5", "1e30 is above 2^63".
Result<std::uint64_t> parseLimitValue(std::string_view text);

/// Applies the policy file text `{"limits": {"image_pixels": 2e9, …}}` to `base`.
///
/// `display_name` starts every message, followed by the JSON pointer:
///   "policy.json: /limits/image_pixel: unknown limit 'image_pixel' — did you mean
///   'image_pixels'?"; "policy.json: /limits/poses: expected a whole number ≥ 0, got -1";
///   "policy.json: /colour: unknown key 'colour' (a policy file has only \"limits\")";
///   "policy.json: not valid JSON: …"; "policy.json: expected an object {\"limits\": {…}}".
/// Errors have kind kBadInput.
Result<Policy> parsePolicyFile(std::string_view text, std::string_view display_name,
                               Policy base = {});

/// Reads the policy file at `path` (at most 1 MiB) and applies it to `base`; errors as
/// parsePolicyFile() and readFileBounded() ("policy.json: cannot open: No such file or
/// directory").
Result<Policy> readPolicyFile(const std::filesystem::path& path, Policy base = {});

/// The policy of the environment `environment` ("NAME=VALUE" strings, as `environ`): the
/// defaults, then the file DQANIM_POLICY names (when set and not empty), then every
/// DQANIM_LIMIT_<NAME> variable, NAME the limit's name in upper case. Errors: the file's; an
/// unknown DQANIM_LIMIT_ variable ("DQANIM_LIMIT_IMAGE_PIXEL: unknown limit 'image_pixel' — did
/// you mean 'image_pixels'?"); a bad value ("DQANIM_LIMIT_POSES: expected a whole number ≥ 0, got
/// \"x\"").
Result<Policy> loadPolicy(const std::vector<std::string>& environment);

/// This process's environment (`environ`) as loadPolicy() takes it.
std::vector<std::string> processEnvironment();

}  // namespace dqanim::policy
