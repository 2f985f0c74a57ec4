#pragma once
/// \file
/// A self-contained HTML report of an image comparison, for a person to look at: `dqanim diff
/// --report DIR` writes it, and so does every tool that compares frames with golden ones (the
/// entries carry a group, e.g. a scene's name, so that frames of several sequences share a page).
///
/// What writeDiffReport() writes:
///     DIR/index.html                  the page: CSS and JavaScript inline, no URL outside DIR
///     DIR/images/NNN-STEM-expected.png  the expected, actual and diff image of every failing
///     DIR/images/NNN-STEM-actual.png    entry (a copy of the input files' bytes; the diff image
///     DIR/images/NNN-STEM-diff.png      encoded, copied or made), NNN the entry's row in the
///                                     summary table (001, 002, …; missing and extra files have
///                                     rows too) and STEM its name reduced to [A-Za-z0-9._-]
///                                     without ".png" (reportImageName()) — unique even when two
///                                     groups hold frames of the same name.
/// The page: a header with the title, the description (the options) and a one-line verdict; a
/// summary table of every entry (passing ones too), worst first (reportOrder()), with the
/// measures and the result, each failing row linking to its frame's section; then, per failing
/// entry, its measures, bounds and failure sentences beside the expected | actual | diff images
/// and a comparison view: the actual image over the expected one, cut at a range slider's
/// position P (the actual image left of P %, the expected one right of it: 0 shows only the
/// expected image, 100 only the actual one) with a button that toggles between the two.
/// Small frames are scaled by a whole factor with `image-rendering: pixelated`, so that every
/// pixel stays a sharp square. The images of the first 8 failing entries load with the page,
/// those of later ones when scrolled near (`loading="lazy"`). The slider's starting position
/// comes from the page's query, `index.html?slider=0` … `?slider=100` (default 50). After the
/// images load, the page's script writes into the DOM what a test reads back: on `<body>`
/// `data-images` (the number of `<img>`) and `data-decoded` (those decoded with a natural width
/// above 0; a lazy image not loaded yet is not), on each `<img>` `data-natural-width`, on each
/// comparison view `data-rect` ("x,y,width,height" of its images in CSS pixels from the page's
/// top left) and `data-slider` (the slider's position).
///
/// The bytes are deterministic: the same report gives the same files (no date unless
/// DiffReport::timestamp is set). Every text is HTML-escaped.
///
/// Example:
///
///     image::DiffReport report;  // ReportEntry: the names, measures and files of a comparison
///     // … one report.entries.push_back(…) per compared frame …
///     if (auto ok = image::writeDiffReport("out/report", report); !ok) report_error(ok.error());

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/image/image_compare.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::image {

/// One compared pair of images.
struct ReportEntry {
  std::string group;  ///< e.g. the scene's name; empty for a plain comparison (no group column)
  std::string name;   ///< the frame's file name (or path), as the page shows it
  std::filesystem::path expected_path;  ///< a PNG file, copied into the report when failing
  std::filesystem::path actual_path;    ///< a PNG file, copied into the report when failing
  /// The measures and the verdict. Its diff_image, when present, is the diff image shown.
  ImageComparison comparison;
  /// A diff image already written (`dqanim diff --diff`), copied when comparison has none.
  std::optional<std::filesystem::path> diff_path;
  /// The options this entry's diff image is made with when it has neither a diff_image nor a
  /// diff_path (e.g. a group's own threshold); not set: DiffReport::diff_options.
  std::optional<CompareOptions> diff_options;
  /// The bounds the entry was judged by, as a reader writes them, e.g. "--threshold 2
  /// --max-pixels 0.25%"; empty: not shown.
  std::string bounds;
};

/// A file present on one side only.
struct ReportAbsent {
  std::string group;  ///< as ReportEntry::group
  std::string name;
};

/// Everything the page shows.
struct DiffReport {
  std::string title = "dqanim diff";
  /// What was compared and how (the inputs, the metric, the bounds), one paragraph per line.
  std::string description;
  /// The metric the comparisons used: under Metric::kSsim entries are ordered by SSIM, and the
  /// threshold column is named after the metric.
  Metric metric = Metric::kDelta;
  std::vector<ReportEntry> entries;
  std::vector<ReportAbsent> missing;  ///< expected but not produced: failures
  std::vector<ReportAbsent> extra;    ///< produced but not expected: failures
  /// When set (or an entry's own diff_options), a failing entry of equal sizes with neither a
  /// diff_image nor a diff_path gets its diff image made here: both files are read again (one
  /// pair at a time, so memory stays at one pair) and compared with these options
  /// (DiffImageRequest::kMake). Neither set: that entry has no diff image.
  std::optional<CompareOptions> diff_options;
  /// Shown under the title when not empty; the page has no date otherwise.
  std::string timestamp;
};

/// The order the page lists the entries in, worst first: the indices of `report.entries`.
///
/// Failing entries come before passing ones. Within each part: sizes that differ first; then,
/// under Metric::kSsim, the lowest SSIM first; then the highest percentage of pixels over the
/// threshold, the highest max delta, the highest mean delta; ties by group, then name, then
/// index (a stable order). Missing and extra files are listed before all entries (nothing was
/// produced to compare), in the order given.
std::vector<std::size_t> reportOrder(const DiffReport& report);

/// `text` with &, <, >, " and ' replaced by their character references (&amp; &lt; &gt; &quot;
/// &#39;), for element content and quoted attribute values alike.
std::string htmlEscape(std::string_view text);

/// The file name an entry's image gets in DIR/images: "NNN-STEM-KIND.png", `rank` 1-based (NNN
/// zero-padded to three digits, more when needed), STEM `name`'s file name without a ".png"
/// ending (any case) with every character outside [A-Za-z0-9._-] replaced by '_' (empty:
/// "frame"), KIND "expected", "actual" or "diff".
std::string reportImageName(std::size_t rank, std::string_view name, std::string_view kind);

/// The HTML page of `report` (the content of index.html), its images named by
/// reportImageName() under "images/". Pure: reads no file. Entries that fail are shown with
/// their images; `has_diff[i]` says whether entry i has a diff image (an empty vector: none).
std::string diffReportHtml(const DiffReport& report, const std::vector<bool>& has_diff = {});

/// Writes the report into `dir` (created with its parents when missing): the images first, each
/// file atomically (writeFileAtomically()), index.html last, so a reader of DIR/index.html never
/// sees a page whose images are not there yet.
///
/// The expected and actual files of failing entries are copied (read with openPng(), so a file
/// that is not a PNG is an error); a diff image is encoded from comparison.diff_image, copied
/// from diff_path, or made (ReportEntry::diff_options, else DiffReport::diff_options). `policy`
/// bounds what is read (`png_pixels`, `diff_bytes` for a diff image made here).
/// Errors (`dir` left as it was: the files this call created are removed, the files of an earlier
/// report it replaced get their old content back, the directories it created go;
/// common/undoable_writes.hpp): an input that cannot be read or is not a PNG, a file that cannot
/// be written (a full disk), `dir` not usable as a directory, DIR/images being or containing the
/// folder of a compared image (a link to ACTUAL: "DIR/images: is or contains the folder of the
/// compared image A/f.png; an output never replaces an input", ErrorKind::kBadInput). Files of an
/// earlier report that are not rewritten are left alone. The stale temporaries of killed writes
/// in DIR and DIR/images are removed first (removeStaleAtomicTemporaries()).
Result<void> writeDiffReport(const std::filesystem::path& dir, const DiffReport& report,
                             const policy::Policy& policy = {});

/// writeDiffReport() with every file's write(2) calls made by `write` (common/atomic_file.hpp:
/// the test seam of a full disk at a chosen file).
Result<void> writeDiffReport(const std::filesystem::path& dir, const DiffReport& report,
                             const policy::Policy& policy, const WriteCall& write);

}  // namespace dqanim::image
