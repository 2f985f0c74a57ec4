// URDF files read with urdfdom into plain data (see dqanim/scene/urdf_model.hpp).
#include "dqanim/scene/urdf_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <mutex>

#include "dqanim/common/read_file.hpp"

namespace dqanim::scene {

namespace {

// urdfdom reports through console_bridge's process-wide output handler; while a file is parsed
// this one collects the messages instead of printing them. One parse at a time holds it.
class CollectingHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

std::mutex& parseMutex() {
  static std::mutex mutex;
  return mutex;
}

DualQuaterniond toPose(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  const Eigen::Vector4d q(w, x, y, z);
  const Quaterniond rotation = Quaterniond::fromCoefficients(q / q.norm());
  const Eigen::Vector3d t(pose.position.x, pose.position.y, pose.position.z);
  return DualQuaterniond::fromRotationTranslation(rotation, t);
}

UrdfJointData::Type jointType(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return UrdfJointData::Type::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return UrdfJointData::Type::kContinuous;
    case urdf::Joint::PRISMATIC:
      return UrdfJointData::Type::kPrismatic;
    case urdf::Joint::FLOATING:
      return UrdfJointData::Type::kFloating;
    case urdf::Joint::PLANAR:
      return UrdfJointData::Type::kPlanar;
    case urdf::Joint::FIXED:
      return UrdfJointData::Type::kFixed;
    default:
      return UrdfJointData::Type::kUnknown;
  }
}

std::optional<UrdfVisualData> visualData(const urdf::Visual& visual,
                                         const urdf::ModelInterface& model) {
  if (!visual.geometry) return std::nullopt;
  UrdfVisualData out;
  out.link_T_visual = toPose(visual.origin);
  UrdfGeometry& g = out.geometry;
  switch (visual.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*visual.geometry);
      g.kind = UrdfGeometry::Kind::kBox;
      g.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*visual.geometry);
      g.kind = UrdfGeometry::Kind::kCylinder;
      g.radius = cylinder.radius;
      g.length = cylinder.length;
      break;
    }
    case urdf::Geometry::SPHERE:
      g.kind = UrdfGeometry::Kind::kSphere;
      g.radius = static_cast<const urdf::Sphere&>(*visual.geometry).radius;
      break;
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*visual.geometry);
      g.kind = UrdfGeometry::Kind::kMesh;
      g.filename = mesh.filename;
      g.scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      break;
    }
  }
  // A material given by name is the robot-level one of that name when there is one (urdfdom
  // keeps both the inline and the named ones there).
  urdf::MaterialSharedPtr material = visual.material;
  if (!visual.material_name.empty()) {
    if (const auto it = model.materials_.find(visual.material_name); it != model.materials_.end()) {
      material = it->second;
    }
  }
  // A texture-only material leaves urdfdom's default colour (0 0 0 1): no colour of its own.
  if (material && !(material->color.r == 0 && material->color.g == 0 && material->color.b == 0 &&
                    !material->texture_filename.empty())) {
    const urdf::Color& c = material->color;
    out.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
  }
  return out;
}

UrdfModelData modelData(const urdf::ModelInterface& model) {
  UrdfModelData out;
  out.name = model.getName();
  std::map<std::string, std::size_t> joint_index;
  for (const auto& [name, joint] : model.joints_) {
    UrdfJointData j;
    j.name = name;
    j.type = jointType(joint->type);
    j.parent_T_joint = toPose(joint->parent_to_joint_origin_transform);
    Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (axis.norm() > 0) j.axis = axis / axis.norm();
    const bool limited =
        j.type == UrdfJointData::Type::kRevolute || j.type == UrdfJointData::Type::kPrismatic;
    if (limited && joint->limits) j.limits = std::pair{joint->limits->lower, joint->limits->upper};
    if (joint->mimic) {
      j.mimic = UrdfJointData::Mimic{joint->mimic->joint_name, joint->mimic->multiplier,
                                     joint->mimic->offset};
    }
    joint_index.emplace(name, out.joints.size());
    out.joints.push_back(std::move(j));
  }
  // The links root first: a walk of the tree with an explicit stack (no recursion).
  std::vector<std::pair<urdf::LinkConstSharedPtr, std::optional<std::size_t>>> stack{
      {model.getRoot(), std::nullopt}};
  while (!stack.empty()) {
    auto [link, parent] = stack.back();
    stack.pop_back();
    UrdfLinkData l;
    l.name = link->name;
    l.parent_link = parent;
    if (link->parent_joint) l.parent_joint = joint_index.at(link->parent_joint->name);
    for (const urdf::VisualSharedPtr& visual : link->visual_array) {
      if (visual) {
        if (auto v = visualData(*visual, model)) l.visuals.push_back(std::move(*v));
      }
    }
    const std::size_t index = out.links.size();
    out.links.push_back(std::move(l));
    for (auto c = link->child_links.rbegin(); c != link->child_links.rend(); ++c) {
      stack.emplace_back(*c, index);
    }
  }
  return out;
}

}  // namespace

std::string urdfJointTypeName(UrdfJointData::Type type) {
  switch (type) {
    case UrdfJointData::Type::kFixed:
      return "fixed";
    case UrdfJointData::Type::kRevolute:
      return "revolute";
    case UrdfJointData::Type::kContinuous:
      return "continuous";
    case UrdfJointData::Type::kPrismatic:
      return "prismatic";
    case UrdfJointData::Type::kFloating:
      return "floating";
    case UrdfJointData::Type::kPlanar:
      return "planar";
    case UrdfJointData::Type::kUnknown:
      break;
  }
  return "unknown";
}

Result<UrdfModelData> parseUrdf(const std::string& xml, std::string_view display_name) {
  const std::string name(display_name);
  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> errors;
  try {
    const std::lock_guard<std::mutex> lock(parseMutex());
    CollectingHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (...) {
      console_bridge::restorePreviousOutputHandler();
      throw;
    }
    console_bridge::restorePreviousOutputHandler();
    errors = std::move(handler.errors);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    return Error{name + ": not a valid URDF: " + e.what(), ErrorKind::kBadInput};
  }
  if (!model) {
    std::string reason;
    for (const std::string& e : errors) reason += (reason.empty() ? "" : "; ") + e;
    if (reason.empty()) reason = "urdfdom could not read it";
    return Error{name + ": not a valid URDF: " + reason, ErrorKind::kBadInput};
  }
  if (!model->getRoot()) {
    return Error{name + ": not a valid URDF: it has no root link", ErrorKind::kBadInput};
  }
  UrdfModelData data = modelData(*model);
  for (const UrdfJointData& joint : data.joints) {
    if (joint.mimic && !model->getJoint(joint.mimic->joint)) {
      return Error{name + ": joint '" + joint.name + "' mimics joint '" + joint.mimic->joint +
                       "', which the URDF does not define",
                   ErrorKind::kBadInput};
    }
  }
  return data;
}

Result<UrdfModelData> readUrdfFile(const std::filesystem::path& path,
                                   std::string_view display_name) {
  Result<std::string> text = readFileBounded(path, kMaxUrdfFileBytes, "a URDF file");
  if (!text) return Error{text.error().message, ErrorKind::kBadInput};
  return parseUrdf(*text, display_name);
}

Result<std::filesystem::path> resolveUrdfMesh(
    const std::string& uri, const std::filesystem::path& urdf_dir,
    const std::map<std::string, std::filesystem::path>& package_paths,
    const std::string& ros_package_path, const std::string& ament_prefix_path) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  if (uri.starts_with(kPackage)) {
    const std::string rest = uri.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (const auto it = package_paths.find(package); it != package_paths.end()) {
      candidates.push_back(it->second / inside);
    }
    const auto each = [](const std::string& list, auto&& add) {
      std::size_t start = 0;
      while (start <= list.size()) {
        const std::size_t colon = std::min(list.find(':', start), list.size());
        if (colon > start) add(fs::path(list.substr(start, colon - start)));
        start = colon + 1;
      }
    };
    each(ros_package_path,
         [&](const fs::path& root) { candidates.push_back(root / package / inside); });
    each(ament_prefix_path, [&](const fs::path& prefix) {
      candidates.push_back(prefix / "share" / package / inside);
    });
  } else if (uri.starts_with(kFile)) {
    candidates.emplace_back(uri.substr(kFile.size()));
  } else {
    const fs::path given(uri);
    candidates.push_back(given.is_absolute() ? given : urdf_dir / given);
  }
  std::string tried;
  for (const fs::path& candidate : candidates) {
    std::error_code ec;
    const fs::path path = candidate.lexically_normal();
    if (fs::is_regular_file(path, ec)) return path;
    tried += (tried.empty() ? "" : ", ") + path.string();
  }
  if (tried.empty()) {
    tried =
        "nowhere: no folder is known for the package (give it in \"package_paths\", or set "
        "ROS_PACKAGE_PATH or AMENT_PREFIX_PATH)";
  }
  return Error{"mesh '" + uri + "' was not found; tried: " + tried, ErrorKind::kBadInput};
}

}  // namespace dqanim::scene
