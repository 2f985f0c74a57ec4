// The manifest beside a render's frames (see render_manifest.hpp).
#include "dqanim/preview/render_manifest.hpp"

#include <charconv>
#include <filesystem>
#include <sstream>
#include <vector>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/content_hash.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/common/version.hpp"
#include "dqanim/renderer/mesh_loader.hpp"

namespace dqanim::preview {
namespace {

constexpr std::string_view kMagic = "dqanim-render-manifest 1";
/// A manifest is a few lines: anything larger is not one.
constexpr std::uintmax_t kMaxRenderManifestBytes = 4096;

bool parseInt(std::string_view text, int& out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  return error == std::errc() && end == text.data() + text.size() && out > 0;
}

/// The value of line `number` (1-based) when it is "KEY VALUE".
Result<std::string> value(const std::vector<std::string>& lines, std::size_t number,
                          std::string_view key) {
  const std::string prefix = std::string(key) + " ";
  if (number > lines.size() || lines[number - 1].rfind(prefix, 0) != 0 ||
      lines[number - 1].size() == prefix.size()) {
    return Error{"line " + std::to_string(number) + ": expected '" + std::string(key) + " …'"};
  }
  return lines[number - 1].substr(prefix.size());
}

}  // namespace

Result<RenderIdentity> renderIdentity(std::string_view scene_name, std::string_view scene_text,
                                      const std::vector<scene::InputFile>& inputs,
                                      const scene::OutputSettings& output, image::PngCompressor png,
                                      renderer::Antialiasing antialiasing) {
  ContentHash hash;
  hash.add(scene_name);
  hash.add(scene_text);
  for (const scene::InputFile& file : inputs) {
    // Only regular files: one a glTF URI names that is not there (a texture assimp draws
    // without) changes no frame, and a FIFO or a directory is the mesh import's to refuse, with
    // its message naming the mesh that references it.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file.path, ec)) continue;
    // The same limit as the mesh import's: a file it would refuse is refused there anyway.
    auto bytes = readFileBounded(file.path, renderer::kMaxMeshFileBytes, "an input file");
    if (!bytes) return bytes.error();
    hash.add(file.path.filename().string());
    hash.add(*bytes);
  }
  RenderIdentity id;
  id.dqanim_version = version();
  id.scene = hash.text();
  id.width = output.width;
  id.height = output.height;
  id.samples = output.samples;
  id.frames = output.frames;
  id.png = png == image::PngCompressor::kZlib ? "small" : "fast";
  id.antialiasing =
      antialiasing == renderer::Antialiasing::kSupersample ? "supersample" : "multisample";
  return id;
}

std::string encodeManifest(const RenderIdentity& id) {
  std::ostringstream out;
  out << kMagic << "\n"
      << "dqanim_version " << id.dqanim_version << "\n"
      << "scene " << id.scene << "\n"
      << "size " << formatImageSize(id.width, id.height, "x") << "\n"  // as --size takes it
      << "samples " << id.samples << "\n"
      << "frames " << id.frames << "\n"
      << "png " << id.png << "\n"
      << "antialiasing " << id.antialiasing << "\n";
  return out.str();
}

Result<RenderIdentity> decodeManifest(std::string_view text) {
  std::vector<std::string> lines;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.empty() || lines[0] != kMagic) {
    return Error{"line 1: expected '" + std::string(kMagic) + "'"};
  }
  RenderIdentity id;
  auto version = value(lines, 2, "dqanim_version");
  auto scene = value(lines, 3, "scene");
  auto size = value(lines, 4, "size");
  auto samples = value(lines, 5, "samples");
  auto frames = value(lines, 6, "frames");
  auto png = value(lines, 7, "png");
  auto antialiasing = value(lines, 8, "antialiasing");
  for (const auto* r : {&version, &scene, &size, &samples, &frames, &png, &antialiasing}) {
    if (!*r) return r->error();
  }
  id.dqanim_version = *version;
  id.scene = *scene;
  const std::size_t x = size->find('x');
  if (x == std::string::npos || !parseInt(std::string_view(*size).substr(0, x), id.width) ||
      !parseInt(std::string_view(*size).substr(x + 1), id.height)) {
    return Error{"line 4: expected 'size WIDTHxHEIGHT'"};
  }
  if (!parseInt(*samples, id.samples)) return Error{"line 5: expected 'samples N'"};
  if (!parseInt(*frames, id.frames)) return Error{"line 6: expected 'frames N'"};
  id.png = *png;
  id.antialiasing = *antialiasing;
  return id;
}

std::string describeDifference(const RenderIdentity& was, const RenderIdentity& now) {
  std::vector<std::string> parts;
  if (was.scene != now.scene) parts.push_back("the scene file or one of its meshes changed");
  if (was.width != now.width || was.height != now.height) {
    parts.push_back("the size was " + formatImageSize(was.width, was.height, "x") + ", now " +
                    formatImageSize(now.width, now.height, "x"));
  }
  if (was.samples != now.samples) {
    parts.push_back("samples was " + std::to_string(was.samples) + ", now " +
                    std::to_string(now.samples));
  }
  if (was.frames != now.frames) {
    parts.push_back("the scene had " + std::to_string(was.frames) + " frames, now " +
                    std::to_string(now.frames));
  }
  if (was.png != now.png) parts.push_back("--png was " + was.png + ", now " + now.png);
  if (was.antialiasing != now.antialiasing) {
    parts.push_back("antialiasing was " + was.antialiasing + ", now " + now.antialiasing);
  }
  if (was.dqanim_version != now.dqanim_version) {
    parts.push_back("they were rendered by dqanim " + was.dqanim_version + ", this is " +
                    now.dqanim_version);
  }
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

Result<std::optional<RenderIdentity>> readManifest(const std::filesystem::path& directory) {
  const std::filesystem::path path = directory / kManifestName;
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) {
    return std::optional<RenderIdentity>();
  }
  auto text = readFileBounded(path, kMaxRenderManifestBytes, "a render manifest");
  if (!text) return Error{text.error().message, ErrorKind::kBadInput};
  auto id = decodeManifest(*text);
  if (!id) {
    return Error{path.string() + ": not a render manifest: " + id.error().message,
                 ErrorKind::kBadInput};
  }
  return std::optional<RenderIdentity>(std::move(*id));
}

Result<void> writeManifest(const std::filesystem::path& directory, const RenderIdentity& identity) {
  const std::string text = encodeManifest(identity);
  return writeFileAtomically(directory / kManifestName,
                             std::span<const std::uint8_t>(
                                 reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace dqanim::preview
