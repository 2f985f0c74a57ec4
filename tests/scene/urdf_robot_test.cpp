// A scene's "robots" (docs/robots.md) through the parser: the link bodies, their visuals and
// materials, package:// resolution in its documented order, a scene of robots alone.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "dqanim/scene/scene_parser.hpp"
#include "dqanim/scene/urdf_model.hpp"
#include "support/scratch_dir.hpp"

namespace dqanim::scene {
namespace {

namespace fs = std::filesystem;

void put(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

TEST(ResolveUrdfMesh, PackagePathsThenRosPackagePathThenAmentPrefixPath) {
  const test::ScratchDir dir;
  const fs::path given = dir / "given", ros = dir / "ros", ament = dir / "ament";
  const std::map<std::string, fs::path> packages = {{"arm", given}};
  const std::string ros_path = (dir / "none").string() + ":" + ros.string();
  const std::string uri = "package://arm/meshes/base.stl";
  // Nowhere: every place is named, in the order tried.
  const auto missing = resolveUrdfMesh(uri, dir.path(), packages, ros_path, ament.string());
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, "mesh 'package://arm/meshes/base.stl' was not found; tried: " +
                                         (given / "meshes/base.stl").string() + ", " +
                                         (dir / "none/arm/meshes/base.stl").string() + ", " +
                                         (ros / "arm/meshes/base.stl").string() + ", " +
                                         (ament / "share/arm/meshes/base.stl").string());
  put(ament / "share/arm/meshes/base.stl", "solid");
  EXPECT_EQ(*resolveUrdfMesh(uri, dir.path(), packages, ros_path, ament.string()),
            ament / "share/arm/meshes/base.stl");
  put(ros / "arm/meshes/base.stl", "solid");
  EXPECT_EQ(*resolveUrdfMesh(uri, dir.path(), packages, ros_path, ament.string()),
            ros / "arm/meshes/base.stl");
  put(given / "meshes/base.stl", "solid");
  EXPECT_EQ(*resolveUrdfMesh(uri, dir.path(), packages, ros_path, ament.string()),
            given / "meshes/base.stl");
  // file:// and relative paths.
  EXPECT_EQ(*resolveUrdfMesh("file://" + (given / "meshes/base.stl").string(), "/", {}, "", ""),
            given / "meshes/base.stl");
  EXPECT_EQ(*resolveUrdfMesh("meshes/base.stl", given, {}, "", ""), given / "meshes/base.stl");
  // A package no one knows.
  EXPECT_NE(resolveUrdfMesh("package://hand/x.stl", dir.path(), {}, "", "")
                .error()
                .message.find("no folder is known for the package"),
            std::string::npos);
}

TEST(UrdfRobots, PrimitiveVisualsWithOriginsAndMaterialsAndNoBodiesKey) {
  const test::ScratchDir dir;
  put(dir / "r.urdf", R"(<?xml version="1.0"?>
<robot name="r">
  <material name="blue"><color rgba="0 0 1 1"/></material>
  <link name="base">
    <visual><origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/>
      <geometry><box size="0.1 0.2 0.3"/></geometry><material name="blue"/></visual>
    <visual><geometry><sphere radius="0.05"/></geometry>
      <material name="red"><color rgba="1 0 0 0.5"/></material></visual>
  </link>
  <link name="tip"><visual><geometry><cylinder radius="0.01" length="0.4"/></geometry></visual></link>
  <link name="empty"/>
  <joint name="j" type="continuous"><parent link="base"/><child link="tip"/><axis xyz="0 0 2"/></joint>
  <joint name="k" type="fixed"><parent link="tip"/><child link="empty"/></joint>
</robot>)");
  auto loaded = parseScene(R"({"robots": [{"name": "r", "urdf": "r.urdf", "joints": {"j": 7}}]})",
                           "s.json", dir.path());
  ASSERT_TRUE(loaded) << loaded.error().message;
  const Scene& s = loaded->scene;
  ASSERT_EQ(s.bodies.size(), 3u);
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_EQ(s.robots[0].first_body, 0u);
  EXPECT_EQ(s.bodies[0].name, "r/base");
  EXPECT_EQ(s.bodies[1].name, "r/tip");
  EXPECT_EQ(s.bodies[1].parent, "r/base");
  EXPECT_EQ(s.bodies[2].parent, "r/tip");
  const auto& base = std::get<UrdfVisualsMesh>(s.bodies[0].mesh);
  ASSERT_EQ(base.visuals.size(), 2u);
  EXPECT_EQ(std::get<BoxMesh>(base.visuals[0].shape).size, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(*base.visuals[0].color, Rgb(0, 0, 1));  // the robot-level material by name
  EXPECT_LE((base.visuals[0].link_T_visual.translation() - Eigen::Vector3d(0, 0, 0.1)).norm(),
            1e-15);
  EXPECT_EQ(std::get<SphereMesh>(base.visuals[1].shape).radius, 0.05);
  EXPECT_EQ(*base.visuals[1].color, Rgb(1, 0, 0));
  EXPECT_EQ(s.bodies[0].opacity, 0.5);  // the alpha of its most transparent material
  const auto& tip = std::get<UrdfVisualsMesh>(s.bodies[1].mesh);
  EXPECT_EQ(std::get<CylinderMesh>(tip.visuals[0].shape).height, 0.4);
  EXPECT_FALSE(tip.visuals[0].color);
  EXPECT_TRUE(std::get<UrdfVisualsMesh>(s.bodies[2].mesh).visuals.empty());
  // The continuous joint's axis is normalized and its value unlimited.
  const auto& joint = std::get<RobotJointSpec>(s.bodies[1].motion);
  EXPECT_EQ(joint.axis, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(joint.value->valueAt(0), 7);
}

TEST(UrdfRobots, ALinkBodyNameTakenByABodyIsRefused) {
  const test::ScratchDir dir;
  put(dir / "r.urdf", R"(<robot name="r"><link name="base"/></robot>)");
  auto loaded = parseScene(
      R"({"bodies": [{"name": "r/base", "mesh": {"primitive": "cube"}}], "robots": [{"name": "r", "urdf": "r.urdf"}]})",
      "s.json", dir.path());
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().message,
            "s.json: /robots/0/name: the link body 'r/base' has the name of /bodies/0");
}

TEST(UrdfRobots, ATrajectoryColumnNamingNoJointIsAWarning) {
  const test::ScratchDir dir;
  put(dir / "r.urdf", R"(<robot name="r"><link name="a"/><link name="b"/>
  <joint name="elbow" type="continuous"><parent link="a"/><child link="b"/></joint></robot>)");
  put(dir / "q.csv", "t,elbw\n0,1\n");
  auto loaded = parseScene(
      R"({"robots": [{"name": "r", "urdf": "r.urdf", "joint_trajectory": {"file": "q.csv"}}]})",
      "s.json", dir.path());
  ASSERT_TRUE(loaded) << loaded.error().message;
  ASSERT_EQ(loaded->warnings.size(), 1u);
  EXPECT_EQ(loaded->warnings[0],
            "s.json: /robots/0/joint_trajectory/file: q.csv: column 'elbw' names no joint of "
            "r.urdf and is not used — did you mean 'elbow'?");
}

}  // namespace
}  // namespace dqanim::scene
