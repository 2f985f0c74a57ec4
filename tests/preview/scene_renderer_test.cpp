// The front door (preview/scene_renderer.hpp): the pixels and bytes of the render job, errors with
// the scene's name, two renderers in one process, renderers on two threads, a warm renderer that
// neither grows nor blanks over many frames.
#include "dqanim/preview/scene_renderer.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "dqanim/preview/frame_set.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "support/frame_checks.hpp"
#include "support/gl_probe.hpp"

namespace dqanim::preview {
namespace {

namespace fs = std::filesystem;

const fs::path kScenes = fs::path(DQANIM_SOURCE_DIR) / "scenes";

/// A small, quick copy of an example scene.
SceneRenderer openSmall(const std::string& stem, int width = 160, int height = 120) {
  SceneRendererOptions options;
  options.width = width;
  options.height = height;
  auto opened = SceneRenderer::open(kScenes / (stem + ".json"), options);
  EXPECT_TRUE(opened.ok()) << opened.error().message;
  return std::move(*opened);
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / "scene_renderer_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string fileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The frames of `frames` as the render job draws them (no files: the frame sink).
std::vector<image::Image> jobFrames(SceneRenderer& renderer, const std::vector<int>& frames) {
  FrameFilesOptions files;
  files.write = false;
  files.frame_list = frames;
  std::vector<image::Image> images;
  RenderJobCallbacks callbacks;
  callbacks.frame_sink = [&images](const image::Image& image) {
    images.push_back(image);
    return Result<void>();
  };
  auto ran = renderer.render(files, callbacks);
  EXPECT_TRUE(ran.ok()) << ran.error().message;
  return images;
}

bool samePixels(const image::Image& a, const image::Image& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels &&
         a.pixels == b.pixels;
}

TEST(SceneRenderer, FramesArePixelsOfTheRenderJobLabelIncluded) {
  DQANIM_SKIP_WITHOUT_GL();
  // trajectory_tum and follow_helix have a label, parent_child ghosts and trails, bennett a
  // linkage; the label is drawn after the read-back, which a frame without it would miss.
  for (const std::string stem :
       {"trajectory_tum", "follow_helix", "parent_child", "bennett_6_24"}) {
    SCOPED_TRACE(stem);
    SceneRenderer renderer = openSmall(stem);
    const std::vector<image::Image> job = jobFrames(renderer, {0, 61, 119});
    ASSERT_EQ(job.size(), 3u);
    for (std::size_t k = 0; k < job.size(); ++k) {
      auto image = renderer.frame(std::vector<int>{0, 61, 119}[k]);
      ASSERT_TRUE(image.ok()) << image.error().message;
      EXPECT_TRUE(samePixels(*image, job[k])) << "frame " << k;
      EXPECT_FALSE(test::isBlank(*image));
    }
  }
}

TEST(SceneRenderer, WriteFrameGivesTheRenderJobsFileBytes) {
  DQANIM_SKIP_WITHOUT_GL();
  SceneRenderer renderer = openSmall("trajectory_tum");
  const fs::path dir = scratch("write_frame");
  FrameFilesOptions files;
  files.directory = dir / "job";
  files.frames = scene::FrameRange{5, 6};
  auto ran = renderer.render(files);
  ASSERT_TRUE(ran.ok()) << ran.error().message;
  EXPECT_EQ(ran->written, 2);
  for (const auto png : {image::PngCompressor::kRuns, image::PngCompressor::kZlib}) {
    ASSERT_TRUE(renderer.writeFrame(5, dir / "one.png", png).ok());
    if (png == image::PngCompressor::kRuns) {
      EXPECT_EQ(fileBytes(dir / "one.png"), fileBytes(framePath(dir / "job", 5, 120)));
    } else {
      EXPECT_LT(fs::file_size(dir / "one.png"), fs::file_size(framePath(dir / "job", 5, 120)));
    }
  }
  // The folders of the path are made, as the header says.
  ASSERT_TRUE(renderer.writeFrame(5, dir / "new" / "folder" / "one.png").ok());
  EXPECT_EQ(fileBytes(dir / "new" / "folder" / "one.png"),
            fileBytes(framePath(dir / "job", 5, 120)));
  // The manifest of the render is the scene's identity: a second render keeps every frame.
  auto again = renderer.render(files);
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->kept, 2);
  EXPECT_EQ(again->rendered, 0);
  EXPECT_TRUE(renderer.framesUpToDate(files));
}

TEST(SceneRenderer, ErrorsNameTheSceneAndWhatWasWrong) {
  auto missing = SceneRenderer::open(kScenes / "no_such_scene.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::kBadInput);
  EXPECT_NE(missing.error().message.find("no_such_scene.json"), std::string::npos);

  auto bad = SceneRenderer::openJson(R"({"bodies": [{"name": "a", "colour": [1, 0, 0]}]})", ".",
                                     "inline.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind, ErrorKind::kBadInput);
  EXPECT_EQ(bad.error().message.rfind("inline.json: ", 0), 0u) << bad.error().message;
  EXPECT_NE(bad.error().message.find("color"), std::string::npos)
      << "did-you-mean: " << bad.error().message;

  SceneRendererOptions three_samples;
  three_samples.samples = 3;
  auto samples = SceneRenderer::open(kScenes / "helix_cube.json", three_samples);
  ASSERT_FALSE(samples.ok());
  EXPECT_NE(samples.error().message.find("samples 3"), std::string::npos);

  SceneRenderer renderer = openSmall("helix_cube");
  auto outside = renderer.frame(120);
  ASSERT_FALSE(outside.ok());
  EXPECT_EQ(outside.error().kind, ErrorKind::kBadInput);
  EXPECT_NE(outside.error().message.find("frame 120 is not one of the scene's frames 0:119"),
            std::string::npos)
      << outside.error().message;
  auto over_input = renderer.writeFrame(0, kScenes / "helix_cube.json");
  ASSERT_FALSE(over_input.ok());
  EXPECT_EQ(over_input.error().kind, ErrorKind::kBadInput);
  EXPECT_NE(over_input.error().message.find("an output never replaces an input"), std::string::npos)
      << over_input.error().message;
  auto extension = renderer.exportGltf(scratch("export") / "scene.obj");
  ASSERT_FALSE(extension.ok());
  EXPECT_EQ(extension.error().kind, ErrorKind::kBadInput);
}

TEST(SceneRenderer, PosesAndTimesAreTheScenesMotionAtTheFrameTimes) {
  SceneRenderer renderer = openSmall("parent_child");
  const std::vector<double> times = renderer.times();
  ASSERT_EQ(times.size(), 120u);
  EXPECT_EQ(times.front(), renderer.scene().time.start);
  EXPECT_EQ(times.back(), renderer.scene().time.end);
  for (const int i : {0, 33, 119}) {
    const auto at_frame = renderer.poses(i);
    const auto at_time = renderer.poses(times[static_cast<std::size_t>(i)]);
    const auto motion = renderer.motion().worldPoses(scene::frameTime(renderer.scene(), i));
    ASSERT_EQ(at_frame.size(), renderer.scene().bodies.size());
    for (std::size_t b = 0; b < at_frame.size(); ++b) {
      EXPECT_EQ(at_frame[b], motion[b]) << "body " << b;
      EXPECT_EQ(at_time[b], motion[b]) << "body " << b;
    }
  }
}

TEST(SceneRenderer, StrobeSheetAndExportAreTheCommandsPictures) {
  DQANIM_SKIP_WITHOUT_GL();
  SceneRenderer renderer = openSmall("helix_cube");
  auto strobe = renderer.strobe(7);
  ASSERT_TRUE(strobe.ok()) << strobe.error().message;
  EXPECT_EQ(strobe->width, 160);
  EXPECT_FALSE(test::isBlank(*strobe));
  // Drawn after frames on the same warm renderer, the strobe is the same still.
  ASSERT_TRUE(renderer.frame(3).ok());
  auto again = renderer.strobe(7);
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(samePixels(*strobe, *again));

  auto sheet = renderer.sheet(3, 2);
  ASSERT_TRUE(sheet.ok()) << sheet.error().message;
  EXPECT_EQ(sheet->width, 3 * 160 + 4 * 6);  // contact_sheet.hpp: C·w + (C + 1)·gap
  // No tile, or a tile of no pixels, is bad input (it divided by zero before it was checked).
  for (const auto& [c, r, w, h] : {std::array{0, 2, 0, 0}, std::array{3, -1, 0, 0},
                                   std::array{2, 2, -5, 10}, std::array{2, 2, 10, 0}}) {
    auto bad = renderer.sheet(c, r, w, h);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().kind, ErrorKind::kBadInput);
    EXPECT_NE(bad.error().message.find("contact sheet"), std::string::npos) << bad.error().message;
  }

  const fs::path glb = scratch("export") / "helix.glb";
  ASSERT_TRUE(renderer.exportGltf(glb).ok());
  EXPECT_EQ(fileBytes(glb).substr(0, 4), "glTF");
}

TEST(SceneRenderer, TwoRenderersInOneProcessKeepTheirOwnPictures) {
  DQANIM_SKIP_WITHOUT_GL();
  SceneRenderer helix = openSmall("helix_cube");
  SceneRenderer linkage = openSmall("bennett_6_24", 200, 150);
  auto helix_alone = helix.frame(10);
  ASSERT_TRUE(helix_alone.ok());
  auto linkage_alone = linkage.frame(10);
  ASSERT_TRUE(linkage_alone.ok());
  // Interleaved, and after the other one is gone.
  for (int round = 0; round < 3; ++round) {
    auto h = helix.frame(10);
    auto l = linkage.frame(10);
    ASSERT_TRUE(h.ok() && l.ok());
    EXPECT_TRUE(samePixels(*h, *helix_alone));
    EXPECT_TRUE(samePixels(*l, *linkage_alone));
  }
  linkage = openSmall("sclerp_keyframes");
  auto h = helix.frame(10);
  ASSERT_TRUE(h.ok());
  EXPECT_TRUE(samePixels(*h, *helix_alone));
}

TEST(SceneRenderer, RenderersOnTwoThreadsGiveTheOneThreadPixels) {
  DQANIM_SKIP_WITHOUT_GL();
  SceneRenderer shared = openSmall("parent_child");
  SceneRenderer own = openSmall("spline_compare");
  std::vector<image::Image> shared_expected, own_expected;
  for (int i = 0; i < 120; i += 17) {
    shared_expected.push_back(*shared.frame(i));
    own_expected.push_back(*own.frame(i));
  }
  // Two threads share one renderer (taking turns on its lock) while a third draws on its own.
  std::vector<int> mismatches(3, 0);
  auto draw = [&](SceneRenderer& renderer, const std::vector<image::Image>& expected, int slot) {
    for (int round = 0; round < 3; ++round) {
      for (int i = 0, k = 0; i < 120; i += 17, ++k) {
        auto image = renderer.frame(i);
        if (!image || !samePixels(*image, expected[static_cast<std::size_t>(k)]))
          ++mismatches[slot];
      }
    }
  };
  std::thread a(draw, std::ref(shared), std::cref(shared_expected), 0);
  std::thread b(draw, std::ref(shared), std::cref(shared_expected), 1);
  std::thread c(draw, std::ref(own), std::cref(own_expected), 2);
  a.join();
  b.join();
  c.join();
  EXPECT_EQ(mismatches, (std::vector<int>{0, 0, 0}));
}

TEST(SceneRenderer, AWarmRendererNeitherGrowsNorBlanks) {
  DQANIM_SKIP_WITHOUT_GL();
  // The suite's short version of the soak benchmark (tests/benchmarks/scene_renderer_soak.cpp,
  // 10^5 frames): after a warm-up, resident memory stays within 5 % (plus 2 MiB of allocator
  // noise) over 800 more frames, and no frame comes back blank.
  SceneRenderer renderer = openSmall("parent_child");
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(renderer.frame(i % 120).ok());
  const long warm = test::residentKiB();
  int blanks = 0;
  for (int i = 0; i < 800; ++i) {
    auto image = renderer.frame(i % 120);
    ASSERT_TRUE(image.ok()) << image.error().message;
    if (test::isBlank(*image)) ++blanks;
  }
  const long after = test::residentKiB();
  EXPECT_EQ(blanks, 0);
  EXPECT_LE(after, warm + warm / 20 + 2048) << "warm " << warm << " KiB, after " << after << " KiB";
}

}  // namespace
}  // namespace dqanim::preview
