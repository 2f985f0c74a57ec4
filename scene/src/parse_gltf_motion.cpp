// A "gltf" motion: one node's animation, read from the glTF file while the scene is parsed so that
// every problem of the file is reported with the scene's location (docs/gltf.md).
#include "dqanim/scene/gltf_animation.hpp"
#include "parser.hpp"

namespace dqanim::scene::parsing {

namespace {

/// How far the node's accumulated uniform scale may be from 1 before the parser warns that the
/// drawn mesh does not carry it: a few float ulps of an exporter's "1".
constexpr double kUnitScaleTolerance = 1e-6;

}  // namespace

GltfSpec Parser::parseGltfMotion(const Fields& fields) {
  GltfSpec spec;
  const Node file = fields.require("file");
  spec.file = inputFile(file, "glTF file", /*nonempty=*/true);
  const std::string given = sanitizeForMessage(file->get_ref<const std::string&>());

  GltfAnimationSelector animation = std::size_t{0};
  if (const auto n = fields.get("animation")) {
    if ((*n)->is_string()) {
      animation = nonEmptyString(*n);
    } else {
      if (!(*n)->is_number()) failGot(*n, "an animation index (0, 1, …) or name");
      animation = static_cast<std::size_t>(integer(*n, 0, std::numeric_limits<int>::max()));
    }
  }
  std::string node;
  if (const auto n = fields.get("node")) node = nonEmptyString(*n);
  if (const auto n = fields.get("up")) spec.y_up = choice(*n, {"z", "y"}) == 1;
  if (const auto n = fields.get("resample")) {
    KeyframeTrackOptions options;
    options.interpolation = interpolationName(*n);
    spec.resample = options;
  }

  std::vector<std::string> warnings;
  Result<GltfNodeAnimation> read = readGltfNodeAnimation(
      spec.file, animation, node, policy_.get(policy::Limit::kMeshFileBytes), warnings);
  if (!read) fail(fields.node().pointer, given + ": " + read.error().message);
  for (const std::string& warning : warnings) warn(file.pointer, given + ": " + warning);
  // The pose is rigid; a scaled node's mesh is drawn at the body mesh's own "scale".
  const std::vector<double> times = read->keyTimes();
  for (const double t : times.empty() ? std::vector<double>{0.0} : times) {
    const double scale = read->worldAt(t).scale;
    if (std::abs(scale - 1) > kUnitScaleTolerance) {
      warn(fields.node().pointer,
           given + ": the node's accumulated scale is " + formatShortest(scale) +
               " at t = " + formatShortest(t) +
               "; a pose is rigid, so the body's mesh is drawn at its own \"scale\"");
      break;
    }
  }
  spec.animation = std::make_shared<const GltfNodeAnimation>(std::move(read).value());
  return spec;
}

}  // namespace dqanim::scene::parsing
