#include "parser.hpp"

namespace dqanim::scene::parsing {

LabelSettings Parser::parseLabel(const Node& node) const {
  const Fields fields(*this, node, SceneObject::kLabel);
  LabelSettings label;
  if (const auto n = fields.get("text")) label.text = labelText(*n);
  if (const auto n = fields.get("time")) label.time = boolean(*n);
  if (const auto n = fields.get("frame")) label.frame = boolean(*n);
  if (const auto n = fields.get("corner")) {
    label.corner = static_cast<LabelCorner>(
        choice(*n, {"top_left", "top_right", "bottom_left", "bottom_right"}));
  }
  if (const auto n = fields.get("size_px")) {
    if (!(*n)->is_number() ||
        !((*n)->get<double>() >= kMinLabelSize && (*n)->get<double>() <= kMaxLabelSize)) {
      failGot(*n, "a number of pixels in [" + formatShortest(kMinLabelSize) + ", " +
                      formatShortest(kMaxLabelSize) + "]");
    }
    label.size_px = (*n)->get<double>();
  }
  if (const auto n = fields.get("color")) label.color = color(*n);
  if (label.text.empty() && !label.time && !label.frame) {
    fail(node.pointer, "the label shows nothing: give it a 'text', or set 'time' or 'frame'");
  }
  return label;
}

// A title: one line of at most kMaxLabelTextBytes, no control characters (a line break would
// have to be laid out; a tab has no glyph).
std::string Parser::labelText(const Node& node) const {
  const std::string expected =
      "a string of at most " + std::to_string(kMaxLabelTextBytes) + " bytes";
  if (!node->is_string()) failGot(node, expected);
  const std::string& text = node->get_ref<const std::string&>();
  if (text.size() > kMaxLabelTextBytes) {
    fail(node.pointer,
         "expected " + expected + ", got one of " + std::to_string(text.size()) + " bytes");
  }
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
      failGot(node, "one line of text without control characters");
    }
  }
  return text;
}

}  // namespace dqanim::scene::parsing
