// The isolated import's answer: encoding and decoding (see mesh_transfer.hpp).
#include "mesh_transfer.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace dqanim::renderer {
namespace {

constexpr char kMagic[8] = {'d', 'q', 'a', 'm', 'e', 's', 'h', '\0'};
constexpr std::uint32_t kKindMesh = 1;
constexpr std::uint32_t kKindRefusal = 2;
constexpr std::size_t kPrefixBytes = 16;      // magic, version, kind
constexpr std::size_t kMeshHeaderBytes = 40;  // … vertex count, index count, colours, reserved
constexpr std::size_t kRefusalHeaderBytes = 24;

void put(std::vector<std::uint8_t>& out, const void* data, std::size_t size) {
  if (size == 0) return;
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out.insert(out.end(), bytes, bytes + size);
}

template <class T>
void putValue(std::vector<std::uint8_t>& out, T value) {
  put(out, &value, sizeof value);
}

std::vector<std::uint8_t> prefix(std::uint32_t kind) {
  std::vector<std::uint8_t> out;
  put(out, kMagic, sizeof kMagic);
  putValue(out, kMeshTransferVersion);
  putValue(out, kind);
  return out;
}

template <class T>
T getValue(std::span<const std::uint8_t> bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

Error invalid(const std::string& why) {
  return Error{"the importer's answer is not valid (" + why + ")"};
}

}  // namespace

std::vector<std::uint8_t> encodeMeshAnswer(const Mesh& mesh) {
  std::vector<std::uint8_t> out = prefix(kKindMesh);
  const bool colours = !mesh.colours.empty();
  out.reserve(kMeshHeaderBytes + mesh.positions.size() * sizeof(glm::vec3) * (colours ? 3 : 2) +
              mesh.indices.size() * sizeof(std::uint32_t));
  putValue(out, static_cast<std::uint64_t>(mesh.positions.size()));
  putValue(out, static_cast<std::uint64_t>(mesh.indices.size()));
  putValue(out, static_cast<std::uint32_t>(colours ? 1 : 0));
  putValue(out, std::uint32_t{0});
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
  put(out, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  put(out, mesh.normals.data(), mesh.normals.size() * sizeof(glm::vec3));
  if (colours) put(out, mesh.colours.data(), mesh.colours.size() * sizeof(glm::vec3));
  put(out, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
  return out;
}

std::vector<std::uint8_t> encodeRefusalAnswer(const std::string& reason) {
  std::string text = reason.empty() ? "the importer gave no reason" : reason;
  if (text.size() > kMaxRefusalLength) text.resize(kMaxRefusalLength);
  std::vector<std::uint8_t> out = prefix(kKindRefusal);
  putValue(out, static_cast<std::uint64_t>(text.size()));
  put(out, text.data(), text.size());
  return out;
}

std::uint64_t announcedAnswerSize(std::span<const std::uint8_t> start) {
  if (start.size() < kPrefixBytes || std::memcmp(start.data(), kMagic, sizeof kMagic) != 0)
    return 0;
  const auto kind = getValue<std::uint32_t>(start, 12);
  if (kind == kKindRefusal && start.size() >= kRefusalHeaderBytes) {
    return kRefusalHeaderBytes +
           std::min<std::uint64_t>(getValue<std::uint64_t>(start, 16), kMaxRefusalLength);
  }
  if (kind != kKindMesh || start.size() < kMeshHeaderBytes) return 0;
  const auto vertices = getValue<std::uint64_t>(start, 16);
  const auto indices = getValue<std::uint64_t>(start, 24);
  const std::uint64_t per_vertex = sizeof(glm::vec3) * (getValue<std::uint32_t>(start, 32) ? 3 : 2);
  // Counts this large announce nothing usable (and their product could overflow).
  constexpr std::uint64_t kBig = std::uint64_t{1} << 40;
  if (vertices > kBig || indices > kBig) return 0;
  return kMeshHeaderBytes + vertices * per_vertex + indices * sizeof(std::uint32_t);
}

Result<Mesh> decodeMeshAnswer(std::span<const std::uint8_t> answer) {
  if (answer.empty()) return invalid("it is empty");
  if (answer.size() < kPrefixBytes) return invalid("it ends inside its header");
  if (std::memcmp(answer.data(), kMagic, sizeof kMagic) != 0) return invalid("wrong magic bytes");
  if (const auto version = getValue<std::uint32_t>(answer, 8); version != kMeshTransferVersion) {
    return invalid("version " + std::to_string(version) + ", expected " +
                   std::to_string(kMeshTransferVersion));
  }
  const auto kind = getValue<std::uint32_t>(answer, 12);
  if (kind == kKindRefusal) {
    if (answer.size() < kRefusalHeaderBytes) return invalid("it ends inside its header");
    const auto length = getValue<std::uint64_t>(answer, 16);
    if (length == 0 || length > kMaxRefusalLength) {
      return invalid("a reason of " + std::to_string(length) + " bytes");
    }
    if (answer.size() - kRefusalHeaderBytes != length) {
      return invalid("the reason is " + std::to_string(answer.size() - kRefusalHeaderBytes) +
                     " bytes, its header says " + std::to_string(length));
    }
    return Error{std::string(reinterpret_cast<const char*>(answer.data()) + kRefusalHeaderBytes,
                             static_cast<std::size_t>(length))};
  }
  if (kind != kKindMesh) return invalid("unknown kind " + std::to_string(kind));
  if (answer.size() < kMeshHeaderBytes) return invalid("it ends inside its header");
  const auto vertices = getValue<std::uint64_t>(answer, 16);
  const auto indices = getValue<std::uint64_t>(answer, 24);
  const auto colours = getValue<std::uint32_t>(answer, 32);
  if (colours > 1 || getValue<std::uint32_t>(answer, 36) != 0) return invalid("a bad flag field");
  // Both counts are bounded by the stream's length before their sizes are multiplied out, so the
  // sums below cannot overflow and nothing is allocated for a count the stream does not hold.
  const std::uint64_t body = answer.size() - kMeshHeaderBytes;
  const std::uint64_t per_vertex = sizeof(glm::vec3) * (colours ? 3 : 2);
  if (vertices > std::numeric_limits<std::uint32_t>::max() || vertices > body / per_vertex ||
      indices > body / sizeof(std::uint32_t) ||
      vertices * per_vertex + indices * sizeof(std::uint32_t) != body) {
    return invalid(std::to_string(vertices) + " vertices and " + std::to_string(indices) +
                   " indices do not fill its " + std::to_string(body) + " bytes");
  }
  Mesh mesh;
  const std::uint8_t* at = answer.data() + kMeshHeaderBytes;
  const auto take = [&](auto& vector, std::uint64_t count) {
    vector.resize(static_cast<std::size_t>(count));
    const std::size_t size = vector.size() * sizeof(vector[0]);
    if (size > 0) std::memcpy(vector.data(), at, size);
    at += size;
  };
  take(mesh.positions, vertices);
  take(mesh.normals, vertices);
  if (colours) take(mesh.colours, vertices);
  take(mesh.indices, indices);
  return mesh;
}

}  // namespace dqanim::renderer
