// Trajectory files (trajectory_file.hpp): a hand-written line scanner over the whole file in
// memory. Numbers are read with std::from_chars (locale-free, exact to the last bit, no stream per
// line), so a million rows parse in a fraction of a second (tests/benchmarks/
// trajectory_benchmark.cpp).
#include "dqanim/scene/trajectory_file.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <system_error>
#include <unordered_map>

#include "dqanim/common/message_text.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/kinematics/homogeneous_matrix.hpp"
#include "dqanim/kinematics/quaternion.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace dqanim::scene {

namespace {

// The first problem of a file, thrown inside this file only and turned into an Error by the
// public functions (as in the scene parser).
struct TrajectoryFailure {
  std::string message;
};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

// A field as shown in a message: escaped and cut at 40 bytes, in single quotes.
std::string shown(std::string_view s) { return quotedName(s, '\''); }

// The lines of a text: each without its '\n' (and a '\r' before it), numbered from 1.
class LineScanner {
 public:
  explicit LineScanner(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (position_ >= text_.size()) return false;
    const char* start = text_.data() + position_;
    const void* newline = std::memchr(start, '\n', text_.size() - position_);
    const std::size_t end =
        newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - text_.data())
                : text_.size();
    line = text_.substr(position_, end - position_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    position_ = end + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t number_ = 0;
};

// Whether a line holds data: neither blank nor a '#' comment.
bool isDataLine(std::string_view line) {
  const std::string_view t = trim(line);
  return !t.empty() && t.front() != '#';
}

// What the rows build, shared by both formats.
class RowReader {
 public:
  RowReader(std::string_view name, const policy::Policy& policy, std::string_view text,
            TrajectoryFormat format)
      : name_(name),
        max_rows_(policy.get(policy::Limit::kTrajectoryRows)),
        text_(text),
        format_(format) {
    // An upper bound on the rows (the lines), so that the keys are allocated once.
    const auto lines = static_cast<std::uint64_t>(std::count(text.begin(), text.end(), '\n')) + 1;
    samples_.reserve(static_cast<std::size_t>(std::min(lines, max_rows_)));
  }

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw TrajectoryFailure{std::string(name_) + ":" + std::to_string(line) + ": " + what};
  }

  // The number in `field` (`what` names its column in messages).
  double number(std::size_t line, std::string_view field, std::string_view what) const {
    std::string_view s = trim(field);
    if (s.empty()) fail(line, "the " + std::string(what) + " field is empty");
    // from_chars takes no '+'; a writer may put one in front of a positive number.
    if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range) {
      fail(line, std::string(what) + " " + shown(s) + " is beyond the range of a double");
    }
    if (ec != std::errc() || end != s.data() + s.size()) {
      // A TUM row separated by commas is a CSV file read as TUM (a scene's "format").
      const bool comma = format_ == TrajectoryFormat::kTum && s.find(',') != std::string_view::npos;
      fail(line, std::string(what) + " " + shown(s) + " is not a number" +
                     (comma ? " (TUM separates numbers by spaces; is this a CSV file?)" : ""));
    }
    if (!std::isfinite(value)) {
      fail(line, std::string(what) + " " + shown(s) + " is not a finite number");
    }
    return value;
  }

  // Appends the pose of one row after checking its time and translation.
  void add(std::size_t line, double time, const Quaterniond& rotation, const Eigen::Vector3d& t) {
    if (!samples_.empty()) {
      const double previous = samples_.back().time;
      if (time == previous) {
        fail(line, "time " + formatShortest(time) +
                       " repeats the previous row's (rows must have distinct times)");
      }
      if (time < previous) {
        fail(line, "time " + formatShortest(time) + " is not after the previous row's " +
                       formatShortest(previous) + " (rows must be sorted by time)");
      }
    }
    if (t.cwiseAbs().maxCoeff() > kMaxPoseCoordinate) {
      fail(line, "the translation (" + formatShortest(t.x()) + ", " + formatShortest(t.y()) + ", " +
                     formatShortest(t.z()) + ") is out of range: coordinates must lie " +
                     "within ±" + formatShortest(kMaxPoseCoordinate));
    }
    if (samples_.size() == max_rows_) failTooManyRows();
    samples_.push_back(Keyframe{time, DualQuaterniond::fromRotationTranslation(rotation, t)});
  }

  // The unit quaternion (w, x, y, z) of a row, refused beyond kTrajectoryUnitTolerance.
  Quaterniond rotation(std::size_t line, double w, double x, double y, double z) const {
    const Eigen::Vector4d c(w, x, y, z);
    // A plain norm: a component beyond 1e154 overflows it to infinity, which is refused below.
    const double norm = c.norm();
    if (norm == 0) fail(line, "the quaternion is zero, not a rotation");
    // |‖q‖ − 1| ≤ kTrajectoryUnitTolerance: rounding of the file's digits, normalized silently.
    if (!(std::abs(norm - 1) <= kTrajectoryUnitTolerance)) {
      fail(line, "quaternion norm " + formatSignificant(norm, 6) + " is off unit by more than " +
                     formatShortest(kTrajectoryUnitTolerance));
    }
    return Quaterniond::fromCoefficients(c / norm);
  }

  // The rotation of a row's 3×3 block, refused unless it is one within kUnitTolerance.
  Quaterniond rotation(std::size_t line, const Eigen::Matrix3d& r) const {
    if (isRotationMatrix(r, kUnitTolerance)) return Quaterniond::fromRotationMatrix(r);
    const double det = r.determinant();
    if (!(det > 0)) {
      fail(line, "the 3×3 block is not a rotation: its determinant is " + formatShortest(det) +
                     (det < 0 ? " (a reflection)" : ""));
    }
    const double error = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    fail(line, "the 3×3 block is not a rotation: max |RᵀR − I| = " + formatSignificant(error, 3) +
                   " is above " + formatShortest(kUnitTolerance));
  }

  Trajectory finish(std::size_t lines) {
    if (samples_.empty()) {
      throw TrajectoryFailure{std::string(name_) + ": no poses: the file has no data rows (" +
                              countText(lines, "line") + ")"};
    }
    return Trajectory{std::move(samples_), std::move(warnings_)};
  }

  void warn(const std::string& what) { warnings_.push_back(std::string(name_) + ": " + what); }

 private:
  // Counts the data rows of the whole file for the message, without parsing them.
  [[noreturn]] void failTooManyRows() const {
    LineScanner scanner(text_);
    std::string_view l;
    std::uint64_t rows = 0;
    while (scanner.next(l)) rows += isDataLine(l) ? 1 : 0;
    throw TrajectoryFailure{
        std::string(name_) + ": " +
        policy::limitExceeded(policy::Limit::kTrajectoryRows, rows, max_rows_, "the file")};
  }

  std::string_view name_;
  std::uint64_t max_rows_;
  std::string_view text_;
  TrajectoryFormat format_;
  std::vector<Keyframe> samples_;
  std::vector<std::string> warnings_;
};

// The number of blank-separated fields of a line (for the message of a wrong count).
std::size_t fieldCount(std::string_view line) {
  std::size_t count = 0;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    if (i == line.size()) break;
    ++count;
    while (i < line.size() && !isBlank(line[i])) ++i;
  }
  return count;
}

// TUM: `timestamp tx ty tz qx qy qz qw`.
Trajectory parseTum(std::string_view text, std::string_view name, const policy::Policy& policy) {
  static constexpr std::array<std::string_view, 8> kWhat = {"timestamp", "tx", "ty", "tz",
                                                            "qx",        "qy", "qz", "qw"};
  RowReader reader(name, policy, text, TrajectoryFormat::kTum);
  LineScanner scanner(text);
  std::string_view line;
  const auto wrongCount = [&](std::size_t n) {
    reader.fail(n, "expected 8 numbers (timestamp tx ty tz qx qy qz qw), found " +
                       std::to_string(fieldCount(line)));
  };
  while (scanner.next(line)) {
    if (!isDataLine(line)) continue;
    const std::size_t n = scanner.number();
    std::array<double, 8> v{};
    // The fast path reads each number where it starts; anything else (a '+', a stray character)
    // goes to RowReader::number() on the whole field, which accepts or explains it.
    const char* p = line.data();
    const char* const end = line.data() + line.size();
    for (std::size_t k = 0; k < 8; ++k) {
      while (p != end && isBlank(*p)) ++p;
      if (p == end) wrongCount(n);
      const auto [stop, ec] = std::from_chars(p, end, v[k]);
      if (ec == std::errc() && (stop == end || isBlank(*stop)) && std::isfinite(v[k])) {
        p = stop;
        continue;
      }
      const char* field_end = p;
      while (field_end != end && !isBlank(*field_end)) ++field_end;
      v[k] =
          reader.number(n, std::string_view(p, static_cast<std::size_t>(field_end - p)), kWhat[k]);
      p = field_end;
    }
    while (p != end && isBlank(*p)) ++p;
    if (p != end) wrongCount(n);
    // TUM writes the quaternion scalar last (qx qy qz qw); ours is scalar first.
    reader.add(n, v[0], reader.rotation(n, v[7], v[4], v[5], v[6]),
               Eigen::Vector3d(v[1], v[2], v[3]));
  }
  return reader.finish(scanner.number());
}

// ---------------------------------------------------------------------------------------------
// CSV.

std::string lowerCase(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

// A header field as a column name: without surrounding blanks and double quotes, in lower case.
std::string columnName(std::string_view field) {
  std::string_view name = trim(field);
  if (name.size() >= 2 && name.front() == '"' && name.back() == '"') {
    name = trim(name.substr(1, name.size() - 2));
  }
  return lowerCase(name);
}

// Splits a CSV line at its commas (no quoting: the fields are numbers and plain names).
void splitCsv(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

constexpr std::array<std::string_view, 7> kPoseColumns = {"x", "y", "z", "qw", "qx", "qy", "qz"};
constexpr std::array<std::string_view, 3> kTimeColumns = {"t", "time", "timestamp"};

// Where each value of a row is: the field index of the time, of x y z qw qx qy qz (quaternion
// form) or of m00 … m33 (matrix form; −1 for an optional last-row column the header lacks).
struct CsvLayout {
  std::size_t fields = 0;
  std::size_t time = 0;
  bool matrix = false;
  std::array<long, 16> columns{};
};

// At most the first 20 names, quoted ("… and N more" after them: a header may have 4·10^5).
std::string listQuoted(const std::vector<std::string>& names) {
  constexpr std::size_t kListed = 20;
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < kListed; ++i) {
    if (i > 0) out += ", ";
    out += shown(names[i]);
  }
  if (names.size() > kListed) out += " and " + std::to_string(names.size() - kListed) + " more";
  return out;
}

// Whether `field` is a number as a data row holds it (from_chars, an optional leading '+').
bool isNumber(std::string_view field) {
  std::string_view s = trim(field);
  if (s.size() > 1 && s.front() == '+') s.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return !s.empty() && ec == std::errc() && end == s.data() + s.size();
}

// The first line's mistakes that are not about names: another separator than the comma (a
// spreadsheet in a locale with decimal commas writes ';'), or no header row at all (the first
// line is data, whose numbers read as column names). Each refusal says what the file seems to be.
void checkHeaderForm(RowReader& reader, std::size_t n,
                     const std::vector<std::string_view>& header) {
  if (header.size() == 1) {
    for (const auto& [separator, name] :
         {std::pair{';', "semicolons (';')"}, std::pair{'\t', "tabs"}}) {
      if (header[0].find(separator) != std::string_view::npos) {
        reader.fail(n, "the header is one column holding " + std::string(name) +
                           ": the columns seem to be separated by " + name +
                           ", but a CSV trajectory separates them by commas (write the file "
                           "with ',' as the separator and '.' as the decimal point)");
      }
    }
  }
  if (std::all_of(header.begin(), header.end(), isNumber)) {
    reader.fail(n,
                "the first line holds numbers, not column names: the file seems to have no "
                "header row; add one naming the columns, such as t,x,y,z,qw,qx,qy,qz");
  }
}

// The layout named by the header at line `n`.
CsvLayout csvLayout(RowReader& reader, std::size_t n, const std::vector<std::string_view>& header) {
  checkHeaderForm(reader, n, header);
  std::vector<std::string> names;
  // Column name → field: a hashed lookup, since a header may hold hundreds of thousands of
  // columns (a search of the names so far for each was quadratic: 4·10^5 columns took minutes).
  std::unordered_map<std::string, long> field_of;
  for (const std::string_view field : header) {
    std::string name = columnName(field);
    if (name.empty()) reader.fail(n, "the header has an empty column name");
    if (!field_of.emplace(name, static_cast<long>(names.size())).second) {
      reader.fail(n, "the header names the column " + shown(name) + " twice");
    }
    names.push_back(std::move(name));
  }
  const auto index = [&](std::string_view name) -> long {
    const auto it = field_of.find(std::string(name));
    return it == field_of.end() ? -1 : it->second;
  };
  std::vector<bool> used(names.size(), false);
  CsvLayout layout;
  layout.fields = names.size();
  long time = -1;
  for (const std::string_view t : kTimeColumns) {
    if (const long i = index(t); i >= 0) {
      if (time >= 0)
        reader.fail(n, "the header has more than one time column (t, time, timestamp)");
      time = i;
    }
  }
  const std::string expected =
      "a CSV trajectory header names the columns t,x,y,z,qw,qx,qy,qz or t,m00,m01,…,m23 (a 4×4 "
      "row-major matrix, m30…m33 optional)";
  if (time < 0) {
    reader.fail(n, "the header has no time column ('t', 'time' or 'timestamp') among " +
                       listQuoted(names) + ": " + expected);
  }
  layout.time = static_cast<std::size_t>(time);
  used[layout.time] = true;
  const std::vector<std::string> matrix = trajectoryMatrixColumns();
  const bool any_quaternion =
      index("qw") >= 0 || index("qx") >= 0 || index("qy") >= 0 || index("qz") >= 0;
  const bool any_matrix = std::any_of(matrix.begin(), matrix.begin() + 12,
                                      [&](const std::string& m) { return index(m) >= 0; });
  if (any_quaternion && any_matrix) {
    reader.fail(n, "the header names both quaternion (qw…) and matrix (m00…) columns: give one");
  }
  layout.matrix = any_matrix;
  std::vector<std::string> missing;
  const auto take = [&](std::size_t slot, std::string_view name, bool required) {
    const long i = index(name);
    layout.columns[slot] = i;
    if (i >= 0) used[static_cast<std::size_t>(i)] = true;
    if (i < 0 && required) missing.emplace_back(name);
  };
  if (layout.matrix) {
    for (std::size_t k = 0; k < 16; ++k) take(k, matrix[k], k < 12);
  } else {
    for (std::size_t k = 0; k < kPoseColumns.size(); ++k) take(k, kPoseColumns[k], true);
  }
  if (!missing.empty()) {
    reader.fail(n, "the header lacks the column" + std::string(missing.size() > 1 ? "s " : " ") +
                       listQuoted(missing) + ": " + expected);
  }
  std::vector<std::string> unused;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!used[i]) unused.push_back(names[i]);
  }
  if (!unused.empty()) {
    reader.warn(std::string(unused.size() > 1 ? "columns " : "column ") + listQuoted(unused) +
                (unused.size() > 1 ? " are" : " is") + " not used");
  }
  return layout;
}

// One data row of a CSV file in `layout`.
void csvRow(RowReader& reader, std::size_t n, const CsvLayout& layout,
            const std::vector<std::string_view>& fields, const std::vector<std::string>& names) {
  if (fields.size() != layout.fields) {
    reader.fail(n, "expected " + std::to_string(layout.fields) + " fields (as the header), found " +
                       std::to_string(fields.size()));
  }
  const double time = reader.number(n, fields[layout.time], names[layout.time]);
  const auto value = [&](std::size_t slot) {
    const auto i = static_cast<std::size_t>(layout.columns[slot]);
    return reader.number(n, fields[i], names[i]);
  };
  if (!layout.matrix) {
    const Eigen::Vector3d t(value(0), value(1), value(2));
    reader.add(n, time, reader.rotation(n, value(3), value(4), value(5), value(6)), t);
    return;
  }
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (std::size_t k = 0; k < 16; ++k) {
    if (layout.columns[k] >= 0) m(k / 4, k % 4) = value(k);
  }
  const Eigen::RowVector4d last = m.row(3);
  if ((last - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > kUnitTolerance) {
    reader.fail(n, "the matrix's last row (" + formatShortest(last[0]) + ", " +
                       formatShortest(last[1]) + ", " + formatShortest(last[2]) + ", " +
                       formatShortest(last[3]) + ") is not 0 0 0 1: not a rigid transform");
  }
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  reader.add(n, time, reader.rotation(n, r), m.topRightCorner<3, 1>());
}

Trajectory parseCsv(std::string_view text, std::string_view name, const policy::Policy& policy) {
  RowReader reader(name, policy, text, TrajectoryFormat::kCsv);
  LineScanner scanner(text);
  std::string_view line;
  std::vector<std::string_view> fields;
  std::optional<CsvLayout> layout;
  std::vector<std::string> names;
  while (scanner.next(line)) {
    if (!isDataLine(line)) continue;
    splitCsv(line, fields);
    if (!layout) {
      layout = csvLayout(reader, scanner.number(), fields);
      for (const std::string_view f : fields) names.push_back(columnName(f));
      continue;
    }
    csvRow(reader, scanner.number(), *layout, fields, names);
  }
  if (!layout) {
    throw TrajectoryFailure{std::string(name) +
                            ": no header: a CSV trajectory file starts with a header row naming "
                            "its columns (t,x,y,z,qw,qx,qy,qz)"};
  }
  return reader.finish(scanner.number());
}

// A header field as written, for a column that names a joint: without surrounding blanks and
// double quotes, case kept (URDF names are case-sensitive).
std::string columnNameAsWritten(std::string_view field) {
  std::string_view name = trim(field);
  if (name.size() >= 2 && name.front() == '"' && name.back() == '"') {
    name = trim(name.substr(1, name.size() - 2));
  }
  return std::string(name);
}

ColumnTable parseColumns(std::string_view text, std::string_view name,
                         const policy::Policy& policy) {
  RowReader reader(name, policy, text, TrajectoryFormat::kCsv);
  const std::uint64_t max_rows = policy.get(policy::Limit::kTrajectoryRows);
  LineScanner scanner(text);
  std::string_view line;
  std::vector<std::string_view> fields;
  ColumnTable table;
  std::size_t time = 0;
  bool have_header = false;
  while (scanner.next(line)) {
    if (!isDataLine(line)) continue;
    splitCsv(line, fields);
    const std::size_t n = scanner.number();
    if (!have_header) {
      checkHeaderForm(reader, n, fields);
      std::unordered_map<std::string, std::size_t> seen;
      long time_field = -1;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string lower = columnName(fields[i]);
        if (lower.empty()) reader.fail(n, "the header has an empty column name");
        if (!seen.emplace(lower, i).second) {
          reader.fail(n, "the header names the column '" + lower + "' twice");
        }
        if (std::find(kTimeColumns.begin(), kTimeColumns.end(), lower) != kTimeColumns.end()) {
          if (time_field >= 0) {
            reader.fail(n, "the header has more than one time column (t, time, timestamp)");
          }
          time_field = static_cast<long>(i);
        }
        table.names.push_back(columnNameAsWritten(fields[i]));
      }
      if (time_field < 0) {
        reader.fail(n, "the header has no time column ('t', 'time' or 'timestamp') among " +
                           listQuoted(table.names) +
                           ": a joint trajectory header names the "
                           "time column and one column per joint, such as t,joint1,joint2");
      }
      time = static_cast<std::size_t>(time_field);
      table.time_column = time;
      table.columns.assign(table.names.size(), {});
      have_header = true;
      continue;
    }
    if (fields.size() != table.names.size()) {
      reader.fail(n, "expected " + std::to_string(table.names.size()) +
                         " fields (as the header), found " + std::to_string(fields.size()));
    }
    const double t = reader.number(n, fields[time], table.names[time]);
    if (!table.times.empty()) {
      const double previous = table.times.back();
      if (t == previous) {
        reader.fail(n, "time " + formatShortest(t) +
                           " repeats the previous row's (rows must have distinct times)");
      }
      if (t < previous) {
        reader.fail(n, "time " + formatShortest(t) + " is not after the previous row's " +
                           formatShortest(previous) + " (rows must be sorted by time)");
      }
    }
    if (table.times.size() == max_rows) {
      throw TrajectoryFailure{std::string(name) + ": " +
                              policy::limitExceeded(policy::Limit::kTrajectoryRows, max_rows + 1,
                                                    max_rows, "the file (at least)")};
    }
    table.times.push_back(t);
    table.lines.push_back(n);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i != time) table.columns[i].push_back(reader.number(n, fields[i], table.names[i]));
    }
  }
  if (!have_header) {
    throw TrajectoryFailure{std::string(name) +
                            ": no header: a joint trajectory file starts with a header row naming "
                            "its columns (t,joint1,joint2,…)"};
  }
  if (table.times.empty()) {
    throw TrajectoryFailure{std::string(name) +
                            ": no rows: the file has a header and no data rows"};
  }
  return table;
}

}  // namespace

Result<ColumnTable> parseColumnTable(std::string_view text, std::string_view display_name,
                                     const policy::Policy& policy) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  try {
    return parseColumns(text, display_name, policy);
  } catch (TrajectoryFailure& failure) {
    return Error{std::move(failure.message), ErrorKind::kBadInput};
  }
}

std::vector<std::string> trajectoryMatrixColumns() {
  std::vector<std::string> names;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      // Appended piecewise: GCC 12 warns falsely (-Wrestrict) about "m" + std::string.
      std::string name = "m";
      name += static_cast<char>('0' + r);
      name += static_cast<char>('0' + c);
      names.push_back(std::move(name));
    }
  }
  return names;
}

Result<Trajectory> parseTrajectory(std::string_view text, TrajectoryFormat format,
                                   std::string_view display_name, const policy::Policy& policy) {
  // A UTF-8 byte order mark, as spreadsheet programs write in front of a CSV file, is not text.
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  try {
    return format == TrajectoryFormat::kTum ? parseTum(text, display_name, policy)
                                            : parseCsv(text, display_name, policy);
  } catch (TrajectoryFailure& failure) {
    return Error{std::move(failure.message), ErrorKind::kBadInput};
  }
}

Result<Trajectory> readTrajectoryFile(const std::filesystem::path& path, TrajectoryFormat format,
                                      std::string_view display_name, const policy::Policy& policy) {
  const std::uint64_t max_bytes = policy.get(policy::Limit::kTrajectoryFileBytes);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes) {
    return Error{
        std::string(display_name) + ": " +
            policy::limitExceeded(policy::Limit::kTrajectoryFileBytes, size, max_bytes, "the file"),
        ErrorKind::kBadInput};
  }
  Result<std::string> text = readFileBounded(path, max_bytes, "a trajectory file");
  if (!text) {
    // readFileBounded() names the path it was given; the user knows the file by display_name.
    std::string message = text.error().message;
    const std::string given = path.string();
    if (message.compare(0, given.size(), given) == 0) {
      message = std::string(display_name) + message.substr(given.size());
    }
    return Error{std::move(message), ErrorKind::kBadInput};
  }
  return parseTrajectory(*text, format, display_name, policy);
}

}  // namespace dqanim::scene
