// Tests of common/content_hash.hpp: FNV-1a 64 over the bytes and then their length, written as
// "fnv1a64:" and 16 lowercase hex digits.
#include "dqanim/common/content_hash.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace dqanim {
namespace {

std::string hashOf(std::initializer_list<std::string_view> parts) {
  ContentHash hash;
  for (std::string_view part : parts) hash.add(part);
  return hash.text();
}

TEST(ContentHash, NothingAddedIsTheOffsetBasis) {
  EXPECT_EQ(ContentHash().text(), "fnv1a64:cbf29ce484222325");
}

TEST(ContentHash, KnownValues) {
  // FNV-1a 64 (prime 0x100000001b3) over the bytes, then over the 8 bytes of the length,
  // least significant first; computed independently of this implementation.
  EXPECT_EQ(hashOf({""}), "fnv1a64:a8c7f832281a39c5");
  EXPECT_EQ(hashOf({"abc"}), "fnv1a64:e5f49fafdcdf1048");
  EXPECT_EQ(hashOf({"ab", "c"}), "fnv1a64:5091916f8ceeb7b0");
}

TEST(ContentHash, TheLengthsSeparateTheParts) {
  EXPECT_NE(hashOf({"ab", "c"}), hashOf({"a", "bc"}));
  EXPECT_NE(hashOf({"abc"}), hashOf({"ab", "c"}));
  EXPECT_NE(hashOf({""}), ContentHash().text());  // an empty part still counts
}

TEST(ContentHash, TheSameBytesGiveTheSameTextAndAnyChangeAnother) {
  const std::string mesh(10000, 'm');
  std::string changed = mesh;
  changed[5000] = 'n';
  EXPECT_EQ(hashOf({mesh, "scene"}), hashOf({mesh, "scene"}));
  EXPECT_NE(hashOf({mesh, "scene"}), hashOf({changed, "scene"}));
  EXPECT_NE(hashOf({std::string_view("\0", 1)}), hashOf({std::string_view("\x01", 1)}));
}

TEST(ContentHash, TextIsSixteenLowercaseHexDigits) {
  const std::string text = hashOf({"any bytes"});
  ASSERT_EQ(text.size(), 8u + 16u);
  EXPECT_EQ(text.substr(0, 8), "fnv1a64:");
  EXPECT_EQ(text.find_first_not_of("0123456789abcdef", 8), std::string::npos) << text;
}

}  // namespace
}  // namespace dqanim

namespace dqanim {
namespace {

// SHA-256 test vectors of FIPS 180-4's examples (csrc.nist.gov, "SHA256.pdf") and of
// `sha256sum`, each in one piece and in pieces that cross the 64-byte blocks unevenly.
TEST(Sha256, KnownValues) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PaddingBoundaries) {
  // 55 bytes pad within one block, 56 need a second one, 64 is exactly a block (`sha256sum`).
  EXPECT_EQ(sha256Hex(std::string(55, 'a')),
            "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(sha256Hex(std::string(56, 'a')),
            "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(sha256Hex(std::string(64, 'a')),
            "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST(Sha256, PiecesDoNotMatter) {
  const std::string text(1000, 'x');
  const std::string whole = sha256Hex(text);
  for (const std::size_t piece :
       {std::size_t{1}, std::size_t{7}, std::size_t{63}, std::size_t{65}}) {
    Sha256 sha;
    for (std::size_t at = 0; at < text.size(); at += piece) {
      sha.add(std::string_view(text).substr(at, piece));
    }
    EXPECT_EQ(sha.hex(), whole) << "pieces of " << piece;
  }
}

TEST(Sha256, ManyBlocksOfVaryingBytes) {
  // Bytes 0, 1, …, 255 repeated to 1 MiB + 3 (`sha256sum`): many blocks in one call (the SHA
  // extensions' path where the CPU has them) and a tail.
  std::string bytes(1048579, '\0');
  for (std::size_t k = 0; k < bytes.size(); ++k) bytes[k] = static_cast<char>(k & 0xff);
  EXPECT_EQ(sha256Hex(bytes), "7bd9eef8bb7f99e63ea0266fd5e9e82c994c0292e0889d0af96ec099ee46e6b7");
}

TEST(Sha256, ThePortableCodeGivesTheSameDigests) {
  // Where the CPU has the SHA extensions the tests above ran them; these hold the portable code
  // to the same values (and are the same test where it has none).
  std::string bytes(1048579, '\0');
  for (std::size_t k = 0; k < bytes.size(); ++k) bytes[k] = static_cast<char>(k & 0xff);
  for (const auto& [text, digest] :
       {std::pair<std::string, std::string>{
            "abc", "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"},
        {std::string(56, 'a'), "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a"},
        {bytes, "7bd9eef8bb7f99e63ea0266fd5e9e82c994c0292e0889d0af96ec099ee46e6b7"}}) {
    Sha256 portable(true);
    portable.add(text);
    EXPECT_EQ(portable.hex(), digest) << text.size() << " bytes";
  }
}

}  // namespace
}  // namespace dqanim
