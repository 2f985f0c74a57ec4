#pragma once
/// \file
/// Structure checks of the mesh formats whose headers declare counts (PLY, OFF), run before
/// assimp sees the file.
///
/// assimp trusts the declared counts: it reserves memory for them before reading (a 188-byte PLY
/// declaring 10⁸ vertices took 1.3 GB and never finished), it loops on a PLY header without
/// `end_header`, it reads an ASCII PLY that holds fewer elements than declared in quadratic time,
/// it aborts (ai_assert) on a PLY face with no indices and it crashed on a binary PLY whose
/// `end_header` was damaged. These checks walk the file once, without keeping it, and refuse such
/// files with a reason:
///
/// - PLY: the header must be complete (`ply`, a `format` of ascii, binary_little_endian or
///   binary_big_endian, `element NAME COUNT` and `property TYPE NAME` / `property list CTYPE ITYPE
///   NAME` lines with known types, `end_header`), read as assimp reads it: any other line is
///   skipped (Blender 2.47 writes one without `comment`), but a property after such a line, which
///   assimp would drop, is refused (mesh_format_check.cpp, readPlyHeader()); no element may declare more than
///   kMaxDeclaredMeshElements; the body must hold every declared element (ASCII: one non-empty line
///   each; binary: the exact bytes, lists walked by their counts); a face's vertex index list must
///   not be empty (ASCII: nor longer than its line).
/// - OFF: the vertex and face counts must be there, at most kMaxDeclaredMeshElements each, and at
///   least as many data lines (non-empty, not `#` comments) must follow as they add up to.
///
/// Cost: one buffered pass over the file (for a binary PLY without lists, no pass: the sizes are
/// exact); the asset meshes take microseconds (docs/robustness.md, "Mesh import").

#include <cstdint>

#include "dqanim/common/regular_file.hpp"
#include "dqanim/common/result.hpp"

namespace dqanim::renderer {

/// Checks the PLY file read by `reader` from its start (`size` bytes long). Errors are the reason
/// alone, e.g. "the PLY header has no end_header line" or "the file ends after 3 of the 100000
/// vertex elements the PLY header declares".
Result<void> checkPlyStructure(FileReader& reader, std::uint64_t size);

/// Checks the OFF file read by `reader` from its start, e.g. "the OFF header declares 100000000
/// vertices and 1 faces, but only 1 lines of data follow".
Result<void> checkOffStructure(FileReader& reader);

}  // namespace dqanim::renderer
