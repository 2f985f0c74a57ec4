#include "dqanim/scene/trajectory_file.hpp"
#include "parser.hpp"

namespace dqanim::scene::parsing {

namespace {

/// The most rows a trajectory with "translation": "lagrange" may have: the Lagrange curve costs
/// O(n²) to set up and O(n) per pose, and a polynomial of degree 1000 through recorded samples
/// oscillates wildly between them anyway (Runge, lagrange.hpp); "linear" has no limit.
constexpr std::size_t kMaxLagrangeRows = 1000;
/// The most rows a trajectory with "interpolation": "spline" may have: the C² solve holds about
/// 1 kB per row while it runs (lie_cubic_spline.hpp), 100 MB here; recorded trajectories that
/// long are dense enough for "sclerp".
constexpr std::size_t kMaxSplineRows = 100000;

}  // namespace

KeyframesSpec Parser::parseTrajectory(const Fields& fields) {
  KeyframesSpec spec;
  spec.options = parseKeyframeOptions(fields);
  const Node file = fields.require("file");
  const std::filesystem::path path = inputFile(file, "trajectory file", /*nonempty=*/false);
  const std::string given = sanitizeForMessage(file->get_ref<const std::string&>());

  TrajectoryFormat format = TrajectoryFormat::kTum;
  if (const auto n = fields.get("format")) {
    // The choices in the order of TrajectoryFormat's enumerators.
    format = static_cast<TrajectoryFormat>(choice(*n, {"tum", "csv"}));
  } else {
    // Without "format", the extension tells: .csv is CSV, .tum and .txt (TUM's own) are TUM.
    std::string extension = path.extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension == ".csv") {
      format = TrajectoryFormat::kCsv;
    } else if (extension != ".tum" && extension != ".txt") {
      fail(fields.node().pointer, "cannot tell the format of " + quoteString(given) +
                                      " from its extension: give \"format\": \"tum\" or \"csv\"");
    }
  }
  // Scene time u = (file time − origin) · scale; origin the first row's time by default.
  std::optional<double> origin;
  if (const auto n = fields.get("time_origin")) {
    const std::string expected =
        "\"first_row\", \"file\" or a number (the file time at scene time 0)";
    if ((*n)->is_string()) {
      const std::string& s = (*n)->get_ref<const std::string&>();
      if (s == "file") {
        origin = 0.0;
      } else if (s != "first_row") {
        failGot(*n, expected);
      }
    } else {
      if (!(*n)->is_number()) failGot(*n, expected);
      origin = number(*n);
    }
  }
  double scale = 1;
  if (const auto n = fields.get("time_scale")) {
    // Frame times are fractions of a second ("1/24" for frames at 24 fps), which no decimal
    // writes exactly: a string is read as the design inputs read theirs (parseNumberText()).
    if ((*n)->is_string()) {
      scale = numberString(*n);
      if (!(scale > 0) || !std::isfinite(scale)) {
        failGot(*n, "a positive number or a string such as \"1/24\"");
      }
    } else {
      scale = positive(*n);
    }
  }

  Result<Trajectory> read = readTrajectoryFile(path, format, given, policy_);
  if (!read) fail(file.pointer, read.error().message);
  for (const std::string& warning : read->warnings) warn(file.pointer, warning);
  std::vector<Keyframe>& samples = read->samples;
  if (spec.options.translation == TranslationInterpolation::kLagrange &&
      samples.size() > kMaxLagrangeRows) {
    fail(fields.node().pointer, "\"translation\": \"lagrange\" takes at most " +
                                    std::to_string(kMaxLagrangeRows) +
                                    " rows (one polynomial through all of them), the file has " +
                                    std::to_string(samples.size()) + ": use \"linear\"");
  }
  if (spec.options.interpolation == KeyframeInterpolation::kSpline &&
      samples.size() > kMaxSplineRows) {
    fail(fields.node().pointer,
         "\"interpolation\": \"spline\" takes at most " + std::to_string(kMaxSplineRows) +
             " rows (a C² solve over all of them), the file has " + std::to_string(samples.size()) +
             ": use \"sclerp\" or \"bspline\"");
  }
  const double from = origin.value_or(samples.front().time);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double file_time = samples[i].time;
    samples[i].time = (file_time - from) * scale;
    if (!std::isfinite(samples[i].time)) {
      fail(fields.node().pointer, given + ": row " + std::to_string(i + 1) + "'s time " +
                                      formatShortest(file_time) +
                                      " maps to a scene time beyond the range of a double");
    }
    if (i > 0 && !(samples[i].time > samples[i - 1].time)) {
      fail(fields.node().pointer, given + ": rows " + std::to_string(i) + " and " +
                                      std::to_string(i + 1) + " map to the same scene time " +
                                      formatShortest(samples[i].time) +
                                      " (their file times are too close for the double "
                                      "precision of (time − time_origin) · time_scale)");
    }
  }
  spec.keys = std::move(samples);
  spec.file = path;
  return spec;
}

}  // namespace dqanim::scene::parsing
