// A scene's label: its lines and their place on a frame (see frame_label.hpp).
#include "dqanim/preview/frame_label.hpp"

#include <algorithm>
#include <cmath>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/number_format.hpp"

namespace dqanim::preview {

namespace {

/// The parts of the second line, joined by " · " (U+00B7, the middle dot).
std::string joinParts(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& part : parts) {
    if (!out.empty()) out += " \u00B7 ";
    out += part;
  }
  return out;
}

/// The title line (when there is one) and the line of `parts` (when any).
std::vector<std::string> labelLines(const std::string& title,
                                    const std::vector<std::string>& parts) {
  std::vector<std::string> lines;
  if (!title.empty()) lines.push_back(title);
  if (!parts.empty()) lines.push_back(joinParts(parts));
  return lines;
}

int scaledPixels(double factor, float size) {
  return static_cast<int>(std::lround(factor * static_cast<double>(size)));
}

}  // namespace

int labelTimeDecimals(const scene::TimeRange& time, int frame_count) {
  const double step = frame_count > 1 ? (time.end - time.start) / (frame_count - 1) : 0.0;
  if (!(step > 0)) return 2;
  int decimals = 1;
  // The first unit 10^-d not above the step; exact powers of ten are compared as decimals
  // (0.1 as a double is slightly above one tenth).
  while (decimals < 6 && std::pow(10.0, -decimals) > step * (1 + 1e-9)) ++decimals;
  return decimals;
}

image::Rgb8 toRgb8(const scene::Rgb& c) {
  const auto channel = [](double v) {
    return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(v, 0.0, 1.0)));
  };
  return {channel(c[0]), channel(c[1]), channel(c[2])};
}

FrameLabel::FrameLabel(const scene::Scene& scene)
    : label_(scene.label.value_or(scene::LabelSettings{})),
      time_(scene.time),
      frames_(scene.output.frames),
      background_(scene.output.background),
      decimals_(labelTimeDecimals(scene.time, scene.output.frames)) {
  DQANIM_ASSERT(scene.label.has_value(),
                "dqanim::preview::FrameLabel::FrameLabel(): the scene has no label");
}

std::string FrameLabel::timeText(double t) const { return formatFixed(t, decimals_); }

std::vector<std::string> FrameLabel::frameLines(int frame) const {
  DQANIM_ASSERT(frame >= 0 && frame < frames_,
                "dqanim::preview::FrameLabel::frameLines(): no such frame");
  std::vector<std::string> parts;
  if (label_.time) {
    // scene::frameTime() of a scene with this label's time range and frame count.
    scene::Scene timing;
    timing.time = time_;
    timing.output.frames = frames_;
    parts.push_back("t = " + timeText(scene::frameTime(timing, frame)) + " s");
  }
  if (label_.frame) {
    parts.push_back("frame " + std::to_string(frame) + " of " + std::to_string(frames_));
  }
  return labelLines(label_.text, parts);
}

std::vector<std::string> FrameLabel::strobeLines(int count) const {
  std::vector<std::string> parts;
  if (label_.time) {
    parts.push_back("t = " + timeText(time_.start) + " to " + timeText(time_.end) + " s");
  }
  if (label_.frame) parts.push_back(countText(static_cast<std::uint64_t>(count), "pose"));
  return labelLines(label_.text, parts);
}

float FrameLabel::fontSize(int height) const {
  // Linear in the height above 480, like the renderer's widths; below, with its square root, so
  // that a preview stays readable: the default 16 px was 8 px at 320×240, now 11.3.
  const double scale = height / 480.0;
  return static_cast<float>(label_.size_px * (scale >= 1 ? scale : std::sqrt(scale)));
}

image::Rgb8 FrameLabel::textColor() const {
  if (label_.color) return toRgb8(*label_.color);
  const double luminance =
      0.2126 * background_[0] + 0.7152 * background_[1] + 0.0722 * background_[2];
  return luminance > 0.5 ? image::Rgb8{28, 28, 32} : image::Rgb8{240, 240, 240};
}

image::PixelBox FrameLabel::plate(const std::vector<std::string>& lines, int width,
                                  int height) const {
  const image::Font& font = image::Font::dejaVuSans();
  const float size = fontSize(height);
  int text_width = 0, line_height = 0;
  for (const std::string& line : lines) {
    const image::TextMetrics m = image::measureText(font, line, size);
    text_width = std::max(text_width, m.advance);
    line_height = m.line_height;
  }
  const int padding = scaledPixels(0.35, size), margin = scaledPixels(0.6, size);
  const int w = text_width + 2 * padding;
  const int h = static_cast<int>(lines.size()) * line_height + 2 * padding;
  const bool right = label_.corner == scene::LabelCorner::kTopRight ||
                     label_.corner == scene::LabelCorner::kBottomRight;
  const bool bottom = label_.corner == scene::LabelCorner::kBottomLeft ||
                      label_.corner == scene::LabelCorner::kBottomRight;
  const int x0 = right ? width - margin - w : margin;
  const int y0 = bottom ? height - margin - h : margin;
  return image::PixelBox{x0, y0, x0 + w, y0 + h};
}

image::PixelBox FrameLabel::draw(image::Image& image, const std::vector<std::string>& lines) const {
  if (lines.empty()) return {};
  const image::Font& font = image::Font::dejaVuSans();
  const float size = fontSize(image.height);
  const image::PixelBox box = plate(lines, image.width, image.height);
  image::blendBox(image, box, toRgb8(background_), kLabelPlateOpacity);
  const int padding = scaledPixels(0.35, size);
  const bool right = label_.corner == scene::LabelCorner::kTopRight ||
                     label_.corner == scene::LabelCorner::kBottomRight;
  int baseline = box.y0 + padding + image::measureText(font, "", size).ascent;
  for (const std::string& line : lines) {
    const image::TextMetrics m = image::measureText(font, line, size);
    const int x = right ? box.x1 - padding - m.advance : box.x0 + padding;
    image::drawText(image, font, line, {x, baseline}, size, textColor());
    baseline += m.line_height;
  }
  return image::PixelBox{std::max(box.x0, 0), std::max(box.y0, 0), std::min(box.x1, image.width),
                         std::min(box.y1, image.height)};
}

}  // namespace dqanim::preview
