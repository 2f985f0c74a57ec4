// Writing glTF documents and their buffer as GLB or embedded .gltf (gltf_builder.hpp).
#include "dqanim/preview/gltf_builder.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include "dqanim/common/assert.hpp"

namespace dqanim::preview {

namespace {

int componentCount(std::string_view type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  return 4;
}

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

GltfBuilder::GltfBuilder() { document_["asset"] = {{"version", "2.0"}, {"generator", "dqanim"}}; }

int GltfBuilder::addView(const void* data, std::size_t bytes, int target) {
  // 4-byte alignment covers every component size (glTF 2.0 §3.6.2.4).
  buffer_.resize((buffer_.size() + 3) / 4 * 4, 0);
  const std::size_t offset = buffer_.size();
  buffer_.resize(offset + bytes);
  std::memcpy(buffer_.data() + offset, data, bytes);
  nlohmann::ordered_json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
  if (target != 0) view["target"] = target;
  nlohmann::ordered_json& views = document_["bufferViews"];
  views.push_back(std::move(view));
  return static_cast<int>(views.size() - 1);
}

int GltfBuilder::addFloats(std::span<const float> values, std::string_view type, bool bounds,
                           int target) {
  const int n = componentCount(type);
  DQANIM_ASSERT(!values.empty() && values.size() % static_cast<std::size_t>(n) == 0,
                "dqanim::preview::GltfBuilder::addFloats(): no values, or not whole elements");
  nlohmann::ordered_json accessor = {
      {"bufferView", addView(values.data(), values.size_bytes(), target)},
      {"componentType", 5126},
      {"count", values.size() / static_cast<std::size_t>(n)},
      {"type", type}};
  if (bounds) {
    std::vector<float> lo(static_cast<std::size_t>(n), std::numeric_limits<float>::max());
    std::vector<float> hi(static_cast<std::size_t>(n), std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::size_t c = i % static_cast<std::size_t>(n);
      lo[c] = std::min(lo[c], values[i]);
      hi[c] = std::max(hi[c], values[i]);
    }
    // Written as doubles, each exactly its float, as the validator compares them.
    accessor["min"] = nlohmann::ordered_json(std::vector<double>(lo.begin(), lo.end()));
    accessor["max"] = nlohmann::ordered_json(std::vector<double>(hi.begin(), hi.end()));
  }
  nlohmann::ordered_json& accessors = document_["accessors"];
  accessors.push_back(std::move(accessor));
  return static_cast<int>(accessors.size() - 1);
}

int GltfBuilder::addIndices(std::span<const std::uint32_t> indices) {
  nlohmann::ordered_json accessor = {
      {"bufferView", addView(indices.data(), indices.size_bytes(), kGltfElementArrayBuffer)},
      {"componentType", 5125},
      {"count", indices.size()},
      {"type", "SCALAR"}};
  nlohmann::ordered_json& accessors = document_["accessors"];
  accessors.push_back(std::move(accessor));
  return static_cast<int>(accessors.size() - 1);
}

int GltfBuilder::addRaw(std::span<const std::uint8_t> bytes, int component_type, std::size_t count,
                        std::string_view type, bool normalized) {
  nlohmann::ordered_json accessor = {{"bufferView", addView(bytes.data(), bytes.size(), 0)},
                                     {"componentType", component_type},
                                     {"count", count},
                                     {"type", type}};
  if (normalized) accessor["normalized"] = true;
  nlohmann::ordered_json& accessors = document_["accessors"];
  accessors.push_back(std::move(accessor));
  return static_cast<int>(accessors.size() - 1);
}

nlohmann::ordered_json GltfBuilder::finished(const std::string& uri) const {
  nlohmann::ordered_json document = document_;
  if (!buffer_.empty()) {
    nlohmann::ordered_json buffer = {{"byteLength", buffer_.size()}};
    if (!uri.empty()) buffer["uri"] = uri;
    document["buffers"] = nlohmann::ordered_json::array({buffer});
  }
  return document;
}

std::vector<std::uint8_t> GltfBuilder::glb() const {
  std::string text = finished("").dump();
  text.resize((text.size() + 3) / 4 * 4, ' ');
  std::vector<std::uint8_t> bin = buffer_;
  bin.resize((bin.size() + 3) / 4 * 4, 0);
  const std::size_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
  std::vector<std::uint8_t> out;
  out.reserve(total);
  appendU32(out, 0x46546C67);  // "glTF"
  appendU32(out, 2);
  appendU32(out, static_cast<std::uint32_t>(total));
  appendU32(out, static_cast<std::uint32_t>(text.size()));
  appendU32(out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), text.begin(), text.end());
  if (!bin.empty()) {
    appendU32(out, static_cast<std::uint32_t>(bin.size()));
    appendU32(out, 0x004E4942);  // "BIN\0"
    out.insert(out.end(), bin.begin(), bin.end());
  }
  return out;
}

std::string GltfBuilder::embeddedJson() const {
  return finished("data:application/octet-stream;base64," + base64(buffer_)).dump(1) + "\n";
}

std::string base64(std::span<const std::uint8_t> bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = static_cast<std::uint32_t>(bytes[i]) << 16;
    if (n > 1) v |= static_cast<std::uint32_t>(bytes[i + 1]) << 8;
    if (n > 2) v |= bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += n > 1 ? kAlphabet[(v >> 6) & 63] : '=';
    out += n > 2 ? kAlphabet[v & 63] : '=';
  }
  return out;
}

}  // namespace dqanim::preview
