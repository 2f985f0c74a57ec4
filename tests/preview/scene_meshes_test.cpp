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

// A y-up file turned so that its up is z: the tetrahedron's vertices (x, y, z) become (x, −z, y).
TEST(BuildMesh, AYUpFileIsTurnedSoThatItsUpIsZ) {
  const auto plain = buildMesh(scene::FileMesh{kTetrahedron, 1.0});
  scene::FileMesh y_up{kTetrahedron, 1.0};
  y_up.y_up = true;
  const auto turned = buildMesh(y_up);
  ASSERT_TRUE(plain.ok() && turned.ok());
  ASSERT_EQ(plain->positions.size(), turned->positions.size());
  for (std::size_t i = 0; i < plain->positions.size(); ++i) {
    const glm::vec3& p = plain->positions[i];
    EXPECT_EQ(turned->positions[i], glm::vec3(p.x, -p.z, p.y)) << i;
  }
}

// A link that rotates about its end: its mesh moved along it in the body frame. Bodies with the
// same mesh but other offsets get meshes of their own; the same offset shares one.
TEST(BuildBodyMeshes, TheMeshOffsetPlacesTheMeshInTheBodyFrame) {
  scene::BodySpec link;
  link.mesh = scene::BoxMesh{Eigen::Vector3d(2.0, 0.5, 0.5)};
  scene::BodySpec moved_link = link;
  moved_link.mesh_offset = DualQuaterniond::fromRotationTranslation(
      Quaterniond::fromAxisAngle(Eigen::Vector3d(0, 0, 1), 0.0), Eigen::Vector3d(1, 0, 0));
  scene::Scene s;
  s.bodies = {link, moved_link, moved_link};  // names do not matter to the meshes
  const auto meshes = buildSceneMeshes(s);
  ASSERT_TRUE(meshes.ok()) << meshes.error().message;
  ASSERT_EQ(meshes->meshes.size(), 2u);
  EXPECT_EQ(meshes->of_body, (std::vector<std::size_t>{0, 1, 1}));
  const renderer::Bounds plain = meshes->meshes[0].bounds();
  const renderer::Bounds moved = meshes->meshes[1].bounds();
  EXPECT_EQ(plain.min.x, -1.0f);
  EXPECT_EQ(moved.min.x, 0.0f);  // the link starts at the body's origin, its joint
  EXPECT_EQ(moved.max.x, 2.0f);
  EXPECT_EQ(moved.min.y, plain.min.y);
}

}  // namespace
}  // namespace dqanim::preview
