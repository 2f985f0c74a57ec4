// URDF robots end to end: `dqanim poses` of a scene's "robots" names every link ROBOT/LINK and
// places it as an independent evaluation of the URDF file does — 4×4 matrices built here from
// the XML's <origin xyz rpy>, <axis> and <mimic> (no dual quaternions), multiplied along the
// chain — to 1e-12 at random joint values.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sstream>

#include "cli/cli_test_support.hpp"

namespace dqanim {
namespace {

using nlohmann::json;
using Matrix4 = Eigen::Matrix4d;

const std::string kRobots = std::string(DQANIM_SOURCE_DIR) + "/assets/robots/example-robot-data";

std::string readText(const std::string& path) {
  const std::vector<std::uint8_t> bytes = test::readBytes(path);
  return std::string(bytes.begin(), bytes.end());
}

/// One <joint> of the XML, read with regular expressions (the test's own reader).
struct XmlJoint {
  std::string name, type, parent, child;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  std::string mimic;
  double multiplier = 1, offset = 0;
  double lower = -3, upper = 3;
};

std::string attribute(const std::string& element, const std::string& name) {
  std::smatch m;
  if (std::regex_search(element, m, std::regex("\\b" + name + "=\"([^\"]*)\""))) return m[1];
  return "";
}

Eigen::Vector3d triple(const std::string& text) {
  std::istringstream in(text);
  Eigen::Vector3d v;
  in >> v.x() >> v.y() >> v.z();
  return v;
}

std::vector<XmlJoint> readJoints(const std::string& xml) {
  std::vector<XmlJoint> out;
  const std::regex joint_re("<joint\\b([^>]*)>([\\s\\S]*?)</joint>");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), joint_re);
       it != std::sregex_iterator(); ++it) {
    const std::string head = (*it)[1], body = (*it)[2];
    XmlJoint j;
    j.name = attribute(head, "name");
    j.type = attribute(head, "type");
    std::smatch m;
    const auto element = [&](const std::string& tag) {
      return std::regex_search(body, m, std::regex("<" + tag + "\\b[^>]*>")) ? m.str(0)
                                                                             : std::string();
    };
    j.parent = attribute(element("parent"), "link");
    j.child = attribute(element("child"), "link");
    if (const std::string o = element("origin"); !o.empty()) {
      if (!attribute(o, "xyz").empty()) j.xyz = triple(attribute(o, "xyz"));
      if (!attribute(o, "rpy").empty()) j.rpy = triple(attribute(o, "rpy"));
    }
    if (const std::string a = element("axis"); !a.empty()) j.axis = triple(attribute(a, "xyz"));
    j.axis.normalize();
    if (const std::string l = element("limit"); !l.empty() && j.type != "continuous") {
      j.lower = std::stod(attribute(l, "lower"));
      j.upper = std::stod(attribute(l, "upper"));
    }
    if (const std::string mm = element("mimic"); !mm.empty()) {
      j.mimic = attribute(mm, "joint");
      if (!attribute(mm, "multiplier").empty())
        j.multiplier = std::stod(attribute(mm, "multiplier"));
      if (!attribute(mm, "offset").empty()) j.offset = std::stod(attribute(mm, "offset"));
    }
    out.push_back(j);
  }
  return out;
}

Eigen::Matrix3d rotX(double a) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return r;
}
Eigen::Matrix3d rotY(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
Eigen::Matrix3d rotZ(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}
/// Rodrigues: R = I + sin q K + (1 − cos q) K², K the cross-product matrix of the unit axis.
Eigen::Matrix3d rotAxis(const Eigen::Vector3d& u, double q) {
  Eigen::Matrix3d k;
  k << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
  return Eigen::Matrix3d::Identity() + std::sin(q) * k + (1 - std::cos(q)) * k * k;
}

/// URDF's joint: Trans(xyz) · Rz(yaw) Ry(pitch) Rx(roll) · (rotation about, or slide along, the
/// axis by q).
Matrix4 jointMatrix(const XmlJoint& j, double q) {
  Matrix4 origin = Matrix4::Identity();
  origin.topLeftCorner<3, 3>() = rotZ(j.rpy.z()) * rotY(j.rpy.y()) * rotX(j.rpy.x());
  origin.topRightCorner<3, 1>() = j.xyz;
  Matrix4 motion = Matrix4::Identity();
  if (j.type == "revolute" || j.type == "continuous")
    motion.topLeftCorner<3, 3>() = rotAxis(j.axis, q);
  if (j.type == "prismatic") motion.topRightCorner<3, 1>() = q * j.axis;
  return origin * motion;
}

/// world_T_link of every link, the base at `base`, joint values by name (mimics follow).
std::map<std::string, Matrix4> forwardKinematics(const std::vector<XmlJoint>& joints,
                                                 const std::map<std::string, double>& q,
                                                 const std::string& root, const Matrix4& base) {
  std::map<std::string, Matrix4> world{{root, base}};
  for (bool grew = true; grew;) {
    grew = false;
    for (const XmlJoint& j : joints) {
      if (world.contains(j.child) || !world.contains(j.parent)) continue;
      double value = 0;
      if (!j.mimic.empty()) {
        value = j.multiplier * (q.contains(j.mimic) ? q.at(j.mimic) : 0.0) + j.offset;
      } else if (q.contains(j.name)) {
        value = q.at(j.name);
      }
      world[j.child] = world[j.parent] * jointMatrix(j, value);
      grew = true;
    }
  }
  return world;
}

Matrix4 matrixOf(const json& body) {
  Matrix4 m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = body["matrix"][r][c].get<double>();
  }
  return m;
}

class RobotPosesTest : public ::testing::Test {
 protected:
  /// The bodies of `dqanim poses` of `scene` at frame `frame`, by name.
  std::map<std::string, Matrix4> poses(const json& scene, int frame = 0) {
    const std::string text = scene.dump();
    test::writeBytes(dir_ / "robot.json", std::vector<std::uint8_t>(text.begin(), text.end()));
    const test::CliRun run = test::runCli(
        {"poses", "robot.json", "--frames", std::to_string(frame)}, {.cwd = dir_.path()});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    std::map<std::string, Matrix4> out;
    if (run.exit_code != 0) return out;
    const json document = json::parse(run.out);
    for (const json& body : document["frames"][0]["bodies"]) {
      out[body["name"].get<std::string>()] = matrixOf(body);
    }
    return out;
  }
  void expectForwardKinematics(const std::string& urdf, const std::string& root,
                               const std::string& robot, unsigned seed) {
    const std::vector<XmlJoint> joints = readJoints(readText(urdf));
    ASSERT_FALSE(joints.empty());
    std::mt19937 engine(seed);
    for (int trial = 0; trial < 5; ++trial) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
      std::map<std::string, double> q;
      json values = json::object();
      for (const XmlJoint& j : joints) {
        if (j.type == "fixed" || !j.mimic.empty()) continue;
        // Mimics must stay inside their own limits: the fingers' multiplier is 1, limits equal.
        std::uniform_real_distribution<double> u(j.lower, j.upper);
        q[j.name] = j.type == "continuous" ? 4 * u(engine) : u(engine);
        values[j.name] = q[j.name];
      }
      // A base pose: a rotation by 0.7 rad about (1, 2, 2)/3 and a translation.
      const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 2) / 3;
      Matrix4 base = Matrix4::Identity();
      base.topLeftCorner<3, 3>() = rotAxis(axis, 0.7);
      base.topRightCorner<3, 1>() = Eigen::Vector3d(0.5, -1, 0.25);
      const json scene = {
          {"robots",
           {{{"name", robot},
             {"urdf", urdf},
             {"package_paths", {{"example-robot-data", kRobots}}},
             {"base",
              {{"translation", {0.5, -1, 0.25}},
               {"rotation", {{"axis", {1.0 / 3, 2.0 / 3, 2.0 / 3}}, {"angle_rad", 0.7}}}}},
             {"joints", values}}}}};
      const std::map<std::string, Matrix4> got = poses(scene);
      const std::map<std::string, Matrix4> expected = forwardKinematics(joints, q, root, base);
      ASSERT_EQ(got.size(), expected.size());
      for (const auto& [link, m] : expected) {
        const std::string name = robot + "/" + link;
        ASSERT_TRUE(got.contains(name)) << name;
        const double error = (got.at(name) - m).cwiseAbs().maxCoeff();
        EXPECT_LE(error, 1e-12) << name << "\ngot\n" << got.at(name) << "\nexpected\n" << m;
      }
    }
  }
  test::ScratchDir dir_;
};

TEST_F(RobotPosesTest, PandaLinksAreTheUrdfsForwardKinematics) {
  // 7 revolute joints, two prismatic fingers (one a <mimic>), fixed joints, rpy origins.
  const unsigned seed = std::random_device{}();
  std::cout << "seed " << seed << "\n";
  expectForwardKinematics(kRobots + "/robots/panda_description/urdf/panda.urdf", "panda_link0",
                          "panda", seed);
}

TEST_F(RobotPosesTest, PendulumLinksAreTheUrdfsForwardKinematics) {
  // Continuous joints, turned beyond 2π.
  const unsigned seed = std::random_device{}();
  std::cout << "seed " << seed << "\n";
  expectForwardKinematics(
      kRobots + "/robots/double_pendulum_description/urdf/double_pendulum_continuous.urdf",
      "base_link", "pendulum", seed);
}

TEST_F(RobotPosesTest, KeysAndTrajectoriesDriveTheJoints) {
  const std::string urdf = kRobots + "/robots/panda_description/urdf/panda.urdf";
  const std::vector<XmlJoint> joints = readJoints(readText(urdf));
  const std::string csv =
      "time,panda_joint2,panda_finger_joint1\n10,0,0\n11,0.5,0.02\n12,1.5,0.04\n";
  test::writeBytes(dir_ / "q.csv", std::vector<std::uint8_t>(csv.begin(), csv.end()));
  // Frames 0..4 at t = 0, 0.5, 1, 1.5, 2: the CSV's scene times are file time − 10.
  json scene = json::parse(R"({
      "output": {"frames": 5}, "time": {"start": 0, "end": 2},
      "robots": [{"name": "arm",
                  "joints": {"panda_joint1": {"keys": [{"time": 0, "value": 0},
                                                       {"time": 2, "value": 1.2}]},
                             "panda_joint4": -1.0},
                  "joint_trajectory": {"file": "q.csv"}}]})");
  scene["robots"][0]["urdf"] = urdf;
  scene["robots"][0]["package_paths"] = {{"example-robot-data", kRobots}};
  const std::vector<std::map<std::string, double>> expected = {
      {{"panda_joint1", 0}, {"panda_joint2", 0}, {"panda_finger_joint1", 0}},
      {{"panda_joint1", 0.3}, {"panda_joint2", 0.25}, {"panda_finger_joint1", 0.01}},
      {{"panda_joint1", 0.6}, {"panda_joint2", 0.5}, {"panda_finger_joint1", 0.02}},
      {{"panda_joint1", 0.9}, {"panda_joint2", 1.0}, {"panda_finger_joint1", 0.03}},
      {{"panda_joint1", 1.2}, {"panda_joint2", 1.5}, {"panda_finger_joint1", 0.04}}};
  for (int frame = 0; frame < 5; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    std::map<std::string, double> q = expected[static_cast<std::size_t>(frame)];
    q["panda_joint4"] = -1.0;
    const auto got = poses(scene, frame);
    const auto want = forwardKinematics(joints, q, "panda_link0", Matrix4::Identity());
    for (const auto& [link, m] : want) {
      ASSERT_TRUE(got.contains("arm/" + link));
      EXPECT_LE((got.at("arm/" + link) - m).cwiseAbs().maxCoeff(), 1e-12) << link;
    }
  }
}

}  // namespace
}  // namespace dqanim
