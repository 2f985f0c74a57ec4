// RenderPool: the same bytes as one Renderer, frames back in submission order with their tags,
// renderers on private library copies, a failing frame's error returned with it.
#include "dqanim/renderer/render_pool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "gl_context.hpp"
#include "support/gl_probe.hpp"
#include "test_scenes.hpp"

namespace dqanim::renderer {
namespace {

constexpr int kWidth = 96, kHeight = 72;

/// Frame k of a short sequence: the everything frame with the first cube moved along the helix.
DrawList sequenceFrame(MeshHandle cube, int k) {
  DrawList f = test::everythingFrame(cube);
  f.meshes[0].world_from_body = test::helixPose(0.4f * static_cast<float>(k));
  return f;
}

RenderPoolOptions poolOptions(int renderers) {
  RenderPoolOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.renderers = renderers;
  return options;
}

/// Every frame still in flight, appended to `done` in order.
void drain(RenderPool& pool, std::vector<RenderedFrame>& done) {
  for (;;) {
    auto finished = pool.next();
    ASSERT_TRUE(finished.ok()) << finished.error().message;
    if (!*finished) return;
    done.push_back(std::move(**finished));
  }
}

/// `RenderPool& var` of `renderers` renderers; skipped only where no GL context can be made at all
/// (support/gl_probe.hpp), failed with the pool's message where one can but the pool cannot.
#define DQANIM_POOL_OR_SKIP(var, renderers)                       \
  DQANIM_SKIP_WITHOUT_GL();                                       \
  auto var##_result = RenderPool::create(poolOptions(renderers)); \
  ASSERT_TRUE(var##_result.ok()) << var##_result.error().message; \
  RenderPool& var = *var##_result

TEST(RenderPool, FramesComeBackInOrderWithTheBytesOfOneRenderer) {
  DQANIM_SKIP_WITHOUT_GL();
  auto single = Renderer::create(kWidth, kHeight, 4);
  ASSERT_TRUE(single.ok()) << single.error().message;
  const MeshHandle single_cube = *single->addMesh(makeCube(2.0f));
  DQANIM_POOL_OR_SKIP(pool, 2);
  pool.waitUntilStarted();
  ASSERT_EQ(pool.renderers(), 2) << "dlmopen() gave no second copy of the GL library";
  // (Sanitizer builds have no private copies; their renderers share the library.)
  EXPECT_EQ(pool.privateLibraries(), GlContext::privateLibrariesSupported() ? 2 : 0);
  auto cube = pool.addMesh(makeCube(2.0f));
  ASSERT_TRUE(cube.ok()) << cube.error().message;
  EXPECT_EQ(*cube, single_cube);

  constexpr int kFrames = 7;
  std::vector<RenderedFrame> done;
  for (int k = 0; k < kFrames; ++k) {
    auto finished = pool.submit(100 + k, sequenceFrame(*cube, k));
    ASSERT_TRUE(finished.ok()) << finished.error().message;
    if (*finished) done.push_back(std::move(**finished));
    EXPECT_LE(k + 1 - static_cast<int>(done.size()), pool.renderers())
        << "at most one per renderer";
  }
  ASSERT_NO_FATAL_FAILURE(drain(pool, done));
  ASSERT_EQ(done.size(), static_cast<std::size_t>(kFrames));
  for (int k = 0; k < kFrames; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(done[k].tag, static_cast<std::uint64_t>(100 + k));
    auto expected = single->render(sequenceFrame(single_cube, k));
    ASSERT_TRUE(expected.ok());
    ASSERT_EQ(done[k].image.width, kWidth);
    ASSERT_EQ(done[k].image.height, kHeight);
    EXPECT_TRUE(done[k].image.pixels == expected->pixels) << "not byte-identical";
    EXPECT_GT(done[k].timings.draw_s, 0.0);
  }
  EXPECT_FALSE(done[0].image.pixels == done[1].image.pixels) << "the frames do differ";
}

TEST(RenderPool, AFailingFrameReturnsItsErrorAndTheOthersStillRender) {
  DQANIM_POOL_OR_SKIP(pool, 2);
  auto cube = pool.addMesh(makeCube(2.0f));
  ASSERT_TRUE(cube.ok());
  pool.waitUntilStarted();  // both renderers take turns from the first frame
  ASSERT_EQ(pool.renderers(), 2);
  DrawList bad = sequenceFrame(*cube, 0);
  bad.meshes[0].mesh = MeshHandle{999};
  ASSERT_TRUE(pool.submit(0, sequenceFrame(*cube, 0)).ok());
  ASSERT_TRUE(pool.submit(1, bad).ok());
  auto first = pool.submit(2, sequenceFrame(*cube, 2));  // returns frame 0
  ASSERT_TRUE(first.ok());
  ASSERT_TRUE(first->has_value());
  EXPECT_EQ((*first)->tag, 0u);
  auto second = pool.next();  // frame 1: the error
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.error().message.find("999"), std::string::npos) << second.error().message;
  auto third = pool.next();
  ASSERT_TRUE(third.ok());
  ASSERT_TRUE(third->has_value());
  EXPECT_EQ((*third)->tag, 2u);
  auto none = pool.next();
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
}

TEST(RenderPool, ARendererStillStartingJoinsWithTheMeshesAddedMeanwhile) {
  DQANIM_SKIP_WITHOUT_GL();
  auto single = Renderer::create(kWidth, kHeight, 4);
  ASSERT_TRUE(single.ok()) << single.error().message;
  const MeshHandle single_cube = *single->addMesh(makeCube(2.0f));
  // Submitted at once: the second renderer is still starting while the first draws.
  DQANIM_POOL_OR_SKIP(pool, 2);
  auto cube = pool.addMesh(makeCube(2.0f));
  ASSERT_TRUE(cube.ok()) << cube.error().message;
  EXPECT_EQ(*cube, single_cube);
  constexpr int kFrames = 40;
  std::vector<RenderedFrame> done;
  for (int k = 0; k < kFrames; ++k) {
    auto finished = pool.submit(k, sequenceFrame(*cube, k % 7));
    ASSERT_TRUE(finished.ok()) << finished.error().message;
    if (*finished) done.push_back(std::move(**finished));
  }
  ASSERT_NO_FATAL_FAILURE(drain(pool, done));
  ASSERT_EQ(done.size(), static_cast<std::size_t>(kFrames));
  for (int k = 0; k < kFrames; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(done[k].tag, static_cast<std::uint64_t>(k)) << "in submission order";
    auto expected = single->render(sequenceFrame(single_cube, k % 7));
    ASSERT_TRUE(expected.ok());
    EXPECT_TRUE(done[k].image.pixels == expected->pixels) << "not byte-identical";
  }
  // By now the second renderer has joined (40 frames take far longer than its start).
  pool.waitUntilStarted();
  EXPECT_EQ(pool.renderers(), 2);
  auto later = pool.addMesh(makeCube(1.0f));  // after it joined: uploaded to both at once
  ASSERT_TRUE(later.ok()) << later.error().message;
}

TEST(RenderPool, ShortJobsGetOneRendererByDefault) {
  // 0.15 s to start a renderer against 3.7 ns a sample: a second one from about 0.375 s of work.
  EXPECT_EQ(usefulRenderers(2, 1, 640, 480, 4), 1);
  EXPECT_EQ(usefulRenderers(2, 24, 160, 120, 4), 1);
  EXPECT_EQ(usefulRenderers(2, 30, 640, 480, 4), 1);
  EXPECT_EQ(usefulRenderers(2, 120, 640, 480, 4), 2);
  EXPECT_EQ(usefulRenderers(4, 120, 640, 480, 4), 2);
  EXPECT_EQ(usefulRenderers(4, 1000, 1920, 1080, 4), 4);
  EXPECT_EQ(usefulRenderers(2, 0, 640, 480, 4), 2) << "frames not known: as many as wanted";
}

TEST(RenderPool, TheDefaultTakesOneRendererPerFreeCore) {
  // 120 frames of 640×480 at 4 samples are worth two renderers by their work alone; whether the
  // second starts depends on the free cores: with one (a 2-core machine with another process
  // busy) it does not.
  const int by_work = usefulRenderers(defaultRenderPoolSize(), 120, 640, 480, 4);
  EXPECT_EQ(defaultRenderers(120, 640, 480, 4, 1), 1);
  EXPECT_EQ(defaultRenderers(120, 640, 480, 4, 2), std::min(2, by_work));
  EXPECT_EQ(defaultRenderers(120, 640, 480, 4, 4), std::min(2, by_work)) << "the work caps it";
  EXPECT_EQ(defaultRenderers(1, 640, 480, 4, 16), 1) << "one frame: one renderer, whatever is free";
  EXPECT_LE(defaultRenderers(120, 640, 480, 4, 16), by_work);
  RenderPoolOptions one_frame = poolOptions(0);
  one_frame.frames = 1;
  DQANIM_SKIP_WITHOUT_GL();
  auto pool = RenderPool::create(one_frame);
  ASSERT_TRUE(pool.ok()) << pool.error().message;
  EXPECT_EQ(pool->renderers(), 1);
  EXPECT_EQ(pool->requestedRenderers(), 1);
}

TEST(RenderPool, APoolOfOneUsesTheSharedLibrary) {
  DQANIM_POOL_OR_SKIP(pool, 1);
  EXPECT_EQ(pool.renderers(), 1);
  EXPECT_EQ(pool.privateLibraries(), 0);
  auto cube = pool.addMesh(makeCube(2.0f));
  ASSERT_TRUE(cube.ok());
  for (int k = 0; k < 3; ++k) {
    auto finished = pool.submit(k, sequenceFrame(*cube, k));
    ASSERT_TRUE(finished.ok());
    // One renderer: each submit after the first returns the frame before it.
    ASSERT_EQ(finished->has_value(), k > 0) << k;
    if (k > 0) {
      EXPECT_EQ((*finished)->tag, static_cast<std::uint64_t>(k - 1));
    }
  }
}

TEST(RenderPool, DefaultSizeIsOnePerCoreWithinTheCap) {
  EXPECT_GE(freeCores(), 1);
  EXPECT_LE(freeCores(), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  EXPECT_GE(defaultRenderPoolSize(), 1);
  EXPECT_LE(defaultRenderPoolSize(), kMaxRenderPoolSize);
}

}  // namespace
}  // namespace dqanim::renderer

namespace dqanim::renderer {
namespace {

TEST(RenderPool, TheSharedLibraryStillWorksAfterAPoolOfOneOnItEnded) {
  {
    DQANIM_POOL_OR_SKIP(pool, 1);
    auto cube = pool.addMesh(makeCube(2.0f));
    ASSERT_TRUE(cube.ok());
    ASSERT_TRUE(pool.submit(0, sequenceFrame(*cube, 0)).ok());
    ASSERT_TRUE(pool.next().ok());
  }  // its worker thread has ended
  auto renderer = Renderer::create(kWidth, kHeight, 4);
  ASSERT_TRUE(renderer.ok());
  auto cube = renderer->addMesh(makeCube(2.0f));
  ASSERT_TRUE(cube.ok());
  auto image = renderer->render(sequenceFrame(*cube, 1));
  EXPECT_TRUE(image.ok());
}

}  // namespace
}  // namespace dqanim::renderer
