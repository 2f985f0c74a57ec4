// Body meshes from scene specs: a file mesh that its scale puts out of the renderer's range, or
// beyond float range, is refused naming the file and the scale (it used to render a blank frame).
#include "dqanim/preview/scene_meshes.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace dqanim::preview {
namespace {

const std::filesystem::path kTetrahedron =
    std::filesystem::path(DQANIM_ASSETS_DIR) / "tetrahedron.obj";

std::string errorOf(const Result<renderer::Mesh>& m) {
  return m.ok() ? "(no error)" : m.error().message;
}

TEST(BuildMesh, AFileMeshIsScaled) {
  const auto m = buildMesh(scene::FileMesh{kTetrahedron, 2.0});
  ASSERT_TRUE(m.ok()) << errorOf(m);
  EXPECT_EQ(m->bounds().max, glm::vec3(2.0f));
}

TEST(BuildMesh, RegressionAScaleBeyondTheRenderersRangeRenderedABlankFrame) {
  EXPECT_EQ(errorOf(buildMesh(scene::FileMesh{kTetrahedron, 1e20})),
            kTetrahedron.string() +
                ": scaled by 1e+20, vertex 0 (1e+20, 1e+20, 1e+20) is out of range: coordinates "
                "must lie within ±1e+18");
  // 1e39 is a valid double but no float: the scale itself becomes infinite.
  EXPECT_EQ(errorOf(buildMesh(scene::FileMesh{kTetrahedron, 1e39})),
            kTetrahedron.string() + ": scaled by 1e+39, vertex 0 (inf, inf, inf) is not finite");
  // Within range after scaling: fine.
  EXPECT_TRUE(buildMesh(scene::FileMesh{kTetrahedron, 1e17}).ok());
}

}  // namespace
}  // namespace dqanim::preview
