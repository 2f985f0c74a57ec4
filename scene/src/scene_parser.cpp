#include "dqanim/scene/scene_parser.hpp"

#include "parser.hpp"

namespace dqanim::scene::parsing {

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
  if (const auto n = fields.get("time")) {
    scene.time = parseTime(*n);
    scene.time_source = TimeSource::kFile;
  }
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

  // "bodies" may be left out when "robots" brings the bodies in.
  const json no_bodies = json::array();
  const Node bodies = fields.has("bodies") || !fields.has("robots") ? fields.require("bodies")
                                                                    : Node{&no_bodies, "/bodies"};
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
  if (const auto n = fields.get("robots")) {
    parseRobots(*n, scene);
    for (std::size_t r = 0; r < scene.robots.size(); ++r) {
      const RobotSpec& robot = scene.robots[r];
      for (std::size_t i = robot.first_body; i < robot.first_body + robot.links; ++i) {
        const auto [it, inserted] = index_of.emplace(scene.bodies[i].name, i);
        if (!inserted) {
          fail(n->pointer + "/" + std::to_string(r) + "/name",
               "the link body " + quoteKey(scene.bodies[i].name) + " has the name of /bodies/" +
                   std::to_string(it->second));
        }
      }
    }
    if (scene.bodies.size() > kMaxBodies) {
      fail(n->pointer, "expected at most " + std::to_string(kMaxBodies) +
                           " bodies with the robots' links, got " +
                           std::to_string(scene.bodies.size()));
    }
  }
  resolveParents(scene, bodies);
  if (const auto n = fields.get("camera")) resolveCameraBodies(scene, *n);
  // Without "time" the frames sample what the motions cover (a 10 s trajectory plays 10 s), not
  // a silent 0 … 1 of it; the default is left only when no motion knows its span.
  if (scene.time_source != TimeSource::kFile) {
    if (const std::optional<TimeRange> span = sceneMotionSpan(scene)) {
      scene.time = *span;
      scene.time_source = TimeSource::kMotions;
    }
  }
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

}  // namespace dqanim::scene::parsing

namespace dqanim::scene {

using parsing::json;
using parsing::ParseFailure;
using parsing::Parser;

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
