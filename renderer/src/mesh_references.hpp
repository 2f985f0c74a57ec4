#pragma once
/// \file
/// The other files a mesh file makes assimp open, found by a cheap scan, so that each can be
/// checked to be a regular file first (a FIFO as a glTF buffer or an OBJ material library hung
/// the importer).
///
/// Found: OBJ `mtllib` names and, in those material libraries, the texture names of `map_*`,
/// `bump`, `disp`, `decal`, `refl` and `norm` lines; every `"uri"` string of a glTF's JSON (the
/// .gltf file, or a .glb's JSON chunk) that is not a `data:` URI (buffers and images). Other
/// formats' references (COLLADA images, FBX externals, …) are not scanned: in the command line the
/// isolated import's time limit ends a hang there (mesh_loader.hpp).

#include <cstdint>
#include <string>
#include <vector>

#include "dqanim/common/regular_file.hpp"

namespace dqanim::renderer {

/// The names after `mtllib` in an OBJ file, as written (one per line: the rest of the line).
std::vector<std::string> objMaterialLibraries(FileReader& reader);

/// The texture file names of an MTL file (the last word of each texture map line).
std::vector<std::string> mtlTextureNames(FileReader& reader);

/// The `"uri"` strings of glTF JSON text that are not `data:` URIs, with JSON escapes decoded.
std::vector<std::string> gltfUris(FileReader& reader);

/// As gltfUris(), for the JSON chunk of a binary glTF (.glb) file of `size` bytes read from its
/// start; nothing when the header is not a glb header (assimp reports that).
std::vector<std::string> glbUris(FileReader& reader, std::uint64_t size);

/// `uri` with %XX escapes decoded (glTF URIs are URI references: a space is written %20).
std::string percentDecoded(const std::string& uri);

}  // namespace dqanim::renderer
