// "robots": URDF robots whose links become bodies named ROBOT/LINK (docs/robots.md).
#include <cstdlib>

#include "dqanim/scene/trajectory_file.hpp"
#include "dqanim/scene/urdf_model.hpp"
#include "parser.hpp"

namespace dqanim::scene::parsing {

namespace {

/// The most robots a scene may bring in (each is a URDF read while parsing).
constexpr std::size_t kMaxRobots = 100;

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value == nullptr ? std::string() : std::string(value);
}

bool movable(UrdfJointData::Type type) {
  return type == UrdfJointData::Type::kRevolute || type == UrdfJointData::Type::kContinuous ||
         type == UrdfJointData::Type::kPrismatic;
}

JointType kinematicType(UrdfJointData::Type type) {
  if (type == UrdfJointData::Type::kPrismatic) return JointType::kPrismatic;
  if (type == UrdfJointData::Type::kFixed) return JointType::kFixed;
  return JointType::kRevolute;
}

}  // namespace

/// What parseRobot() knows of one robot while it reads the joints' values.
struct Parser::RobotJoints {
  const UrdfModelData& model;
  std::string urdf_name;                     ///< the URDF's display name, for messages
  std::map<std::string, std::size_t> index;  ///< joint name → index in model.joints
  /// The values of each driven joint (by index); null: not driven.
  std::vector<std::shared_ptr<const JointCurve>> curves;
};

void Parser::parseRobots(const Node& node, Scene& scene) {
  if (!node->is_array()) failGot(node, "an array of robots");
  if (node->size() > kMaxRobots) {
    fail(node.pointer, "expected at most " + std::to_string(kMaxRobots) + " robots, got " +
                           std::to_string(node->size()));
  }
  for (std::size_t i = 0; i < node->size(); ++i) {
    const Node robot = node.element(i);
    const RobotSpec spec = parseRobot(robot, scene);
    for (const RobotSpec& other : scene.robots) {
      if (other.name == spec.name) {
        fail(robot.pointer + "/name", "the robot name " + quoteKey(spec.name) + " is already used");
      }
    }
    scene.robots.push_back(spec);
  }
}

RobotSpec Parser::parseRobot(const Node& node, Scene& scene) {
  namespace fs = std::filesystem;
  const Fields fields(*this, node, SceneObject::kRobot);
  RobotSpec robot;
  const Node name_node = fields.require("name");
  robot.name = nonEmptyString(name_node);
  if (robot.name.find('/') != std::string::npos) {
    fail(name_node.pointer, "a robot name cannot contain '/' (its links are named ROBOT/LINK)");
  }
  const Node urdf = fields.require("urdf");
  robot.urdf = inputFile(urdf, "URDF file", /*nonempty=*/true);
  const std::string urdf_name = sanitizeForMessage(urdf->get_ref<const std::string&>());
  std::map<std::string, fs::path> package_paths;
  if (const auto n = fields.get("package_paths")) {
    requireObject(*n, "an object of package names and folders, such as {\"my_robot\": \".\"}");
    for (const auto& [package, folder] : (*n)->items()) {
      const Node entry = n->child(package);
      fs::path path = fs::path(nonEmptyString(entry));
      if (path.is_relative()) path = base_dir_ / path;
      std::error_code ec;
      if (!fs::is_directory(path, ec)) {
        fail(entry.pointer, "the folder " + quoteString(folder.get<std::string>()) + " (" +
                                sanitizeForMessage(path.lexically_normal().string()) +
                                ") of package " + quoteKey(package) + " does not exist");
      }
      package_paths.emplace(package, path.lexically_normal());
    }
  }
  DualQuaterniond base;
  if (const auto n = fields.get("base")) base = parsePose(Fields(*this, *n, SceneObject::kPose));

  Result<UrdfModelData> model = readUrdfFile(robot.urdf, urdf_name);
  if (!model) fail(urdf.pointer, model.error().message);
  RobotJoints joints{*model, urdf_name, {}, {}};
  for (std::size_t j = 0; j < model->joints.size(); ++j) {
    const UrdfJointData& joint = model->joints[j];
    if (!movable(joint.type) && joint.type != UrdfJointData::Type::kFixed) {
      fail(urdf.pointer, urdf_name + ": joint " + quoteKey(joint.name) + " is " +
                             urdfJointTypeName(joint.type) +
                             ": only revolute, continuous, prismatic and fixed joints are "
                             "supported (docs/robots.md); make it fixed, or split it into "
                             "prismatic and revolute joints");
    }
    joints.index.emplace(joint.name, j);
  }
  joints.curves.resize(model->joints.size());
  if (const auto n = fields.get("joints")) parseJointValues(*n, joints);
  if (const auto n = fields.get("joint_trajectory")) parseJointTrajectory(*n, joints);

  robot.first_body = scene.bodies.size();
  robot.links = model->links.size();
  const fs::path urdf_dir = robot.urdf.parent_path();
  const std::string ros_package_path = environment("ROS_PACKAGE_PATH");
  const std::string ament_prefix_path = environment("AMENT_PREFIX_PATH");
  for (const UrdfLinkData& link : model->links) {
    BodySpec body;
    body.name = robot.name + "/" + link.name;
    body.color = Rgb(1, 1, 1);  // the visuals carry their colours
    UrdfVisualsMesh mesh;
    for (const UrdfVisualData& v : link.visuals) {
      UrdfVisual visual;
      visual.link_T_visual = v.link_T_visual;
      visual.scale = v.geometry.scale;
      if (v.rgba) {
        visual.color = Rgb(v.rgba->x(), v.rgba->y(), v.rgba->z()).cwiseMax(0.0).cwiseMin(1.0);
        body.opacity = std::min(body.opacity, std::clamp(v.rgba->w(), 0.0, 1.0));
      }
      switch (v.geometry.kind) {
        case UrdfGeometry::Kind::kBox:
          visual.shape = BoxMesh{v.geometry.box_size};
          break;
        case UrdfGeometry::Kind::kCylinder:
          visual.shape = CylinderMesh{v.geometry.radius, v.geometry.length};
          break;
        case UrdfGeometry::Kind::kSphere:
          visual.shape = SphereMesh{v.geometry.radius};
          break;
        case UrdfGeometry::Kind::kMesh: {
          Result<fs::path> path = resolveUrdfMesh(v.geometry.filename, urdf_dir, package_paths,
                                                  ros_package_path, ament_prefix_path);
          if (!path) {
            fail(urdf.pointer, urdf_name + ": link " + quoteKey(link.name) + ": " +
                                   sanitizeForMessage(path.error().message));
          }
          std::error_code ec;
          if (fs::file_size(*path, ec) == 0 || ec) {
            fail(urdf.pointer, urdf_name + ": link " + quoteKey(link.name) + ": mesh " +
                                   quoteString(v.geometry.filename) + " (" +
                                   sanitizeForMessage(path->string()) + ") is empty");
          }
          if (!(v.geometry.scale.minCoeff() > 0) || !v.geometry.scale.allFinite()) {
            fail(urdf.pointer, urdf_name + ": link " + quoteKey(link.name) + ": mesh " +
                                   quoteString(v.geometry.filename) + " has the scale " +
                                   describe(v.geometry.scale) + "; a scale must be positive");
          }
          visual.shape = FileMesh{*path};
          break;
        }
      }
      if (!(v.geometry.box_size.minCoeff() > 0 && v.geometry.radius > 0 && v.geometry.length > 0)) {
        fail(urdf.pointer, urdf_name + ": link " + quoteKey(link.name) +
                               ": a visual's box size, radius or length is not positive");
      }
      mesh.visuals.push_back(std::move(visual));
    }
    body.mesh = std::move(mesh);
    if (!link.parent_link) {
      body.motion = StaticSpec{base};
    } else {
      body.parent = robot.name + "/" + model->links[*link.parent_link].name;
      body.motion = jointMotion(joints, *link.parent_joint);
    }
    scene.bodies.push_back(std::move(body));
  }
  if (const auto n = fields.get("links")) parseRobotLinks(*n, *model, scene, robot);
  return robot;
}

void Parser::parseRobotLinks(const Node& node, const UrdfModelData& model, Scene& scene,
                             const RobotSpec& robot) const {
  requireObject(node,
                "an object of link names and their overlays, such as "
                "{\"tool0\": {\"trail\": true}}");
  std::vector<std::string> names;
  for (const UrdfLinkData& link : model.links) names.push_back(link.name);
  for (const auto& [name, value] : node->items()) {
    const Node entry = node.child(name);
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      std::string message = "the URDF has no link named " + quoteKey(name);
      if (const auto match = closestMatch(name, names)) {
        message += " — did you mean " + quoteKey(*match) + "?";
      }
      fail(entry.pointer, message);
    }
    BodySpec& body = scene.bodies[robot.first_body + static_cast<std::size_t>(it - names.begin())];
    const Fields fields(*this, entry, SceneObject::kRobotLink);
    if (const auto n = fields.get("axes")) body.axes = boolean(*n);
    if (const auto n = fields.get("axes_length")) body.axes_length = length(*n);
    if (const auto n = fields.get("trail")) body.trail = boolean(*n);
    if (const auto n = fields.get("ghosts")) body.ghosts = integer(*n, 0, kMaxGhosts);
    if (const auto n = fields.get("opacity")) body.opacity = unitInterval(*n);
  }
}

RobotJointSpec Parser::jointMotion(const RobotJoints& joints, std::size_t j) const {
  const UrdfJointData& joint = joints.model.joints[j];
  RobotJointSpec spec;
  spec.joint = joint.name;
  spec.origin = joint.parent_T_joint;
  spec.type = kinematicType(joint.type);
  spec.axis = joint.axis;
  if (!movable(joint.type)) return spec;
  // A mimic joint follows its joint (through a chain of mimics, composed).
  std::size_t driver = j;
  for (std::size_t steps = 0; joints.model.joints[driver].mimic; ++steps) {
    const UrdfJointData::Mimic& mimic = *joints.model.joints[driver].mimic;
    if (steps > joints.model.joints.size()) break;  // mimics in a circle: nothing drives them
    spec.offset = spec.multiplier * mimic.offset + spec.offset;
    spec.multiplier *= mimic.multiplier;
    driver = joints.index.at(mimic.joint);
  }
  spec.value = joints.curves[driver];
  return spec;
}

void Parser::checkJointValue(const RobotJoints& joints, std::size_t j, double value,
                             const std::string& pointer, const std::string& where) const {
  // The joint itself, and every joint that mimics it (their values follow from this one).
  std::vector<std::size_t> checked{j};
  for (std::size_t k = 0; k < joints.model.joints.size(); ++k) {
    if (k != j) checked.push_back(k);
  }
  for (const std::size_t k : checked) {
    const UrdfJointData& joint = joints.model.joints[k];
    double q = value;
    if (k != j) {
      if (!joint.mimic || joint.mimic->joint != joints.model.joints[j].name) continue;
      q = joint.mimic->multiplier * value + joint.mimic->offset;
    }
    if (!joint.limits) continue;
    const auto [lower, upper] = *joint.limits;
    if (q >= lower && q <= upper) continue;
    const std::string mimic = k == j ? ""
                                     : " (it mimics " + quoteKey(joints.model.joints[j].name) +
                                           " at " + formatShortest(value) + ")";
    fail(pointer, where + "joint " + quoteKey(joint.name) + " value " + formatShortest(q) + mimic +
                      " is outside its limits [" + formatShortest(lower) + ", " +
                      formatShortest(upper) + "] (" + joints.urdf_name + ")");
  }
}

std::size_t Parser::drivenJoint(const RobotJoints& joints, const std::string& name,
                                const std::string& pointer) const {
  const auto it = joints.index.find(name);
  if (it == joints.index.end()) {
    std::vector<std::string> names;
    for (const UrdfJointData& joint : joints.model.joints) {
      if (movable(joint.type) && !joint.mimic) names.push_back(joint.name);
    }
    std::string message = joints.urdf_name + " has no joint named " + quoteKey(name);
    if (const auto match = closestMatch(name, names)) {
      message += " — did you mean " + quoteKey(*match) + "?";
    }
    fail(pointer, message);
  }
  const UrdfJointData& joint = joints.model.joints[it->second];
  if (!movable(joint.type)) {
    fail(pointer, "joint " + quoteKey(name) + " is " + urdfJointTypeName(joint.type) +
                      " and takes no value");
  }
  if (joint.mimic) {
    fail(pointer, "joint " + quoteKey(name) + " mimics " + quoteKey(joint.mimic->joint) +
                      " (<mimic> in the URDF): give the values of " + quoteKey(joint.mimic->joint));
  }
  if (joints.curves[it->second]) {
    fail(pointer, "joint " + quoteKey(name) +
                      " is given twice (in \"joints\" and "
                      "\"joint_trajectory\")");
  }
  return it->second;
}

void Parser::parseJointValues(const Node& node, RobotJoints& joints) {
  requireObject(node, "an object of joint names and values");
  for (const auto& [name, value] : node->items()) {
    const Node entry = node.child(name);
    const std::size_t j = drivenJoint(joints, name, entry.pointer);
    if (entry->is_number()) {
      const double q = number(entry);
      checkJointValue(joints, j, q, entry.pointer, "");
      joints.curves[j] = std::make_shared<JointCurve>(JointCurve::constant(q));
      continue;
    }
    if (!entry->is_object()) {
      failGot(entry, "a number (rad or m) or {\"keys\": [{\"time\": …, \"value\": …}, …]}");
    }
    const Fields fields(*this, entry, SceneObject::kJointKeys);
    JointCurve::Interpolation interpolation = JointCurve::Interpolation::kLinear;
    if (const auto n = fields.get("interpolation")) {
      interpolation = static_cast<JointCurve::Interpolation>(choice(*n, {"linear", "spline"}));
    }
    const Node keys = fields.require("keys");
    if (!keys->is_array() || keys->empty()) failGot(keys, "a non-empty array of keys");
    if (keys->size() > kMaxKeys) {
      fail(keys.pointer, "expected at most " + std::to_string(kMaxKeys) + " keys, got " +
                             std::to_string(keys->size()));
    }
    std::vector<double> times, values;
    for (std::size_t k = 0; k < keys->size(); ++k) {
      const Node key = keys.element(k);
      const Fields key_fields(*this, key, SceneObject::kJointKey);
      const Node time = key_fields.require("time");
      const double t = number(time);
      if (!times.empty() && !(t > times.back())) {
        failGot(time, "a time after the previous key's (" + formatShortest(times.back()) + ")");
      }
      const Node value_node = key_fields.require("value");
      const double q = number(value_node);
      checkJointValue(joints, j, q, value_node.pointer, "");
      times.push_back(t);
      values.push_back(q);
    }
    joints.curves[j] = std::make_shared<JointCurve>(
        JointCurve::keys(std::move(times), std::move(values), interpolation));
  }
}

void Parser::parseJointTrajectory(const Node& node, RobotJoints& joints) {
  const Fields fields(*this, node, SceneObject::kJointTrajectory);
  JointCurve::Interpolation interpolation = JointCurve::Interpolation::kLinear;
  if (const auto n = fields.get("interpolation")) {
    interpolation = static_cast<JointCurve::Interpolation>(choice(*n, {"linear", "spline"}));
  }
  const Node file = fields.require("file");
  const std::filesystem::path path = inputFile(file, "joint trajectory file", /*nonempty=*/false);
  const std::string given = sanitizeForMessage(file->get_ref<const std::string&>());
  const std::uint64_t max_bytes = policy_.get(policy::Limit::kTrajectoryFileBytes);
  std::error_code ec;
  if (const std::uintmax_t size = std::filesystem::file_size(path, ec); !ec && size > max_bytes) {
    fail(file.pointer, given + ": " +
                           policy::limitExceeded(policy::Limit::kTrajectoryFileBytes, size,
                                                 max_bytes, "the file"));
  }
  Result<std::string> text = readFileBounded(path, max_bytes, "a joint trajectory file");
  if (!text) fail(file.pointer, sanitizeForMessage(text.error().message));
  Result<ColumnTable> table = parseColumnTable(*text, given, policy_);
  if (!table) fail(file.pointer, table.error().message);
  // Scene time = file time − the first row's, as a trajectory motion's default time_origin.
  std::vector<double> times = table->times;
  const double from = times.front();
  for (double& t : times) t -= from;
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1]) || !std::isfinite(times[i])) {
      fail(file.pointer, given + ":" + std::to_string(table->lines[i]) +
                             ": the time is too close to the previous row's for double precision "
                             "once the first row's time is taken off");
    }
  }
  std::vector<std::string> unused;
  for (std::size_t c = 0; c < table->names.size(); ++c) {
    if (c == table->time_column) continue;
    const std::string& name = table->names[c];
    if (!joints.index.contains(name)) {
      unused.push_back(name);
      continue;
    }
    const std::size_t j = drivenJoint(joints, name, file.pointer);
    const std::vector<double>& values = table->columns[c];
    for (std::size_t r = 0; r < values.size(); ++r) {
      checkJointValue(joints, j, values[r], file.pointer,
                      given + ":" + std::to_string(table->lines[r]) + ": ");
    }
    joints.curves[j] = std::make_shared<JointCurve>(JointCurve::keys(times, values, interpolation));
  }
  if (!unused.empty()) {
    std::vector<std::string> names;
    for (const UrdfJointData& joint : joints.model.joints) {
      if (movable(joint.type) && !joint.mimic) names.push_back(joint.name);
    }
    std::string columns;
    for (const std::string& name : unused)
      columns += (columns.empty() ? "" : ", ") + quoteKey(name);
    std::string message = given + ": " + (unused.size() > 1 ? "columns " : "column ") + columns +
                          (unused.size() > 1 ? " name" : " names") + " no joint of " +
                          joints.urdf_name + " and " + (unused.size() > 1 ? "are" : "is") +
                          " not used";
    if (const auto match = closestMatch(unused.front(), names)) {
      message += " — did you mean " + quoteKey(*match) + "?";
    }
    warn(file.pointer, message);
  }
}

}  // namespace dqanim::scene::parsing
