// What the glTF loader checks before and around tinygltf (scene/src/gltf_files.hpp): the JSON
// depth scan (at and just past the limit, brackets inside strings and escapes, a GLB's JSON
// chunk, its cost per MB), and the files URIs name (a FIFO refused, not waited for); then the
// readers' answers to hostile files that crashed or aborted before (a channel naming node 99, a
// rest rotation [1e300, 0, 0, 1e300], a CUBICSPLINE rotation through zero).
#include "gltf_files.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dqanim/scene/gltf_animation.hpp"
#include "dqanim/scene/gltf_mesh.hpp"
#include "dqanim/scene/json_document.hpp"

namespace dqanim::scene {
namespace {

namespace fs = std::filesystem;

std::string nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST(JsonNesting, TheScanFindsTheFirstBracketPastTheLimitAndSkipsStrings) {
  EXPECT_EQ(findJsonNestingBeyond(nested(128), 128), std::string_view::npos);
  EXPECT_EQ(findJsonNestingBeyond(nested(129), 128), 128u);
  EXPECT_EQ(findJsonNestingBeyond(R"({"a": [{"b": 1}]})", 3), std::string_view::npos);
  EXPECT_EQ(findJsonNestingBeyond(R"({"a": [{"b": 1}]})", 2), 7u);
  // Brackets in strings, an escaped quote and an escaped backslash before the closing quote.
  EXPECT_EQ(findJsonNestingBeyond(R"(["[[[[", "\"[[[", "\\", "{{"])", 1), std::string_view::npos);
  EXPECT_EQ(findJsonNestingBeyond(R"(["\\"], [)", 1), std::string_view::npos);
  EXPECT_EQ(findJsonNestingBeyond(R"([["\\"]])", 1), 1u);
}

TEST(GltfJsonDepth, GltfAndGlbTextsDeeperThanTheLimitAreRefusedWithTheirPlace) {
  EXPECT_TRUE(
      detail::checkGltfJsonDepth(R"({"asset": {"version": "2.0"}, "extras": )" + nested(127) + "}")
          .ok());
  const std::string deep = "{\n  \"extras\": " + nested(100000) + "}";
  EXPECT_EQ(detail::checkGltfJsonDepth(deep).error().message,
            "the JSON nests deeper than 128 levels (line 2, column 140)");
  // GLB: header (magic, version 2, length), JSON chunk (length, "JSON", text).
  const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<char*>(&v), 4); };
  const std::string glb = "glTF" + u32(2) + u32(static_cast<std::uint32_t>(20 + deep.size())) +
                          u32(static_cast<std::uint32_t>(deep.size())) + "JSON" + deep;
  EXPECT_EQ(detail::checkGltfJsonDepth(glb).error().message,
            "the JSON nests deeper than 128 levels (byte 141 of the JSON chunk)");
  // A chunk that claims more than the file has is scanned to the end of the file.
  const std::string short_glb = "glTF" + u32(2) + u32(0) + u32(0xFFFFFFFF) + "JSON" + deep;
  EXPECT_FALSE(detail::checkGltfJsonDepth(short_glb).ok());
  EXPECT_TRUE(detail::checkGltfJsonDepth("glTF").ok());  // too short: tinygltf's to refuse
}

// The cost of the check, printed (not asserted: the machine is shared): a typical glTF text of
// nested objects and numbers, and the worst case for the scan, a text that is all strings.
TEST(GltfJsonDepth, CostPerMegabyteIsPrinted) {
  std::string text = "{\"accessors\": [";
  while (text.size() < (std::size_t{16} << 20)) {
    text += R"({"bufferView": 12, "componentType": 5126, "count": 1024, "type": "VEC3", )"
            R"("min": [-1.5, -2.25, 0.125], "max": [1.5, 2.25, 3.0], "name": "accessor"},)";
  }
  text += "{}]}";
  const auto start = std::chrono::steady_clock::now();
  constexpr int kRepeats = 5;
  for (int i = 0; i < kRepeats; ++i) ASSERT_TRUE(detail::checkGltfJsonDepth(text).ok());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / kRepeats;
  const double megabytes = static_cast<double>(text.size()) / (1 << 20);
  std::printf("glTF JSON depth check: %.1f MiB in %.2f ms, %.3f ms per MiB\n", megabytes,
              seconds * 1e3, seconds * 1e3 / megabytes);
}

fs::path scratch() {
  const fs::path dir =
      fs::temp_directory_path() / ("dqanim_gltf_files_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string base64(const std::string& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t c = 0; c < 4; ++c) out += c <= n ? kDigits[(v >> (18 - 6 * c)) & 63] : '=';
  }
  return out;
}

/// One node "link" (with `node_fields` added) and a LINEAR animation of its `path` over
/// t = 0, 1: `values` as floats (VEC3, or VEC4 for rotations; three per key for CUBICSPLINE).
std::string gltfText(const std::string& node_fields, const std::string& path,
                     const std::string& interpolation, const std::vector<float>& values,
                     const std::string& buffer_uri = "", int target = 0) {
  std::vector<float> floats = {0, 1};
  floats.insert(floats.end(), values.begin(), values.end());
  std::string bytes(floats.size() * 4, '\0');
  std::memcpy(bytes.data(), floats.data(), bytes.size());
  const std::string b64 = base64(bytes);
  const int components = path == "rotation" ? 4 : 3;
  const std::string uri =
      buffer_uri.empty() ? "data:application/octet-stream;base64," + b64 : buffer_uri;
  return R"({"asset": {"version": "2.0"}, "nodes": [{"name": "link")" + node_fields +
         R"(}], "buffers": [{"byteLength": )" + std::to_string(bytes.size()) + R"(, "uri": ")" +
         uri + R"("}], "bufferViews": [{"buffer": 0, "byteLength": 8}, {"buffer": 0, )" +
         R"("byteOffset": 8, "byteLength": )" + std::to_string(bytes.size() - 8) +
         R"(}], "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, )" +
         R"("type": "SCALAR"}, {"bufferView": 1, "componentType": 5126, "count": )" +
         std::to_string(values.size() / static_cast<std::size_t>(components)) +
         R"(, "type": "VEC)" + std::to_string(components) +
         R"("}], "animations": [{"samplers": [{"input": 0, "output": 1, "interpolation": ")" +
         interpolation + R"("}], "channels": [{"sampler": 0, "target": {"node": )" +
         std::to_string(target) + R"(, "path": ")" + path + R"("}}]}]})";
}

Result<GltfNodeAnimation> readText(const std::string& name, const std::string& text) {
  const fs::path file = scratch() / name;
  writeText(file, text);
  std::vector<std::string> warnings;
  return readGltfNodeAnimation(file, std::size_t{0}, "", std::uint64_t{1} << 30, warnings);
}

TEST(GltfFiles, ABufferThatIsAFifoIsRefusedForMotionsAndMeshesWithoutWaiting) {
  const fs::path dir = scratch();
  fs::remove(dir / "fifo.bin");
  ASSERT_EQ(::mkfifo((dir / "fifo.bin").c_str(), 0600), 0);
  const std::string text = gltfText("", "translation", "LINEAR", {0, 0, 0, 1, 0, 0}, "fifo.bin");
  const std::string expected = "it references \"fifo.bin\" (" + (dir / "fifo.bin").string() +
                               "), which is not a regular file (it is a FIFO)";
  auto motion = readText("fifo.gltf", text);
  ASSERT_FALSE(motion.ok());
  EXPECT_EQ(motion.error().message, expected);
  auto mesh = readGltfNodeMesh(dir / "fifo.gltf", "link");
  ASSERT_FALSE(mesh.ok());
  EXPECT_EQ(mesh.error().message, expected);
}

TEST(GltfReader, RegressionAChannelTargetingNode99OfAOneNodeFileIsRefused) {
  auto read =
      readText("node99.gltf", gltfText("", "translation", "LINEAR", {0, 0, 0, 1, 0, 0}, "", 99));
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message,
            "animation 0 channel 0: node 99 does not exist (the file has 1 node)");
}

TEST(GltfReader, RegressionARestRotationOf1e300IsTheQuarterTurnItPointsAt) {
  auto read = readText("huge_rotation.gltf", gltfText(R"(, "rotation": [1e300, 0, 0, 1e300])",
                                                      "translation", "LINEAR", {0, 0, 0, 1, 0, 0}));
  ASSERT_TRUE(read.ok()) << read.error().message;
  const Quaterniond q = read->worldAt(0.5).rotation;
  EXPECT_NEAR(q.w(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.x(), std::sqrt(0.5), 1e-15);
  EXPECT_TRUE(read->worldAt(0.5).pose().coefficients().allFinite());
}

TEST(GltfReader, RegressionATranslationOf1e300IsRefused) {
  auto read = readText("far.gltf", gltfText(R"(, "translation": [1e300, 0, 0])", "scale", "LINEAR",
                                            {1, 1, 1, 2, 2, 2}));
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message,
            "node 0 \"link\" can be carried 1e+300 from the origin by its chain's translations "
            "and scales, beyond the ±1e+18 of a pose");
}

// A channel path glTF 2.0 does not define (an extension's "pointer", a typo) was warned about as
// "morph target weights"; it is named as the file gives it, escaped.
TEST(GltfReader, RegressionAnUnknownChannelPathIsNamedAsGivenNotAsMorphTargetWeights) {
  for (const auto& [path, expected] :
       {std::pair<std::string, std::string>{
            "weights",
            "animation 0 channel 0 (node 0 \"link\" weights): not a rigid motion (morph target "
            "weights), ignored"},
        {"pointer",
         "animation 0 channel 0 (node 0 \"link\" pointer): the path \"pointer\" is none of glTF "
         "2.0's (translation, rotation, scale, weights), ignored"},
        {"transl\\u001bation",
         "animation 0 channel 0 (node 0 \"link\" transl\\x1Bation): the path "
         "\"transl\\x1Bation\" is none of glTF 2.0's (translation, rotation, scale, weights), "
         "ignored"}}) {
    const fs::path file = scratch() / "path.gltf";
    writeText(file, gltfText("", path, "LINEAR", {0, 0, 0, 1, 0, 0}));
    std::vector<std::string> warnings;
    auto read = readGltfNodeAnimation(file, std::size_t{0}, "", std::uint64_t{1} << 30, warnings);
    ASSERT_TRUE(read.ok()) << read.error().message;
    ASSERT_EQ(warnings.size(), 1u) << path;
    EXPECT_EQ(warnings[0], expected);
  }
}

/// A CUBICSPLINE rotation channel over t = 0, 1 from (x, y, z, w) values with tangents.
GltfChannel cubicRotation(const std::vector<double>& values) {
  GltfChannel c;
  c.path = GltfPath::kRotation;
  c.interpolation = GltfInterpolation::kCubicSpline;
  c.times = {0, 1};
  c.values = values;
  return c;
}

TEST(GltfAnimation, RegressionACubicRotationThroughZeroTakesTheNearerKey) {
  // q → −q with zero tangents: p(½) = ½ q − ½ q = 0 exactly; the rotation is q on both sides.
  const GltfChannel antipodal =
      cubicRotation({0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0});
  for (const double t : {0.25, 0.5, 0.75}) {
    const Eigen::Vector4d v = evaluateGltfChannel(antipodal, t);
    EXPECT_NEAR(std::abs(v[3]), 1.0, 1e-15) << t;
  }
  // At the tie u = ½ the later key: −q, the same rotation.
  EXPECT_EQ(evaluateGltfChannel(antipodal, 0.5), Eigen::Vector4d(0, 0, 0, -1));
  // Tangents of 3e38 (as floats): at u = ½ they cancel and absorb the values, p = 0 in double.
  const double b = static_cast<float>(3e38);
  const GltfChannel huge =
      cubicRotation({b, b, b, b, 0, 0, 0, 1, b, b, b, b, b, b, b, b, 0, 0, 0, 1, b, b, b, b});
  for (const double t : {0.01, 0.25, 0.5, 0.75, 0.99}) {
    const Eigen::Vector4d v = evaluateGltfChannel(huge, t);
    EXPECT_TRUE(v.allFinite()) << t;
    EXPECT_NEAR(v.norm(), 1.0, 1e-15) << t;
  }
  EXPECT_EQ(evaluateGltfChannel(huge, 0.5), Eigen::Vector4d(0, 0, 0, 1));
}

}  // namespace
}  // namespace dqanim::scene
