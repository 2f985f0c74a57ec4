// Real mesh files that the import's checks must let through (renderer/src/mesh_format_check.hpp):
// files written by other programs, which assimp reads correctly, render. Each is kept with its
// licence in tests/preview/real_meshes/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "dqanim/preview/scene_renderer.hpp"
#include "dqanim/renderer/mesh_loader.hpp"
#include "support/frame_checks.hpp"
#include "support/gl_probe.hpp"

namespace dqanim::preview {
namespace {

namespace fs = std::filesystem;

const fs::path kRealMeshes = fs::path(DQANIM_SOURCE_DIR) / "tests" / "preview" / "real_meshes";

/// A one-body scene of `mesh` in a folder of its own, framed by the default camera.
fs::path sceneOf(const fs::path& mesh, const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / "real_mesh_files_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.json";
  std::ofstream(scene) << R"({"output": {"width": 96, "height": 72, "frames": 1, "samples": 1},
    "bodies": [{"name": "mesh", "mesh": {"file": ")"
                       << mesh.string() << R"("}}]})";
  return scene;
}

// Blender 2.47's PLY exporter writes "Created by Blender3D 247 - www.blender.org, source file: "
// as the third header line, without "comment". assimp skips it; the header check refused it
// ("line 3 of the PLY header (…) is not a PLY header line"), so the file no longer rendered.
TEST(RealMeshFiles, RegressionBlender247PlyWithAHeaderLineWithoutCommentRenders) {
  const fs::path wuson = kRealMeshes / "Wuson.ply";
  const Result<renderer::Mesh> mesh = renderer::loadMesh(wuson);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_GT(mesh->indices.size(), 0u);

  DQANIM_SKIP_WITHOUT_GL();
  auto opened = SceneRenderer::open(sceneOf(wuson, "wuson"), {});
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  const Result<image::Image> frame = opened->frame(0);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  EXPECT_FALSE(test::isBlank(*frame));
}

}  // namespace
}  // namespace dqanim::preview
