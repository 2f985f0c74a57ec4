// Reading one node's animation from a glTF 2.0 file with tinygltf (gltf_animation.hpp).
//
// tinygltf parses the JSON, the GLB container and the buffers (embedded base64, side .bin or the
// GLB's BIN chunk); everything the animation needs is then checked here, so that a broken file is
// an error naming what is wrong rather than a read outside a buffer. Images are never decoded.
#include <tiny_gltf.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

#include "dqanim/common/message_text.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/common/regular_file.hpp"
#include "dqanim/common/suggest.hpp"
#include "dqanim/kinematics/homogeneous_matrix.hpp"
#include "dqanim/scene/gltf_animation.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "gltf_accessor_view.hpp"
#include "gltf_files.hpp"
#include "gltf_model.hpp"

namespace dqanim::scene {

namespace {

std::string quotedList(const std::vector<std::string>& names) {
  constexpr std::size_t kListed = 20;
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < kListed; ++i) {
    out += (i ? ", " : "") + quotedName(names[i]);
  }
  return out + (names.size() > kListed ? ", …" : "");
}

/// " — did you mean \"X\"?" for a near miss among `names`, else "".
std::string didYouMean(const std::string& name, const std::vector<std::string>& names) {
  const auto match = closestMatch(name, names);
  return match ? " — did you mean " + quotedName(*match) + "?" : "";
}

std::string nodeLabel(const tinygltf::Model& model, int index) {
  const std::string& name = model.nodes[static_cast<std::size_t>(index)].name;
  return "node " + std::to_string(index) + (name.empty() ? "" : " " + quotedName(name));
}

/// " (the file has N nodes)", for a node index that does not exist.
std::string nodeCount(const tinygltf::Model& model) {
  const std::size_t n = model.nodes.size();
  return " (the file has " + std::to_string(n) + (n == 1 ? " node)" : " nodes)");
}

/// Every channel of the animation targets a node of the file (or none: glTF lets an extension
/// name the target) and has a sampler; before anything indexes the nodes by a channel.
Result<void> checkChannels(const tinygltf::Model& model, const tinygltf::Animation& animation,
                           std::size_t animation_index) {
  for (std::size_t c = 0; c < animation.channels.size(); ++c) {
    const tinygltf::AnimationChannel& channel = animation.channels[c];
    const std::string what =
        "animation " + std::to_string(animation_index) + " channel " + std::to_string(c);
    if (channel.target_node < -1 ||
        (channel.target_node >= 0 &&
         static_cast<std::size_t>(channel.target_node) >= model.nodes.size())) {
      return Error{what + ": node " + std::to_string(channel.target_node) + " does not exist" +
                   nodeCount(model)};
    }
    if (channel.sampler < 0 ||
        static_cast<std::size_t>(channel.sampler) >= animation.samplers.size()) {
      return Error{what + ": sampler " + std::to_string(channel.sampler) + " does not exist"};
    }
  }
  return {};
}

/// "the scale (2, 1, 1) is not uniform" when it is not (kGltfUniformScaleTolerance), else "".
std::string nonUniform(double x, double y, double z) {
  const double most = std::max({std::abs(x), std::abs(y), std::abs(z)});
  if (std::abs(x - y) <= kGltfUniformScaleTolerance * most &&
      std::abs(x - z) <= kGltfUniformScaleTolerance * most) {
    return "";
  }
  return "the scale (" + formatShortest(x) + ", " + formatShortest(y) + ", " + formatShortest(z) +
         ") is not uniform: a rigid body can only carry a uniform scale";
}

/// A node's rest T·R·S: its matrix decomposed, or its translation, rotation and scale.
Result<GltfSimilarity> restTransform(const tinygltf::Model& model, int index) {
  const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
  GltfSimilarity rest;
  const std::string label = nodeLabel(model, index);
  if (node.matrix.size() == 16) {
    // Column-major; M = [s R t; 0 1].
    Eigen::Matrix3d m;
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) m(r, c) = node.matrix[static_cast<std::size_t>(4 * c + r)];
    }
    rest.translation = {node.matrix[12], node.matrix[13], node.matrix[14]};
    const Eigen::Vector3d columns = m.colwise().norm();
    if (const std::string bad = nonUniform(columns[0], columns[1], columns[2]); !bad.empty()) {
      return Error{label + "'s matrix: " + bad};
    }
    rest.scale = columns[0];
    const Eigen::Matrix3d r = m / rest.scale;
    if (!(rest.scale > 0) || !isRotationMatrix(r, 1e-5)) {
      return Error{label + "'s matrix is not a rotation times a uniform scale"};
    }
    rest.rotation = Quaterniond::fromRotationMatrix(r);
    return rest;
  }
  if (node.translation.size() == 3) {
    rest.translation = {node.translation[0], node.translation[1], node.translation[2]};
  }
  if (node.rotation.size() == 4) {
    const Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    // Divided by its largest component first: |q| of [1e300, 0, 0, 1e300] overflows to ∞ (and
    // q / ∞ = 0), while the direction, a quarter turn about x, is a rotation like any other.
    const double most = q.coefficients().cwiseAbs().maxCoeff();
    if (!std::isfinite(most)) return Error{label + "'s rotation is not finite"};
    if (!(most > 0)) return Error{label + "'s rotation is zero"};
    rest.rotation = (q / most).normalized();
  }
  if (node.scale.size() == 3) {
    if (const std::string bad = nonUniform(node.scale[0], node.scale[1], node.scale[2]);
        !bad.empty()) {
      return Error{label + ": " + bad};
    }
    rest.scale = node.scale[0];
  }
  return rest;
}

/// The channel of sampler `sampler_index`, checked (see readGltfNodeAnimation()).
Result<GltfChannel> readChannel(const tinygltf::Model& model, const tinygltf::Animation& animation,
                                int sampler_index, GltfPath path, const std::string& what) {
  if (sampler_index < 0 || static_cast<std::size_t>(sampler_index) >= animation.samplers.size()) {
    return Error{what + ": sampler " + std::to_string(sampler_index) + " does not exist"};
  }
  const tinygltf::AnimationSampler& sampler =
      animation.samplers[static_cast<std::size_t>(sampler_index)];
  GltfChannel channel;
  channel.path = path;
  if (sampler.interpolation == "STEP") {
    channel.interpolation = GltfInterpolation::kStep;
  } else if (sampler.interpolation == "CUBICSPLINE") {
    channel.interpolation = GltfInterpolation::kCubicSpline;
  } else if (sampler.interpolation == "LINEAR" || sampler.interpolation.empty()) {
    channel.interpolation = GltfInterpolation::kLinear;
  } else {
    return Error{what + ": unknown interpolation " + quotedName(sampler.interpolation) +
                 " (expected LINEAR, STEP or CUBICSPLINE)"};
  }
  auto times = detail::readGltfAccessor(model, sampler.input, 1, false, what + "'s key times");
  if (!times) return times.error();
  channel.times = std::move(*times);
  if (channel.times.empty()) return Error{what + ": the sampler has no keys"};
  for (std::size_t k = 1; k < channel.times.size(); ++k) {
    if (!(channel.times[k] > channel.times[k - 1])) {
      return Error{what + ": key " + std::to_string(k) + "'s time " +
                   formatShortest(channel.times[k]) + " is not later than key " +
                   std::to_string(k - 1) + "'s (" + formatShortest(channel.times[k - 1]) +
                   "): key times increase strictly"};
    }
  }
  const bool rotation = path == GltfPath::kRotation;
  auto values = detail::readGltfAccessor(model, sampler.output, channel.components(), rotation,
                                         what + "'s values");
  if (!values) return values.error();
  channel.values = std::move(*values);
  const std::size_t per_key = channel.interpolation == GltfInterpolation::kCubicSpline ? 3 : 1;
  const std::size_t elements =
      channel.values.size() / static_cast<std::size_t>(channel.components());
  if (elements != per_key * channel.times.size()) {
    return Error{what + ": " + std::to_string(channel.times.size()) + " key times need " +
                 std::to_string(per_key * channel.times.size()) + " values" +
                 (per_key == 3 ? " (in-tangent, value, out-tangent per key)" : "") + ", got " +
                 std::to_string(elements)};
  }
  for (std::size_t e = 0; e < elements; ++e) {
    const double* v = channel.values.data() + e * static_cast<std::size_t>(channel.components());
    if (path == GltfPath::kScale) {
      if (const std::string bad = nonUniform(v[0], v[1], v[2]); !bad.empty()) {
        return Error{what + ": element " + std::to_string(e) + ": " + bad};
      }
    }
    const bool is_value = per_key == 1 || e % 3 == 1;
    if (rotation && is_value &&
        !(std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2]) + std::abs(v[3]) > 0)) {
      return Error{what + ": key " + std::to_string(e / per_key) + "'s rotation is zero"};
    }
  }
  return channel;
}

/// The largest |value| channel `c` takes at any time: |x, y, z| of a translation, |s| of a
/// scale. The keys' for STEP and LINEAR; for CUBICSPLINE each segment adds
/// (4/27) Δ (|b_k| + |a_{k+1}|) to the larger of its two values, since the Hermite weights of the
/// values (h00 + h01 = 1) lie in [0, 1] and those of the tangents within ±4/27.
double magnitudeBound(const GltfChannel& c) {
  const auto size = [&](std::size_t e) {
    const double* v = c.values.data() + e * static_cast<std::size_t>(c.components());
    return c.path == GltfPath::kScale ? std::abs(v[0]) : std::hypot(v[0], v[1], v[2]);
  };
  double most = 0;
  if (c.interpolation != GltfInterpolation::kCubicSpline) {
    for (std::size_t e = 0; e < c.times.size(); ++e) most = std::max(most, size(e));
    return most;
  }
  most = size(1);
  for (std::size_t k = 0; k + 1 < c.times.size(); ++k) {
    const double tangents = size(3 * k + 2) + size(3 * k + 3);
    const double delta = c.times[k + 1] - c.times[k];
    most = std::max(most, std::max(size(3 * k + 1), size(3 * k + 4)) + 4.0 / 27 * delta * tangents);
  }
  return most;
}

/// Refuses a node that its chain's translations and scales can carry beyond ±kMaxPoseCoordinate
/// (or to NaN, an infinite scale times a zero translation): |t_world| ≤ Σ_i (Π_{j<i} s_j) |t_i|
/// with each factor at its largest over time. A pose that far is not drawable (the renderer
/// squares coordinates in float) and its camera framing would divide ∞ by ∞.
Result<void> checkWorldRange(const GltfNodeAnimation& animation, const tinygltf::Model& model) {
  double reach = 0, scale = 1;
  for (const GltfChainNode& node : animation.chain) {
    const double t = node.translation
                         ? magnitudeBound(*node.translation)
                         : std::hypot(node.rest.translation[0], node.rest.translation[1],
                                      node.rest.translation[2]);
    reach += scale * t;
    scale *= node.scale ? magnitudeBound(*node.scale) : std::abs(node.rest.scale);
  }
  if (reach <= kMaxPoseCoordinate) return {};
  return Error{nodeLabel(model, animation.chain.back().index) + " can be carried " +
               formatShortest(reach) +
               " from the origin by its chain's translations and scales, beyond the ±" +
               formatShortest(kMaxPoseCoordinate) + " of a pose"};
}

Result<std::size_t> selectAnimation(const tinygltf::Model& model,
                                    const GltfAnimationSelector& selector) {
  if (model.animations.empty()) return Error{"the file has no animations"};
  if (const auto* index = std::get_if<std::size_t>(&selector)) {
    if (*index >= model.animations.size()) {
      return Error{"animation " + std::to_string(*index) + " does not exist: the file has " +
                   std::to_string(model.animations.size()) + " (0 to " +
                   std::to_string(model.animations.size() - 1) + ")"};
    }
    return *index;
  }
  const std::string& name = std::get<std::string>(selector);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < model.animations.size(); ++i) {
    if (model.animations[i].name == name) return i;
    names.push_back(model.animations[i].name);
  }
  return Error{"no animation is named " + quotedName(name) + didYouMean(name, names) +
               " (the file's animations: " + quotedList(names) + ")"};
}

Result<int> selectNode(const tinygltf::Model& model, const tinygltf::Animation& animation,
                       const std::string& name) {
  if (name.empty()) {
    std::vector<int> moved;
    for (const tinygltf::AnimationChannel& c : animation.channels) {
      if (c.target_node >= 0 && std::find(moved.begin(), moved.end(), c.target_node) == moved.end())
        moved.push_back(c.target_node);
    }
    if (moved.size() != 1) {
      return Error{"the animation moves " + std::to_string(moved.size()) +
                   " nodes: name one with \"node\""};
    }
    return moved.front();
  }
  return detail::findGltfNode(model, name);
}

/// The chain root … node by the nodes' children lists; an error for a node with two parents or a
/// cycle.
Result<std::vector<int>> parentChain(const tinygltf::Model& model, int node) {
  std::vector<int> parent(model.nodes.size(), -1);
  for (std::size_t p = 0; p < model.nodes.size(); ++p) {
    for (int c : model.nodes[p].children) {
      if (c < 0 || static_cast<std::size_t>(c) >= model.nodes.size()) {
        return Error{nodeLabel(model, static_cast<int>(p)) + "'s child " + std::to_string(c) +
                     " does not exist" + nodeCount(model)};
      }
      if (parent[static_cast<std::size_t>(c)] >= 0) {
        return Error{nodeLabel(model, c) + " has two parents"};
      }
      parent[static_cast<std::size_t>(c)] = static_cast<int>(p);
    }
  }
  std::vector<int> chain;
  for (int i = node; i >= 0; i = parent[static_cast<std::size_t>(i)]) {
    if (chain.size() > model.nodes.size()) return Error{"the node hierarchy has a cycle"};
    chain.push_back(i);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

}  // namespace

namespace detail {

/// Images are not needed for motions: accepted without decoding.
namespace {
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}
}  // namespace

/// At most the first kListed names, quoted, separated by commas ("…" after them).
/// A normalized integer as a float, glTF 2.0 §3.11 ("Animations"): c / 127, c / 255, c / 32767,
/// c / 65535, the signed ones clamped at −1.
namespace {
double normalizedComponent(const unsigned char* p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return std::max(static_cast<double>(*reinterpret_cast<const std::int8_t*>(p)) / 127.0, -1.0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return static_cast<double>(*p) / 255.0;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, sizeof v);
      return std::max(static_cast<double>(v) / 32767.0, -1.0);
    }
    default: {
      std::uint16_t v;
      std::memcpy(&v, p, sizeof v);
      return static_cast<double>(v) / 65535.0;
    }
  }
}
}  // namespace

/// The numbers of accessor `index`, `components` per element, checked: bounds (the accessor's
/// view), type, component type, finite values. `normalized_ok`: normalized bytes and shorts are
/// accepted too.
Result<std::vector<double>> readGltfAccessor(const tinygltf::Model& model, int index,
                                             int components, bool normalized_ok,
                                             const std::string& what) {
  auto view = gltfAccessorView(model, index, what);
  if (!view) return view.error();
  const std::string name = gltfAccessorName(what, index);
  const int type = components == 1   ? TINYGLTF_TYPE_SCALAR
                   : components == 3 ? TINYGLTF_TYPE_VEC3
                                     : TINYGLTF_TYPE_VEC4;
  if (view->type != type) {
    return Error{name + ": expected " + std::to_string(components) +
                 " components per element (type " + (components == 1 ? "SCALAR" : "VEC") +
                 (components == 1 ? "" : std::to_string(components)) + ")"};
  }
  const int component_type = view->component_type;
  const bool is_float = component_type == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool is_normalized =
      view->normalized && (component_type == TINYGLTF_COMPONENT_TYPE_BYTE ||
                           component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                           component_type == TINYGLTF_COMPONENT_TYPE_SHORT ||
                           component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  if (!is_float && !(normalized_ok && is_normalized)) {
    return Error{name + (normalized_ok ? ": expected float or normalized integer components"
                                       : ": expected float components")};
  }
  std::vector<double> out;
  out.reserve(view->count * static_cast<std::size_t>(components));
  for (std::size_t i = 0; i < view->count; ++i) {
    for (int c = 0; c < components; ++c) {
      const unsigned char* p =
          view->element(i) + static_cast<std::size_t>(c) * view->component_size;
      double v;
      if (is_float) {
        float f;
        std::memcpy(&f, p, sizeof f);
        v = f;
      } else {
        v = normalizedComponent(p, component_type);
      }
      if (!std::isfinite(v)) {
        return Error{name + ": element " + std::to_string(i) + " is not finite"};
      }
      out.push_back(v);
    }
  }
  return out;
}

namespace {
/// Whether the regular file at `path` starts with GLB's magic "glTF" (false when it cannot be
/// read: the read that follows names why).
bool startsWithGlbMagic(const std::filesystem::path& path) {
  Result<RegularFile> file = openRegularFile(path);
  if (!file) return false;
  char magic[4] = {};
  return ::read(file->fd.get(), magic, sizeof magic) == 4 && std::memcmp(magic, "glTF", 4) == 0;
}
}  // namespace

Result<tinygltf::Model> loadGltfModel(const std::filesystem::path& path,
                                      const policy::Policy& policy) {
  // The file's own size first, so that a file above the budget is refused before it is read.
  const std::uint64_t max_bytes = policy.get(policy::Limit::kGltfBytes);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes) {
    return Error{policy::limitExceeded(policy::Limit::kGltfBytes, size, max_bytes, "the file"),
                 ErrorKind::kBadInput};
  }
  // A .gltf file is all JSON: one above gltf_json_bytes is refused before it is read (a 300 MB
  // data: URI is then not read at all); a GLB's JSON chunk is judged once its header is read.
  if (!ec && size > policy.get(policy::Limit::kGltfJsonBytes) && !startsWithGlbMagic(path)) {
    return policy.check(policy::Limit::kGltfJsonBytes, size, "the JSON text (data: URIs included)")
        .error();
  }
  auto bytes = readFileBounded(path, max_bytes, "glTF files");
  if (!bytes) return bytes.error();
  if (bytes->size() > std::numeric_limits<unsigned>::max()) return Error{"the file is too large"};
  const bool glb = bytes->size() >= 4 && bytes->compare(0, 4, "glTF") == 0;
  std::string_view json = *bytes;
  if (glb) {
    // Before tinygltf: its check of the BIN chunk's length is 8 bytes short (gltf_files.hpp).
    auto chunk = glbJsonChunk(*bytes);
    if (!chunk) return chunk.error();
    json = *chunk;
  }
  // The JSON becomes a document and each data: URI a copy and its decoded bytes in tinygltf.
  if (auto ok = policy.check(policy::Limit::kGltfJsonBytes, json.size(),
                             glb ? "the JSON chunk" : "the JSON text (data: URIs included)");
      !ok) {
    return ok.error();
  }
  // Before tinygltf sees the text: its conversion of JSON values recurses (gltf_files.hpp).
  if (auto depth = checkGltfJsonDepth(*bytes); !depth) return depth.error();
  const std::string base = path.parent_path().string();
  GltfFileAccess files(base, policy, bytes->size());
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skipImage, nullptr);
  loader.SetFsCallbacks(files.callbacks());
  tinygltf::Model model;
  std::string err;
  std::string warn;
  const auto length = static_cast<unsigned>(bytes->size());
  const bool ok =
      glb ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                        reinterpret_cast<const unsigned char*>(bytes->data()),
                                        length, base)
          : loader.LoadASCIIFromString(&model, &err, &warn, bytes->data(), length, base);
  // A refused image is only a warning to tinygltf; to dqanim, as to the mesh import, it is the
  // file's error.
  if (files.problem()) return Error{*files.problem(), ErrorKind::kBadInput};
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    return Error{"not a readable glTF 2.0 file: " +
                 (err.empty() ? std::string("unknown error") : sanitizeForMessage(err))};
  }
  return model;
}

Result<int> findGltfNode(const tinygltf::Model& model, const std::string& name) {
  std::vector<int> found;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (model.nodes[i].name == name) found.push_back(static_cast<int>(i));
  }
  if (found.size() > 1) {
    return Error{std::to_string(found.size()) + " nodes are named " + quotedName(name) +
                 ": the node must be named uniquely"};
  }
  if (found.empty()) {
    std::vector<std::string> names;
    for (const tinygltf::Node& n : model.nodes) names.push_back(n.name);
    return Error{"no node is named " + quotedName(name) + didYouMean(name, names) +
                 " (the file's nodes: " + quotedList(names) + ")"};
  }
  return found.front();
}

}  // namespace detail

namespace detail {

Result<GltfNodeAnimation> gltfNodeAnimation(const tinygltf::Model& model_read,
                                            const GltfAnimationSelector& animation_selector,
                                            const std::string& node_name,
                                            std::vector<std::string>& warnings) {
  const tinygltf::Model* model = &model_read;
  auto animation_index = selectAnimation(*model, animation_selector);
  if (!animation_index) return animation_index.error();
  const tinygltf::Animation& animation = model->animations[*animation_index];
  if (auto checked = checkChannels(*model, animation, *animation_index); !checked) {
    return checked.error();
  }
  auto node = selectNode(*model, animation, node_name);
  if (!node) return node.error();
  auto chain = parentChain(*model, *node);
  if (!chain) return chain.error();

  GltfNodeAnimation out;
  out.animation_name = animation.name;
  std::map<int, std::size_t> position;  // node index → place in the chain
  for (int index : *chain) {
    auto rest = restTransform(*model, index);
    if (!rest) return rest.error();
    GltfChainNode link;
    link.index = index;
    link.name = model->nodes[static_cast<std::size_t>(index)].name;
    link.rest = *rest;
    position[index] = out.chain.size();
    out.chain.push_back(std::move(link));
  }
  for (std::size_t c = 0; c < animation.channels.size(); ++c) {
    const tinygltf::AnimationChannel& channel = animation.channels[c];
    const auto at = position.find(channel.target_node);
    if (at == position.end()) continue;  // another node's motion
    const std::string what = "animation " + std::to_string(*animation_index) + " channel " +
                             std::to_string(c) + " (" + nodeLabel(*model, channel.target_node) +
                             " " + nameForMessage(channel.target_path) + ")";
    GltfChainNode& link = out.chain[at->second];
    std::optional<GltfChannel>* slot = nullptr;
    GltfPath property = GltfPath::kTranslation;
    if (channel.target_path == "translation") {
      slot = &link.translation;
    } else if (channel.target_path == "rotation") {
      slot = &link.rotation;
      property = GltfPath::kRotation;
    } else if (channel.target_path == "scale") {
      slot = &link.scale;
      property = GltfPath::kScale;
    } else if (channel.target_path == "weights") {
      warnings.push_back(what + ": not a rigid motion (morph target weights), ignored");
      continue;
    } else {
      // Not a path of glTF 2.0 (an extension's, or a mistake): named as the file gives it.
      warnings.push_back(what + ": the path " + quotedName(channel.target_path) +
                         " is none of glTF 2.0's (translation, rotation, scale, weights), ignored");
      continue;
    }
    if (*slot) return Error{what + ": the property is animated by two channels"};
    if (model->nodes[static_cast<std::size_t>(channel.target_node)].matrix.size() == 16) {
      return Error{what + ": the node has a matrix, which glTF forbids animating"};
    }
    auto read = readChannel(*model, animation, channel.sampler, property, what);
    if (!read) return read.error();
    *slot = std::move(*read);
  }
  if (auto range = checkWorldRange(out, *model); !range) return range.error();
  return out;
}

}  // namespace detail

Result<GltfNodeAnimation> readGltfNodeAnimation(const std::filesystem::path& path,
                                                const GltfAnimationSelector& animation,
                                                const std::string& node,
                                                const policy::Policy& policy,
                                                std::vector<std::string>& warnings) {
  auto model = detail::loadGltfModel(path, policy);
  if (!model) return model.error();
  return detail::gltfNodeAnimation(*model, animation, node, warnings);
}

Result<GltfNodeAnimation> readGltfNodeAnimation(const std::filesystem::path& path,
                                                const GltfAnimationSelector& animation,
                                                const std::string& node, std::uintmax_t max_bytes,
                                                std::vector<std::string>& warnings) {
  policy::Policy policy;
  policy.set(policy::Limit::kGltfBytes, max_bytes);
  return readGltfNodeAnimation(path, animation, node, policy, warnings);
}

}  // namespace dqanim::scene
