// Mesh files: each format loads with its triangles, bounds, normals and colours; broken files are
// clear errors that name the file.
#include "dqanim/renderer/mesh_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <iterator>

namespace dqanim::renderer {
namespace {

const std::filesystem::path kAssets = DQANIM_ASSETS_DIR;

/// A fresh directory under the system temp directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    path_ =
        std::filesystem::temp_directory_path() /
        ("dqanim_mesh_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::filesystem::path file(const std::string& name, const std::string& contents) const {
    const auto p = path_ / name;
    std::ofstream(p, std::ios::binary) << contents;
    return p;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void expectUnitNormals(const Mesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f) << m.name;
}

TEST(LoadMesh, ObjWithMaterialColourAndGeneratedFlatNormals) {
  auto m = loadMesh(kAssets / "tetrahedron.obj");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->triangleCount(), 4u);
  expectUnitNormals(*m);
  // Every edge of a tetrahedron is sharper than the 45° smoothing limit: 3 vertices per face.
  EXPECT_EQ(m->vertexCount(), 12u);
  ASSERT_EQ(m->colours.size(), m->vertexCount());
  EXPECT_NEAR(m->colours[0].r, 0.10f, 1e-6f);
  EXPECT_NEAR(m->colours[0].g, 0.60f, 1e-6f);
  EXPECT_NEAR(m->colours[0].b, 0.55f, 1e-6f);
  EXPECT_EQ(m->bounds().min, glm::vec3(-1.0f));
  EXPECT_EQ(m->bounds().max, glm::vec3(1.0f));
  // Generated normals point outward (the faces wind counter-clockwise from outside).
  for (std::size_t i = 0; i < m->vertexCount(); ++i) {
    EXPECT_GT(glm::dot(m->normals[i], m->positions[i]), 0.0f);
  }
}

TEST(LoadMesh, AsciiStlWithFacetNormals) {
  auto m = loadMesh(kAssets / "wedge.stl");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->triangleCount(), 8u);
  expectUnitNormals(*m);
  EXPECT_EQ(m->bounds().min, glm::vec3(0.0f));
  EXPECT_EQ(m->bounds().max, glm::vec3(2.0f, 1.0f, 1.0f));
  EXPECT_TRUE(m->colours.empty());  // STL has no colours: the instance colour applies
}

/// A COLLADA file with one triangle at z = 1 and the up axis `up` (Z_UP, Y_UP).
std::string colladaTriangle(const std::string& up) {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>)" +
         up + R"(</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 1  1 0 1  0 1 1</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n">
    <instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
}

TEST(LoadMesh, ColladaCoordinatesAreUsedAsWrittenWhateverTheUpAxis) {
  // A URDF's DAE visuals are written Z_UP in their link frames; assimp turned them to its y-up
  // convention (z = 1 became y = 1), which took the Panda's links apart.
  const TempDir dir;
  for (const std::string up : {"Z_UP", "Y_UP"}) {
    auto m = loadMesh(dir.file("triangle_" + up + ".dae", colladaTriangle(up)));
    ASSERT_TRUE(m.ok()) << up << ": " << m.error().message;
    EXPECT_EQ(m->triangleCount(), 1u);
    EXPECT_EQ(m->bounds().min, glm::vec3(0.0f, 0.0f, 1.0f)) << up;
    EXPECT_EQ(m->bounds().max, glm::vec3(1.0f, 1.0f, 1.0f)) << up;
  }
}

TEST(LoadMesh, PlyWithVertexColours) {
  auto m = loadMesh(kAssets / "octahedron.ply");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->triangleCount(), 8u);
  expectUnitNormals(*m);
  ASSERT_EQ(m->colours.size(), m->vertexCount());
  // The vertex at +x is red (230, 40, 30)/255.
  bool found = false;
  for (std::size_t i = 0; i < m->vertexCount(); ++i) {
    if (m->positions[i] == glm::vec3(1.0f, 0.0f, 0.0f)) {
      found = true;
      EXPECT_NEAR(m->colours[i].r, 230.0f / 255.0f, 1e-3f);
      EXPECT_NEAR(m->colours[i].g, 40.0f / 255.0f, 1e-3f);
    }
  }
  EXPECT_TRUE(found);
}

TEST(LoadMesh, GltfAndGlbFlattenTheNodeTransformAndKeepTheBaseColour) {
  for (const char* name : {"pyramid.gltf", "pyramid.glb"}) {
    auto m = loadMesh(kAssets / name);
    ASSERT_TRUE(m.ok()) << name << ": " << m.error().message;
    EXPECT_EQ(m->triangleCount(), 6u) << name;
    expectUnitNormals(*m);
    // The node's translation (0, 0, 1) is applied: z from 1 to 2.5.
    EXPECT_NEAR(m->bounds().min.z, 1.0f, 1e-6f) << name;
    EXPECT_NEAR(m->bounds().max.z, 2.5f, 1e-6f) << name;
    ASSERT_FALSE(m->colours.empty()) << name;
    EXPECT_NEAR(m->colours[0].r, 0.8f, 1e-6f) << name;
    EXPECT_NEAR(m->colours[0].g, 0.3f, 1e-6f) << name;
    EXPECT_NEAR(m->colours[0].b, 0.6f, 1e-6f) << name;
  }
}

TEST(LoadMesh, ObjWithQuadsIsTriangulatedAndSmoothedBelow45Degrees) {
  TempDir dir;
  // A shallow roof: two quads meeting at 10°, so the generated normals are shared (smooth).
  const auto path = dir.file("roof.obj",
                             "v 0 0 0\nv 1 0 0.0875\nv 1 1 0.0875\nv 0 1 0\n"
                             "v 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n");
  auto m = loadMesh(path);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->triangleCount(), 4u);
  EXPECT_EQ(m->vertexCount(), 6u);
  EXPECT_TRUE(m->colours.empty());
}

TEST(LoadMesh, MissingFileIsAnErrorNamingIt) {
  auto m = loadMesh(kAssets / "no_such_mesh.obj");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("no_such_mesh.obj"), std::string::npos) << m.error().message;
  EXPECT_NE(m.error().message.find(": could not be imported: the file does not exist"),
            std::string::npos)
      << m.error().message;
}

TEST(LoadMesh, DirectoryIsNotReadableAsAMesh) {
  TempDir dir;
  std::filesystem::create_directory(dir.path() / "folder.obj");
  auto m = loadMesh(dir.path() / "folder.obj");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("folder.obj"), std::string::npos) << m.error().message;
  EXPECT_NE(m.error().message.find(
                ": could not be imported: the file is not a regular file (it is a directory)"),
            std::string::npos)
      << m.error().message;
}

TEST(LoadMesh, EmptyFileIsAnError) {
  TempDir dir;
  auto m = loadMesh(dir.file("empty.stl", ""));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("empty.stl"), std::string::npos) << m.error().message;
  EXPECT_NE(m.error().message.find("empty"), std::string::npos) << m.error().message;
}

TEST(LoadMesh, FileWithoutTrianglesIsAnError) {
  TempDir dir;
  auto m = loadMesh(dir.file("points.obj", "# only vertices\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("points.obj"), std::string::npos) << m.error().message;
}

TEST(LoadMesh, CorruptFilesAreErrorsNamingThem) {
  TempDir dir;
  std::string garbage(300, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<char>((i * 37) % 251);
  for (const char* name : {"corrupt.glb", "corrupt.ply", "corrupt.gltf"}) {
    auto m = loadMesh(dir.file(name, garbage));
    ASSERT_FALSE(m.ok()) << name;
    EXPECT_NE(m.error().message.find(name), std::string::npos) << m.error().message;
  }
  // A glb header that promises more than the file holds.
  std::string truncated("glTF\x02\0\0\0\xff\xff\0\0", 12);
  auto m = loadMesh(dir.file("truncated.glb", truncated));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("truncated.glb"), std::string::npos) << m.error().message;
}

TEST(LoadMesh, RegressionNanVerticesRenderedABlankFrame) {
  // A NaN (or, beyond float range, an infinite) vertex made the whole frame blank, with exit 0,
  // other bodies included. It is an error naming the file and the vertex.
  TempDir dir;
  const auto nan = dir.file("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  auto m = loadMesh(nan);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message.rfind(nan.string() + ": could not be imported: vertex ", 0), 0u)
      << m.error().message;
  EXPECT_NE(m.error().message.find("is not finite"), std::string::npos) << m.error().message;
  const auto huge = dir.file("huge.obj", "v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  m = loadMesh(huge);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("is not finite"), std::string::npos) << m.error().message;
}

TEST(LoadMesh, CoordinatesBeyondTheRendersRangeAreRefused) {
  TempDir dir;
  const auto far = dir.file("far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 1e20\nf 1 2 3\n");
  auto m = loadMesh(far);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("is out of range: coordinates must lie within ±1e+18"),
            std::string::npos)
      << m.error().message;
}

TEST(LoadMesh, RegressionDeeplyNestedGltfNodesOverflowedTheStack) {
  // 10,000 nested nodes: the flattening recursed once per level and overflowed the stack. It now
  // walks with an explicit stack, and the node transforms still accumulate: each level moves the
  // mesh by 0.001 along x.
  TempDir dir;
  std::ifstream in(kAssets / "pyramid.gltf");
  std::string gltf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The asset's keys are sorted: "nodes", "scene" and "scenes" end it. Replace them.
  const std::size_t nodes_at = gltf.find("\"nodes\"");
  ASSERT_NE(nodes_at, std::string::npos);
  gltf.resize(nodes_at);
  gltf += "\"nodes\": [";
  constexpr int kDepth = 10000;
  for (int i = 0; i < kDepth - 1; ++i) {
    gltf += "{\"translation\": [0.001, 0, 0], \"children\": [" + std::to_string(i + 1) + "]},";
  }
  gltf += "{\"mesh\": 0}], \"scene\": 0, \"scenes\": [{\"nodes\": [0]}]}";
  auto m = loadMesh(dir.file("deep.gltf", gltf));
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_NEAR(m->bounds().centre().x, 0.001f * (kDepth - 1), 1e-2f);
}

}  // namespace
}  // namespace dqanim::renderer
