#pragma once
/// \file
/// The answer an isolated mesh import sends from the child to the parent (mesh_loader.hpp): the
/// flattened Mesh, or the reason the file was refused, as one compact byte stream.
///
/// Layout (native byte order and float format: both ends are the same program on one machine):
///
///     offset  size  field
///     0       8     magic "dqamesh\0"
///     8       4     version (kMeshTransferVersion)
///     12      4     kind: 1 a mesh, 2 a refusal
///   a mesh:
///     16      8     vertex count V (< 2³², indices are 32-bit)
///     24      8     index count I
///     32      4     1 when colours follow, else 0
///     36      4     0 (reserved)
///     40      12 V  positions (x, y, z float)
///             12 V  normals
///            [12 V] colours
///             4 I   indices (uint32)
///   a refusal:
///     16      8     length L of the reason (1 … kMaxRefusalLength)
///     24      L     the reason, UTF-8
///
/// The parent trusts nothing in the stream: decodeMeshAnswer() refuses a wrong magic or version,
/// an unknown kind, counts that do not add up to the stream's exact length (so a truncated or
/// padded stream, or a header that lies, is refused before anything is allocated for it), and a
/// non-zero reserved field. The values themselves (indices in range, finite coordinates) are
/// judged afterwards by validateMesh(), as for an in-process import.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/renderer/mesh.hpp"

namespace dqanim::renderer {

inline constexpr std::uint32_t kMeshTransferVersion = 1;
/// Reasons are sentences; a longer one is cut to this many bytes by encodeRefusalAnswer().
inline constexpr std::size_t kMaxRefusalLength = 64 * 1024;

/// The answer carrying `mesh` (its name is not sent: the parent names the mesh after the file).
std::vector<std::uint8_t> encodeMeshAnswer(const Mesh& mesh);

/// The answer carrying the reason a file was refused (cut to kMaxRefusalLength bytes; an empty
/// reason is sent as "the importer gave no reason").
std::vector<std::uint8_t> encodeRefusalAnswer(const std::string& reason);

/// The total length in bytes that the start of an answer announces (a mesh answer's counts, a
/// refusal's length), or 0 while fewer bytes than its header have arrived or when they are not an
/// answer's. A hint for allocating the buffer once; decodeMeshAnswer() judges the real length.
std::uint64_t announcedAnswerSize(std::span<const std::uint8_t> start);

/// The mesh of a mesh answer; for a refusal, Error{the reason}; for anything else, Error{"the
/// importer's answer is not valid (…)"}.
Result<Mesh> decodeMeshAnswer(std::span<const std::uint8_t> answer);

}  // namespace dqanim::renderer
