// The checks before a mesh file reaches assimp (renderer/src/mesh_file_check.hpp): what may be
// opened, PLY and OFF structure against the header, and the files a mesh references. Each
// regression test is named after what the file used to do to the program.
#include "mesh_file_check.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "dqanim/renderer/mesh_loader.hpp"
#include "image/image_test_support.hpp"

namespace dqanim::renderer {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = DQANIM_ASSETS_DIR;

/// Three vertices and one face, as an ASCII PLY header (9 lines).
const std::string kPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
const std::string kPlyBody = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

std::string binaryHeader(const std::string& endianness, const std::string& count_type = "uchar") {
  return "ply\nformat " + endianness +
         " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list " +
         count_type + " int vertex_indices\nend_header\n";
}

/// Three little-endian float vertices (36 bytes).
std::string binaryVertices() {
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  return std::string(reinterpret_cast<const char*>(v), sizeof v);
}

/// One face with a uchar count: count, then `count` little-endian int indices 0, 1, 2, ….
std::string binaryFace(unsigned char count) {
  std::string face(1, static_cast<char>(count));
  for (int i = 0; i < count; ++i) face.append(reinterpret_cast<const char*>(&i), 4);
  return face;
}

class MeshFileCheck : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& bytes) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  fs::path fifo(const std::string& name) {
    const fs::path path = dir_ / name;
    EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0) << path;
    return path;
  }
  /// The error text, or "ok".
  std::string check(const fs::path& path) {
    const auto result = checkMeshFile(path);
    return result.ok() ? "ok" : result.error().message;
  }
  std::string check(const std::string& name, const std::string& bytes) {
    return check(write(name, bytes));
  }
  test::ScratchDir dir_;
};

TEST_F(MeshFileCheck, EveryAssetPasses) {
  for (const char* name : {"tetrahedron.obj", "wedge.stl", "octahedron.ply", "pyramid.gltf",
                           "pyramid.glb", "tetrahedron.mtl"}) {
    const auto result = checkMeshFile(kAssets / name);
    ASSERT_TRUE(result.ok()) << name << ": " << result.error().message;
    EXPECT_EQ(*result, fs::file_size(kAssets / name)) << name;
  }
  EXPECT_EQ(check("ok.ply", kPlyHeader + kPlyBody), "ok");
  EXPECT_EQ(check("ok_binary.ply",
                  binaryHeader("binary_little_endian") + binaryVertices() + binaryFace(3)),
            "ok");
}

// --- What may be opened ---------------------------------------------------------------------

TEST_F(MeshFileCheck, OnlyExistingNonEmptyRegularFilesOfAUsableSize) {
  EXPECT_EQ(check(dir_ / "missing.obj"), "the file does not exist");
  fs::create_directory(dir_ / "folder.obj");
  EXPECT_EQ(check(dir_ / "folder.obj"), "the file is not a regular file (it is a directory)");
  EXPECT_EQ(check(fifo("pipe.obj")), "the file is not a regular file (it is a FIFO)");
  EXPECT_EQ(check(fs::path("/dev/null")),
            "the file is not a regular file (it is a character device)");
  EXPECT_EQ(check("empty.stl", ""), "the file is empty");
  // A sparse file one byte over the limit (no disk space used).
  const fs::path huge = write("huge.stl", "");
  fs::resize_file(huge, kMaxMeshFileBytes + 1);
  EXPECT_EQ(check(huge), "the file is 1073741825 bytes; at most 1073741824 (1 GiB) are imported");
}

TEST_F(MeshFileCheck, RegressionASymbolicLinkLoopSaidTheFileDidNotExist) {
  fs::create_symlink("loop.obj", dir_ / "loop.obj");
  EXPECT_EQ(check(dir_ / "loop.obj"),
            "the file is a symbolic link loop (its path cannot be resolved)");
  // A link to a regular file is followed.
  fs::create_symlink(kAssets / "wedge.stl", dir_ / "link.stl");
  EXPECT_EQ(check(dir_ / "link.stl"), "ok");
}

// --- PLY ------------------------------------------------------------------------------------

TEST_F(MeshFileCheck, RegressionPlyHeaderWithoutEndHeaderHung) {
  const std::string no_end = kPlyHeader.substr(0, kPlyHeader.find("end_header"));
  EXPECT_EQ(check("ascii.ply", no_end), "the PLY header has no end_header line");
  const std::string binary = binaryHeader("binary_little_endian");
  EXPECT_EQ(check("binary.ply", binary.substr(0, binary.find("end_header"))),
            "the PLY header has no end_header line");
  EXPECT_EQ(check("comment.ply", "ply\ncomment only a comment\n"),
            "the PLY header has no end_header line");
}

TEST_F(MeshFileCheck, RegressionPlyThatIsOnlyAHeaderHung) {
  EXPECT_EQ(check("ascii.ply", kPlyHeader),
            "the file ends after 0 of the 3 vertex elements the PLY header declares");
  EXPECT_EQ(check("binary.ply", binaryHeader("binary_little_endian")),
            "the file ends after 0 of the 3 vertex elements the PLY header declares");
}

TEST_F(MeshFileCheck, RegressionAsciiPlyHoldingFewerVerticesThanDeclaredTookQuadraticTime) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 100000\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  EXPECT_EQ(check("short.ply", header + "0 0 0\n1 0 0\n\n0 1 0\n"),
            "the file ends after 3 of the 100000 vertex elements the PLY header declares");
}

TEST_F(MeshFileCheck, RegressionTinyPlyDeclaring1e8VerticesAllocatedGigabytes) {
  std::string header = kPlyHeader;
  header.replace(header.find("vertex 3"), 8, "vertex 100000000");
  EXPECT_EQ(check("huge.ply", header + kPlyBody),
            "the PLY header declares 100000000 vertex elements; at most 50000000 of one element "
            "are imported");
  // At the limit the header is accepted, and the body is what is missing.
  header.replace(header.find("vertex 100000000"), 16, "vertex 50000000");
  EXPECT_EQ(check("limit.ply", header + kPlyBody),
            "the file ends after 4 of the 50000000 vertex elements the PLY header declares");
}

TEST_F(MeshFileCheck, RegressionPlyFaceWithoutIndicesAborted) {
  std::string header = kPlyHeader;
  header.replace(header.find("face 1"), 6, "face 2");
  EXPECT_EQ(check("ascii.ply", header + kPlyBody + "0\n"),
            "face 1 (line 14) has no vertex indices");
  std::string binary = binaryHeader("binary_little_endian");
  binary.replace(binary.find("face 1"), 6, "face 2");
  const std::string body = binaryVertices() + binaryFace(3) + binaryFace(0);
  EXPECT_EQ(check("binary.ply", binary + body),
            "face 1 (byte " + std::to_string(binary.size() + 36 + 13) + ") has no vertex indices");
  // One or two indices are a point or a line, which assimp drops: not refused here.
  EXPECT_EQ(check("line.ply", header + kPlyBody + "2 0 1\n"), "ok");
}

TEST_F(MeshFileCheck, RegressionBinaryPlyWithDamagedEndHeaderCrashed) {
  std::string header = binaryHeader("binary_little_endian");
  header.replace(header.find("end_header"), 10, "end_headxr");
  // assimp skips lines it does not know, so the damaged line is skipped too, and the header
  // then never ends: refused, naming the line.
  EXPECT_EQ(check("damaged.ply", header + binaryVertices() + binaryFace(3)),
            "the PLY header has no end_header line (line 9, \"end_headxr\", is not a PLY header "
            "line)");
}

// Blender 2.47 writes "Created by Blender3D 247 - www.blender.org, source file: " as the third
// header line (PLY/Wuson.ply of assimp's test models: tests/preview/real_mesh_files_test.cpp
// renders it). assimp skips lines it does not know; the check refused them.
TEST_F(MeshFileCheck, RegressionBlender247HeaderLineWithoutCommentIsSkippedAsAssimpSkipsIt) {
  std::string header = kPlyHeader;
  header.insert(header.find("element"),
                "Created by Blender3D 247 - www.blender.org, source file: \n");
  EXPECT_EQ(check("blender.ply", header + kPlyBody), "ok");
  std::string binary = binaryHeader("binary_little_endian");
  binary.insert(binary.find("element"), "Created by Blender3D 247\n");
  EXPECT_EQ(check("blender_binary.ply", binary + binaryVertices() + binaryFace(3)), "ok");
}

// What assimp 5.2.5 reads correctly (each tried with Debian's libassimp5): lines it does not know
// between elements and before end_header, blank lines, words after a count or a property name, a
// second format line (it reads the first), "double64".
TEST_F(MeshFileCheck, HeaderLinesAssimpSkipsAreSkipped) {
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string header = kPlyHeader;
    header.replace(header.find(from), from.size(), to);
    return check("header.ply", header + kPlyBody);
  };
  EXPECT_EQ(with("element face 1\n", "made by hand\nelement face 1\n"), "ok");
  EXPECT_EQ(with("end_header\n", "end_headerx\n   \t\nend_header\n"), "ok");
  EXPECT_EQ(with("property float y\n", "\nproperty float y\n"), "ok");  // an empty line
  EXPECT_EQ(with("element vertex 3\n", "element vertex 3 extra words\n"), "ok");
  EXPECT_EQ(with("property float x\n", "property float x units\n"), "ok");
  EXPECT_EQ(with("property float z\n", "property double64 z\n"), "ok");
  EXPECT_EQ(with("element face 1\n", "format binary_little_endian 1.0\nelement face 1\n"), "ok");
}

// assimp ends an element's property list at the first line that is not a property — a comment
// and a line of blanks included — and drops the properties after it (it read y = z = 0 for the
// header below): the file would be read with another layout than the one it declares.
TEST_F(MeshFileCheck, APropertyThatAssimpWouldDropIsRefusedNamingBothLines) {
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string header = kPlyHeader;
    header.replace(header.find(from), from.size(), to);
    return check("header.ply", header + kPlyBody);
  };
  EXPECT_EQ(with("property float y\n", "comment between\nproperty float y\n"),
            "line 6 of the PLY header (\"property float y\") comes after line 5 (\"comment "
            "between\"), which ends the properties of element vertex for the importer: it would "
            "read the element without this property");
  EXPECT_EQ(with("property float y\n", " \nproperty float y\n"),
            "line 6 of the PLY header (\"property float y\") comes after line 5 (\" \"), which "
            "ends the properties of element vertex for the importer: it would read the element "
            "without this property");
  EXPECT_EQ(with("property float x\n", "\x1b[2J\nproperty float x\n"),
            "line 5 of the PLY header (\"property float x\") comes after line 4 (\"\\x1B[2J\"), "
            "which ends the properties of element vertex for the importer: it would read the "
            "element without this property");
}

TEST_F(MeshFileCheck, NamesFromTheHeaderAreEscapedInMessages) {
  std::string header = kPlyHeader;
  header.replace(header.find("element vertex 3"), 16, "element v\x1b[2Jx 100000000");
  EXPECT_EQ(check("escaped.ply", header + kPlyBody),
            "the PLY header declares 100000000 v\\x1B[2Jx elements; at most 50000000 of one "
            "element are imported");
}

TEST_F(MeshFileCheck, BinaryPlyBodiesAreWalkedExactly) {
  const std::string header = binaryHeader("binary_little_endian");
  EXPECT_EQ(check("short_vertices.ply", header + binaryVertices().substr(0, 35)),
            "the file ends after 2 of the 3 vertex elements the PLY header declares");
  const std::string face = binaryFace(3);
  EXPECT_EQ(check("short_face.ply", header + binaryVertices() + face.substr(0, face.size() - 1)),
            "the file ends after 0 of the 1 face elements the PLY header declares");
  // A big-endian int count of 3, then three big-endian indices.
  const std::string big = binaryHeader("binary_big_endian", "int");
  std::string big_face = {0, 0, 0, 3};
  big_face += std::string(12, '\0');
  EXPECT_EQ(check("big_endian.ply", big + std::string(36, '\0') + big_face), "ok");
  // A negative length (int -1).
  const std::string little_int = binaryHeader("binary_little_endian", "int");
  EXPECT_EQ(check("negative.ply", little_int + binaryVertices() + std::string(4, '\xff')),
            "face 0: the list vertex_indices has a negative length (-1)");
}

TEST_F(MeshFileCheck, AsciiListLongerThanItsLineIsRefused) {
  EXPECT_EQ(check("long_list.ply", kPlyHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n"),
            "line 13: the list vertex_indices declares 3 values, but the line holds 2 after it");
}

TEST_F(MeshFileCheck, PlyHeaderLinesMustBeKnown) {
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string header = kPlyHeader;
    header.replace(header.find(from), from.size(), to);
    return check("header.ply", header + kPlyBody);
  };
  EXPECT_EQ(with("property float y", "property float3 y"),
            "line 5 of the PLY header (\"property float3 y\") has an unknown type");
  EXPECT_EQ(with("property list uchar int", "property list float int"),
            "line 8 of the PLY header (\"property list float int vertex_indices\") has an unknown "
            "type (a list's length must have an integer type)");
  EXPECT_EQ(with("element vertex 3", "element vertex three"),
            "line 3 of the PLY header (\"element vertex three\") is not \"element NAME COUNT\"");
  EXPECT_EQ(with("element vertex 3", "element vertex -3"),
            "line 3 of the PLY header (\"element vertex -3\") is not \"element NAME COUNT\"");
  EXPECT_EQ(with("format ascii 1.0", "format utf16 1.0"),
            "line 2 of the PLY header (\"format utf16 1.0\") names no known format (ascii, "
            "binary_little_endian or binary_big_endian)");
  EXPECT_EQ(with("format ascii 1.0\n", ""),
            "the PLY header has no format line (format ascii 1.0, binary_little_endian 1.0 or "
            "binary_big_endian 1.0)");
  EXPECT_EQ(check("orphan.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
            "line 3 of the PLY header (\"property float x\") comes before any element");
}

// --- OFF ------------------------------------------------------------------------------------

TEST_F(MeshFileCheck, RegressionTinyOffDeclaring1e8VerticesAllocatedGigabytes) {
  EXPECT_EQ(check("vertices.off", "OFF\n100000000 1 0\n0 0 0\n"),
            "the OFF header declares 100000000 vertices; at most 50000000 are imported");
  EXPECT_EQ(check("faces.off", "OFF\n3 200000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
            "the OFF header declares 200000000 faces; at most 50000000 are imported");
}

TEST_F(MeshFileCheck, OffMustHoldTheLinesItsHeaderDeclares) {
  EXPECT_EQ(check("short.off", "OFF\n30000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
            "the OFF header declares 30000 vertices and 1 faces, but only 4 lines of data follow");
  // Counts on the keyword's line, comments and blank lines are fine.
  EXPECT_EQ(check("ok.off", "# a triangle\nOFF 3 1 0\n\n0 0 0\n# between\n1 0 0\n0 1 0\n3 0 1 2"),
            "ok");
  EXPECT_EQ(check("no_counts.off", "OFF\n"), "the OFF header has no vertex and face counts");
  EXPECT_EQ(check("bad_counts.off", "OFF\nthree 1 0\n"),
            "the OFF header's counts (\"three 1 0\") do not start with two whole numbers "
            "(vertices and faces)");
}

// --- References -----------------------------------------------------------------------------

TEST_F(MeshFileCheck, RegressionObjMaterialLibraryThatIsAFifoHung) {
  fifo("fifo.mtl");
  EXPECT_EQ(check("mesh.obj", "mtllib fifo.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            "it references \"fifo.mtl\" (" + (dir_ / "fifo.mtl").string() +
                "), which is not a regular file (it is a FIFO)");
  // A missing library is assimp's to report (a warning): not refused here.
  EXPECT_EQ(check("missing.obj", "mtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "ok");
}

TEST_F(MeshFileCheck, RegressionTextureThatIsAFifoHung) {
  fifo("fifo.png");
  write("tex.mtl", "newmtl m\nKd 1 0 0\nmap_Kd -s 1 1 1 fifo.png\n");
  EXPECT_EQ(check("mesh.obj", "mtllib tex.mtl\nusemtl m\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            "it references \"fifo.png\" (" + (dir_ / "fifo.png").string() +
                "), which is not a regular file (it is a FIFO)");
}

TEST_F(MeshFileCheck, RegressionGltfBufferThatIsAFifoHung) {
  fifo("fifo.bin");
  const std::string gltf =
      R"({"asset": {"version": "2.0", "generator": "uri: \"not.bin\""},)"
      R"( "buffers": [{"byteLength": 4, "uri": "data:application/octet-stream;base64,AAAAAA=="},)"
      R"( {"byteLength": 4, "uri" : "fifo.bin"}]})";
  EXPECT_EQ(check("mesh.gltf", gltf), "it references \"fifo.bin\" (" +
                                          (dir_ / "fifo.bin").string() +
                                          "), which is not a regular file (it is a FIFO)");
  // Percent-encoded names and escaped JSON strings are decoded.
  fifo("my buffer.bin");
  EXPECT_EQ(check("encoded.gltf", R"({"images": [{"uri": "my%20buffer\u002ebin"}]})"),
            "it references \"my buffer.bin\" (" + (dir_ / "my buffer.bin").string() +
                "), which is not a regular file (it is a FIFO)");
}

TEST_F(MeshFileCheck, GlbJsonChunkReferencesAreChecked) {
  fifo("fifo.png");
  std::string json = R"({"images":[{"uri":"fifo.png"}]})";
  while (json.size() % 4 != 0) json += ' ';
  std::string glb = "glTF";
  const auto u32 = [&](std::uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(static_cast<std::uint32_t>(20 + json.size()));
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534Au);  // "JSON"
  glb += json;
  EXPECT_EQ(check("mesh.glb", glb), "it references \"fifo.png\" (" + (dir_ / "fifo.png").string() +
                                        "), which is not a regular file (it is a FIFO)");
}

}  // namespace
}  // namespace dqanim::renderer
