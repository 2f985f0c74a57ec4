#pragma once
/// \file
/// The open revolute chain of a factorization P = (t − H_1)⋯(t − H_n) as a URDF robot description
/// (ROS's Unified Robot Description Format), so that ROS tools can load and drive it.
///
/// The robot: link `base` (the fixed frame of P), joints `joint_1` … `joint_n` of type revolute
/// with links `link_1` … `link_n`, and a fixed joint to the link `end_effector`, whose frame is the
/// moving frame of P. The link frames are the home frames of homeJointFrames() (joint_frames.hpp:
/// z on the joint axis, x along the common normal to the next axis, Craig's modified
/// Denavit–Hartenberg convention); each joint's <origin> is frame_{i−1}⁻¹ frame_i, its axis
/// "0 0 1". Joint angle 0 is the home configuration t = ∞, where every factor is the identity and
/// the end effector coincides with the base. At curve parameter t joint i stands at
///   q_i(t) = 2 atan2(|h_i|, t − h0_i)  for H_i = h0_i + h_i + ε d_i  (rotationAngle()),
/// in (0, 2π): 2π as t → −∞, π at t = h0_i, 0 as t → +∞. The joint limits are therefore [0, 2π].
/// With q_i = q_i(t) for all i, the end effector's pose is P(t)'s (Study-normalized) pose; each
/// joint's comment in the file gives h0_i and |h_i|.
/// URDF has one root link per file, so each factorization is a file of its own.

#include <filesystem>
#include <string>
#include <vector>

#include "dqanim/common/input_file.hpp"
#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"

namespace dqanim::mechanism {

/// The URDF text (ending in a newline) of the open chain of the factors H_1 … H_n; `robot_name`
/// is written as the robot's name attribute (letters, digits, '_' and '-' only: the caller's
/// names are fixed strings) and `description` as a comment ("--" is replaced by "- -").
/// Precondition: each H_i has a non-zero primal vector part (a rotation quaternion).
/// `base` is the pose of the chain's fixed frame in the frame of the link `base` (identity for a
/// monic P; the leading coefficient C_n for C = C_n P, so that the end effector follows C(t)): it
/// is folded into the first joint's origin and the end effector's, the joint angles unchanged.
std::string openChainUrdf(const std::vector<DualQuaterniond>& factors,
                          const std::string& robot_name, const std::string& description,
                          const DualQuaterniond& base = DualQuaterniond());

/// One open chain for writeChainUrdfs(): its factors, name and description as in openChainUrdf().
struct UrdfChain {
  std::vector<DualQuaterniond> factors;
  std::string robot_name;
  std::string description;
};

/// Writes each chain to urdfPathFor(file, k, chains.size()), atomically, all on the same `base`;
/// the paths written, or the first write error. Before anything is written every one of those
/// paths is checked against `inputs` (checkOutputIsNoInput(), common/output_path.hpp: "--urdf
/// chain-1.urdf: is the input file (chain-1.urdf); an output never replaces an input",
/// ErrorKind::kBadInput), so that FILE-2 never replaces the input a design was read from.
Result<std::vector<std::filesystem::path>> writeChainUrdfs(
    const std::filesystem::path& file, const std::vector<UrdfChain>& chains,
    const DualQuaterniond& base, const std::vector<InputFile>& inputs = {});

/// The file for factorization k (1-based) of `count`: `file` itself when count is 1, otherwise
/// the stem with "-k" before the extension (linkage.urdf → linkage-1.urdf, linkage-2.urdf, …).
std::filesystem::path urdfPathFor(const std::filesystem::path& file, std::size_t k,
                                  std::size_t count);

}  // namespace dqanim::mechanism
