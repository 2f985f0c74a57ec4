// Golden manifests, plain lines or JSON (see golden_manifest.hpp).
#include "dqanim/preview/golden_manifest.hpp"

#include <algorithm>
#include <charconv>
#include <set>
#include <sstream>

#include "dqanim/common/message_text.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/common/suggest.hpp"
#include "dqanim/image/bound_options.hpp"
#include "dqanim/scene/image_size.hpp"
#include "dqanim/scene/json_document.hpp"

namespace dqanim::preview {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr int kMaxFrameNumber = 1'000'000'000;

Result<int> frameNumber(const std::string& word) {
  int value = -1;
  const char* end = word.data() + word.size();
  const auto [at, ec] = std::from_chars(word.data(), end, value);
  if (word.empty() || ec != std::errc() || at != end || value < 0 || value > kMaxFrameNumber) {
    return Error{quotedName(word) + " is not a frame number"};
  }
  return value;
}

std::vector<std::string> splitWords(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

/// The entry's options (--size, --name and the bounds) from the words after its frames.
Result<void> parseEntryOptions(const std::vector<std::string>& words, GoldenEntry& entry) {
  auto parsed = image::parseBoundOptions(words, {"--size", "--name"});
  if (!parsed) return parsed.error();
  entry.bounds = parsed->options;
  entry.bounds_text = parsed->bounds_text;
  if (auto size = parsed->text.find("--size"); size != parsed->text.end()) {
    // Checked here, where the caller names the manifest line; the suite applies it later.
    if (auto ok = scene::parseImageSize(size->second); !ok) return ok.error();
    entry.size = size->second;
  }
  if (auto name = parsed->text.find("--name"); name != parsed->text.end())
    entry.name = name->second;
  return {};
}

/// The name of an entry without one: the scene file's stem.
void defaultName(GoldenEntry& entry) {
  if (entry.name.empty()) entry.name = entry.scene.stem().string();
}

Result<GoldenManifest> readPlain(const std::string& text, GoldenManifest manifest) {
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    const std::vector<std::string> words = splitWords(line);
    if (words.empty()) continue;
    GoldenEntry entry;
    entry.where = manifest.path.string() + ":" + std::to_string(number);
    const auto fail = [&](const std::string& what) { return Error{entry.where + ": " + what}; };
    if (words.size() < 2)
      return fail("expected SCENE FRAMES [OPTIONS], found only " + quotedName(words[0]));
    entry.scene = manifest.path.parent_path() / words[0];
    auto frames = parseFrameList(words[1]);
    if (!frames) return fail("frames " + quotedName(words[1]) + ": " + frames.error().message);
    entry.frames = std::move(*frames);
    if (auto ok = parseEntryOptions({words.begin() + 2, words.end()}, entry); !ok) {
      return fail(ok.error().message);
    }
    defaultName(entry);
    manifest.entries.push_back(std::move(entry));
  }
  return manifest;
}

/// A JSON bound value as the text of its command-line option.
Result<std::string> boundWord(const std::string& key, const Json& value) {
  if (key == "ignore_aa") {
    if (!value.is_boolean()) return Error{"expected true or false"};
    return std::string(value.get<bool>() ? "" : "-");
  }
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number()) return formatSignificant(value.get<double>(), 17);
  return Error{"expected a number or a string"};
}

/// `bounds` of a JSON entry as the words of `dqanim diff` options.
Result<std::vector<std::string>> boundWords(const Json& bounds, const std::string& pointer) {
  static const std::vector<std::string> kKeys = {
      "max_delta", "mean_delta", "max_pixels", "threshold", "ignore_aa", "metric", "min_ssim"};
  if (!bounds.is_object()) return Error{pointer + ": expected an object of bounds"};
  std::vector<std::string> words;
  for (const auto& [key, value] : bounds.items()) {
    const std::string at = pointer + "/" + nameForMessage(scene::escapeJsonPointerToken(key));
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      std::string message = at + ": unknown key";
      if (auto near = closestMatch(key, kKeys)) message += " (did you mean " + *near + "?)";
      return Error{message};
    }
    auto word = boundWord(key, value);
    if (!word) return Error{at + ": " + word.error().message};
    if (*word == "-") continue;  // ignore_aa false
    std::string option = "--" + key;
    std::replace(option.begin(), option.end(), '_', '-');
    words.push_back(option);
    if (!word->empty()) words.push_back(*word);
  }
  return words;
}

/// A JSON string member (`required`: an error when missing).
Result<std::string> stringMember(const Json& object, const char* key, const std::string& pointer,
                                 bool required) {
  if (!object.contains(key)) {
    if (required) return Error{pointer + ": missing \"" + key + "\""};
    return std::string();
  }
  if (!object[key].is_string()) return Error{pointer + "/" + key + ": expected a string"};
  return object[key].get<std::string>();
}

Result<std::vector<int>> jsonFrames(const Json& frames, const std::string& at) {
  if (frames.is_string()) {
    auto parsed = parseFrameList(frames.get<std::string>());
    if (!parsed) return Error{at + ": " + parsed.error().message};
    return parsed;
  }
  if (!frames.is_array() || frames.empty()) {
    return Error{at + ": expected an array of frame numbers or a string such as \"0,59,119\""};
  }
  std::string list;
  for (const Json& frame : frames) {
    if (!frame.is_number_integer()) return Error{at + ": expected whole frame numbers"};
    if (!list.empty()) list += ',';
    list += std::to_string(frame.get<long long>());
  }
  auto parsed = parseFrameList(list);
  if (!parsed) return Error{at + ": " + parsed.error().message};
  return parsed;
}

Result<GoldenEntry> jsonEntry(const Json& item, const Json& top, const GoldenManifest& manifest,
                              const std::string& pointer) {
  static const std::vector<std::string> kKeys = {"scene", "frames", "name", "size", "bounds"};
  GoldenEntry entry;
  entry.where = manifest.path.string() + ": " + pointer;
  const std::string name = manifest.path.string() + ": ";
  if (!item.is_object()) return Error{entry.where + ": expected an object"};
  for (const auto& [key, value] : item.items()) {
    if (std::find(kKeys.begin(), kKeys.end(), key) != kKeys.end()) continue;
    std::string message = entry.where + "/" + nameForMessage(key) + ": unknown key";
    if (auto near = closestMatch(key, kKeys)) message += " (did you mean " + *near + "?)";
    return Error{message};
  }
  auto scene = stringMember(item, "scene", pointer, true);
  if (!scene) return Error{name + scene.error().message};
  entry.scene = manifest.path.parent_path() / *scene;
  if (!item.contains("frames")) return Error{entry.where + ": missing \"frames\""};
  auto frames = jsonFrames(item["frames"], pointer + "/frames");
  if (!frames) return Error{name + frames.error().message};
  entry.frames = std::move(*frames);
  auto entry_name = stringMember(item, "name", pointer, false);
  auto size = stringMember(item.contains("size") ? item : top, "size",
                           item.contains("size") ? pointer : std::string(), false);
  if (!entry_name) return Error{name + entry_name.error().message};
  if (!size) return Error{name + size.error().message};
  entry.name = *entry_name;
  const bool own_bounds = item.contains("bounds");
  std::vector<std::string> words;
  if (own_bounds || top.contains("bounds")) {
    auto bounds = boundWords(own_bounds ? item["bounds"] : top["bounds"],
                             own_bounds ? pointer + "/bounds" : std::string("/bounds"));
    if (!bounds) return Error{name + bounds.error().message};
    words = std::move(*bounds);
  }
  if (!size->empty()) words.insert(words.end(), {"--size", *size});
  if (auto ok = parseEntryOptions(words, entry); !ok)
    return Error{entry.where + ": " + ok.error().message};
  defaultName(entry);
  return entry;
}

Result<GoldenManifest> readJson(const std::string& text, GoldenManifest manifest) {
  const std::string name = manifest.path.string();
  auto document = scene::parseJsonDocument(text, name);
  if (!document) return document.error();
  const Json& top = *document;
  if (!top.is_object()) return Error{name + ": expected a JSON object with \"entries\""};
  for (const auto& [key, value] : top.items()) {
    static const std::vector<std::string> kKeys = {"$schema", "golden", "size", "bounds",
                                                   "entries"};
    if (std::find(kKeys.begin(), kKeys.end(), key) != kKeys.end()) continue;
    std::string message = name + ": /" + nameForMessage(key) + ": unknown key";
    if (auto near = closestMatch(key, kKeys)) message += " (did you mean " + *near + "?)";
    return Error{message};
  }
  auto golden = stringMember(top, "golden", "", false);
  if (!golden) return Error{name + ": " + golden.error().message};
  if (!golden->empty()) manifest.golden_dir = manifest.path.parent_path() / *golden;
  if (!top.contains("entries") || !top["entries"].is_array()) {
    return Error{name + ": /entries: expected an array of entries"};
  }
  const Json& entries = top["entries"];
  for (std::size_t k = 0; k < entries.size(); ++k) {
    auto entry = jsonEntry(entries[k], top, manifest, "/entries/" + std::to_string(k));
    if (!entry) return entry.error();
    manifest.entries.push_back(std::move(*entry));
  }
  return manifest;
}

Result<void> checkNames(const GoldenManifest& manifest) {
  if (manifest.entries.empty()) return Error{manifest.path.string() + ": no entries"};
  std::set<std::string> names;
  for (const GoldenEntry& entry : manifest.entries) {
    if (entry.name.empty() || entry.name == "." || entry.name == ".." ||
        entry.name.find('/') != std::string::npos) {
      return Error{entry.where + ": name " + quotedName(entry.name) + " is not a folder name"};
    }
    if (!names.insert(entry.name).second) {
      return Error{entry.where + ": a second entry named " + quotedName(entry.name) +
                   " (each entry's golden frames need a folder of their own; give --name)"};
    }
  }
  return {};
}

}  // namespace

Result<std::vector<int>> parseFrameList(const std::string& text) {
  std::vector<int> frames;
  std::istringstream in(text);
  for (std::string piece; std::getline(in, piece, ',');) {
    const std::size_t colon = piece.find(':');
    auto first = frameNumber(piece.substr(0, colon));
    if (!first) return first.error();
    int last = *first;
    if (colon != std::string::npos) {
      auto to = frameNumber(piece.substr(colon + 1));
      if (!to) return to.error();
      if (*to < *first) return Error{"range " + quotedName(piece) + " runs backwards"};
      if (*to - *first > 100'000)
        return Error{"range " + quotedName(piece) + " is longer than 100000 frames"};
      last = *to;
    }
    for (int frame = *first; frame <= last; ++frame) frames.push_back(frame);
  }
  if (frames.empty()) return Error{"no frame given"};
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

Result<GoldenManifest> readGoldenManifest(const fs::path& path) {
  auto text = readFileBounded(path, kMaxManifestBytes, "a golden manifest");
  if (!text) return text.error();
  GoldenManifest manifest;
  manifest.path = path;
  manifest.golden_dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const std::size_t first = text->find_first_not_of(" \t\r\n");
  auto read = first != std::string::npos && (*text)[first] == '{'
                  ? readJson(*text, std::move(manifest))
                  : readPlain(*text, std::move(manifest));
  if (!read) return read.error();
  if (auto ok = checkNames(*read); !ok) return ok.error();
  return read;
}

}  // namespace dqanim::preview
