// PLY and OFF structure checks before assimp (see mesh_format_check.hpp).
#include "mesh_format_check.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/common/message_text.hpp"
#include "dqanim/renderer/mesh_loader.hpp"

namespace dqanim::renderer {
namespace {

/// The longest line kept while walking a text body; a longer data line is refused (no mesh has
/// one: a face of 10,000 indices is about 60 KiB).
constexpr std::size_t kMaxLineLength = std::size_t{1} << 20;

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  const auto space = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
  };
  while (i < line.size()) {
    while (i < line.size() && space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !space(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

bool isBlank(std::string_view line) {
  return line.find_first_not_of(" \t\r\v\f") == std::string_view::npos;
}

/// A whole token as an unsigned integer, or nothing.
std::optional<std::uint64_t> parseCount(std::string_view word) {
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size()) return std::nullopt;
  return value;
}

/// A whole token as a signed integer, or nothing.
std::optional<std::int64_t> parseInteger(std::string_view word) {
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size()) return std::nullopt;
  return value;
}

/// A header line in a message: escaped, cut at 60 bytes, in double quotes.
std::string shownText(std::string_view text) { return quotedName(text, '"', 60); }

// ---------------------------------------------------------------------------------------------
// PLY

enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

struct PlyType {
  std::string_view name;
  int size;
  bool integer;
  bool is_signed;
};

/// The PLY scalar types (both spellings, and assimp's "double64"), with their sizes in a binary
/// body.
constexpr std::array<PlyType, 17> kPlyTypes = {{{"char", 1, true, true},
                                                {"int8", 1, true, true},
                                                {"uchar", 1, true, false},
                                                {"uint8", 1, true, false},
                                                {"short", 2, true, true},
                                                {"int16", 2, true, true},
                                                {"ushort", 2, true, false},
                                                {"uint16", 2, true, false},
                                                {"int", 4, true, true},
                                                {"int32", 4, true, true},
                                                {"uint", 4, true, false},
                                                {"uint32", 4, true, false},
                                                {"float", 4, false, true},
                                                {"float32", 4, false, true},
                                                {"double", 8, false, true},
                                                {"float64", 8, false, true},
                                                {"double64", 8, false, true}}};

std::optional<PlyType> plyType(std::string_view name) {
  for (const PlyType& t : kPlyTypes) {
    if (t.name == name) return t;
  }
  return std::nullopt;
}

struct PlyProperty {
  std::string name;
  PlyType type{};  ///< the scalar's type, or a list's item type
  bool list = false;
  PlyType count_type{};  ///< a list's length type
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;

  bool hasList() const {
    return std::any_of(properties.begin(), properties.end(),
                       [](const PlyProperty& p) { return p.list; });
  }
  /// Bytes per element in a binary body when it has no list.
  std::uint64_t fixedSize() const {
    std::uint64_t size = 0;
    for (const PlyProperty& p : properties) size += static_cast<std::uint64_t>(p.type.size);
    return size;
  }
  /// Whether property `p` is the vertex index list of a face, which assimp asserts is not empty.
  bool isFaceIndexList(const PlyProperty& p) const {
    return p.list && name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index");
  }
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::uint64_t lines = 0;  ///< header lines, `end_header` included
};

std::string headerLine(std::uint64_t number, std::string_view line) {
  return "line " + std::to_string(number) + " of the PLY header (" + shownText(line) + ")";
}

/// A `property TYPE NAME` or `property list COUNT_TYPE TYPE NAME` line (words after the name
/// are ignored, as assimp ignores them).
Result<PlyProperty> plyProperty(std::uint64_t number, std::string_view line,
                                const std::vector<std::string_view>& w) {
  if (w.size() >= 5 && w[1] == "list") {
    const auto count_type = plyType(w[2]);
    const auto item_type = plyType(w[3]);
    if (!count_type || !item_type || !count_type->integer) {
      return Error{headerLine(number, line) +
                   " has an unknown type (a list's length must have an integer type)"};
    }
    return PlyProperty{std::string(w[4]), *item_type, true, *count_type};
  }
  if (w.size() >= 3 && w[1] != "list") {
    const auto type = plyType(w[1]);
    if (!type) return Error{headerLine(number, line) + " has an unknown type"};
    return PlyProperty{std::string(w[2]), *type, false, {}};
  }
  return Error{headerLine(number, line) +
               " is not \"property TYPE NAME\" or \"property list COUNT_TYPE TYPE NAME\""};
}

/// A header line that is not `format`, `element`, `property` nor `end_header`: its number and
/// text, for messages.
struct SkippedLine {
  std::uint64_t number = 0;
  std::string text;
};

/// Reads the header as assimp's PLY parser does (code/AssetLib/Ply/PlyParser.cpp,
/// DOM::ParseHeader and Element::ParseElement), so that the body is walked with the layout assimp
/// will read and no file it reads correctly is refused:
/// - any other line — a comment, obj_info, a line of blanks, a second format line, text such as
///   Blender 2.47's "Created by Blender3D 247 - www.blender.org, source file: " — is skipped; only
///   an empty line is skipped without effect;
/// - but an element's property list ends at the first such line: assimp skips the properties
///   after it too, so it would read the element with a different layout from the one declared
///   (a comment between "property float x" and "property float y" made it read y = z = 0). Such
///   a property is refused, naming both lines;
/// - words after an element's count or a property's name are ignored, and only the first format
///   line counts.
Result<PlyHeader> readPlyHeader(FileReader& reader) {
  PlyHeader header;
  bool have_format = false;
  bool properties_open = false;         // whether the last element's property list goes on
  std::optional<SkippedLine> list_end;  // the line that ended it
  std::optional<SkippedLine> unknown;   // the first line the format does not define
  std::string line;
  bool truncated = false;
  std::uint64_t line_start = reader.offset();
  while (reader.readLine(line, kMaxLineLength, &truncated)) {
    const std::uint64_t number = ++header.lines;
    // An empty line is exactly "\n": assimp skips it, but not a "\r\n" (readLine drops the '\r').
    const bool empty_line = reader.offset() - line_start == 1;
    line_start = reader.offset();
    const std::vector<std::string_view> w = splitWords(line);
    if (number == 1) {
      if (w.empty() || w[0] != "ply") return Error{"the file does not start with \"ply\""};
      continue;
    }
    if (empty_line) continue;
    const std::string_view keyword = w.empty() ? std::string_view() : w[0];
    const bool is_format = keyword == "format" && !have_format;
    if (!is_format && keyword != "element" && keyword != "property" && keyword != "end_header") {
      properties_open = false;
      list_end = SkippedLine{number, line};
      const bool defined = w.empty() || keyword == "comment" || keyword == "obj_info";
      if (!defined && !unknown) unknown = SkippedLine{number, line};
      continue;
    }
    if (truncated)
      return Error{"line " + std::to_string(number) + " of the PLY header is too long"};
    if (keyword == "end_header") {
      if (!have_format) {
        return Error{
            "the PLY header has no format line (format ascii 1.0, binary_little_endian 1.0 "
            "or binary_big_endian 1.0)"};
      }
      return header;
    }
    if (is_format) {
      if (w.size() < 2) return Error{headerLine(number, line) + " names no format"};
      if (w[1] == "ascii") {
        header.format = PlyFormat::kAscii;
      } else if (w[1] == "binary_little_endian") {
        header.format = PlyFormat::kBinaryLittleEndian;
      } else if (w[1] == "binary_big_endian") {
        header.format = PlyFormat::kBinaryBigEndian;
      } else {
        return Error{headerLine(number, line) +
                     " names no known format (ascii, binary_little_endian or binary_big_endian)"};
      }
      have_format = true;
      properties_open = false;
      list_end = SkippedLine{number, line};
    } else if (keyword == "element") {
      const std::optional<std::uint64_t> count = w.size() >= 3 ? parseCount(w[2]) : std::nullopt;
      if (!count) return Error{headerLine(number, line) + " is not \"element NAME COUNT\""};
      if (*count > kMaxDeclaredMeshElements) {
        return Error{"the PLY header declares " + std::to_string(*count) + " " +
                     nameForMessage(w[1]) + " elements; at most " +
                     std::to_string(kMaxDeclaredMeshElements) + " of one element are imported"};
      }
      header.elements.push_back({std::string(w[1]), *count, {}});
      properties_open = true;
    } else {
      if (header.elements.empty()) {
        return Error{headerLine(number, line) + " comes before any element"};
      }
      if (!properties_open) {
        return Error{headerLine(number, line) + " comes after line " +
                     std::to_string(list_end->number) + " (" + shownText(list_end->text) +
                     "), which ends the properties of element " +
                     nameForMessage(header.elements.back().name) +
                     " for the importer: it would read the element without this property"};
      }
      Result<PlyProperty> p = plyProperty(number, line, w);
      if (!p) return p.error();
      header.elements.back().properties.push_back(std::move(*p));
    }
  }
  if (reader.failed()) return Error{"the file cannot be read"};
  std::string message = "the PLY header has no end_header line";
  if (unknown) {
    message += " (line " + std::to_string(unknown->number) + ", " + shownText(unknown->text) +
               ", is not a PLY header line)";
  }
  return Error{message};
}

std::string endsEarly(std::uint64_t done, const PlyElement& e) {
  return "the file ends after " + std::to_string(done) + " of the " + std::to_string(e.count) +
         " " + nameForMessage(e.name) + " elements the PLY header declares";
}

Result<void> checkPlyAsciiBody(FileReader& reader, const PlyHeader& header) {
  std::uint64_t number = header.lines;
  std::string line;
  bool truncated = false;
  for (const PlyElement& e : header.elements) {
    const bool walk_lists = e.hasList();
    for (std::uint64_t i = 0; i < e.count; ++i) {
      // One element per line (assimp reads them so); blank lines do not count.
      do {
        if (!reader.readLine(line, kMaxLineLength, &truncated)) {
          if (reader.failed()) return Error{"the file cannot be read"};
          return Error{endsEarly(i, e)};
        }
        ++number;
      } while (isBlank(line));
      if (truncated) {
        return Error{"line " + std::to_string(number) + " is longer than " +
                     std::to_string(kMaxLineLength) + " bytes"};
      }
      if (!walk_lists) continue;
      const std::vector<std::string_view> w = splitWords(line);
      std::size_t at = 0;
      for (const PlyProperty& p : e.properties) {
        if (at >= w.size()) break;  // too few values: assimp's to report
        if (!p.list) {
          ++at;
          continue;
        }
        const std::optional<std::int64_t> length = parseInteger(w[at++]);
        if (!length) break;
        if (*length == 0 && e.isFaceIndexList(p)) {
          return Error{"face " + std::to_string(i) + " (line " + std::to_string(number) +
                       ") has no vertex indices"};
        }
        if (*length < 0 || static_cast<std::uint64_t>(*length) > w.size() - at) {
          return Error{"line " + std::to_string(number) + ": the list " + nameForMessage(p.name) +
                       " declares " + std::to_string(*length) + " values, but the line holds " +
                       std::to_string(w.size() - at) + " after it"};
        }
        at += static_cast<std::size_t>(*length);
      }
    }
  }
  return {};
}

/// A binary list length of `type` from `bytes` in the file's byte order.
std::int64_t listLength(const unsigned char* bytes, const PlyType& type, bool big_endian) {
  std::uint64_t u = 0;
  for (int k = 0; k < type.size; ++k) {
    const int at = big_endian ? k : type.size - 1 - k;
    u = (u << 8) | bytes[at];
  }
  if (type.is_signed && type.size < 8 && (u >> (8 * type.size - 1)) != 0) {
    return static_cast<std::int64_t>(u) - (std::int64_t{1} << (8 * type.size));
  }
  return static_cast<std::int64_t>(u);
}

Result<void> checkPlyBinaryBody(FileReader& reader, const PlyHeader& header, std::uint64_t size) {
  const bool big_endian = header.format == PlyFormat::kBinaryBigEndian;
  for (const PlyElement& e : header.elements) {
    if (!e.hasList()) {
      // Fixed-size elements: the bytes they need are known without reading them.
      const std::uint64_t each = e.fixedSize();
      const std::uint64_t left = size > reader.offset() ? size - reader.offset() : 0;
      if (each > 0 && e.count > left / each) return Error{endsEarly(left / each, e)};
      reader.skip(e.count * each);
      continue;
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& p : e.properties) {
        if (!p.list) {
          if (reader.skip(static_cast<std::uint64_t>(p.type.size)) !=
              static_cast<std::uint64_t>(p.type.size)) {
            return Error{endsEarly(i, e)};
          }
          continue;
        }
        std::array<unsigned char, 8> bytes{};
        if (!reader.read(bytes.data(), static_cast<std::size_t>(p.count_type.size))) {
          return Error{endsEarly(i, e)};
        }
        const std::int64_t length = listLength(bytes.data(), p.count_type, big_endian);
        if (length == 0 && e.isFaceIndexList(p)) {
          return Error{
              "face " + std::to_string(i) + " (byte " +
              std::to_string(reader.offset() - static_cast<std::uint64_t>(p.count_type.size)) +
              ") has no vertex indices"};
        }
        if (length < 0) {
          return Error{"face " + std::to_string(i) + ": the list " + nameForMessage(p.name) +
                       " has a negative length (" + std::to_string(length) + ")"};
        }
        const std::uint64_t bytes_needed =
            static_cast<std::uint64_t>(length) * static_cast<std::uint64_t>(p.type.size);
        if (reader.skip(bytes_needed) != bytes_needed) return Error{endsEarly(i, e)};
      }
    }
  }
  if (reader.failed()) return Error{"the file cannot be read"};
  return {};
}

}  // namespace

Result<void> checkPlyStructure(FileReader& reader, std::uint64_t size) {
  auto header = readPlyHeader(reader);
  if (!header) return header.error();
  if (header->format == PlyFormat::kAscii) return checkPlyAsciiBody(reader, *header);
  return checkPlyBinaryBody(reader, *header, size);
}

// ---------------------------------------------------------------------------------------------
// OFF

Result<void> checkOffStructure(FileReader& reader) {
  std::string line;
  bool truncated = false;
  // The next line with content (not blank, not a # comment), split into words.
  const auto next_content = [&](std::vector<std::string_view>& words) {
    while (reader.readLine(line, kMaxLineLength, &truncated)) {
      words = splitWords(line);
      if (!words.empty() && words[0].front() != '#') return true;
    }
    return false;
  };
  std::vector<std::string_view> words;
  if (!next_content(words)) return {};  // nothing: assimp reports it
  std::string keyword(words[0]);
  std::transform(keyword.begin(), keyword.end(), keyword.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // OFF, COFF, NOFF, STOFF, 4OFF, …; anything else is not an OFF header this check knows.
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "off") != 0) return {};
  std::vector<std::string_view> counts(words.begin() + 1, words.end());
  std::string counts_line;
  if (counts.empty()) {
    if (!next_content(words)) return Error{"the OFF header has no vertex and face counts"};
    counts = words;
  }
  counts_line = line;
  const auto vertices = counts.size() >= 2 ? parseCount(counts[0]) : std::nullopt;
  const auto faces = counts.size() >= 2 ? parseCount(counts[1]) : std::nullopt;
  if (!vertices || !faces) {
    return Error{"the OFF header's counts (" + shownText(counts_line) +
                 ") do not start with two whole numbers (vertices and faces)"};
  }
  for (const auto& [count, what] : {std::pair{*vertices, "vertices"}, std::pair{*faces, "faces"}}) {
    if (count > kMaxDeclaredMeshElements) {
      return Error{"the OFF header declares " + std::to_string(count) + " " + what + "; at most " +
                   std::to_string(kMaxDeclaredMeshElements) + " are imported"};
    }
  }
  const std::uint64_t needed = *vertices + *faces;
  std::uint64_t found = 0;
  while (found < needed && next_content(words)) ++found;
  if (reader.failed()) return Error{"the file cannot be read"};
  if (found < needed) {
    return Error{"the OFF header declares " + std::to_string(*vertices) + " vertices and " +
                 std::to_string(*faces) + " faces, but only " + std::to_string(found) +
                 " lines of data follow"};
  }
  return {};
}

}  // namespace dqanim::renderer
