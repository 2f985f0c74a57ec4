// Finding the files a mesh file references (see mesh_references.hpp).
#include "mesh_references.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <string_view>

namespace dqanim::renderer {
namespace {

/// Longer names are not file names anyone uses; their lines and strings are skipped.
constexpr std::size_t kMaxNameLength = 4096;

std::string_view trimmed(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t\r\v\f");
  if (first == std::string_view::npos) return {};
  const std::size_t last = s.find_last_not_of(" \t\r\v\f");
  return s.substr(first, last - first + 1);
}

std::string lowercase(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool isJsonSpace(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// Appends code point `cp` to `out` as UTF-8.
void appendUtf8(std::string& out, unsigned cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xc0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3f));
  } else {
    out += static_cast<char>(0xe0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (cp & 0x3f));
  }
}

/// Reads a JSON string after its opening quote, through the closing one, decoding escapes, at
/// most `limit` bytes of the file. Returns false when the string was longer than kMaxNameLength
/// (its text is then incomplete) or the input ended.
bool readJsonString(FileReader& reader, std::uint64_t limit, std::string& out) {
  out.clear();
  bool complete = true;
  const auto get = [&]() { return reader.offset() < limit ? reader.get() : -1; };
  for (int c = get(); c >= 0; c = get()) {
    if (c == '"') return complete;
    if (c == '\\') {
      const int e = get();
      if (e < 0) return false;
      unsigned cp = static_cast<unsigned>(e);
      switch (e) {
        case 'b':
          cp = '\b';
          break;
        case 'f':
          cp = '\f';
          break;
        case 'n':
          cp = '\n';
          break;
        case 'r':
          cp = '\r';
          break;
        case 't':
          cp = '\t';
          break;
        case 'u': {
          cp = 0;
          for (int k = 0; k < 4; ++k) {
            const int h = get();
            if (h < 0 || !std::isxdigit(h)) return false;
            cp = cp * 16 +
                 static_cast<unsigned>(std::isdigit(h) ? h - '0' : std::tolower(h) - 'a' + 10);
          }
          break;
        }
        default:
          break;  // \" \\ \/ stand for themselves
      }
      if (out.size() < kMaxNameLength)
        appendUtf8(out, cp);
      else
        complete = false;
    } else if (out.size() < kMaxNameLength) {
      out += static_cast<char>(c);
    } else {
      complete = false;
    }
  }
  return false;
}

/// The non-data `"uri"` values of the JSON text read until offset `limit`.
std::vector<std::string> jsonUris(FileReader& reader, std::uint64_t limit) {
  std::vector<std::string> uris;
  std::string text;
  bool after_uri_key = false;   // the last token was the string "uri"
  bool uri_value_next = false;  // … followed by ':'
  while (reader.offset() < limit) {
    const int c = reader.get();
    if (c < 0) break;
    if (c == '"') {
      const bool complete = readJsonString(reader, limit, text);
      if (uri_value_next) {
        if (complete && text.rfind("data:", 0) != 0 && !text.empty()) uris.push_back(text);
        uri_value_next = after_uri_key = false;
      } else {
        after_uri_key = complete && text == "uri";
      }
    } else if (c == ':') {
      uri_value_next = after_uri_key;
      after_uri_key = false;
    } else if (!isJsonSpace(c)) {
      after_uri_key = uri_value_next = false;
    }
  }
  return uris;
}

std::uint32_t littleEndian32(const unsigned char* b) {
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

}  // namespace

std::vector<std::string> objMaterialLibraries(FileReader& reader) {
  std::vector<std::string> names;
  std::string line;
  bool truncated = false;
  while (reader.readLine(line, kMaxNameLength, &truncated)) {
    const std::string_view t = trimmed(line);
    if (truncated || t.size() < 7 || t.compare(0, 6, "mtllib") != 0) continue;
    if (t[6] != ' ' && t[6] != '\t') continue;
    const std::string_view name = trimmed(t.substr(7));
    if (!name.empty()) names.emplace_back(name);
  }
  return names;
}

std::vector<std::string> mtlTextureNames(FileReader& reader) {
  std::vector<std::string> names;
  std::string line;
  bool truncated = false;
  while (reader.readLine(line, kMaxNameLength, &truncated)) {
    const std::string_view t = trimmed(line);
    if (truncated || t.empty()) continue;
    const std::size_t end_of_key = t.find_first_of(" \t");
    if (end_of_key == std::string_view::npos) continue;
    const std::string key = lowercase(t.substr(0, end_of_key));
    if (key.rfind("map_", 0) != 0 && key != "bump" && key != "disp" && key != "decal" &&
        key != "refl" && key != "norm") {
      continue;
    }
    // Options (-s 1 1 1, -bm 0.5, …) come first; the file name is the last word.
    const std::size_t last_space = t.find_last_of(" \t");
    names.emplace_back(t.substr(last_space + 1));
  }
  return names;
}

std::vector<std::string> gltfUris(FileReader& reader) {
  return jsonUris(reader, ~std::uint64_t{0});
}

std::vector<std::string> glbUris(FileReader& reader, std::uint64_t size) {
  // Header: "glTF", version, total length; then the first chunk: length, type ("JSON" in glTF 2,
  // 0 in glTF 1's binary extension), and the JSON text.
  std::array<unsigned char, 20> header{};
  if (!reader.read(header.data(), header.size()) || std::memcmp(header.data(), "glTF", 4) != 0) {
    return {};
  }
  const std::uint32_t version = littleEndian32(header.data() + 4);
  const std::uint32_t length = littleEndian32(header.data() + 12);
  const std::uint32_t type = littleEndian32(header.data() + 16);
  const bool json = (version == 2 && type == 0x4E4F534Au) || (version == 1 && type == 0);
  if (!json) return {};
  return jsonUris(reader, std::min<std::uint64_t>(size, header.size() + std::uint64_t{length}));
}

std::string percentDecoded(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

}  // namespace dqanim::renderer
