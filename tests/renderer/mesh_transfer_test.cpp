// The isolated import's answer (renderer/src/mesh_transfer.hpp): a mesh or a refusal survives the
// round trip exactly; a truncated, padded or lying stream is refused before it is trusted.
#include "mesh_transfer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace dqanim::renderer {
namespace {

Mesh sampleMesh(bool colours) {
  Mesh m = makeCube(2.0f);
  if (colours) m.colours.assign(m.positions.size(), glm::vec3(0.25f, 0.5f, 1.0f));
  // Values whose bits a careless round trip would lose.
  m.positions[0] = glm::vec3(-0.0f, std::numeric_limits<float>::denorm_min(), 1e18f);
  return m;
}

std::string errorOf(const Result<Mesh>& m) { return m.ok() ? "(no error)" : m.error().message; }

void expectSameBits(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.colours.size(), b.colours.size());
  ASSERT_EQ(a.indices, b.indices);
  EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * 12), 0);
  EXPECT_EQ(std::memcmp(a.normals.data(), b.normals.data(), a.normals.size() * 12), 0);
  if (!a.colours.empty()) {
    EXPECT_EQ(std::memcmp(a.colours.data(), b.colours.data(), a.colours.size() * 12), 0);
  }
}

TEST(MeshTransfer, AMeshRoundTripsBitForBitWithAndWithoutColours) {
  for (const bool colours : {false, true}) {
    const Mesh sent = sampleMesh(colours);
    const std::vector<std::uint8_t> bytes = encodeMeshAnswer(sent);
    EXPECT_EQ(bytes.size(),
              40 + sent.positions.size() * (colours ? 36 : 24) + sent.indices.size() * 4);
    const auto received = decodeMeshAnswer(bytes);
    ASSERT_TRUE(received.ok()) << errorOf(received);
    expectSameBits(*received, sent);
    EXPECT_EQ(received->name, "");  // the parent names it after the file
  }
}

TEST(MeshTransfer, TheStartOfAnAnswerAnnouncesItsLength) {
  for (const auto& bytes : {encodeMeshAnswer(sampleMesh(true)), encodeMeshAnswer(sampleMesh(false)),
                            encodeRefusalAnswer("a reason")}) {
    EXPECT_EQ(announcedAnswerSize(bytes), bytes.size());
    EXPECT_EQ(announcedAnswerSize(std::span(bytes.data(), 15)), 0u);  // not enough yet
  }
  const std::vector<std::uint8_t> garbage(64, 'x');
  EXPECT_EQ(announcedAnswerSize(garbage), 0u);
}

TEST(MeshTransfer, AnEmptyMeshRoundTrips) {
  const auto received = decodeMeshAnswer(encodeMeshAnswer(Mesh{}));
  ASSERT_TRUE(received.ok()) << errorOf(received);
  EXPECT_EQ(received->vertexCount(), 0u);
  EXPECT_TRUE(received->indices.empty());
}

TEST(MeshTransfer, ARefusalCarriesItsReason) {
  EXPECT_EQ(errorOf(decodeMeshAnswer(encodeRefusalAnswer("the PLY header has no end_header line"))),
            "the PLY header has no end_header line");
  EXPECT_EQ(errorOf(decodeMeshAnswer(encodeRefusalAnswer(""))), "the importer gave no reason");
  const std::string long_reason(kMaxRefusalLength + 10, 'x');
  EXPECT_EQ(errorOf(decodeMeshAnswer(encodeRefusalAnswer(long_reason))).size(), kMaxRefusalLength);
}

TEST(MeshTransfer, EveryTruncationIsRefused) {
  for (const auto& bytes : {encodeMeshAnswer(sampleMesh(true)), encodeRefusalAnswer("a reason")}) {
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      const auto received = decodeMeshAnswer(std::span(bytes.data(), n));
      ASSERT_FALSE(received.ok()) << n;
      EXPECT_EQ(received.error().message.rfind("the importer's answer is not valid (", 0), 0u)
          << n << ": " << received.error().message;
    }
  }
}

TEST(MeshTransfer, PaddingIsRefused) {
  std::vector<std::uint8_t> bytes = encodeMeshAnswer(sampleMesh(false));
  bytes.push_back(0);
  EXPECT_EQ(errorOf(decodeMeshAnswer(bytes)),
            "the importer's answer is not valid (24 vertices and 36 indices do not fill its 721 "
            "bytes)");
}

TEST(MeshTransfer, LyingHeadersAreRefused) {
  const std::vector<std::uint8_t> good = encodeMeshAnswer(sampleMesh(false));
  const auto with = [&](std::size_t offset, auto value) {
    std::vector<std::uint8_t> bytes = good;
    std::memcpy(bytes.data() + offset, &value, sizeof value);
    return errorOf(decodeMeshAnswer(bytes));
  };
  EXPECT_EQ(with(0, 'D'), "the importer's answer is not valid (wrong magic bytes)");
  EXPECT_EQ(with(8, std::uint32_t{2}),
            "the importer's answer is not valid (version 2, expected 1)");
  EXPECT_EQ(with(12, std::uint32_t{7}), "the importer's answer is not valid (unknown kind 7)");
  // Counts that would overflow a size computation, or claim more than the stream holds.
  EXPECT_EQ(with(16, std::numeric_limits<std::uint64_t>::max()),
            "the importer's answer is not valid (18446744073709551615 vertices and 36 indices do "
            "not fill its 720 bytes)");
  EXPECT_EQ(with(24, std::uint64_t{1} << 62),
            "the importer's answer is not valid (24 vertices and 4611686018427387904 indices do "
            "not fill its 720 bytes)");
  EXPECT_EQ(with(32, std::uint32_t{1}),  // colours claimed: the sizes no longer add up
            "the importer's answer is not valid (24 vertices and 36 indices do not fill its 720 "
            "bytes)");
  EXPECT_EQ(with(32, std::uint32_t{2}), "the importer's answer is not valid (a bad flag field)");
  EXPECT_EQ(with(36, std::uint32_t{1}), "the importer's answer is not valid (a bad flag field)");

  std::vector<std::uint8_t> refusal = encodeRefusalAnswer("why");
  const std::uint64_t lie = 1000;
  std::memcpy(refusal.data() + 16, &lie, sizeof lie);
  EXPECT_EQ(errorOf(decodeMeshAnswer(refusal)),
            "the importer's answer is not valid (the reason is 3 bytes, its header says 1000)");
}

TEST(MeshTransfer, IndicesOutOfRangeSurviveDecodingForValidateMeshToJudge) {
  // Decoding checks the stream's shape; the values are validateMesh()'s, as for any mesh.
  Mesh m = sampleMesh(false);
  m.indices[0] = 999;
  const auto received = decodeMeshAnswer(encodeMeshAnswer(m));
  ASSERT_TRUE(received.ok()) << errorOf(received);
  EXPECT_EQ(validateMesh(*received), "an index is out of range");
}

}  // namespace
}  // namespace dqanim::renderer
