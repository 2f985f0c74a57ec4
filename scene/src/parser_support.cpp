#include "parser.hpp"

namespace dqanim::scene::parsing {

// ---------------------------------------------------------------------------------------------
// Describing values in messages.

// A string value in double quotes, escaped and cut by the one function for names from files.
std::string quoteString(const std::string& s) { return quotedName(s, '"'); }

// What a value is, for "got …": the value itself when short, else its kind.
std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return v.dump();
    case json::value_t::number_float:
      return formatShortest(v.get<double>());
    case json::value_t::string:
      return quoteString(v.get_ref<const std::string&>());
    case json::value_t::array: {
      constexpr std::size_t kMaxShown = 9;
      bool scalars = v.size() <= kMaxShown;
      for (const json& e : v) scalars = scalars && !e.is_structured();
      if (scalars) {
        std::string out = "[";
        for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + describe(v[i]);
        out += "]";
        if (out.size() <= 120) return out;
      }
      if (v.empty()) return "an empty array";
      return "an array of " + std::to_string(v.size()) + (v.size() == 1 ? " element" : " elements");
    }
    case json::value_t::object:
      return v.empty() ? "an empty object" : "an object";
    default:
      return "binary data";
  }
}

std::string describe(const Vec3& v) {
  // Appended piece by piece: GCC 12's -Wrestrict misfires on "[" + std::string + … once inlined.
  std::string out(1, '[');
  for (int i = 0; i < 3; ++i) {
    if (i > 0) out += ", ";
    out += formatShortest(v[i]);
  }
  out += ']';
  return out;
}

// A key or a body name in single quotes, cut like a quoted value.
std::string quoteKey(std::string_view key) { return quotedName(key, '\''); }

std::string joinQuoted(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + json(words[i]).dump();
  }
  return out;
}

// Every body's index by its name (names are unique once parsed).
std::map<std::string, std::size_t> bodyIndices(const Scene& scene) {
  std::map<std::string, std::size_t> index_of;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) index_of.emplace(scene.bodies[i].name, i);
  return index_of;
}

Fields::Fields(const Parser& parser, Node node, SceneObject object)
    : parser_(parser), node_(std::move(node)) {
  parser_.requireObject(node_);
  const std::vector<std::string>& allowed = sceneKeys(object);
  for (const auto& [key, value] : node_->items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string message = "unknown key " + quoteKey(key);
    if (const auto match = closestMatch(key, allowed)) {
      message += " — did you mean " + quoteKey(*match) + "?";
    } else {
      message += " (expected one of: ";
      for (std::size_t i = 0; i < allowed.size(); ++i) message += (i ? ", " : "") + allowed[i];
      message += ")";
    }
    parser_.fail(node_.pointer + "/" + escapeJsonPointerToken(key), message);
  }
}

Node Fields::require(std::string_view key) const {
  if (!has(key)) parser_.fail(node_.pointer, "missing required key " + quoteKey(key));
  return node_.child(key);
}

}  // namespace dqanim::scene::parsing
