// The URDF of a factorization's open chain (dqanim/mechanism/urdf_writer.hpp), read back by a real URDF parser
// (urdfdom): forward kinematics at the joint angles q_i(t) = rotationAngle(H_i, t) must give the
// motion polynomial's pose at t. End to end: `dqanim factor --urdf` and ROS's check_urdf.
#include "dqanim/mechanism/urdf_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dqanim/kinematics/homogeneous_matrix.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "support/run_cli.hpp"

namespace dqanim {
namespace {

using Matrix4 = Eigen::Matrix4d;

DualQuaterniond dq(double w, double x, double y, double z, double dw, double dx, double dy,
                   double dz) {
  return DualQuaterniond(Quaterniond(w, x, y, z), Quaterniond(dw, dx, dy, dz));
}

/// The 4×4 of a urdf::Pose (position, then rotation as a unit quaternion x, y, z, w).
Matrix4 toMatrix(const urdf::Pose& p) {
  Matrix4 m = Matrix4::Identity();
  const Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  m.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix();
  m.block<3, 1>(0, 3) = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return m;
}

/// Forward kinematics of a serial URDF from its root to its only leaf: each joint's origin, then
/// its rotation by angles[i] about its axis (revolute joints in order; fixed joints add none).
Matrix4 forwardKinematics(const urdf::ModelInterface& model, const std::vector<double>& angles) {
  Matrix4 pose = Matrix4::Identity();
  urdf::LinkConstSharedPtr link = model.getRoot();
  std::size_t k = 0;
  while (link && !link->child_joints.empty()) {
    EXPECT_EQ(link->child_joints.size(), 1u) << "a serial chain";
    const urdf::Joint& joint = *link->child_joints[0];
    pose = pose * toMatrix(joint.parent_to_joint_origin_transform);
    if (joint.type == urdf::Joint::REVOLUTE) {
      const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
      Matrix4 r = Matrix4::Identity();
      r.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angles.at(k++), axis.normalized()).matrix();
      pose = pose * r;
    }
    link = model.getLink(joint.child_link_name);
  }
  EXPECT_EQ(k, angles.size());
  return pose;
}

/// For several t: the parsed URDF's end effector at q_i(t) against P(t)'s pose.
void expectUrdfReproducesTheMotion(const std::vector<DualQuaterniond>& factors) {
  const std::string text = mechanism::openChainUrdf(factors, "test_chain", "test");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  ASSERT_TRUE(model) << text;
  const DualQuaternionPolynomiald p = DualQuaternionPolynomiald::fromLinearFactors(factors);
  for (double t : {-7.0, -1.5, -0.25, 0.0, 0.5, 1.0, 3.0, 40.0}) {
    std::vector<double> q;
    for (const DualQuaterniond& h : factors) q.push_back(rotationAngle(h, t));
    const Matrix4 urdf_pose = forwardKinematics(*model, q);
    const Matrix4 expected = toGraphicsMatrix(p(t).normalized());
    const double error = (urdf_pose - expected).cwiseAbs().maxCoeff();
    EXPECT_LE(error, 1e-9) << "t = " << t << "\nURDF\n" << urdf_pose << "\nP(t)\n" << expected;
  }
}

const DualQuaterniond kH1 = dq(1, -3. / 7, 8. / 7, 5. / 7, 0, 19. / 49, -46. / 49, 85. / 49);
const DualQuaterniond kH2 = dq(0, -4. / 7, -1. / 7, 9. / 7, 0, 30. / 49, -3. / 49, 13. / 49);

TEST(UrdfWriter, ForwardKinematicsReproducesExample624) {
  expectUrdfReproducesTheMotion({kH1, kH2});
  // Both factorizations as the library finds them (H_1 H_2 and K_1 K_2).
  const MotionPolynomialAnalysis<double> a = analyzeMotionPolynomial(
      DualQuaternionPolynomiald::fromLinearFactors(std::vector<DualQuaterniond>{kH1, kH2}));
  for (const Factorization<double>& f : factorizeAll(a)) expectUrdfReproducesTheMotion(f.factors);
}

TEST(UrdfWriter, ForwardKinematicsReproducesRandomChains) {
  std::mt19937 engine(20261217);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 1; n <= 5; ++n) {
    std::vector<DualQuaterniond> h;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d v(u(engine), u(engine), u(engine) + 1.5);
      const Eigen::Vector3d c(u(engine), u(engine), u(engine));
      h.emplace_back(Quaterniond(u(engine), v), Quaterniond::pure(c.cross(v)));
    }
    SCOPED_TRACE("seed 20261217, degree " + std::to_string(n));
    expectUrdfReproducesTheMotion(h);
  }
}

TEST(UrdfWriter, ParallelAndIntersectingAxesGiveValidFrames) {
  // A planar chain (all axes along z, through (0,0,0), (1,0,0), (1,2,0)): parallel axes.
  const auto about_z_through = [](double x, double y, double h0) {
    const Eigen::Vector3d v(0, 0, 0.8);
    return DualQuaterniond(Quaterniond(h0, v),
                           Quaterniond::pure(Eigen::Vector3d(x, y, 0).cross(v)));
  };
  expectUrdfReproducesTheMotion(
      {about_z_through(0, 0, 0.3), about_z_through(1, 0, -0.5), about_z_through(1, 2, 1)});
  // A spherical chain (all axes through the origin): intersecting axes, and a repeated axis.
  expectUrdfReproducesTheMotion({dq(0.2, 1, 0, 0, 0, 0, 0, 0), dq(-1, 0, 1, 0.5, 0, 0, 0, 0),
                                 dq(0.5, 0, 1, 0.5, 0, 0, 0, 0)});
}

TEST(UrdfWriter, PathsAreNumberedForSeveralFactorizations) {
  EXPECT_EQ(mechanism::urdfPathFor("out/linkage.urdf", 1, 1), "out/linkage.urdf");
  EXPECT_EQ(mechanism::urdfPathFor("out/linkage.urdf", 2, 3), "out/linkage-2.urdf");
  EXPECT_EQ(mechanism::urdfPathFor("linkage", 1, 2), "linkage-1");
}

/// check_urdf's path, or empty when it is not installed (Debian: liburdfdom-tools).
std::filesystem::path checkUrdf() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::filesystem::path p = std::filesystem::path(dir) / "check_urdf";
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return {};
}

TEST(UrdfWriter, FactorWritesOneFilePerFactorizationThatCheckUrdfAccepts) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("dqanim-urdf-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const test::CliRun r =
      test::runCli({"factor", std::string(DQANIM_POLYNOMIAL_TEST_DATA) + "/example_6_24.json",
                    "--urdf", (dir / "linkage.urdf").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote 2 URDF files"), std::string::npos) << r.err;
  const std::filesystem::path tool = checkUrdf();
  for (const char* name : {"linkage-1.urdf", "linkage-2.urdf"}) {
    ASSERT_TRUE(std::filesystem::exists(dir / name)) << name;
    std::ifstream in(dir / name);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(urdf::parseURDF(text)) << name;
    if (tool.empty()) continue;
    const test::CliRun check = test::runProgram(tool, {(dir / name).string()});
    EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
    EXPECT_NE(check.out.find("Successfully Parsed XML"), std::string::npos) << check.out;
  }
  std::filesystem::remove_all(dir);
  if (tool.empty()) GTEST_SKIP() << "check_urdf is not installed (Debian: liburdfdom-tools)";
}

/// Reads a whole file.
std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The factors H_1 … H_n of factorization k in `dqanim design`'s JSON.
std::vector<DualQuaterniond> designFactors(const std::string& json, int k) {
  const nlohmann::json design = nlohmann::json::parse(json);
  std::vector<DualQuaterniond> factors;
  for (const auto& h : design["factorizations"][k]["factors"]) {
    const std::vector<double> c = h.get<std::vector<double>>();
    factors.push_back(dq(c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]));
  }
  return factors;
}

TEST(UrdfWriter, DesignChainsPassThroughTheGivenPoses) {
  // design_three_poses.json: poses 0 and 1 at t = 0, 1 and pose 2 at t = ∞ (all joints at 0).
  // Each chain is based at C_n, so its end effector at q_i(t_k) is pose k itself, not C_n⁻¹ of it.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("dqanim-design-urdf-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string input = std::string(DQANIM_POLYNOMIAL_TEST_DATA) + "/design_three_poses.json";
  const test::CliRun r = test::runCli({"design", input, "--urdf", (dir / "bennett.urdf").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote 2 URDF files"), std::string::npos) << r.err;
  const Matrix4 rz = [] {
    Matrix4 m = Matrix4::Identity();
    m.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).matrix();
    m.block<3, 1>(0, 3) = Eigen::Vector3d(1, 0, 0.5);
    return m;
  }();
  // Pose 2: twice the half-turn about x followed by the translation (1, 1, 1).
  Matrix4 half_turn = Matrix4::Identity();
  half_turn.topLeftCorner<3, 3>() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  half_turn.block<3, 1>(0, 3) = Eigen::Vector3d(1, 1, 1);
  const std::vector<std::pair<double, Matrix4>> poses = {
      {0.0, Matrix4::Identity()}, {1.0, rz}, {INFINITY, half_turn}};
  const std::filesystem::path tool = checkUrdf();
  for (const char* name : {"bennett-1.urdf", "bennett-2.urdf"}) {
    SCOPED_TRACE(name);
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(fileText(dir / name));
    ASSERT_TRUE(model);
    // The factors of this chain, read back from the JSON of the same design.
    const test::CliRun json = test::runCli({"design", input});
    ASSERT_EQ(json.exit_code, 0) << json.err;
    const auto factors = designFactors(json.out, name[8] - '1');
    for (const auto& [t, expected] : poses) {
      std::vector<double> q;
      for (const DualQuaterniond& h : factors)
        q.push_back(std::isinf(t) ? 0.0 : rotationAngle(h, t));
      const Matrix4 urdf_pose = forwardKinematics(*model, q);
      EXPECT_LE((urdf_pose - expected).cwiseAbs().maxCoeff(), 1e-9) << "t = " << t << "\nURDF\n"
                                                                    << urdf_pose << "\ngiven pose\n"
                                                                    << expected;
    }
    if (!tool.empty()) {
      EXPECT_EQ(test::runProgram(tool, {(dir / name).string()}).exit_code, 0);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(UrdfWriter, DesignUrdfPlaysBackAsASceneRobotAlongTheDesignsCurve) {
  // `dqanim design --urdf`'s chain brought into a scene's "robots": with joint i at
  // q_i(t) = rotationAngle(H_i, t) its end_effector body is the design's curve at t, the pose
  // of all joints at 0 (t = ∞) times the normalized P(t) = (t − H_1)(t − H_2).
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("dqanim-design-robot-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string input = std::string(DQANIM_POLYNOMIAL_TEST_DATA) + "/design_three_poses.json";
  const test::CliRun r = test::runCli({"design", input, "--urdf", (dir / "bennett.urdf").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const test::CliRun design = test::runCli({"design", input});
  ASSERT_EQ(design.exit_code, 0) << design.err;
  const std::vector<DualQuaterniond> factors = designFactors(design.out, 0);
  const DualQuaternionPolynomiald p = DualQuaternionPolynomiald::fromLinearFactors(factors);
  // The pose at t = ∞: pose 2 of the design input, the half-turn about x then (1, 1, 1).
  Matrix4 at_infinity = Matrix4::Identity();
  at_infinity.topLeftCorner<3, 3>() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  at_infinity.block<3, 1>(0, 3) = Eigen::Vector3d(1, 1, 1);
  for (const double t : {0.0, 0.5, 1.0, 2.5, -1.0}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    nlohmann::json joints = nlohmann::json::object();
    for (std::size_t i = 0; i < factors.size(); ++i) {
      joints["joint_" + std::to_string(i + 1)] = rotationAngle(factors[i], t);
    }
    const nlohmann::json scene = {
        {"robots", {{{"name", "bennett"}, {"urdf", "bennett-1.urdf"}, {"joints", joints}}}}};
    std::ofstream(dir / "scene.json") << scene.dump();
    const test::CliRun poses =
        test::runCli({"poses", (dir / "scene.json").string(), "--frames", "0"});
    ASSERT_EQ(poses.exit_code, 0) << poses.err;
    const nlohmann::json bodies = nlohmann::json::parse(poses.out)["frames"][0]["bodies"];
    const auto end = std::find_if(bodies.begin(), bodies.end(), [](const nlohmann::json& b) {
      return b["name"] == "bennett/end_effector";
    });
    ASSERT_NE(end, bodies.end()) << poses.out;
    Matrix4 got;
    for (int row = 0; row < 4; ++row) {
      for (int col = 0; col < 4; ++col) got(row, col) = (*end)["matrix"][row][col].get<double>();
    }
    const Matrix4 expected = at_infinity * toGraphicsMatrix(p(t).normalized());
    EXPECT_LE((got - expected).cwiseAbs().maxCoeff(), 1e-9) << "got\n"
                                                            << got << "\nexpected\n"
                                                            << expected;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dqanim
