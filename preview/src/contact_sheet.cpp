// A contact sheet: tiles rendered by a RenderJob, captioned and laid out (see contact_sheet.hpp).
#include "dqanim/preview/contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/preview/frame_label.hpp"
#include "dqanim/preview/render_job.hpp"

namespace dqanim::preview {

namespace {

/// Two pixels to spare on each side of a caption.
constexpr int kCaptionSpare = 4;

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& part : parts) {
    if (!out.empty()) out += " \u00B7 ";
    out += part;
  }
  return out;
}

/// Draws `lines` centred in `box` at `size`, made smaller when the widest would not fit the box's
/// width with kCaptionSpare pixels to spare.
void drawCentred(image::Image& image, const std::vector<std::string>& lines, image::PixelBox box,
                 float size) {
  const image::Font& font = image::Font::dejaVuSans();
  int widest = 0;
  for (const std::string& line : lines) {
    widest = std::max(widest, image::measureText(font, line, size).advance);
  }
  const int room = box.x1 - box.x0 - kCaptionSpare;
  if (widest > room && room > 0) size *= static_cast<float>(room) / static_cast<float>(widest);
  const image::TextMetrics blank = image::measureText(font, "", size);
  const int height = static_cast<int>(lines.size()) * blank.line_height;
  int baseline = box.y0 + (box.y1 - box.y0 - height) / 2 +
                 (blank.line_height - blank.ascent - blank.descent) / 2 + blank.ascent;
  for (const std::string& line : lines) {
    const int x = box.x0 + (box.x1 - box.x0 - image::measureText(font, line, size).advance) / 2;
    image::drawText(image, font, line, {x, baseline}, size, kSheetText);
    baseline += blank.line_height;
  }
}

/// Copies `tile` (RGB, the layout's tile size) into its place on the sheet.
void placeTile(image::Image& sheet, const image::PixelBox& box, const image::Image& tile) {
  DQANIM_ASSERT(tile.channels == sheet.channels && tile.width == box.x1 - box.x0 &&
                    tile.height == box.y1 - box.y0,
                "dqanim::preview::renderContactSheet(): a tile is not of the tile size");
  const std::size_t row_bytes = static_cast<std::size_t>(tile.width) * tile.channels;
  for (int y = 0; y < tile.height; ++y) {
    std::memcpy(sheet.pixel(box.x0, box.y0 + y), tile.pixel(0, y), row_bytes);
  }
}

image::Image blankSheet(const SheetLayout& layout) {
  image::Image sheet(layout.width, layout.height, 3);
  for (std::size_t i = 0; i < sheet.pixels.size(); i += 3) {
    sheet.pixels[i] = kSheetBackground.r;
    sheet.pixels[i + 1] = kSheetBackground.g;
    sheet.pixels[i + 2] = kSheetBackground.b;
  }
  return sheet;
}

}  // namespace

std::vector<int> sheetFrames(int frame_count, int tiles) {
  DQANIM_ASSERT(tiles >= 1 && tiles <= frame_count,
                "dqanim::preview::sheetFrames(): the tiles must be 1 to the frame count");
  std::vector<int> frames;
  if (tiles == 1) return {0};
  // round(k·(N − 1)/(n − 1)) in integers: ⌊(2k(N − 1) + (n − 1)) / (2(n − 1))⌋.
  const std::int64_t span = frame_count - 1, steps = tiles - 1;
  for (std::int64_t k = 0; k < tiles; ++k) {
    frames.push_back(static_cast<int>((2 * k * span + steps) / (2 * steps)));
  }
  return frames;
}

TileSize defaultSheetTile(SheetGrid grid, int width, int height) {
  const int widest = (kSheetDefaultMaxWidth - (grid.columns + 1) * kSheetGap) / grid.columns;
  if (width <= widest) return {width, height};
  const int w = std::max(widest, 1);
  const int h = static_cast<int>(std::lround(static_cast<double>(height) * w / width));
  return {w, std::max(h, 1)};
}

float captionSize(int tile_height) {
  return std::clamp(static_cast<float>(tile_height) / 24.0f, 10.0f, 18.0f);
}

SheetLayout planSheet(SheetGrid grid, TileSize tile, bool title, int caption_lines) {
  SheetLayout layout;
  layout.grid = grid;
  layout.tile = tile;
  layout.caption_size = captionSize(tile.height);
  layout.caption_height = caption_lines * static_cast<int>(std::lround(1.7 * layout.caption_size));
  if (title) {
    layout.title_size = 1.4f * layout.caption_size;
    layout.title_height = static_cast<int>(std::lround(1.8 * layout.title_size));
  }
  layout.width = grid.columns * tile.width + (grid.columns + 1) * kSheetGap;
  layout.height = layout.title_height + grid.rows * (tile.height + layout.caption_height) +
                  (grid.rows + 1) * kSheetGap;
  return layout;
}

image::PixelBox SheetLayout::tileBox(int k) const {
  const int column = k % grid.columns, row = k / grid.columns;
  const int x0 = kSheetGap + column * (tile.width + kSheetGap);
  const int y0 = title_height + kSheetGap + row * (tile.height + caption_height + kSheetGap);
  return {x0, y0, x0 + tile.width, y0 + tile.height};
}

image::PixelBox SheetLayout::captionBox(int k) const {
  const image::PixelBox t = tileBox(k);
  return {t.x0, t.y1, t.x1, t.y1 + caption_height};
}

Result<void> checkSheet(const SheetLayout& layout, int frame_count, const policy::Policy& policy) {
  const int tiles = layout.grid.tiles();
  if (tiles > frame_count) {
    return Error{countText(static_cast<std::uint64_t>(tiles), "tile") + ", but the scene has " +
                     countText(static_cast<std::uint64_t>(frame_count), "frame"),
                 ErrorKind::kBadInput};
  }
  const std::uint64_t pixels = static_cast<std::uint64_t>(layout.width) * layout.height;
  const std::string what =
      "the sheet, " + std::to_string(layout.width) + "×" + std::to_string(layout.height) + ",";
  for (const policy::Limit limit : {policy::Limit::kImagePixels, policy::Limit::kPngPixels}) {
    if (auto ok = policy.check(limit, pixels, what); !ok) return ok;
  }
  return {};
}

std::vector<std::string> sheetCaption(const scene::Scene& scene, int frame) {
  const int decimals = labelTimeDecimals(scene.time, scene.output.frames);
  return {"frame " + std::to_string(frame),
          "t = " + formatFixed(scene::frameTime(scene, frame), decimals) + " s"};
}

Result<SheetPlan> planContactSheet(const scene::Scene& scene, SheetGrid grid,
                                   const policy::Policy& policy) {
  SheetPlan plan;
  plan.title = scene.label ? scene.label->text : std::string();
  const TileSize tile{scene.output.width, scene.output.height};
  if (grid.tiles() > scene.output.frames) {
    return checkSheet(planSheet(grid, tile, false), scene.output.frames, policy).error();
  }
  plan.frames = sheetFrames(scene.output.frames, grid.tiles());
  int widest = 0;
  for (const int frame : plan.frames) {
    plan.captions.push_back(sheetCaption(scene, frame));
    widest =
        std::max(widest, image::measureText(image::Font::dejaVuSans(), joined(plan.captions.back()),
                                            captionSize(tile.height))
                             .advance);
  }
  const bool one_line = widest <= tile.width - kCaptionSpare;
  if (one_line) {
    for (std::vector<std::string>& caption : plan.captions) caption = {joined(caption)};
  }
  plan.layout = planSheet(grid, tile, !plan.title.empty(), one_line ? 1 : 2);
  if (auto ok = checkSheet(plan.layout, scene.output.frames, policy); !ok) return ok.error();
  return plan;
}

Result<image::Image> renderContactSheet(scene::Scene scene, scene::SceneMotion motion,
                                        SheetGrid grid, const ContactSheetOptions& options) {
  auto plan = planContactSheet(scene, grid, options.policy);
  if (!plan) return plan.error();
  RenderJobOptions job_options;
  job_options.write = false;
  job_options.frame_list = plan->frames;
  job_options.jobs = options.jobs;
  job_options.backend = options.backend;
  job_options.mesh_import = options.mesh_import;
  job_options.policy = options.policy;
  job_options.meshes = options.meshes;
  scene.label.reset();  // the captions say it under each tile
  auto job = RenderJob::create(std::move(scene), std::move(motion), std::move(job_options));
  if (!job) return job.error();

  const SheetLayout& layout = plan->layout;
  image::Image sheet = blankSheet(layout);
  int k = 0;
  RenderJobCallbacks callbacks;
  callbacks.frame_sink = [&](const image::Image& tile) {
    placeTile(sheet, layout.tileBox(k), tile);
    drawCentred(sheet, plan->captions[static_cast<std::size_t>(k)], layout.captionBox(k),
                layout.caption_size);
    ++k;
    return Result<void>();
  };
  if (auto stats = job->run(callbacks); !stats) return stats.error();
  if (!plan->title.empty()) {
    drawCentred(sheet, {plan->title},
                {0, kSheetGap / 2, layout.width, layout.title_height + kSheetGap / 2},
                layout.title_size);
  }
  return sheet;
}

}  // namespace dqanim::preview
