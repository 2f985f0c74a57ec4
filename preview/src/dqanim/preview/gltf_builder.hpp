#pragma once
/// \file
/// Writing glTF 2.0 files: a JSON document plus one binary buffer, packed as GLB (the binary
/// container: a 12-byte header, the JSON chunk, the BIN chunk) or as a .gltf whose buffer is
/// embedded as a base64 data URI. The scene exporter (gltf_export.hpp) builds its file with it,
/// and the tests write their animation files with it. No GL.
///
/// Every accessor gets a buffer view of its own, 4-byte aligned (glTF 2.0 §3.6.2.4: an
/// accessor's offset must be a multiple of its component size); float accessors may carry the
/// min / max that POSITION attributes and animation inputs require.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dqanim::preview {

/// glTF's bufferView targets (glTF 2.0 §5.11.4).
inline constexpr int kGltfArrayBuffer = 34962;         ///< vertex attributes
inline constexpr int kGltfElementArrayBuffer = 34963;  ///< indices

class GltfBuilder {
 public:
  /// An empty document with its "asset" (version 2.0, generator "dqanim").
  GltfBuilder();

  /// The document, for the caller to add nodes, meshes, animations, … (accessors through the
  /// functions below).
  nlohmann::ordered_json& document() { return document_; }

  /// Appends `values` (components() floats per element, `type` "SCALAR", "VEC2", "VEC3" or
  /// "VEC4") as a FLOAT accessor; with `bounds` its per-component min and max. `target`: the
  /// buffer view's target (kGltfArrayBuffer) or 0 for none (animation data). Returns its index.
  /// Precondition: values.size() is a multiple of the type's component count, and non-zero.
  int addFloats(std::span<const float> values, std::string_view type, bool bounds, int target = 0);
  /// Appends triangle indices as an UNSIGNED_INT SCALAR accessor (target kGltfElementArrayBuffer).
  int addIndices(std::span<const std::uint32_t> indices);
  /// Appends a normalized integer accessor (glTF's normalized BYTE / UNSIGNED_BYTE / SHORT /
  /// UNSIGNED_SHORT, component_type 5120–5123) holding `bytes` as they are: for tests of readers.
  int addRaw(std::span<const std::uint8_t> bytes, int component_type, std::size_t count,
             std::string_view type, bool normalized);

  /// The GLB file (glTF 2.0 §4.4): header, JSON chunk padded with spaces, BIN chunk padded
  /// with zeros.
  std::vector<std::uint8_t> glb() const;
  /// The .gltf file: the JSON with the buffer as a "data:application/octet-stream;base64," URI.
  std::string embeddedJson() const;

 private:
  int addView(const void* data, std::size_t bytes, int target);
  /// The document with its one buffer (its uri when `uri` is non-empty).
  nlohmann::ordered_json finished(const std::string& uri) const;

  nlohmann::ordered_json document_;
  std::vector<std::uint8_t> buffer_;
};

/// Base64 (RFC 4648, with padding) of `bytes`.
std::string base64(std::span<const std::uint8_t> bytes);

}  // namespace dqanim::preview
