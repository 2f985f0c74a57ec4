// The GL set-up of a scene and the strobe still (GL): error kinds, meshes uploaded once per spec.
#include "dqanim/preview/scene_gl.hpp"

#include <gtest/gtest.h>

#include "dqanim/preview/scene_renderer.hpp"
#include "dqanim/scene/scene_motion.hpp"
#include "dqanim/scene/scene_parser.hpp"
#include "image/image_test_support.hpp"
#include "support/gl_probe.hpp"

namespace dqanim::preview {
namespace {

scene::Scene parse(const std::string& text, const std::filesystem::path& base_dir) {
  auto loaded = scene::parseScene(text, "t.json", base_dir);
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded.ok() ? std::move(loaded->scene) : scene::Scene{};
}

constexpr const char* kTwoCubes = R"({
  "output": {"width": 80, "height": 60, "frames": 3, "samples": 1},
  "bodies": [{"name": "a", "mesh": {"primitive": "cube", "size": 1}},
             {"name": "b", "mesh": {"primitive": "cube", "size": 1}, "trail": true,
              "motion": {"type": "helix"}}]
})";

ScenePoolOptions oneRenderer() {
  ScenePoolOptions options;
  options.renderers = 1;
  return options;
}

TEST(SceneGl, UploadsEqualMeshesOnce) {
  test::ScratchDir dir;
  const scene::Scene s = parse(kTwoCubes, dir.path());
  DQANIM_SKIP_WITHOUT_GL();
  auto gl = createSceneGl(s);
  ASSERT_TRUE(gl.ok()) << gl.error().message;
  ASSERT_EQ(gl->meshes.handles.size(), 2u);
  EXPECT_EQ(gl->meshes.handles[0].id, gl->meshes.handles[1].id);
  EXPECT_EQ(gl->renderer.width(), 80);
  EXPECT_EQ(gl->renderer.height(), 60);
  auto pool = createScenePool(s, oneRenderer());
  ASSERT_TRUE(pool.ok()) << pool.error().message;
  EXPECT_EQ(pool->pool->renderers(), 1);
  EXPECT_EQ(pool->pool->width(), 80);
  EXPECT_EQ(pool->meshes.handles.size(), 2u);
}

TEST(SceneGl, UnreadableMeshIsBadInputNamingTheBody) {
  test::ScratchDir dir;
  const std::string junk = "this is not a mesh\n";
  test::writeBytes(dir / "junk.stl", std::vector<std::uint8_t>(junk.begin(), junk.end()));
  const scene::Scene s =
      parse(R"({"bodies": [{"name": "a", "mesh": {"file": "junk.stl"}}]})", dir.path());
  // Without GL the error is the context's (kFailure): the mesh is not reached.
  DQANIM_SKIP_WITHOUT_GL();
  auto gl = createSceneGl(s);
  ASSERT_FALSE(gl.ok());
  EXPECT_EQ(gl.error().kind, ErrorKind::kBadInput) << gl.error().message;
  EXPECT_EQ(gl.error().message.rfind("/bodies/0/mesh: ", 0), 0u) << gl.error().message;
  auto pool = createScenePool(s, oneRenderer());
  ASSERT_FALSE(pool.ok());
  EXPECT_EQ(pool.error().kind, ErrorKind::kBadInput) << pool.error().message;
  EXPECT_EQ(pool.error().message, gl.error().message);
}

TEST(SceneGl, RendererThatCannotBeMadeIsAFailureNotBadInput) {
  test::ScratchDir dir;
  scene::Scene s = parse(kTwoCubes, dir.path());
  DQANIM_SKIP_WITHOUT_GL();
  // Wider than any GL renderbuffer (the scene parser would refuse it; a binding might not).
  s.output.width = 1 << 20;
  s.output.height = 1;
  auto gl = createSceneGl(s);
  ASSERT_FALSE(gl.ok());
  EXPECT_EQ(gl.error().kind, ErrorKind::kFailure) << gl.error().message;
  auto pool = createScenePool(s, oneRenderer());
  ASSERT_FALSE(pool.ok());
  EXPECT_EQ(pool.error().kind, ErrorKind::kFailure) << pool.error().message;
}

TEST(Strobe, RendersOneStillOfTheSceneSize) {
  test::ScratchDir dir;
  const scene::Scene s = parse(kTwoCubes, dir.path());
  auto renderer = SceneRenderer::open(s);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  DQANIM_SKIP_WITHOUT_GL();
  auto one = renderer->strobe(1);
  ASSERT_TRUE(one.ok()) << one.error().message;
  EXPECT_EQ(one->width, 80);
  EXPECT_EQ(one->height, 60);
  auto five = renderer->strobe(5);
  ASSERT_TRUE(five.ok()) << five.error().message;
  EXPECT_NE(one->pixels, five->pixels);  // more poses of the moving cube
}

}  // namespace
}  // namespace dqanim::preview
