#pragma once
/// \file
/// glTF 2.0 animations as plain data, evaluated exactly as the glTF 2.0 specification's
/// Appendix C ("Interpolation") says, and read from .gltf / .glb files (readGltfNodeAnimation(),
/// gltf_reader.cpp, with tinygltf: it keeps CUBICSPLINE tangents, which assimp 5.2 drops).
/// docs/gltf.md documents how a glTF node becomes a dqanim body.
///
/// A channel samples one property (translation, rotation, scale) of one node at key times t_k
/// (seconds, strictly increasing):
/// - before the first key and after the last the value clamps to the first / last key's value;
/// - at a key time the key's value is used as is (no interpolation is evaluated);
/// - STEP: v_k on [t_k, t_{k+1});
/// - LINEAR: (1 − u) v_k + u v_{k+1}, u = (t − t_k)/(t_{k+1} − t_k); rotations by Slerp on the
///   shorter arc (slerpShortestPath(), keys normalized first);
/// - CUBICSPLINE: each key stores (a_k in-tangent, v_k, b_k out-tangent) and, with Δ = t_{k+1} − t_k,
///     p(u) = (2u³ − 3u² + 1) v_k + Δ (u³ − 2u² + u) b_k + (−2u³ + 3u²) v_{k+1} + Δ (u³ − u²) a_{k+1};
///   a rotation is normalized after evaluation; where p(u) = 0 (q → −q with zero tangents at
///   u = ½, or huge tangents cancelling in double) the nearer key's rotation is taken.
/// A node's world transform is the product of its ancestors' and its own T·R·S, root first; with
/// uniform scales the product of similarities is (t_a + s_a R_a t_b, R_a R_b, s_a s_b).

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/motion.hpp"
#include "dqanim/kinematics/quaternion.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::scene {

/// How a glTF sampler interpolates (its "interpolation").
enum class GltfInterpolation { kStep, kLinear, kCubicSpline };

/// The node property a channel animates ("target.path"; "weights" is not read).
enum class GltfPath { kTranslation, kRotation, kScale };

/// One sampler bound to one property: key times and values, as doubles.
struct GltfChannel {
  GltfPath path = GltfPath::kTranslation;
  GltfInterpolation interpolation = GltfInterpolation::kLinear;
  /// Seconds, non-empty, strictly increasing.
  std::vector<double> times;
  /// components() numbers per element, one element per key, or three per key for CUBICSPLINE
  /// (in-tangent, value, out-tangent, as the file stores them). Rotations are (x, y, z, w), glTF's
  /// order; normalized-integer outputs are already turned into floats.
  std::vector<double> values;

  int components() const { return path == GltfPath::kRotation ? 4 : 3; }
  /// The value of key k (for CUBICSPLINE the middle element of its triple).
  Eigen::Vector4d keyValue(std::size_t k) const;
};

/// The channel's value at time t (Appendix C, see the file comment): 3 numbers for translation
/// and scale (the 4th is 0), a unit (x, y, z, w) for rotations. Precondition: the channel is
/// well formed (readGltfNodeAnimation() checks it), t is not NaN.
Eigen::Vector4d evaluateGltfChannel(const GltfChannel& channel, double t);

/// A rigid motion with a uniform scale: v ↦ s R v + t (glTF's T·R·S with sx = sy = sz = s).
struct GltfSimilarity {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Quaterniond rotation;  ///< unit
  double scale = 1;

  /// this ∘ child: (t_a + s_a R_a t_b, R_a R_b, s_a s_b).
  GltfSimilarity operator*(const GltfSimilarity& child) const;
  /// The rigid part R + (ε/2) T R.
  DualQuaterniond pose() const;
};

/// One node of the chain from the root to the animated node: its rest T·R·S (the file's
/// translation/rotation/scale, or its matrix decomposed) and the channels that replace them.
struct GltfChainNode {
  std::string name;  ///< the file's name ("" when it has none)
  int index = 0;     ///< the node's index in the file
  GltfSimilarity rest;
  std::optional<GltfChannel> translation;
  std::optional<GltfChannel> rotation;
  std::optional<GltfChannel> scale;

  /// The node's local T·R·S at time t.
  GltfSimilarity localAt(double t) const;
};

/// How far from uniform a scale may be, relative: |s_i − s_j| ≤ 1e-6 · max|s|. glTF stores
/// floats, so a uniform scale written by an exporter agrees to a few ulps (1e-7); a visibly
/// non-uniform one (a squashed robot link) differs by far more and cannot be a rigid body.
inline constexpr double kGltfUniformScaleTolerance = 1e-6;

/// The animation of one node with its parent chain, root first (the node last).
struct GltfNodeAnimation {
  std::vector<GltfChainNode> chain;
  std::string animation_name;  ///< the animation's name in the file ("" when it has none)

  /// world_T_node(t) in the file's frame (root first, T·R·S of each).
  GltfSimilarity worldAt(double t) const;
  /// Every channel's key times on the chain, merged, sorted, without duplicates.
  std::vector<double> keyTimes() const;
};

/// Which animation of a file: its index, or its name.
using GltfAnimationSelector = std::variant<std::size_t, std::string>;

/// Reads the animation `animation` of the glTF 2.0 file `path` (.gltf with embedded or side
/// buffers, or .glb) for the node named `node` (empty: the one node the animation moves).
///
/// The file is read whole within `policy` (loadGltfModel(): `gltf_bytes` for the file and its
/// buffers together, `gltf_json_bytes` for its JSON). Checked (errors are sentences for the caller to
/// prefix with the file and location): the file parses as glTF 2.0; the animation and the node
/// exist (names are listed when they do not, the node's name is unique); every sampler feeding
/// the chain has float key times that increase strictly, outputs of the right type (float, or for
/// rotations normalized bytes or shorts) and count (three per key for CUBICSPLINE), no sparse
/// accessors, accessors within their buffers; scales (rest and keyed) are uniform (a rigid body:
/// non-uniform scale is refused); a node matrix is a rotation times a uniform scale plus a
/// translation. Warnings (e.g. channels the chain does not use) go to `warnings`.
Result<GltfNodeAnimation> readGltfNodeAnimation(const std::filesystem::path& path,
                                                const GltfAnimationSelector& animation,
                                                const std::string& node,
                                                const policy::Policy& policy,
                                                std::vector<std::string>& warnings);
/// As above with the built-in limits but `gltf_bytes` set to `max_bytes`.
Result<GltfNodeAnimation> readGltfNodeAnimation(const std::filesystem::path& path,
                                                const GltfAnimationSelector& animation,
                                                const std::string& node, std::uintmax_t max_bytes,
                                                std::vector<std::string>& warnings);

/// The rotation turning glTF's +Y up onto dqanim's +Z up: +90° about x (x stays, y ↦ z,
/// z ↦ −y). A "gltf" motion with "up": "y" (the default, glTF's convention) gives
/// kGltfYUpToZUp · world_T_node; the exporter writes kGltfYUpToZUp⁻¹ · world_T_body.
DualQuaterniond gltfYUpToZUp();

/// A Motion that evaluates a GltfNodeAnimation: parent_T_body(t) = up · world_T_node(t).pose()
/// (the node's uniform scale is not part of a pose: docs/gltf.md).
class GltfNodeMotion final : public Motion {
 public:
  GltfNodeMotion(std::shared_ptr<const GltfNodeAnimation> animation, DualQuaterniond up)
      : animation_(std::move(animation)), up_(up) {}
  DualQuaterniond poseAt(double t) const override;
  const GltfNodeAnimation& animation() const { return *animation_; }

 private:
  std::shared_ptr<const GltfNodeAnimation> animation_;
  DualQuaterniond up_;
};

}  // namespace dqanim::scene
