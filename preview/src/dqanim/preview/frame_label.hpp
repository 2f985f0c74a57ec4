#pragma once
/// \file
/// A scene's `label` laid out on its frames: what the lines say and where they go
/// (docs/scene-format.md, "label"). The pixels are drawn by image/text.hpp after the renderer's
/// read-back, so a label never changes the rendered scene around it.
///
/// Lines: the title (when the label has a `text`), then one line of the parts that are on, joined
/// by " · " — "t = 1.25 s" (`time`) and "frame 12 of 120" (`frame`, the number of the frame's file,
/// counted from 0, and the scene's frame count). A strobe still says "t = 0.00 to 6.28 s" and
/// "7 poses" instead.
///
/// Placement, in pixels of the image, with s = fontSize(height) (size_px at 480 high, scaled with
/// the image: linearly above, like the renderer's `_px` widths, with the square root below): the
/// lines sit on a plate of the scene's background
/// colour at kLabelPlateOpacity (so that the text stays readable where a body or a trail passes
/// under it), with a padding of round(0.35 s) around the lines; the plate keeps a margin of
/// round(0.6 s) from the two image edges of its corner. Lines are left-aligned in the left corners
/// and right-aligned in the right ones; consecutive baselines are the font's line height apart.

#include <string>
#include <vector>

#include "dqanim/image/image.hpp"
#include "dqanim/image/text.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::preview {

/// The opacity of the plate behind a label's lines.
inline constexpr float kLabelPlateOpacity = 0.7f;

/// The label of one scene's frames. Keeps copies of what it needs (the label, the time range, the
/// frame count, the background), so it may outlive the scene and be used from several threads.
class FrameLabel {
 public:
  /// Precondition: scene.label is set.
  explicit FrameLabel(const scene::Scene& scene);

  /// The lines of frame i's label (see the file comment). Precondition: 0 ≤ i < frame count.
  std::vector<std::string> frameLines(int frame) const;
  /// The lines of a strobe still with `count` poses.
  std::vector<std::string> strobeLines(int count) const;

  /// Where `lines` go in an image of width × height: the plate (the lines lie within it).
  image::PixelBox plate(const std::vector<std::string>& lines, int width, int height) const;
  /// Draws `lines` into `image` (the plate, then the text); returns the plate, the only pixels
  /// touched (clipped to the image). Precondition: image.channels is 3 or 4.
  image::PixelBox draw(image::Image& image, const std::vector<std::string>& lines) const;

  /// The font size in pixels in an image `height` pixels high: size_px · h / 480 for h ≥ 480,
  /// size_px · √(h / 480) below (a linear scale made the default 16 px an unreadable 8 px at
  /// 320×240 and 4 px at 160×120; the square root gives 11.3 and 8).
  float fontSize(int height) const;
  /// The text colour: the label's, else dark grey on a light background and near white on a
  /// dark one (by the background's luminance, 0.2126 r + 0.7152 g + 0.0722 b against 0.5).
  image::Rgb8 textColor() const;
  const scene::LabelSettings& settings() const { return label_; }

 private:
  std::string timeText(double t) const;

  scene::LabelSettings label_;
  scene::TimeRange time_;
  int frames_ = 1;
  scene::Rgb background_;
  int decimals_ = 2;
};

/// The decimals a label writes times with: the fewest, from 1 to 6, whose unit 10^−d is at most
/// the time between frames (end − start)/(N − 1), so that consecutive frames show different
/// times; 2 when every frame is at one instant.
int labelTimeDecimals(const scene::TimeRange& time, int frame_count);

/// The colour `c` ∈ [0, 1]³ as 8-bit sRGB (each channel rounded).
image::Rgb8 toRgb8(const scene::Rgb& c);

}  // namespace dqanim::preview
