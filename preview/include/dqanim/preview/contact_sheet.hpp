#pragma once
/// \file
/// A contact sheet: C × R frames of a scene in one image, in time order (left to right, then top
/// to bottom), each with its frame number and time written under it. What `dqanim strobe --sheet
/// CxR` writes. The tiles are rendered by a RenderJob (render_job.hpp) with a frame list, so they
/// are the bytes `dqanim render` gives for those frames at the tile size (without the scene's
/// label: the captions say what it would).
///
///   auto plan = planContactSheet(scene, {4, 3});       // to check before GL starts
///   auto sheet = renderContactSheet(scene, motion, {4, 3});
///
/// Which frames: tile k of n = C·R shows frame round(k·(N − 1)/(n − 1)) of the scene's N frames
/// (sheetFrames()), so the first tile is frame 0 and the last frame N − 1; n ≤ N, which makes the
/// frames distinct.
///
/// Layout (SheetLayout), in pixels, for tiles of w × h (the scene's output size when rendered):
/// a gap of kSheetGap around and between the cells; each cell is the tile with a caption band
/// under it, "frame 12 · t = 0.63 s" centred in it (on two lines, "frame 12" over "t = 0.63 s",
/// when the widest caption is wider than a tile; made smaller when even a line is); when the
/// scene's label has a title, a title band across the top. The sheet is therefore
///   width  = C·w + (C + 1)·gap,
///   height = R·(h + caption) + (R + 1)·gap (+ title band),
/// on a light grey (kSheetBackground), the text in dark grey.

#include <memory>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/image/image.hpp"
#include "dqanim/image/text.hpp"
#include "dqanim/policy/policy.hpp"
#include "dqanim/preview/scene_meshes.hpp"
#include "dqanim/renderer/gl_backend.hpp"
#include "dqanim/renderer/mesh_loader.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_motion.hpp"

namespace dqanim::preview {

/// The pixels around and between the cells of a sheet.
inline constexpr int kSheetGap = 6;
/// The widest a sheet gets with the default tile size (defaultSheetTile()).
inline constexpr int kSheetDefaultMaxWidth = 1920;
/// The sheet's background and the colour of its text.
inline constexpr image::Rgb8 kSheetBackground{224, 224, 224};
inline constexpr image::Rgb8 kSheetText{28, 28, 32};

/// Columns and rows of a sheet.
struct SheetGrid {
  int columns = 1;
  int rows = 1;
  int tiles() const { return columns * rows; }
};

/// The frames of the tiles, in order: round(k·(N − 1)/(n − 1)) for k = 0 … n − 1 (0 alone for
/// n = 1), with N = frame_count and n = tiles. Precondition: 1 ≤ tiles ≤ frame_count.
std::vector<int> sheetFrames(int frame_count, int tiles);

/// The default tile size for a scene of width × height: the scene's size, made smaller (keeping
/// its aspect, each side at least 1) when the sheet would otherwise be wider than
/// kSheetDefaultMaxWidth. A 4 × 3 sheet of a 640 × 480 scene has tiles of 472 × 354 (a sheet of
/// 1918 × 1198).
struct TileSize {
  int width = 0;
  int height = 0;
};
TileSize defaultSheetTile(SheetGrid grid, int width, int height);

/// Where everything goes on a sheet (see the file comment).
struct SheetLayout {
  SheetGrid grid;
  TileSize tile;
  int caption_height = 0;  ///< the band under each tile
  float caption_size = 0;  ///< its font size in pixels
  int title_height = 0;    ///< the band across the top; 0 without a title
  float title_size = 0;
  int width = 0;
  int height = 0;
  /// The pixels of tile k (0 … n − 1, left to right, then top to bottom).
  image::PixelBox tileBox(int k) const;
  /// The caption band under tile k.
  image::PixelBox captionBox(int k) const;
};

/// The caption font size for tiles `tile_height` pixels high: tile_height / 24, from 10 to 18
/// pixels; the band is round(1.7 × that) high a line.
float captionSize(int tile_height);
/// The layout of `grid` with tiles of `tile`, captions of `caption_lines` lines (1 or 2), and a
/// title band when `title` is true.
SheetLayout planSheet(SheetGrid grid, TileSize tile, bool title, int caption_lines = 1);

/// Whether a sheet may be made: its tiles no more than the scene's frames, its pixels within the
/// policy's `image_pixels` and `png_pixels` (the sheet is one image, written as one PNG). Errors
/// (kBadInput) for a caller to prefix with the option: "12 tiles, but the scene has 10 frames";
/// "the sheet, 9702×7254, is 70378308 pixels, above the limit … (png_pixels) …".
Result<void> checkSheet(const SheetLayout& layout, int frame_count, const policy::Policy& policy);

/// The caption under a tile showing frame i, as its two parts: "frame 12" and "t = 0.63 s" (the
/// time with the decimals of a frame label, labelTimeDecimals()); on one line they are joined by
/// " · ". Precondition: 0 ≤ frame < the scene's frames.
std::vector<std::string> sheetCaption(const scene::Scene& scene, int frame);

/// Everything about the sheet of `scene` (tiles at its output size) but the pixels: the frames,
/// the captions (one or two lines each, as the layout has), the title (the label's text) and the
/// layout. Errors: checkSheet()'s.
struct SheetPlan {
  std::vector<int> frames;
  std::vector<std::vector<std::string>> captions;
  std::string title;
  SheetLayout layout;
};
Result<SheetPlan> planContactSheet(const scene::Scene& scene, SheetGrid grid,
                                   const policy::Policy& policy = {});

struct ContactSheetOptions {
  renderer::GlBackend backend = renderer::GlBackend::kAuto;
  int jobs = 0;  ///< renderers, as RenderJobOptions::jobs
  renderer::MeshImportOptions mesh_import;
  policy::Policy policy;
  /// The bodies' meshes built already (RenderJobOptions::meshes); empty: built with mesh_import.
  std::shared_ptr<const SceneMeshes> meshes;
};

/// The contact sheet of `scene` moving by `motion`, tiles at the scene's output size and samples
/// (set them to the tile size first, e.g. to defaultSheetTile()). The sheet's title is the
/// label's text; the tiles have no label. Errors: planContactSheet()'s, RenderJob::create()'s
/// and run()'s. Precondition: motion is SceneMotion::build(scene).
Result<image::Image> renderContactSheet(scene::Scene scene, scene::SceneMotion motion,
                                        SheetGrid grid, const ContactSheetOptions& options = {});

}  // namespace dqanim::preview
