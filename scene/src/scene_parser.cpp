#include "dqanim/scene/scene_parser.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <new>
#include <numbers>
#include <optional>
#include <system_error>

#include "dqanim/common/number_format.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/kinematics/homogeneous_matrix.hpp"
#include "dqanim/scene/image_size.hpp"
#include "dqanim/scene/json_document.hpp"
#include "dqanim/scene/scene_keys.hpp"
#include "dqanim/scene/suggest.hpp"

namespace dqanim::scene {

namespace {

using json = nlohmann::ordered_json;
using Vec3 = Eigen::Vector3d;

// The first problem found; thrown inside this file only and turned into an Error by parseScene(),
// so the schema walk reads as a list of checks instead of a chain of early returns.
struct ParseFailure {
  std::string message;
};

// ---------------------------------------------------------------------------------------------
// Describing values in messages.

constexpr std::size_t kMaxQuotedBytes = 40;

std::string quoteString(const std::string& s) {
  std::size_t cut = s.size();
  bool truncated = false;
  if (cut > kMaxQuotedBytes) {
    cut = kMaxQuotedBytes;
    // Do not split a UTF-8 sequence.
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    truncated = true;
  }
  std::string out = json(s.substr(0, cut)).dump(-1, ' ', false, json::error_handler_t::replace);
  if (truncated) out.insert(out.size() - 1, "…");
  return out;
}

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

// A key or a body name in single quotes, cut like a quoted value (kMaxQuotedBytes, "…").
std::string quoteKey(std::string_view key) {
  std::size_t cut = key.size();
  if (cut > kMaxQuotedBytes) {
    cut = kMaxQuotedBytes;
    // Do not split a UTF-8 sequence.
    while (cut > 0 && (static_cast<unsigned char>(key[cut]) & 0xC0) == 0x80) --cut;
  }
  // Appended piece by piece: GCC 12's -Wrestrict misfires on "'" + std::string + "'".
  std::string out(1, '\'');
  out += sanitizeForMessage(key.substr(0, cut));
  if (cut < key.size()) out += "…";
  out += '\'';
  return out;
}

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

// ---------------------------------------------------------------------------------------------
// A value and its JSON pointer.

struct Node {
  const json* value;
  std::string pointer;

  const json& operator*() const { return *value; }
  const json* operator->() const { return value; }
  Node child(std::string_view key) const {
    return Node{&value->at(std::string(key)), pointer + "/" + escapeJsonPointerToken(key)};
  }
  Node element(std::size_t i) const {
    return Node{&(*value)[i], pointer + "/" + std::to_string(i)};
  }
};

bool allFinite(const Vec3& v) { return v.allFinite(); }

class Parser;

// The keys of one JSON object, checked against the keys its kind of object may have (the table of
// scene_keys.cpp, which docs/scene.schema.json agrees with).
class Fields {
 public:
  Fields(const Parser& parser, Node node, SceneObject object);
  bool has(std::string_view key) const { return node_->contains(std::string(key)); }
  std::optional<Node> get(std::string_view key) const {
    if (!has(key)) return std::nullopt;
    return node_.child(key);
  }
  Node require(std::string_view key) const;
  const Node& node() const { return node_; }

 private:
  const Parser& parser_;
  Node node_;
};

class Parser {
 public:
  Parser(std::string display_name, std::filesystem::path base_dir, const policy::Policy& policy)
      : name_(std::move(display_name)), base_dir_(std::move(base_dir)), policy_(policy) {}

  LoadedScene parse(const json& root);

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw ParseFailure{prefix(pointer) + message};
  }
  [[noreturn]] void failGot(const Node& node, const std::string& expected) const {
    fail(node.pointer, "expected " + expected + ", got " + describe(*node));
  }
  void warn(const std::string& pointer, const std::string& message) {
    warnings_.push_back(prefix(pointer) + message);
  }

  // Requires an object; `expected` names what it should be in the message.
  void requireObject(const Node& node, const std::string& expected = "an object") const {
    if (!node->is_object()) failGot(node, expected);
  }

 private:
  std::string prefix(const std::string& pointer) const {
    return pointer.empty() ? name_ + ": " : name_ + ": " + sanitizeForMessage(pointer) + ": ";
  }

  // Scalars.
  double number(const Node& node) const {
    if (!node->is_number()) failGot(node, "a number");
    const double v = node->get<double>();
    if (!std::isfinite(v)) failGot(node, "a finite number");
    return v;
  }
  double positive(const Node& node) const {
    if (!node->is_number() || !(node->get<double>() > 0) || !std::isfinite(node->get<double>())) {
      failGot(node, "a positive number");
    }
    return node->get<double>();
  }
  /// A length in scene units: positive and within the coordinates a pose may have.
  double length(const Node& node) const {
    const double v = positive(node);
    if (v > kMaxPoseCoordinate) failGot(node, "a positive number ≤ 1e18");
    return v;
  }
  double nonNegative(const Node& node) const {
    if (!node->is_number() || !(node->get<double>() >= 0) || !std::isfinite(node->get<double>())) {
      failGot(node, "a number ≥ 0");
    }
    return node->get<double>();
  }
  double unitInterval(const Node& node) const {
    if (!node->is_number() || !(node->get<double>() >= 0 && node->get<double>() <= 1)) {
      failGot(node, "a number in [0, 1]");
    }
    return node->get<double>();
  }
  int integer(const Node& node, long long lo, long long hi) const {
    const std::string expected =
        "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!node->is_number()) failGot(node, expected);
    const double v = node->get<double>();
    // Integers, and numbers written with a fraction or exponent that are integral (640.0, 1e3).
    if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || v != std::floor(v)) {
      failGot(node, expected);
    }
    return static_cast<int>(v);
  }
  bool boolean(const Node& node) const {
    if (!node->is_boolean()) failGot(node, "true or false");
    return node->get<bool>();
  }
  std::string nonEmptyString(const Node& node) const {
    if (!node->is_string() || node->get_ref<const std::string&>().empty()) {
      failGot(node, "a non-empty string");
    }
    return node->get<std::string>();
  }
  // One of `choices`; the index of the match.
  std::size_t choice(const Node& node, const std::vector<std::string>& choices) const {
    const std::string expected = "one of " + joinQuoted(choices);
    if (!node->is_string()) failGot(node, expected);
    const std::string& s = node->get_ref<const std::string&>();
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (s == choices[i]) return i;
    }
    std::string message = "expected " + expected + ", got " + describe(*node);
    if (const auto match = closestMatch(s, choices))
      message += " — did you mean \"" + *match + "\"?";
    fail(node.pointer, message);
  }

  // Fixed-size arrays of numbers.
  template <int N>
  Eigen::Matrix<double, N, 1> numbers(const Node& node, const std::string& expected) const {
    if (!node->is_array() || node->size() != static_cast<std::size_t>(N)) failGot(node, expected);
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) {
      const json& e = (*node)[static_cast<std::size_t>(i)];
      if (!e.is_number() || !std::isfinite(e.get<double>())) failGot(node, expected);
      out[i] = e.get<double>();
    }
    return out;
  }
  Vec3 vector3(const Node& node) const { return numbers<3>(node, "an array of 3 numbers"); }
  Vec3 nonZeroVector(const Node& node, const std::string& noun) const {
    const Vec3 v = vector3(node);
    if (v.cwiseAbs().maxCoeff() == 0) fail(node.pointer, "the " + noun + " is zero");
    return v;
  }
  Rgb color(const Node& node) const {
    const std::string expected = "an array of 3 numbers in [0, 1]";
    if (!node->is_array() || node->size() != 3) failGot(node, expected);
    Rgb out;
    for (std::size_t i = 0; i < 3; ++i) {
      const json& e = (*node)[i];
      if (!e.is_number() || !(e.get<double>() >= 0 && e.get<double>() <= 1)) {
        failGot(node, expected);
      }
      out[static_cast<Eigen::Index>(i)] = e.get<double>();
    }
    return out;
  }
  template <int N>
  Eigen::Matrix<double, N, N> matrix(const Node& node, const std::string& expected) const {
    if (!node->is_array() || node->size() != static_cast<std::size_t>(N)) failGot(node, expected);
    Eigen::Matrix<double, N, N> m;
    for (int r = 0; r < N; ++r) {
      const Node row = node.element(static_cast<std::size_t>(r));
      m.row(r) = numbers<N>(row, "an array of " + std::to_string(N) + " numbers (row " +
                                     std::to_string(r) + " of " + expected + ")")
                     .transpose();
    }
    return m;
  }
  void checkRotationBlock(const Node& node, const Eigen::Matrix3d& r) const {
    if (isRotationMatrix(r, kUnitTolerance)) return;
    const double det = r.determinant();
    if (!(det > 0)) {
      fail(node.pointer, "expected a rotation matrix, got one with determinant " +
                             formatShortest(det) + (det < 0 ? " (a reflection)" : ""));
    }
    const double error = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    fail(node.pointer, "expected a rotation matrix (max |RᵀR − I| ≤ " +
                           formatShortest(kUnitTolerance) +
                           "), got one with max |RᵀR − I| = " + formatShortest(error));
  }

  // Sections.
  OutputSettings parseOutput(const Node& node) const;
  TimeRange parseTime(const Node& node) const;
  CameraSettings parseCamera(const Node& node);
  /// The keys that move the camera: follow, follow_rotation, look_at, motion.
  void parseCameraMotion(const Fields& fields, CameraSettings& camera);
  /// The static checks of the camera rig: a target apart from the position, an up vector not
  /// along the view (left to the frames when the camera looks at a moving body).
  void checkCameraRig(const Node& node, const CameraSettings& camera) const;
  std::vector<Light> parseLights(const Node& node) const;
  LabelSettings parseLabel(const Node& node) const;
  std::string labelText(const Node& node) const;
  BodySpec parseBody(const Node& node);
  MeshSpec parseMesh(const Node& node) const;
  FileMesh parseMeshFile(const Node& node) const;
  MotionSpec parseMotion(const Node& node);
  KeyframesSpec parseKeyframes(const Fields& fields);
  MotionPolynomialSpec parseMotionPolynomial(const Fields& fields) const;
  /// A pose in any of its forms (parsePoseForm()), its translation within ±kMaxPoseCoordinate.
  DualQuaterniond parsePose(const Fields& fields);
  DualQuaterniond parsePoseForm(const Fields& fields);
  Quaterniond parseRotation(const Node& node);
  DualQuaterniond parseDualQuaternion(const Node& node);
  void resolveParents(Scene& scene, const Node& bodies) const;
  /// The index of the body named `name` (at `pointer`), with a did-you-mean when there is none.
  /// `index_of` maps every body name to its index.
  std::size_t bodyIndex(const Scene& scene, const std::map<std::string, std::size_t>& index_of,
                        const std::string& name, const std::string& pointer) const;
  void resolveCameraBodies(Scene& scene, const Node& camera) const;
  /// The mesh draws of one frame, Σ (1 + ghosts), against the policy's `draws_per_frame`.
  void checkDraws(const Scene& scene, const std::string& pointer) const {
    std::uint64_t draws = 0;
    for (const BodySpec& body : scene.bodies) draws += 1 + static_cast<std::uint64_t>(body.ghosts);
    if (auto ok = policy_.check(policy::Limit::kDrawsPerFrame, draws,
                                std::to_string(scene.bodies.size()) + " bodies with their ghosts");
        !ok) {
      fail(pointer, ok.error().message);
    }
  }

  std::string name_;
  std::filesystem::path base_dir_;
  const policy::Policy& policy_;
  std::vector<std::string> warnings_;
};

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

// ---------------------------------------------------------------------------------------------
// The top level.

LoadedScene Parser::parse(const json& root) {
  const Node top{&root, ""};
  if (!root.is_object()) failGot(top, "a JSON object at the top level");
  const Fields fields(*this, top, SceneObject::kScene);
  // "$schema" names a JSON schema for editors (docs/scene.schema.json); its value is not used.
  if (const auto n = fields.get("$schema"); n && !(*n)->is_string()) {
    failGot(*n, "a string (the path or URL of a JSON schema)");
  }
  Scene scene;
  if (const auto n = fields.get("output")) scene.output = parseOutput(*n);
  if (const auto n = fields.get("time")) scene.time = parseTime(*n);
  if (const auto n = fields.get("camera")) scene.camera = parseCamera(*n);
  if (const auto n = fields.get("lights")) {
    scene.lights = parseLights(*n);
    scene.default_lights = false;
  }
  if (const auto n = fields.get("ambient")) scene.ambient = unitInterval(*n);
  if (const auto n = fields.get("ground")) scene.ground = boolean(*n);
  if (const auto n = fields.get("ground_shadow")) scene.ground_shadow = boolean(*n);
  if (const auto n = fields.get("world_axes")) scene.world_axes = boolean(*n);
  if (const auto n = fields.get("axes_length")) scene.axes_length = length(*n);
  if (const auto n = fields.get("label")) scene.label = parseLabel(*n);

  const Node bodies = fields.require("bodies");
  if (!bodies->is_array()) failGot(bodies, "an array of bodies");
  if (bodies->size() > kMaxBodies) {
    fail(bodies.pointer, "expected at most " + std::to_string(kMaxBodies) + " bodies, got " +
                             std::to_string(bodies->size()));
  }
  std::map<std::string, std::size_t> index_of;
  for (std::size_t i = 0; i < bodies->size(); ++i) {
    const Node body = bodies.element(i);
    scene.bodies.push_back(parseBody(body));
    const std::string& name = scene.bodies.back().name;
    const auto [it, inserted] = index_of.emplace(name, i);
    if (!inserted) {
      fail(body.pointer + "/name", "the name " + quoteKey(name) + " is already used by /bodies/" +
                                       std::to_string(it->second));
    }
  }
  resolveParents(scene, bodies);
  if (const auto n = fields.get("camera")) resolveCameraBodies(scene, *n);
  checkDraws(scene, bodies.pointer);
  return LoadedScene{std::move(scene), std::move(warnings_)};
}

OutputSettings Parser::parseOutput(const Node& node) const {
  const Fields fields(*this, node, SceneObject::kOutput);
  OutputSettings out;
  if (const auto n = fields.get("width")) out.width = integer(*n, 1, kMaxImageSide);
  if (const auto n = fields.get("height")) out.height = integer(*n, 1, kMaxImageSide);
  if (Result<void> size = checkImageSize(out.width, out.height); !size) {
    fail(node.pointer, size.error().message);
  }
  if (const auto n = fields.get("frames")) out.frames = integer(*n, 1, kMaxFrames);
  if (const auto n = fields.get("fps")) out.fps = positive(*n);
  if (const auto n = fields.get("samples")) {
    if (!(*n)->is_number() || !((*n)->get<double>() == 1 || (*n)->get<double>() == 4)) {
      failGot(*n, "1 or 4");
    }
    out.samples = static_cast<int>((*n)->get<double>());
  }
  if (Result<void> pixels = checkImagePixels(out.width, out.height, out.samples, policy_);
      !pixels) {
    fail(node.pointer, pixels.error().message);
  }
  if (const auto n = fields.get("background")) out.background = color(*n);
  return out;
}

TimeRange Parser::parseTime(const Node& node) const {
  const Fields fields(*this, node, SceneObject::kTime);
  TimeRange time;
  if (const auto n = fields.get("start")) time.start = number(*n);
  if (const auto n = fields.get("end")) {
    time.end = number(*n);
    if (!(time.end >= time.start)) {
      failGot(*n, "a number ≥ start (" + formatShortest(time.start) + ")");
    }
  } else if (!(time.end >= time.start)) {
    fail(node.pointer + "/start", "expected a number ≤ end (" + formatShortest(time.end) +
                                      ", the default), got " + formatShortest(time.start));
  }
  if (!std::isfinite(time.end - time.start)) {
    fail(node.pointer, "the span end − start is too large for a double");
  }
  return time;
}

CameraSettings Parser::parseCamera(const Node& node) {
  const Fields fields(*this, node, SceneObject::kCamera);
  CameraSettings camera;
  if (const auto n = fields.get("position")) {
    camera.position = vector3(*n);
    camera.position_given = true;
  }
  if (const auto n = fields.get("target")) {
    camera.target = vector3(*n);
    camera.target_given = true;
  }
  if (const auto n = fields.get("up")) camera.up = nonZeroVector(*n, "up vector");
  if (const auto n = fields.get("projection")) {
    camera.projection = choice(*n, {"perspective", "orthographic"}) == 0
                            ? Projection::kPerspective
                            : Projection::kOrthographic;
  }
  if (const auto n = fields.get("fov_deg")) {
    if (camera.projection != Projection::kPerspective) {
      fail(n->pointer, "'fov_deg' applies only to \"projection\": \"perspective\"");
    }
    if (!(*n)->is_number() || !((*n)->get<double>() > 0 && (*n)->get<double>() < 180)) {
      failGot(*n, "a number of degrees in (0, 180)");
    }
    camera.fov_deg = (*n)->get<double>();
  }
  if (const auto n = fields.get("ortho_height")) {
    if (camera.projection != Projection::kOrthographic) {
      fail(n->pointer, "'ortho_height' applies only to \"projection\": \"orthographic\"");
    }
    camera.ortho_height = positive(*n);
    camera.ortho_height_given = true;
  }
  parseCameraMotion(fields, camera);
  checkCameraRig(node, camera);
  return camera;
}

void Parser::parseCameraMotion(const Fields& fields, CameraSettings& camera) {
  const Node& node = fields.node();
  if (fields.has("follow") && fields.has("motion")) {
    fail(node.pointer,
         "give 'follow' or 'motion', not both (a followed camera rides with the body's motion)");
  }
  if (fields.has("follow") && fields.has("look_at")) {
    fail(node.pointer,
         "give 'follow' or 'look_at', not both (a followed camera looks at its 'target' in the "
         "body's frame, whose origin is [0, 0, 0])");
  }
  if (const auto n = fields.get("follow")) camera.follow = nonEmptyString(*n);
  if (const auto n = fields.get("follow_rotation")) {
    if (camera.follow.empty()) fail(n->pointer, "'follow_rotation' applies only with 'follow'");
    camera.follow_rotation = boolean(*n);
  }
  if (const auto n = fields.get("look_at")) {
    if (fields.has("target")) {
      fail(node.pointer + "/target",
           "give 'target' or 'look_at', not both (the camera looks at the body's origin)");
    }
    camera.look_at = nonEmptyString(*n);
  }
  if (const auto n = fields.get("motion")) {
    camera.motion = parseMotion(*n);
    const auto* polynomial = std::get_if<MotionPolynomialSpec>(&*camera.motion);
    if (polynomial != nullptr && polynomial->linkage) {
      fail(n->pointer + "/linkage", "the camera's motion draws no linkage");
    }
  }
}

void Parser::checkCameraRig(const Node& node, const CameraSettings& camera) const {
  // A camera that looks at a body has a target that moves; it is checked by no frame here.
  if (!camera.look_at.empty()) return;
  const Vec3 view = camera.target - camera.position;
  const std::string target_pointer = node.pointer + "/target";
  if (!allFinite(view)) fail(target_pointer, "the target is too far from the camera position");
  if (view.cwiseAbs().maxCoeff() == 0) {
    fail(target_pointer, "the target equals the camera position " + describe(camera.position));
  }
  const Vec3 direction = view / view.stableNorm();
  const Vec3 up = camera.up / camera.up.stableNorm();
  if (direction.cross(up).norm() < 1e-9) {
    fail(node.pointer + "/up", "the up vector " + describe(camera.up) +
                                   " is parallel to the viewing direction " + describe(view));
  }
}

std::vector<Light> Parser::parseLights(const Node& node) const {
  if (!node->is_array()) failGot(node, "an array of lights");
  if (node->size() > kMaxLights) {
    fail(node.pointer, "expected at most " + std::to_string(kMaxLights) + " lights, got " +
                           std::to_string(node->size()));
  }
  std::vector<Light> lights;
  for (std::size_t i = 0; i < node->size(); ++i) {
    const Fields fields(*this, node.element(i), SceneObject::kLight);
    Light light;
    const Vec3 direction = nonZeroVector(fields.require("direction"), "direction");
    light.direction = direction / direction.stableNorm();
    if (const auto n = fields.get("intensity")) light.intensity = nonNegative(*n);
    if (const auto n = fields.get("color")) light.color = color(*n);
    if (const auto n = fields.get("space"))
      light.camera_space = choice(*n, {"world", "camera"}) == 1;
    lights.push_back(light);
  }
  return lights;
}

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

// ---------------------------------------------------------------------------------------------
// Bodies and meshes.

BodySpec Parser::parseBody(const Node& node) {
  const Fields fields(*this, node, SceneObject::kBody);
  BodySpec body;
  body.name = nonEmptyString(fields.require("name"));
  body.mesh = parseMesh(fields.require("mesh"));
  if (const auto n = fields.get("mesh_offset")) {
    body.mesh_offset = parsePose(Fields(*this, *n, SceneObject::kPose));
  }
  if (const auto n = fields.get("color")) body.color = color(*n);
  if (const auto n = fields.get("opacity")) body.opacity = unitInterval(*n);
  if (const auto n = fields.get("specular")) body.specular = unitInterval(*n);
  if (const auto n = fields.get("shininess")) {
    if (!(*n)->is_number() || !((*n)->get<double>() >= 1 && (*n)->get<double>() <= 1000)) {
      failGot(*n, "a number in [1, 1000]");
    }
    body.shininess = (*n)->get<double>();
  }
  if (const auto n = fields.get("outline")) body.outline = boolean(*n);
  if (const auto n = fields.get("outline_color")) body.outline_color = color(*n);
  if (const auto n = fields.get("axes")) body.axes = boolean(*n);
  if (const auto n = fields.get("axes_length")) body.axes_length = length(*n);
  if (const auto n = fields.get("trail")) body.trail = boolean(*n);
  if (const auto n = fields.get("ghosts")) body.ghosts = integer(*n, 0, kMaxGhosts);
  if (const auto n = fields.get("parent")) body.parent = nonEmptyString(*n);
  if (const auto n = fields.get("motion")) body.motion = parseMotion(*n);
  if (const auto n = fields.get("screw_axis")) {
    body.screw_axis = boolean(*n);
    const auto* keys = std::get_if<KeyframesSpec>(&body.motion);
    if (body.screw_axis &&
        (keys == nullptr || keys->options.interpolation != KeyframeInterpolation::kScLerp)) {
      fail(n->pointer,
           "'screw_axis' applies only to a \"keyframes\" motion with \"sclerp\" interpolation");
    }
  }
  return body;
}

const std::vector<std::string> kPrimitives = {"cube", "box",   "sphere", "cylinder",
                                              "cone", "arrow", "plane"};

MeshSpec Parser::parseMesh(const Node& node) const {
  if (node->is_string()) return parseMeshFile(node);
  requireObject(node,
                "a primitive such as {\"primitive\": \"cube\", \"size\": 2} or the path of a mesh "
                "file");
  const bool has_primitive = node->contains("primitive");
  const bool has_file = node->contains("file");
  if (has_primitive && has_file) fail(node.pointer, "give 'primitive' or 'file', not both");
  if (has_file) {
    const Fields fields(*this, node, SceneObject::kMeshFile);
    FileMesh mesh = parseMeshFile(fields.require("file"));
    if (const auto n = fields.get("scale")) mesh.scale = positive(*n);
    if (const auto n = fields.get("up")) mesh.y_up = choice(*n, {"z", "y"}) == 1;
    return mesh;
  }
  if (!has_primitive) {
    fail(node.pointer, "missing required key 'primitive' (or 'file' for a mesh file)");
  }
  switch (choice(node.child("primitive"), kPrimitives)) {
    case 0: {
      const Fields fields(*this, node, SceneObject::kMeshCube);
      CubeMesh mesh;
      if (const auto n = fields.get("size")) mesh.size = positive(*n);
      return mesh;
    }
    case 1: {
      const Fields fields(*this, node, SceneObject::kMeshBox);
      BoxMesh mesh;
      if (const auto n = fields.get("size")) {
        mesh.size = numbers<3>(*n, "an array of 3 positive numbers");
        if (!(mesh.size.minCoeff() > 0)) failGot(*n, "an array of 3 positive numbers");
      }
      return mesh;
    }
    case 2: {
      const Fields fields(*this, node, SceneObject::kMeshSphere);
      SphereMesh mesh;
      if (const auto n = fields.get("radius")) mesh.radius = positive(*n);
      return mesh;
    }
    case 3: {
      const Fields fields(*this, node, SceneObject::kMeshCylinder);
      CylinderMesh mesh;
      if (const auto n = fields.get("radius")) mesh.radius = positive(*n);
      if (const auto n = fields.get("height")) mesh.height = positive(*n);
      return mesh;
    }
    case 4: {
      const Fields fields(*this, node, SceneObject::kMeshCone);
      ConeMesh mesh;
      if (const auto n = fields.get("radius")) mesh.radius = positive(*n);
      if (const auto n = fields.get("height")) mesh.height = positive(*n);
      return mesh;
    }
    case 5: {
      const Fields fields(*this, node, SceneObject::kMeshArrow);
      ArrowMesh mesh;
      if (const auto n = fields.get("length")) mesh.length = positive(*n);
      if (const auto n = fields.get("radius")) mesh.radius = positive(*n);
      return mesh;
    }
    default: {
      const Fields fields(*this, node, SceneObject::kMeshPlane);
      PlaneMesh mesh;
      if (const auto n = fields.get("size")) {
        mesh.size = numbers<2>(*n, "an array of 2 positive numbers");
        if (!(mesh.size.minCoeff() > 0)) failGot(*n, "an array of 2 positive numbers");
      }
      return mesh;
    }
  }
}

FileMesh Parser::parseMeshFile(const Node& node) const {
  const std::string given = nonEmptyString(node);
  if (given.find('\0') != std::string::npos) {
    fail(node.pointer, "the mesh path contains a NUL character");
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path path = fs::path(given);
  if (path.is_relative()) path = base_dir_ / path;
  const fs::path absolute = fs::absolute(path, ec);
  if (!ec) path = absolute;
  path = path.lexically_normal();
  const std::string shown = quoteString(given) + " (" + sanitizeForMessage(path.string()) + ")";
  const fs::file_status status = fs::status(path, ec);
  // status() fails without saying "not found" for a loop or an unreadable parent directory.
  if (ec == std::errc::too_many_symbolic_link_levels) {
    fail(node.pointer, "mesh file " + shown + " is a symbolic link loop (it cannot be resolved)");
  }
  if (ec && status.type() == fs::file_type::none) {
    fail(node.pointer, "mesh file " + shown + " cannot be resolved: " + ec.message());
  }
  if (!fs::exists(status)) fail(node.pointer, "mesh file " + shown + " does not exist");
  if (fs::is_directory(status)) fail(node.pointer, "mesh file " + shown + " is a directory");
  if (!fs::is_regular_file(status)) {
    fail(node.pointer, "mesh file " + shown + " is not a regular file");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) fail(node.pointer, "mesh file " + shown + " cannot be read: " + ec.message());
  if (size == 0) fail(node.pointer, "mesh file " + shown + " is empty");
  std::ifstream probe(path, std::ios::binary);
  if (!probe || probe.peek() == std::ifstream::traits_type::eof()) {
    fail(node.pointer, "mesh file " + shown + " cannot be read");
  }
  FileMesh mesh;
  mesh.path = path;
  return mesh;
}

std::size_t Parser::bodyIndex(const Scene& scene,
                              const std::map<std::string, std::size_t>& index_of,
                              const std::string& name, const std::string& pointer) const {
  if (const auto it = index_of.find(name); it != index_of.end()) return it->second;
  std::vector<std::string> names;  // in file order, for the suggestion
  for (const BodySpec& body : scene.bodies) names.push_back(body.name);
  std::string message = "no body is named " + quoteKey(name);
  if (const auto match = closestMatch(name, names)) {
    message += " — did you mean " + quoteKey(*match) + "?";
  }
  fail(pointer, message);
}

void Parser::resolveCameraBodies(Scene& scene, const Node& camera) const {
  CameraSettings& settings = scene.camera;
  const std::map<std::string, std::size_t> index_of = bodyIndices(scene);
  if (!settings.follow.empty()) {
    settings.follow_index = bodyIndex(scene, index_of, settings.follow, camera.pointer + "/follow");
  }
  if (!settings.look_at.empty()) {
    settings.look_at_index =
        bodyIndex(scene, index_of, settings.look_at, camera.pointer + "/look_at");
  }
}

void Parser::resolveParents(Scene& scene, const Node& bodies) const {
  const std::size_t n = scene.bodies.size();
  const std::map<std::string, std::size_t> index_of = bodyIndices(scene);
  for (std::size_t i = 0; i < n; ++i) {
    BodySpec& body = scene.bodies[i];
    if (body.parent.empty()) continue;
    const std::string pointer = bodies.pointer + "/" + std::to_string(i) + "/parent";
    if (body.parent == body.name) fail(pointer, "a body cannot be its own parent");
    body.parent_index = bodyIndex(scene, index_of, body.parent, pointer);
  }
  // Cycles: follow each parent chain, colouring bodies in progress (1) and finished (2).
  std::vector<int> state(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> path;
    std::size_t j = i;
    while (state[j] == 0) {
      state[j] = 1;
      path.push_back(j);
      if (!scene.bodies[j].parent_index) break;
      j = *scene.bodies[j].parent_index;
    }
    // Stopped at a body in progress that has a parent: j is on the current path again, and the
    // chain from j back to j is a cycle. (Stopping at a root or a finished body is fine.)
    if (state[j] == 1 && scene.bodies[j].parent_index) {
      const auto start = std::find(path.begin(), path.end(), j);
      std::string chain;
      for (auto it = start; it != path.end(); ++it) {
        chain += quoteKey(scene.bodies[*it].name) + " → ";
      }
      chain += quoteKey(scene.bodies[j].name);
      fail(bodies.pointer + "/" + std::to_string(j) + "/parent",
           "the parents form a cycle: " + chain);
    }
    for (const std::size_t k : path) state[k] = 2;
  }
}

// ---------------------------------------------------------------------------------------------
// Motions, poses and rotations.

const std::vector<std::string> kMotionTypes = {"helix", "static", "keyframes", "motion_polynomial"};

MotionSpec Parser::parseMotion(const Node& node) {
  requireObject(node, "a motion object with a \"type\"");
  if (!node->contains("type")) {
    fail(node.pointer, "missing required key 'type' (one of " + joinQuoted(kMotionTypes) + ")");
  }
  switch (choice(node.child("type"), kMotionTypes)) {
    case 0: {
      const Fields fields(*this, node, SceneObject::kMotionHelix);
      HelixSpec helix;
      if (const auto n = fields.get("alpha")) helix.alpha = number(*n);
      if (const auto n = fields.get("beta")) helix.beta = number(*n);
      if (const auto n = fields.get("T")) helix.period = positive(*n);
      return helix;
    }
    case 1: {
      const Fields fields(*this, node, SceneObject::kMotionStatic);
      return StaticSpec{parsePose(fields)};
    }
    case 2: {
      const Fields fields(*this, node, SceneObject::kMotionKeyframes);
      return parseKeyframes(fields);
    }
    default: {
      const Fields fields(*this, node, SceneObject::kMotionPolynomial);
      return parseMotionPolynomial(fields);
    }
  }
}

KeyframesSpec Parser::parseKeyframes(const Fields& fields) {
  KeyframesSpec spec;
  if (const auto n = fields.get("interpolation")) {
    // The choices in the order of KeyframeInterpolation's enumerators.
    spec.options.interpolation =
        static_cast<KeyframeInterpolation>(choice(*n, {"sclerp", "slerp", "nlerp"}));
  }
  if (const auto n = fields.get("translation")) {
    if (spec.options.interpolation == KeyframeInterpolation::kScLerp) {
      fail(n->pointer,
           "'translation' applies only to \"slerp\" and \"nlerp\" interpolation (ScLerp moves "
           "along the screw)");
    }
    // The choices in the order of TranslationInterpolation's enumerators.
    spec.options.translation =
        static_cast<TranslationInterpolation>(choice(*n, {"linear", "lagrange"}));
  }
  if (const auto n = fields.get("shortest_path")) spec.options.shortest_path = boolean(*n);
  const Node keys = fields.require("keys");
  if (!keys->is_array()) failGot(keys, "an array of keys");
  if (keys->empty()) failGot(keys, "at least one key");
  if (keys->size() > kMaxKeys) {
    fail(keys.pointer, "expected at most " + std::to_string(kMaxKeys) + " keys, got " +
                           std::to_string(keys->size()));
  }
  for (std::size_t i = 0; i < keys->size(); ++i) {
    const Fields key(*this, keys.element(i), SceneObject::kKey);
    Keyframe keyframe;
    const Node time = key.require("time");
    keyframe.time = number(time);
    if (i > 0 && !(keyframe.time > spec.keys.back().time)) {
      failGot(time, "a time greater than " + formatShortest(spec.keys.back().time) +
                        " (the previous key's: key times increase strictly)");
    }
    keyframe.pose = parsePose(key);
    spec.keys.push_back(keyframe);
  }
  return spec;
}

MotionPolynomialSpec Parser::parseMotionPolynomial(const Fields& fields) const {
  MotionPolynomialSpec spec;
  const bool has_coefficients = fields.has("coefficients");
  const bool has_factors = fields.has("factors");
  const Node& node = fields.node();
  if (has_coefficients && has_factors) {
    fail(node.pointer, "give 'coefficients' or 'factors', not both");
  }
  if (!has_coefficients && !has_factors) {
    fail(node.pointer, "missing required key 'coefficients' (or 'factors')");
  }
  spec.form = has_coefficients ? MotionPolynomialSpec::Form::kCoefficients
                               : MotionPolynomialSpec::Form::kFactors;
  const Node values = fields.require(has_coefficients ? "coefficients" : "factors");
  const std::size_t minimum = has_coefficients ? 2 : 1;
  const std::string what = has_coefficients ? "coefficients" : "factors";
  if (!values->is_array()) failGot(values, "an array of " + what);
  if (values->size() < minimum) {
    failGot(values, has_coefficients ? "at least 2 coefficients (a polynomial of degree ≥ 1)"
                                     : "at least 1 factor");
  }
  // Degree n: n + 1 coefficients or n factors.
  const std::uint64_t most =
      policy_.get(policy::Limit::kPolynomialDegree) + (has_coefficients ? 1 : 0);
  if (values->size() > most) {
    fail(values.pointer,
         policy::limitExceeded(policy::Limit::kPolynomialDegree,
                               values->size() - (has_coefficients ? 1 : 0),
                               policy_.get(policy::Limit::kPolynomialDegree),
                               "the degree of " + std::to_string(values->size()) + " " + what));
  }
  for (std::size_t i = 0; i < values->size(); ++i) {
    spec.values.push_back(
        numbers<8>(values.element(i), "an array of 8 numbers [w, x, y, z, dw, dx, dy, dz]"));
  }
  if (const auto n = fields.get("parameter")) {
    const std::string expected = "\"full\" or an array [t0, t1] of 2 numbers";
    if ((*n)->is_string()) {
      if ((*n)->get_ref<const std::string&>() != "full") failGot(*n, expected);
      spec.full = true;
    } else {
      const Eigen::Vector2d range = numbers<2>(*n, expected);
      spec.full = false;
      spec.parameter_start = range[0];
      spec.parameter_end = range[1];
    }
  }
  if (const auto n = fields.get("order")) {
    const std::size_t degree = has_coefficients ? spec.values.size() - 1 : spec.values.size();
    // n! factorization orders; beyond 12! the bound is the int range.
    long long orders = 1;
    for (std::size_t k = 2; k <= degree && orders <= std::numeric_limits<int>::max(); ++k) {
      orders *= static_cast<long long>(k);
    }
    const long long hi = std::min<long long>(orders - 1, std::numeric_limits<int>::max());
    if (hi < std::numeric_limits<int>::max()) {
      const double v = (*n)->is_number() ? (*n)->get<double>() : -1;
      if (!(v >= 0 && v <= static_cast<double>(hi)) || v != std::floor(v)) {
        failGot(*n, "an integer in [0, " + std::to_string(hi) +
                        "] (a motion polynomial of degree " + std::to_string(degree) + " has " +
                        std::to_string(degree) + "! = " + std::to_string(orders) +
                        " factorization orders)");
      }
    }
    spec.order = integer(*n, 0, hi);
  }
  if (const auto n = fields.get("linkage")) spec.linkage = boolean(*n);
  return spec;
}

DualQuaterniond Parser::parsePose(const Fields& fields) {
  const DualQuaterniond pose = parsePoseForm(fields);
  const Vec3 t = pose.translation();
  if (!t.allFinite() || t.cwiseAbs().maxCoeff() > kMaxPoseCoordinate) {
    const std::string what = t.allFinite() ? describe(t) + " is out of range"
                                           : std::string("is beyond the range of a double");
    fail(fields.node().pointer, "the translation " + what + ": coordinates must lie within ±" +
                                    formatShortest(kMaxPoseCoordinate));
  }
  return pose;
}

DualQuaterniond Parser::parsePoseForm(const Fields& fields) {
  const bool has_parts = fields.has("translation") || fields.has("rotation");
  const bool has_dual_quaternion = fields.has("dual_quaternion");
  const bool has_matrix4 = fields.has("matrix4");
  if (int{has_parts} + int{has_dual_quaternion} + int{has_matrix4} > 1) {
    fail(fields.node().pointer,
         "give the pose as 'translation'/'rotation', as 'dual_quaternion' or as 'matrix4', not "
         "more than one");
  }
  if (has_dual_quaternion) return parseDualQuaternion(fields.require("dual_quaternion"));
  if (has_matrix4) {
    const Node node = fields.require("matrix4");
    const Eigen::Matrix4d m = matrix<4>(node, "a 4×4 row-major matrix [R t; 0 0 0 1]");
    const Eigen::RowVector4d last = m.row(3);
    if ((last - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > kUnitTolerance) {
      fail(node.pointer + "/3", "expected the last row [0, 0, 0, 1] of a rigid transform, got " +
                                    describe(json::array({last[0], last[1], last[2], last[3]})));
    }
    checkRotationBlock(node, m.topLeftCorner<3, 3>());
    return fromGraphicsMatrix(m);
  }
  Vec3 translation = Vec3::Zero();
  Quaterniond rotation;
  if (const auto n = fields.get("translation")) translation = vector3(*n);
  if (const auto n = fields.get("rotation")) rotation = parseRotation(*n);
  return DualQuaterniond::fromRotationTranslation(rotation, translation);
}

Quaterniond Parser::parseRotation(const Node& node) {
  requireObject(node,
                "a rotation {\"axis\": [x, y, z], \"angle_deg\": a}, {\"axis\": [x, y, z], "
                "\"angle_rad\": a}, {\"quaternion\": [w, x, y, z]} or {\"matrix\": [[…], […], "
                "[…]]}");
  const Fields fields(*this, node, SceneObject::kRotation);
  const bool has_axis_angle =
      fields.has("axis") || fields.has("angle_deg") || fields.has("angle_rad");
  const bool has_quaternion = fields.has("quaternion");
  const bool has_matrix = fields.has("matrix");
  const int forms = int{has_axis_angle} + int{has_quaternion} + int{has_matrix};
  if (forms != 1) {
    fail(node.pointer, std::string(forms == 0 ? "missing rotation: " : "") +
                           "give one of 'axis' with 'angle_deg' or 'angle_rad', 'quaternion' or "
                           "'matrix'");
  }
  if (has_quaternion) {
    const Node n = fields.require("quaternion");
    const Eigen::Vector4d c = numbers<4>(n, "an array of 4 numbers [w, x, y, z]");
    const double norm = c.stableNorm();
    if (norm == 0) fail(n.pointer, "the quaternion is zero, not a rotation");
    if (std::abs(norm - 1) > kUnitTolerance) {
      warn(n.pointer,
           "the quaternion has norm " + formatShortest(norm) + ", not 1; it was normalized");
    }
    return Quaterniond::fromCoefficients(c / norm);
  }
  if (has_matrix) {
    const Node n = fields.require("matrix");
    const Eigen::Matrix3d m = matrix<3>(n, "a 3×3 row-major rotation matrix");
    checkRotationBlock(n, m);
    return Quaterniond::fromRotationMatrix(m);
  }
  const Vec3 axis = nonZeroVector(fields.require("axis"), "rotation axis");
  if (fields.has("angle_deg") && fields.has("angle_rad")) {
    fail(node.pointer, "give 'angle_deg' or 'angle_rad', not both");
  }
  if (!fields.has("angle_deg") && !fields.has("angle_rad")) {
    fail(node.pointer, "missing required key 'angle_deg' (or 'angle_rad')");
  }
  const double angle = fields.has("angle_deg")
                           ? number(fields.require("angle_deg")) * (std::numbers::pi / 180)
                           : number(fields.require("angle_rad"));
  // Unit axis first: fromAxisAngle's own |axis| would underflow for tiny axes such as 1e-200.
  return Quaterniond::fromAxisAngle(axis / axis.stableNorm(), angle);
}

DualQuaterniond Parser::parseDualQuaternion(const Node& node) {
  const DualQuaternionCoefficients c =
      numbers<8>(node, "an array of 8 numbers [w, x, y, z, dw, dx, dy, dz]");
  const double primal_norm = c.head<4>().stableNorm();
  if (primal_norm == 0) fail(node.pointer, "the primal part is zero: not a rigid transform");
  const DualQuaterniond given = DualQuaterniond::fromCoefficients(c);
  const DualQuaterniond unit = (given / primal_norm).normalized();
  if (!unit.coefficients().allFinite()) {
    fail(node.pointer, "the dual quaternion cannot be normalized (its dual part is too large)");
  }
  if (!given.isUnitRelative(kUnitTolerance)) {
    const DualNumber<double> n = given.squaredNorm();
    warn(node.pointer, "the dual quaternion is not unit (|Q1|² = " + formatShortest(n.real) +
                           ", Study residual 2⟨Q1, Q2⟩ = " + formatShortest(n.dual) +
                           "); it was normalized");
  }
  return unit;
}

}  // namespace

Result<LoadedScene> parseScene(std::string_view text, std::string_view display_name,
                               const std::filesystem::path& base_dir,
                               const policy::Policy& policy) {
  const std::string name = sanitizeForMessage(display_name);
  try {
    Result<json> document = parseJsonDocument(text, name);
    if (!document) return document.error();
    std::error_code ec;
    std::filesystem::path base = std::filesystem::absolute(base_dir, ec);
    if (ec) base = base_dir;
    Parser parser(name, base, policy);
    return parser.parse(*document);
  } catch (const ParseFailure& failure) {
    return Error{failure.message};
  } catch (const std::bad_alloc&) {
    return Error{name + ": out of memory while reading the scene"};
  } catch (const std::exception& e) {
    return Error{name + ": cannot read the scene: " + sanitizeForMessage(e.what())};
  }
}

Result<LoadedScene> loadSceneFile(const std::filesystem::path& path, const policy::Policy& policy) {
  namespace fs = std::filesystem;
  const std::string name = sanitizeForMessage(path.string());
  try {
    const Result<std::string> text = readFileBounded(path, kMaxSceneFileBytes, "a scene file");
    // Its messages start with the raw path; the scene's messages show it sanitized.
    if (!text) return Error{sanitizeForMessage(text.error().message)};
    fs::path base_dir = path.parent_path();
    if (base_dir.empty()) base_dir = ".";
    return parseScene(*text, path.string(), base_dir, policy);
  } catch (const std::bad_alloc&) {
    return Error{name + ": out of memory while reading the scene file"};
  } catch (const std::exception& e) {
    return Error{name + ": cannot read: " + sanitizeForMessage(e.what())};
  }
}

}  // namespace dqanim::scene
