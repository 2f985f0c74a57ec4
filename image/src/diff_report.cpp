// The HTML report of an image comparison (diff_report.hpp): the order of the entries, the page's
// markup, style and script, and the files written beside it.
#include "dqanim/image/diff_report.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <span>
#include <tuple>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/common/undoable_writes.hpp"
#include "dqanim/image/perceptual_metrics.hpp"
#include "dqanim/image/png.hpp"

namespace dqanim::image {
namespace {

namespace fs = std::filesystem;

/// The sort key of an entry, smaller is worse (see reportOrder()).
auto badnessKey(const ReportEntry& e, Metric metric) {
  const ImageComparison& c = e.comparison;
  const ImageMeasures& m = c.measures;
  const bool measured = !c.size_mismatch;
  // Without an SSIM every entry ranks as 1 (identical structure), so the next keys decide.
  const double ssim = metric == Metric::kSsim && measured && m.ssim ? *m.ssim : 1.0;
  return std::make_tuple(c.passed(), !c.size_mismatch, ssim,
                         measured ? -m.percent_over_threshold : 0.0, measured ? -m.max_delta : 0,
                         measured ? -m.mean_delta : 0.0);
}

/// "0.3333" (4 significant digits), "∞" for an infinite value.
std::string shortNumber(double x, int digits = 4) {
  if (std::isinf(x)) return "∞";
  return formatSignificant(x, digits);
}

/// A row of the page: a missing or extra file, or an entry (index into DiffReport::entries).
struct Row {
  std::size_t rank = 0;          ///< 1-based position in the table
  const char* absent = nullptr;  ///< "missing" or "extra"; nullptr for an entry
  const ReportAbsent* file = nullptr;
  std::size_t entry = 0;
};

std::vector<Row> pageRows(const DiffReport& report) {
  std::vector<Row> rows;
  for (const ReportAbsent& file : report.missing) rows.push_back({0, "missing", &file, 0});
  for (const ReportAbsent& file : report.extra) rows.push_back({0, "extra", &file, 0});
  for (std::size_t index : reportOrder(report)) rows.push_back({0, nullptr, nullptr, index});
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].rank = i + 1;
  return rows;
}

bool hasGroups(const DiffReport& report) {
  auto named = [](const auto& item) { return !item.group.empty(); };
  return std::any_of(report.entries.begin(), report.entries.end(), named) ||
         std::any_of(report.missing.begin(), report.missing.end(), named) ||
         std::any_of(report.extra.begin(), report.extra.end(), named);
}

bool hasSsim(const DiffReport& report) {
  return std::any_of(report.entries.begin(), report.entries.end(),
                     [](const ReportEntry& e) { return e.comparison.measures.ssim.has_value(); });
}

/// The whole factor small frames are shown at: the largest that keeps the image within
/// `max_width` × `max_height` CSS pixels, at least 1 and at most 8.
int zoomFor(int width, int height, int max_width, int max_height) {
  if (width <= 0 || height <= 0) return 1;
  return std::clamp(std::min(max_width / width, max_height / height), 1, 8);
}

// The style: neutral greys in light and dark, one accent, red and green for the verdicts.
constexpr const char* kStyle = R"css(
:root { color-scheme: light dark; --bg: #f5f6f8; --fg: #1c2027; --muted: #5f6875; --card: #ffffff;
  --line: #dde1e7; --head: #eef0f3; --accent: #2b5cc4; --fail: #b3261e; --fail-bg: #fbe9e7;
  --pass: #2e7d32; --pass-bg: #e7f4e8; --absent: #8a5a00; --absent-bg: #fff3d6; }
@media (prefers-color-scheme: dark) { :root { --bg: #14171c; --fg: #e4e7eb; --muted: #9aa3ae;
  --card: #1d2127; --line: #323942; --head: #252a31; --accent: #82a8ff; --fail: #ff8a80;
  --fail-bg: #3b1f1e; --pass: #81c784; --pass-bg: #1c3320; --absent: #ffcc66;
  --absent-bg: #3a2f14; } }
* { box-sizing: border-box; }
body { margin: 0; background: var(--bg); color: var(--fg);
  font: 15px/1.5 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif; }
header, main { max-width: 1280px; margin: 0 auto; padding: 0 24px; }
header { padding-top: 24px; }
h1 { font-size: 24px; margin: 0 0 4px; }
h2 { font-size: 18px; margin: 0 0 12px; }
h3 { font-size: 13px; margin: 16px 0 4px; color: var(--muted); text-transform: uppercase;
  letter-spacing: 0.04em; }
.description { color: var(--muted); margin: 0; white-space: pre-wrap; }
.verdict { font-size: 17px; font-weight: 600; margin: 12px 0 20px; }
.verdict.fail { color: var(--fail); } .verdict.pass { color: var(--pass); }
.card { background: var(--card); border: 1px solid var(--line); border-radius: 10px;
  padding: 18px 20px; margin: 0 0 20px; }
table { border-collapse: collapse; width: 100%; font-variant-numeric: tabular-nums; }
th, td { padding: 6px 10px; text-align: left; border-bottom: 1px solid var(--line); }
th { background: var(--head); font-size: 13px; font-weight: 600; color: var(--muted); }
td.num, th.num { text-align: right; white-space: nowrap; }
td.name { width: 35%; word-break: break-all; }
tbody tr:last-child td { border-bottom: none; }
a { color: var(--accent); text-decoration: none; } a:hover { text-decoration: underline; }
.badge { display: inline-block; padding: 1px 8px; border-radius: 999px; font-size: 12px;
  font-weight: 600; vertical-align: middle; }
.badge.fail { color: var(--fail); background: var(--fail-bg); }
.badge.pass { color: var(--pass); background: var(--pass-bg); }
.badge.absent { color: var(--absent); background: var(--absent-bg); }
.rank { color: var(--muted); font-weight: 400; margin-right: 6px; }
.group { color: var(--muted); font-weight: 400; }
.top { margin-left: auto; font-size: 13px; font-weight: 400; }
.frame h2 { display: flex; gap: 10px; align-items: center; flex-wrap: wrap; }
.images { display: flex; gap: 16px; flex-wrap: wrap; margin: 0 0 18px; }
figure { margin: 0; max-width: 100%; }
figcaption { font-size: 13px; color: var(--muted); margin-top: 4px; }
img { display: block; max-width: 100%; height: auto; image-rendering: pixelated;
  background: repeating-conic-gradient(#c8ccd2 0 25%, #eceef1 0 50%) 0 0 / 16px 16px; }
.detail { display: flex; gap: 24px; flex-wrap: wrap; align-items: flex-start; }
.compare { flex: 0 1 auto; max-width: 100%; }
.stack { position: relative; max-width: 100%; }
.layer { position: absolute; inset: 0; }
.layer img { width: 100%; height: 100%; }
.layer.actual { clip-path: inset(0 calc(100% - var(--pos, 50%)) 0 0); }
.tag { position: absolute; top: 8px; padding: 1px 7px; border-radius: 4px; font-size: 12px;
  color: #fff; background: rgba(20, 23, 28, 0.6); pointer-events: none; }
.tag.left { left: 8px; } .tag.right { right: 8px; }
.split { position: absolute; top: 0; bottom: 0; left: var(--pos, 50%); width: 2px;
  margin-left: -1px; background: #fff; box-shadow: 0 0 0 1px rgba(0, 0, 0, 0.4);
  pointer-events: none; }
.compare[data-slider="0"] .split, .compare[data-slider="100"] .split { display: none; }
.controls { display: flex; align-items: center; gap: 10px; margin-top: 8px; font-size: 13px;
  color: var(--muted); }
.controls input { flex: 1; accent-color: var(--accent); }
button { font: inherit; font-size: 13px; padding: 3px 12px; border-radius: 6px; cursor: pointer;
  border: 1px solid var(--line); background: var(--head); color: var(--fg); }
.measures { flex: 1 1 260px; min-width: 240px; }
dl { display: grid; grid-template-columns: max-content 1fr; gap: 2px 14px; margin: 0;
  font-variant-numeric: tabular-nums; }
dt { color: var(--muted); } dd { margin: 0; }
ul.failures { margin: 0; padding-left: 18px; color: var(--fail); }
.bounds { margin: 0; font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-size: 13px; }
.note { color: var(--muted); }
)css";

// The slider (and the button) cut the actual image at --pos; the query's slider=P sets where it
// starts; after loading, the count of decoded images and where each comparison view lies go into
// the DOM for tests to read.
constexpr const char* kScript = R"js(
(function () {
  var start = 50;
  var given = new URLSearchParams(window.location.search).get("slider");
  if (given !== null && /^[0-9]+(\.[0-9]+)?$/.test(given)) start = Math.min(100, Number(given));
  function show(view, value) {
    var range = view.querySelector("input[type=range]");
    range.value = String(value);
    view.style.setProperty("--pos", value + "%");
    view.dataset.slider = String(value);
    view.querySelector("button").textContent = value < 50 ? "Show actual" : "Show expected";
  }
  document.querySelectorAll(".compare").forEach(function (view) {
    var range = view.querySelector("input[type=range]");
    range.addEventListener("input", function () { show(view, Number(range.value)); });
    view.querySelector("button").addEventListener("click", function () {
      show(view, Number(range.value) < 50 ? 100 : 0);
    });
    show(view, start);
  });
  window.addEventListener("load", function () {
    var images = Array.prototype.slice.call(document.images), decoded = 0;
    images.forEach(function (image) {
      image.dataset.naturalWidth = String(image.naturalWidth);
      if (image.complete && image.naturalWidth > 0) decoded += 1;
    });
    document.querySelectorAll(".compare").forEach(function (view) {
      var box = view.querySelector(".stack").getBoundingClientRect();
      view.dataset.rect = [box.left + window.scrollX, box.top + window.scrollY, box.width,
        box.height].map(Math.round).join(",");
    });
    document.body.dataset.images = String(images.length);
    document.body.dataset.decoded = String(decoded);
  });
})();
)js";

/// The failing frames whose images load with the page; those after them load when scrolled near
/// (loading="lazy"), so that a page of a hundred failing 1920×1080 frames opens at once.
constexpr std::size_t kEagerSections = 8;

std::string imageTag(const std::string& file, const char* css_class, const std::string& alt,
                     int width, int height, bool lazy) {
  std::string tag = "<img class=\"" + std::string(css_class) + "\" src=\"images/" +
                    htmlEscape(file) + "\" alt=\"" + htmlEscape(alt) + "\" width=\"" +
                    std::to_string(width) + "\" height=\"" + std::to_string(height) + "\"";
  if (lazy) tag += " loading=\"lazy\"";
  return tag + ">";
}

std::string displayName(const std::string& group, const std::string& name) {
  if (group.empty()) return htmlEscape(name);
  return "<span class=\"group\">" + htmlEscape(group) + " /</span> " + htmlEscape(name);
}

/// The cells of the measures, as the summary table shows them.
std::string measureCells(const ImageComparison& c, bool ssim_column) {
  const int columns = 4 + (ssim_column ? 1 : 0);
  if (c.size_mismatch) {
    return "<td class=\"note\" colspan=\"" + std::to_string(columns) +
           "\">size differs: " + formatImageSize(c.expected_width, c.expected_height) + " vs " +
           formatImageSize(c.actual_width, c.actual_height) + "</td>";
  }
  const ImageMeasures& m = c.measures;
  std::string cells = "<td class=\"num\">" + std::to_string(m.max_delta) + "</td>";
  cells += "<td class=\"num\">" + shortNumber(m.mean_delta) + "</td>";
  cells += "<td class=\"num\">" + std::to_string(m.pixels_over_threshold) + " (" +
           shortNumber(m.percent_over_threshold) + "%)</td>";
  cells += "<td class=\"num\">" + (std::isinf(m.psnr) ? std::string("∞") : shortNumber(m.psnr)) +
           (std::isinf(m.psnr) ? "" : " dB") + "</td>";
  if (ssim_column) cells += "<td class=\"num\">" + (m.ssim ? formatSsim(*m.ssim) : "") + "</td>";
  return cells;
}

std::string summaryTable(const DiffReport& report, const std::vector<Row>& rows) {
  const bool groups = hasGroups(report);
  const bool ssim = hasSsim(report);
  std::string html = "<section class=\"card\"><h2>Summary</h2><table id=\"summary\"><thead><tr>";
  html += "<th class=\"num\">#</th>";
  if (groups) html += "<th>Group</th>";
  html += "<th>Frame</th><th>Result</th><th class=\"num\">Max delta</th>";
  html += "<th class=\"num\">Mean delta</th><th class=\"num\">Over threshold</th>";
  html += "<th class=\"num\">PSNR</th>";
  if (ssim) html += "<th class=\"num\">SSIM</th>";
  html += "</tr></thead><tbody>\n";
  for (const Row& row : rows) {
    const std::string& group = row.absent ? row.file->group : report.entries[row.entry].group;
    const std::string& name = row.absent ? row.file->name : report.entries[row.entry].name;
    const bool passed = !row.absent && report.entries[row.entry].comparison.passed();
    const std::string result = row.absent ? row.absent : passed ? "pass" : "different";
    html += "<tr class=\"" + std::string(passed ? "pass" : "fail") + "\" data-rank=\"" +
            std::to_string(row.rank) + "\" data-group=\"" + htmlEscape(group) + "\" data-name=\"" +
            htmlEscape(name) + "\" data-result=\"" + result + "\">";
    html += "<td class=\"num\">" + std::to_string(row.rank) + "</td>";
    if (groups) html += "<td>" + htmlEscape(group) + "</td>";
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + string in a ?:.
    html += "<td class=\"name\">";
    if (passed || row.absent) {
      html += htmlEscape(name);
    } else {
      html += "<a href=\"#f" + std::to_string(row.rank) + "\">";
      html += htmlEscape(name);
      html += "</a>";
    }
    html += "</td>";
    const char* badge = row.absent ? "absent" : passed ? "pass" : "fail";
    html += "<td><span class=\"badge " + std::string(badge) + "\">" + result + "</span></td>";
    if (row.absent) {
      const bool missing = std::string(row.absent) == "missing";
      html += "<td class=\"note\" colspan=\"" + std::to_string(4 + (ssim ? 1 : 0)) + "\">" +
              (missing ? "expected, but not produced" : "produced, but not expected") + "</td>";
    } else {
      html += measureCells(report.entries[row.entry].comparison, ssim);
    }
    html += "</tr>\n";
  }
  return html + "</tbody></table></section>\n";
}

/// The definition list of an entry's measures.
std::string measureList(const ImageComparison& c) {
  std::string html = "<dl>";
  auto item = [&](const std::string& term, const std::string& value) {
    html += "<dt>" + term + "</dt><dd>" + value + "</dd>";
  };
  if (c.size_mismatch) {
    item("Expected size", formatImageSize(c.expected_width, c.expected_height));
    item("Actual size", formatImageSize(c.actual_width, c.actual_height));
    return html + "</dl>";
  }
  const ImageMeasures& m = c.measures;
  item("Size", formatImageSize(m.width, m.height));
  std::string max = std::to_string(m.max_delta);
  if (m.max_delta_x >= 0) {
    max += " at x=" + std::to_string(m.max_delta_x) + ", y=" + std::to_string(m.max_delta_y);
  }
  item("Max delta", max);
  item("Mean delta", shortNumber(m.mean_delta, 6));
  item("Over threshold", countText(m.pixels_over_threshold, "pixel") + " (" +
                             shortNumber(m.percent_over_threshold, 6) + "%)");
  item("Differing pixels", std::to_string(m.differing_pixels));
  item("PSNR", std::isinf(m.psnr) ? std::string("∞ (identical)") : shortNumber(m.psnr, 6) + " dB");
  if (m.ssim) item("SSIM", formatSsim(*m.ssim));
  if (m.aa_pixels_skipped > 0) item("Anti-aliasing skipped", std::to_string(m.aa_pixels_skipped));
  return html + "</dl>";
}

/// The comparison view: the actual image over the expected one, cut at the slider.
std::string compareView(const std::string& expected, const std::string& actual, int width,
                        int height, bool lazy) {
  const int zoom = zoomFor(width, height, 640, 480);
  const int w = width * zoom, h = height * zoom;
  std::string html =
      "<div class=\"compare\" data-slider=\"50\" style=\"width:" + std::to_string(w) + "px\">";
  html += "<div class=\"stack\" style=\"aspect-ratio:" + std::to_string(width) + "/" +
          std::to_string(height) + "\">";
  // Left of the cut the actual image, right of it the expected one, each layer with its label.
  html += "<div class=\"layer expected\">" +
          imageTag(expected, "expected", "expected", w, h, lazy) +
          "<span class=\"tag right\">expected</span></div>";
  html += "<div class=\"layer actual\">" + imageTag(actual, "actual", "actual", w, h, lazy) +
          "<span class=\"tag left\">actual</span></div>";
  html += "<div class=\"split\"></div></div>";
  html +=
      "<div class=\"controls\"><span>expected</span><input type=\"range\" min=\"0\" max=\"100\" "
      "step=\"1\" value=\"50\" aria-label=\"expected to actual\"><span>actual</span>"
      "<button type=\"button\">Show expected</button></div></div>";
  return html;
}

/// The section of one failing entry (`rank` its row), its images loaded lazily or not.
std::string frameSection(const ReportEntry& e, std::size_t rank, bool has_diff, bool lazy) {
  const ImageComparison& c = e.comparison;
  const std::string expected = reportImageName(rank, e.name, "expected");
  const std::string actual = reportImageName(rank, e.name, "actual");
  std::string html = "<section class=\"card frame\" id=\"f" + std::to_string(rank) +
                     "\" data-name=\"" + htmlEscape(e.name) + "\"><h2><span class=\"rank\">#" +
                     std::to_string(rank) + "</span>" + displayName(e.group, e.name) +
                     " <span class=\"badge fail\">different</span><a class=\"top\" "
                     "href=\"#summary\">summary ↑</a></h2>";
  const int ew = c.size_mismatch ? c.expected_width : c.measures.width;
  const int eh = c.size_mismatch ? c.expected_height : c.measures.height;
  const int aw = c.size_mismatch ? c.actual_width : ew;
  const int ah = c.size_mismatch ? c.actual_height : eh;
  const int zoom = zoomFor(std::max(ew, aw), std::max(eh, ah), 320, 320);
  auto figure = [&](const std::string& file, const char* kind, int w, int h) {
    return "<figure>" + imageTag(file, kind, kind, w * zoom, h * zoom, lazy) + "<figcaption>" +
           kind + "</figcaption></figure>";
  };
  html += "<div class=\"images\">" + figure(expected, "expected", ew, eh) +
          figure(actual, "actual", aw, ah);
  if (has_diff) html += figure(reportImageName(rank, e.name, "diff"), "diff", ew, eh);
  html += "</div><div class=\"detail\">";
  if (!c.size_mismatch) html += compareView(expected, actual, ew, eh, lazy);
  html += "<div class=\"measures\"><h3>Measures</h3>" + measureList(c);
  if (!e.bounds.empty()) {
    html += "<h3>Bounds</h3><p class=\"bounds\">" + htmlEscape(e.bounds) + "</p>";
  }
  html += "<h3>Failures</h3><ul class=\"failures\">";
  for (const std::string& failure : c.failures) html += "<li>" + htmlEscape(failure) + "</li>";
  html += "</ul>";
  if (has_diff) {
    html +=
        "<p class=\"note\">Diff: the expected image faded, pixels over the threshold red, "
        "skipped anti-aliasing pixels yellow.</p>";
  }
  return html + "</div></div></section>\n";
}

/// "2 of 5 images differ, 1 missing" or "All 5 images within tolerance".
std::string verdictText(const DiffReport& report) {
  const std::size_t failed =
      std::count_if(report.entries.begin(), report.entries.end(),
                    [](const ReportEntry& e) { return !e.comparison.passed(); });
  std::string text;
  if (failed == 0 && report.missing.empty() && report.extra.empty()) {
    text = report.entries.size() == 1
               ? "The image is within tolerance"
               : "All " + countText(report.entries.size(), "image") + " within tolerance";
    return text;
  }
  text = std::to_string(failed) + " of " + countText(report.entries.size(), "image") +
         (failed == 1 ? " differs" : " differ");
  if (!report.missing.empty()) text += ", " + std::to_string(report.missing.size()) + " missing";
  if (!report.extra.empty()) text += ", " + std::to_string(report.extra.size()) + " extra";
  return text;
}

bool reportPassed(const DiffReport& report) {
  return report.missing.empty() && report.extra.empty() &&
         std::all_of(report.entries.begin(), report.entries.end(),
                     [](const ReportEntry& e) { return e.comparison.passed(); });
}

/// The report's writes (common/undoable_writes.hpp: a failure puts the folder back as it was),
/// each through the caller's write call.
struct Undo {
  UndoableWrites writes;
  WriteCall call;
  Error fail(Error error) { return writes.undo(std::move(error)); }
};

Result<void> writeBytes(const fs::path& path, std::span<const std::uint8_t> bytes, Undo& undo) {
  if (auto ok = undo.writes.write(path, bytes, undo.call); !ok) return undo.fail(ok.error());
  return {};
}

Result<void> writeText(const fs::path& path, const std::string& text, Undo& undo) {
  return writeBytes(
      path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), undo);
}

/// Refuses a report whose images folder is, or contains, the folder of an image it shows (DIR/images
/// a link to ACTUAL): the copies written there would replace the compared files. Only the images
/// folder: a golden check keeps its actual frames under its report folder by design.
Result<void> reportOutputsUsable(const fs::path& images, const DiffReport& report) {
  std::set<std::string> folders;
  for (const ReportEntry& e : report.entries) {
    for (const fs::path& file :
         {e.expected_path, e.actual_path, e.diff_path.value_or(fs::path())}) {
      if (file.empty()) continue;
      const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
      if (!folders.insert(folder.string()).second) continue;
      if (isSameOrAncestor(images, folder)) {
        return Error{images.string() + ": is or contains the folder of the compared image " +
                         file.string() + "; an output never replaces an input",
                     ErrorKind::kBadInput};
      }
    }
  }
  return {};
}

/// The diff image of a failing entry: encoded, copied or made; false when there is none.
Result<bool> writeDiffImage(const ReportEntry& e, const DiffReport& report, const PngFile& expected,
                            const PngFile& actual, const fs::path& out,
                            const policy::Policy& policy, Undo& undo) {
  if (e.comparison.size_mismatch) return false;
  if (e.comparison.diff_image) {
    auto bytes = encodePng(*e.comparison.diff_image);
    if (!bytes) return undo.fail(bytes.error());
    if (auto ok = writeBytes(out, *bytes, undo); !ok) return ok.error();
    return true;
  }
  if (e.diff_path) {
    auto file = openPng(*e.diff_path, policy);
    if (!file) return undo.fail(file.error());
    if (auto ok = writeText(out, file->bytes, undo); !ok) return ok.error();
    return true;
  }
  const std::optional<CompareOptions>& options =
      e.diff_options ? e.diff_options : report.diff_options;
  if (!options) return false;
  const DiffImageRequest make = DiffImageRequest::kMake;
  if (auto ok = checkComparisonMemory(expected, actual, make, policy); !ok) {
    return undo.fail(ok.error());
  }
  auto expected_image = decodePng(expected, policy);
  if (!expected_image) return undo.fail(expected_image.error());
  auto actual_image = decodePng(actual, policy);
  if (!actual_image) return undo.fail(actual_image.error());
  const ImageComparison again = compareImages(*expected_image, *actual_image, *options, make);
  if (!again.diff_image) return false;
  auto bytes = encodePng(*again.diff_image);
  if (!bytes) return undo.fail(bytes.error());
  if (auto ok = writeBytes(out, *bytes, undo); !ok) return ok.error();
  return true;
}

}  // namespace

std::vector<std::size_t> reportOrder(const DiffReport& report) {
  std::vector<std::size_t> order(report.entries.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const ReportEntry& ea = report.entries[a];
    const ReportEntry& eb = report.entries[b];
    const auto ka = badnessKey(ea, report.metric);
    const auto kb = badnessKey(eb, report.metric);
    if (ka != kb) return ka < kb;
    return std::tie(ea.group, ea.name) < std::tie(eb.group, eb.name);
  });
  return order;
}

std::string htmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string reportImageName(std::size_t rank, std::string_view name, std::string_view kind) {
  std::string stem = fs::path(std::string(name)).filename().string();
  if (stem.size() >= 4) {
    std::string ending = stem.substr(stem.size() - 4);
    std::transform(ending.begin(), ending.end(), ending.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (ending == ".png") stem.resize(stem.size() - 4);
  }
  for (char& ch : stem) {
    const bool kept = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') ||
                      (ch >= '0' && ch <= '9') || ch == '.' || ch == '_' || ch == '-';
    if (!kept) ch = '_';
  }
  if (stem.empty()) stem = "frame";
  std::string number = std::to_string(rank);
  if (number.size() < 3) number.insert(0, 3 - number.size(), '0');
  std::string file = number;
  file += '-';
  file += stem;
  file += '-';
  file += kind;
  file += ".png";
  return file;
}

std::string diffReportHtml(const DiffReport& report, const std::vector<bool>& has_diff) {
  const std::vector<Row> rows = pageRows(report);
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
      htmlEscape(report.title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n";
  html += "<body data-images=\"0\" data-decoded=\"0\">\n<header>\n<h1>" + htmlEscape(report.title) +
          "</h1>\n";
  if (!report.timestamp.empty()) {
    html += "<p class=\"description\">" + htmlEscape(report.timestamp) + "</p>\n";
  }
  if (!report.description.empty()) {
    html += "<p class=\"description\">" + htmlEscape(report.description) + "</p>\n";
  }
  const bool passed = reportPassed(report);
  html += "<p class=\"verdict " + std::string(passed ? "pass" : "fail") + "\" id=\"verdict\">" +
          htmlEscape(verdictText(report)) + "</p>\n</header>\n<main>\n";
  html += summaryTable(report, rows);
  std::size_t sections = 0;
  for (const Row& row : rows) {
    if (row.absent || report.entries[row.entry].comparison.passed()) continue;
    const bool diff = row.entry < has_diff.size() && has_diff[row.entry];
    html += frameSection(report.entries[row.entry], row.rank, diff, ++sections > kEagerSections);
  }
  html += "</main>\n<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
  return html;
}

Result<void> writeDiffReport(const fs::path& dir, const DiffReport& report,
                             const policy::Policy& policy) {
  return writeDiffReport(dir, report, policy, WriteCall());
}

Result<void> writeDiffReport(const fs::path& dir, const DiffReport& report,
                             const policy::Policy& policy, const WriteCall& write) {
  if (auto ok = checkOutputDirectory(dir); !ok) return ok.error();
  const fs::path images = dir / "images";
  if (auto ok = reportOutputsUsable(images, report); !ok) return ok.error();
  // The report's own temporaries a killed run left (writeFileAtomically()'s, of its files).
  for (const fs::path& folder : {dir, images}) {
    if (auto removed = removeStaleAtomicTemporaries(folder); !removed) return removed.error();
  }
  Undo undo{UndoableWrites(), write};
  undo.writes.willCreate(dir);
  std::error_code ec;
  if (fs::create_directories(dir, ec); ec) {
    return undo.fail(
        Error{"cannot create the report directory " + dir.string() + ": " + ec.message()});
  }
  std::vector<bool> has_diff(report.entries.size(), false);
  for (const Row& row : pageRows(report)) {
    if (row.absent || report.entries[row.entry].comparison.passed()) continue;
    const ReportEntry& e = report.entries[row.entry];
    if (!fs::is_directory(images, ec)) {
      undo.writes.willCreate(images);
      if (fs::create_directory(images, ec); ec) {
        return undo.fail(Error{"cannot create " + images.string() + ": " + ec.message()});
      }
    }
    auto expected = openPng(e.expected_path, policy);
    if (!expected) return undo.fail(expected.error());
    auto actual = openPng(e.actual_path, policy);
    if (!actual) return undo.fail(actual.error());
    const fs::path out = images / reportImageName(row.rank, e.name, "expected");
    if (auto ok = writeText(out, expected->bytes, undo); !ok) return ok.error();
    const fs::path out_actual = images / reportImageName(row.rank, e.name, "actual");
    if (auto ok = writeText(out_actual, actual->bytes, undo); !ok) return ok.error();
    const fs::path out_diff = images / reportImageName(row.rank, e.name, "diff");
    auto diff = writeDiffImage(e, report, *expected, *actual, out_diff, policy, undo);
    if (!diff) return diff.error();
    has_diff[row.entry] = *diff;
  }
  if (auto ok = writeText(dir / "index.html", diffReportHtml(report, has_diff), undo); !ok) {
    return ok.error();
  }
  undo.writes.commit();
  return {};
}

}  // namespace dqanim::image
