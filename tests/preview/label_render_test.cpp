// Labels on rendered frames and strobe stills, and the contact sheet (GL; skipped without a
// context). A label is drawn after the read-back, so a labelled frame equals the unlabelled one
// exactly outside the label's plate.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "dqanim/preview/contact_sheet.hpp"
#include "dqanim/preview/frame_label.hpp"
#include "dqanim/preview/render_job.hpp"
#include "dqanim/preview/scene_renderer.hpp"
#include "dqanim/scene/scene_parser.hpp"
#include "support/gl_probe.hpp"

namespace dqanim::preview {
namespace {

using ::testing::HasSubstr;

/// The helix cube, small: 240×180, one sample, 4 frames over one turn, trail and moving frame.
std::string smallScene(const std::string& label_key) {
  return R"({
  "output": {"width": 240, "height": 180, "frames": 4, "samples": 1},
  "time": {"start": 0, "end": 6.283185307179586},
  "ground": true,)" +
         label_key + R"(
  "bodies": [{"name": "cube", "mesh": {"primitive": "cube", "size": 2}, "axes": true,
              "trail": true, "motion": {"type": "helix", "alpha": 2, "beta": 0.5}}]
})";
}

const std::string kLabel =
    R"("label": {"text": "Helix", "frame": true, "corner": "bottom_right", "size_px": 24},)";

scene::Scene parsed(const std::string& text) {
  auto loaded = scene::parseScene(text, "small.json", ".");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded.ok() ? std::move(loaded->scene) : scene::Scene{};
}

/// Frames `list` of the scene through a RenderJob without writing; nothing, and the test has
/// failed with the reason, where the job cannot be made (the caller has skipped where no GL
/// context can be made at all).
std::optional<std::vector<image::Image>> renderList(const scene::Scene& s, std::vector<int> list) {
  auto motion = scene::SceneMotion::build(s);
  if (!motion) {
    ADD_FAILURE() << "SceneMotion::build: " << motion.error().message;
    return std::nullopt;
  }
  RenderJobOptions options;
  options.write = false;
  options.frame_list = std::move(list);
  options.jobs = 1;
  auto job = RenderJob::create(s, *motion, options);
  if (!job) {
    ADD_FAILURE() << "RenderJob::create: " << job.error().message;
    return std::nullopt;
  }
  std::vector<image::Image> frames;
  RenderJobCallbacks callbacks;
  callbacks.frame_sink = [&frames](const image::Image& frame) {
    frames.push_back(frame);
    return Result<void>();
  };
  auto stats = job->run(callbacks);
  EXPECT_TRUE(stats.ok()) << stats.error().message;
  return frames;
}

bool inside(const image::PixelBox& box, int x, int y) {
  return x >= box.x0 && x < box.x1 && y >= box.y0 && y < box.y1;
}

/// Pixels of `labelled` that differ from `plain`: none outside `plate`; returns how many inside
/// are dark text (every channel below 100).
int expectOnlyThePlateDiffers(const image::Image& plain, const image::Image& labelled,
                              const image::PixelBox& plate) {
  EXPECT_EQ(plain.width, labelled.width);
  EXPECT_EQ(plain.height, labelled.height);
  int dark = 0;
  for (int y = 0; y < plain.height; ++y) {
    for (int x = 0; x < plain.width; ++x) {
      const std::uint8_t* a = plain.pixel(x, y);
      const std::uint8_t* b = labelled.pixel(x, y);
      const bool same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
      if (!inside(plate, x, y)) {
        if (!same) ADD_FAILURE() << "the label changed " << x << "," << y << " outside its plate";
        if (!same) return dark;
      } else if (b[0] < 100 && b[1] < 100 && b[2] < 100) {
        ++dark;
      }
    }
  }
  return dark;
}

TEST(LabelRender, ALabelledFrameDiffersOnlyInItsCorner) {
  DQANIM_SKIP_WITHOUT_GL();
  const scene::Scene plain = parsed(smallScene(""));
  const scene::Scene labelled = parsed(smallScene(kLabel));
  auto a = renderList(plain, {1, 3});
  auto b = renderList(labelled, {1, 3});
  ASSERT_TRUE(a && b);
  ASSERT_TRUE(b->size() == 2 && a->size() == 2);
  const FrameLabel label(labelled);
  for (int k = 0; k < 2; ++k) {
    const int frame = k == 0 ? 1 : 3;
    const image::PixelBox plate = label.plate(label.frameLines(frame), 240, 180);
    // The font: 24 px · √(180 / 480) = 14.7 px (FrameLabel::fontSize()); bottom_right: the
    // plate ends round(0.6 · 14.7) = 9 pixels from the right and bottom edges.
    EXPECT_EQ(plate.x1, 240 - 9);
    EXPECT_EQ(plate.y1, 180 - 9);
    EXPECT_LT(plate.x0, 240 / 2 + 20) << "two lines of 14.7-px text: more than half the width";
    const int dark = expectOnlyThePlateDiffers((*a)[k], (*b)[k], plate);
    EXPECT_GT(dark, 40) << "frame " << frame << ": the text is not dark enough or missing";
  }
  // Frames 1 and 3 have different labels ("frame 1 of 4", "frame 3 of 4").
  EXPECT_NE((*b)[0], (*b)[1]);
}

TEST(LabelRender, TheStrobeHasTheLabelToo) {
  DQANIM_SKIP_WITHOUT_GL();
  const scene::Scene plain = parsed(smallScene(""));
  const scene::Scene labelled = parsed(smallScene(kLabel));
  auto plain_renderer = SceneRenderer::open(plain);
  auto labelled_renderer = SceneRenderer::open(labelled);
  ASSERT_TRUE(plain_renderer.ok() && labelled_renderer.ok());
  auto a = plain_renderer->strobe(5);
  ASSERT_TRUE(a.ok()) << a.error().message;
  auto b = labelled_renderer->strobe(5);
  ASSERT_TRUE(b.ok()) << b.error().message;
  const FrameLabel label(labelled);
  const image::PixelBox plate = label.plate(label.strobeLines(5), 240, 180);
  EXPECT_GT(expectOnlyThePlateDiffers(*a, *b, plate), 40);
}

TEST(LabelRender, AFrameListIsRenderedWithoutWritingOnly) {
  const scene::Scene s = parsed(smallScene(""));
  auto motion = scene::SceneMotion::build(s);
  ASSERT_TRUE(motion.ok());
  RenderJobOptions options;
  options.frame_list = {0, 2};
  options.directory = "unused";
  auto writing = RenderJob::create(s, *motion, options);
  ASSERT_FALSE(writing);
  EXPECT_EQ(writing.error().kind, ErrorKind::kBadInput);
  options.write = false;
  options.frame_list = {2, 2};
  auto repeated = RenderJob::create(s, *motion, options);
  ASSERT_FALSE(repeated);
  EXPECT_THAT(repeated.error().message, HasSubstr("frame list element 1 (2) is not an increasing"));
  options.frame_list = {0, 4};
  EXPECT_FALSE(RenderJob::create(s, *motion, options));
}

TEST(ContactSheetRender, TilesAreTheFramesInTimeOrderWithCaptions) {
  const scene::Scene s = parsed(smallScene(kLabel));
  auto motion = scene::SceneMotion::build(s);
  ASSERT_TRUE(motion.ok());
  ContactSheetOptions options;
  options.jobs = 1;
  DQANIM_SKIP_WITHOUT_GL();
  auto sheet = renderContactSheet(s, *motion, {2, 2}, options);
  ASSERT_TRUE(sheet.ok()) << sheet.error().message;
  auto plan = planContactSheet(s, {2, 2});
  ASSERT_TRUE(plan.ok());
  const SheetLayout& layout = plan->layout;
  EXPECT_EQ(layout.caption_height, 17) << "one line of 10 px";
  EXPECT_GT(layout.title_height, 0);
  ASSERT_EQ(sheet->width, 2 * 240 + 3 * kSheetGap);
  ASSERT_EQ(sheet->height, layout.title_height + 2 * (180 + layout.caption_height) + 3 * kSheetGap);
  // The tiles are the frames without the label, as RenderJob renders them.
  scene::Scene unlabelled = s;
  unlabelled.label.reset();
  auto frames = renderList(unlabelled, {0, 1, 2, 3});
  ASSERT_TRUE(frames && frames->size() == 4);
  for (int k = 0; k < 4; ++k) {
    const image::PixelBox box = layout.tileBox(k);
    for (int y = 0; y < 180; ++y) {
      ASSERT_TRUE(std::equal((*frames)[k].pixel(0, y), (*frames)[k].pixel(0, y) + 240 * 3,
                             sheet->pixel(box.x0, box.y0 + y)))
          << "tile " << k << " row " << y << " is not frame " << k;
    }
    int dark = 0;
    const image::PixelBox caption = layout.captionBox(k);
    for (int y = caption.y0; y < caption.y1; ++y) {
      for (int x = caption.x0; x < caption.x1; ++x) dark += sheet->pixel(x, y)[0] < 100;
    }
    EXPECT_GT(dark, 30) << "caption of tile " << k;
  }
  EXPECT_NE((*frames)[0], (*frames)[3]);
}

TEST(ContactSheetRender, MoreTilesThanFramesIsBadInput) {
  const scene::Scene s = parsed(smallScene(""));
  auto motion = scene::SceneMotion::build(s);
  ASSERT_TRUE(motion.ok());
  auto sheet = renderContactSheet(s, *motion, {3, 2});
  ASSERT_FALSE(sheet);
  EXPECT_EQ(sheet.error().kind, ErrorKind::kBadInput);
  EXPECT_EQ(sheet.error().message, "6 tiles, but the scene has 4 frames");
}

}  // namespace
}  // namespace dqanim::preview
