#pragma once
// A URDF file read by urdfdom into plain data (docs/robots.md): the links root first (every
// parent before its children), their visuals, the joints with their origins, axes, limits and
// mimics. Nothing of urdfdom leaks past this header. Private to the scene library; the scene
// parser (parse_robot.cpp) turns the result into bodies.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"

namespace dqanim::scene {

/// Largest URDF file read, in bytes (robots' URDFs are tens of kilobytes).
inline constexpr std::uintmax_t kMaxUrdfFileBytes = std::uintmax_t{64} << 20;

struct UrdfGeometry {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Ones();
  double radius = 1;
  double length = 1;     ///< a cylinder's, along z
  std::string filename;  ///< a mesh's URI as written (package://, file:// or a path)
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

struct UrdfVisualData {
  UrdfGeometry geometry;
  DualQuaterniond link_T_visual;
  /// The material's rgba, inline or by name from the robot's materials; none without a colour.
  std::optional<Eigen::Vector4d> rgba;
};

struct UrdfLinkData {
  std::string name;
  std::vector<UrdfVisualData> visuals;
  /// The joint whose child this link is (index in UrdfModelData::joints); none for the root.
  std::optional<std::size_t> parent_joint;
  std::optional<std::size_t> parent_link;  ///< index in UrdfModelData::links
};

struct UrdfJointData {
  enum class Type { kFixed, kRevolute, kContinuous, kPrismatic, kFloating, kPlanar, kUnknown };
  std::string name;
  Type type = Type::kFixed;
  DualQuaterniond parent_T_joint;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit (urdfdom normalizes it)
  /// [lower, upper] of a revolute or prismatic joint; none for the others.
  std::optional<std::pair<double, double>> limits;
  struct Mimic {
    std::string joint;
    double multiplier = 1;
    double offset = 0;
  };
  std::optional<Mimic> mimic;
};

struct UrdfModelData {
  std::string name;
  std::vector<UrdfLinkData> links;  ///< the root first, every parent before its children
  std::vector<UrdfJointData> joints;
};

/// The name of a joint type as URDF writes it ("revolute", "floating", …).
std::string urdfJointTypeName(UrdfJointData::Type type);

/// Parses URDF XML text with urdfdom. Errors: "NAME: not a valid URDF: REASON" with urdfdom's
/// reasons (its log lines, collected instead of printed), e.g. a malformed XML, a joint naming a
/// missing link, two root links, a link with two parents; and a mimic naming a joint that does
/// not exist. Never prints (urdfdom's console output is captured while it parses).
Result<UrdfModelData> parseUrdf(const std::string& xml, std::string_view display_name);

/// Reads the file with readFileBounded() (at most kMaxUrdfFileBytes) and parses it.
Result<UrdfModelData> readUrdfFile(const std::filesystem::path& path,
                                   std::string_view display_name);

/// Where a visual mesh URI points: `package://NAME/REST` is looked up as DIR/REST for DIR the
/// folder `package_paths` gives NAME, then ROOT/NAME/REST for every ROOT of `ros_package_path`
/// (':'-separated), then PREFIX/share/NAME/REST for every PREFIX of `ament_prefix_path`; the
/// first existing regular file wins. `file:///abs` is that path; any other URI is a path relative
/// to `urdf_dir` (absolute paths as they are). Errors name the URI and every place tried:
/// "mesh 'package://p/m.dae' was not found; tried: /a/m.dae, /b/p/m.dae".
Result<std::filesystem::path> resolveUrdfMesh(
    const std::string& uri, const std::filesystem::path& urdf_dir,
    const std::map<std::string, std::filesystem::path>& package_paths,
    const std::string& ros_package_path, const std::string& ament_prefix_path);

}  // namespace dqanim::scene
