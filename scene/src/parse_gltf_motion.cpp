// A "gltf" motion: one node's animation, read from the glTF file while the scene is parsed so that
// every problem of the file is reported with the scene's location (docs/gltf.md).
#include <tiny_gltf.h>

#include "dqanim/scene/gltf_animation.hpp"
#include "gltf_model.hpp"
#include "parser.hpp"

namespace dqanim::scene::parsing {

namespace {

/// How far the node's accumulated uniform scale may be from 1 before the parser warns that the
/// drawn mesh does not carry it: a few float ulps of an exporter's "1".
constexpr double kUnitScaleTolerance = 1e-6;

}  // namespace

Result<std::shared_ptr<const tinygltf::Model>> Parser::readGltfModel(
    const std::filesystem::path& path) {
  const std::optional<FileIdentity> identity = fileIdentity(path);
  if (identity) {
    if (auto kept = gltf_models_.find(*identity)) return kept;
  }
  auto model = detail::loadGltfModel(path, policy_);
  if (!model) return model.error();
  std::uint64_t bytes = 0;  // what the budget counted: the buffers (the JSON is gone)
  for (const tinygltf::Buffer& buffer : model->buffers) bytes += buffer.data.size();
  auto shared = std::make_shared<const tinygltf::Model>(std::move(*model));
  if (!identity) return shared;
  return gltf_models_.keep(*identity, std::move(shared), bytes);
}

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

  // One node's animation of one file, read once per scene: bodies naming it again share it (its
  // warnings were given for the first).
  const std::optional<FileIdentity> identity = fileIdentity(spec.file);
  const auto* index = std::get_if<std::size_t>(&animation);
  const std::pair<FileIdentity, std::string> key{
      identity.value_or(FileIdentity{}),
      (index ? "#" + std::to_string(*index) : "=" + std::get<std::string>(animation)) + '\0' +
          node};
  if (auto kept = identity ? gltf_animations_.find(key) : nullptr) {
    spec.animation = std::move(kept);
    if (spec.resample) {
      checkSplineKeys(fields.node().pointer, *spec.resample, spec.animation->keyTimes().size());
    }
    return spec;
  }
  std::vector<std::string> warnings;
  auto model = readGltfModel(spec.file);
  if (!model) fail(fields.node().pointer, given + ": " + model.error().message);
  Result<GltfNodeAnimation> read = detail::gltfNodeAnimation(**model, animation, node, warnings);
  if (!read) fail(fields.node().pointer, given + ": " + read.error().message);
  for (const std::string& warning : warnings) warn(file.pointer, given + ": " + warning);
  // The pose is rigid; a scaled node's mesh is drawn at the body mesh's own "scale".
  const std::vector<double> times = read->keyTimes();
  // Resampled, the keys are the chain's key times, as many as the file has keys.
  if (spec.resample) checkSplineKeys(fields.node().pointer, *spec.resample, times.size());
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
  if (identity) gltf_animations_.keep(key, spec.animation, 0);
  return spec;
}

}  // namespace dqanim::scene::parsing
