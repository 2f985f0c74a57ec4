// The open chain of a factorization as URDF (see urdf_writer.hpp).
#include "dqanim/mechanism/urdf_writer.hpp"

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <span>
#include <sstream>

#include "dqanim/common/atomic_file.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/kinematics/homogeneous_matrix.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "dqanim/kinematics/polynomial/joint_frames.hpp"

namespace dqanim::mechanism {
namespace {

using Matrix4 = Eigen::Matrix4d;

/// "x y z" with the shortest round-trip numbers (no "-0").
std::string triple(double a, double b, double c) {
  const auto f = [](double x) { return formatShortest(x == 0.0 ? 0.0 : x); };
  return f(a) + " " + f(b) + " " + f(c);
}

/// URDF's <origin xyz rpy> of a rigid transform: R = Rz(yaw) Ry(pitch) Rx(roll) (fixed axes x,
/// y, z in that order). At cos(pitch) = 0 only yaw − roll (or yaw + roll) is defined: roll = 0.
std::string origin(const Matrix4& m) {
  const double r00 = m(0, 0), r10 = m(1, 0), r20 = m(2, 0);
  const double pitch = std::atan2(-r20, std::hypot(r00, r10));
  double roll = 0.0, yaw = 0.0;
  if (std::hypot(r00, r10) > 1e-12) {
    roll = std::atan2(m(2, 1), m(2, 2));
    yaw = std::atan2(r10, r00);
  } else {
    // R = Rz(yaw) Ry(±π/2): column 1 is (−sin yaw, cos yaw, 0).
    yaw = std::atan2(-m(0, 1), m(1, 1));
  }
  return "<origin xyz=\"" + triple(m(0, 3), m(1, 3), m(2, 3)) + "\" rpy=\"" +
         triple(roll, pitch, yaw) + "\"/>";
}

std::string commentText(std::string s) {
  for (std::size_t p = s.find("--"); p != std::string::npos; p = s.find("--", p)) {
    s.replace(p, 2, "- -");
  }
  return s;
}

}  // namespace

std::string openChainUrdf(const std::vector<DualQuaterniond>& factors,
                          const std::string& robot_name, const std::string& description,
                          const DualQuaterniond& base) {
  const Matrix4 base_matrix = toGraphicsMatrix(base);
  std::vector<Matrix4> frames = homeJointFrames(factors);
  for (Matrix4& frame : frames) frame = base_matrix * frame;
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n"
    << "<!-- " << commentText(description) << " -->\n"
    << "<!-- Written by dqanim. Joint angle 0 is the home configuration t = infinity; at\n"
    << "     curve parameter t joint i stands at q_i = 2 atan2(|h_i|, t - h0_i) in (0, 2 pi).\n"
    << "     Link frames: z on the joint axis, x along the common normal to the next axis\n"
    << "     (modified Denavit-Hartenberg). -->\n"
    << "<robot name=\"" << robot_name << "\">\n"
    << "  <link name=\"base\"/>\n";
  Matrix4 previous = Matrix4::Identity();
  const std::string upper = formatShortest(2 * std::numbers::pi);
  for (std::size_t i = 0; i < factors.size(); ++i) {
    const DualQuaterniond& h = factors[i];
    const std::string parent = i == 0 ? "base" : "link_" + std::to_string(i);
    const std::string child = "link_" + std::to_string(i + 1);
    s << "  <!-- joint_" << i + 1 << ": h0 = " << formatShortest(h.primal().w())
      << ", |h| = " << formatShortest(h.primal().vec().norm()) << " -->\n"
      << "  <joint name=\"joint_" << i + 1 << "\" type=\"revolute\">\n"
      << "    <parent link=\"" << parent << "\"/>\n"
      << "    <child link=\"" << child << "\"/>\n"
      << "    " << origin(invertedRigid(previous) * frames[i]) << "\n"
      << "    <axis xyz=\"0 0 1\"/>\n"
      << "    <limit lower=\"0\" upper=\"" << upper << "\" effort=\"0\" velocity=\"0\"/>\n"
      << "  </joint>\n"
      << "  <link name=\"" << child << "\"/>\n";
    previous = frames[i];
  }
  const std::string last = factors.empty() ? "base" : "link_" + std::to_string(factors.size());
  s << "  <joint name=\"end_effector_joint\" type=\"fixed\">\n"
    << "    <parent link=\"" << last << "\"/>\n"
    << "    <child link=\"end_effector\"/>\n"
    << "    " << origin(invertedRigid(previous) * base_matrix) << "\n"
    << "  </joint>\n"
    << "  <link name=\"end_effector\"/>\n"
    << "</robot>\n";
  return s.str();
}

Result<std::vector<std::filesystem::path>> writeChainUrdfs(const std::filesystem::path& file,
                                                           const std::vector<UrdfChain>& chains,
                                                           const DualQuaterniond& base,
                                                           const std::vector<InputFile>& inputs) {
  for (std::size_t k = 0; k < chains.size(); ++k) {
    const std::filesystem::path path = urdfPathFor(file, k + 1, chains.size());
    if (auto ok = checkOutputIsNoInput("--urdf", path, inputs); !ok) return ok.error();
  }
  std::vector<std::filesystem::path> written;
  for (std::size_t k = 0; k < chains.size(); ++k) {
    const UrdfChain& chain = chains[k];
    const std::string text =
        openChainUrdf(chain.factors, chain.robot_name, chain.description, base);
    const std::filesystem::path path = urdfPathFor(file, k + 1, chains.size());
    const Result<void> ok = writeFileAtomically(
        path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
    if (!ok) return ok.error();
    written.push_back(path);
  }
  return written;
}

std::filesystem::path urdfPathFor(const std::filesystem::path& file, std::size_t k,
                                  std::size_t count) {
  if (count == 1) return file;
  std::filesystem::path p = file;
  p.replace_filename(file.stem().string() + "-" + std::to_string(k) + file.extension().string());
  return p;
}

}  // namespace dqanim::mechanism
