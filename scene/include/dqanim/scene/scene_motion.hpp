#pragma once
/// \file
/// From a parsed Scene (scene_file.hpp) to kinematics: each body's MotionSpec becomes a
/// dqanim::Motion, bodies with a parent are composed with it, and worldPoses() gives every body's
/// world pose at a scene time. This is the single source of truth for the poses that `dqanim
/// poses` prints and `dqanim render` draws. No GL.
///
/// Frames: a body's own motion gives motion_T_body(t), placed in its parent by the body's fixed
/// "origin" (parent_T_motion, the identity by default): parent_T_body(t) = origin · motion(t); its
/// world pose is
///   world_T_body(t) = world_T_parent(t) · parent_T_body(t)
/// (dual quaternions multiplied in that order, docs/conventions.md), evaluated parents first.
///
/// Example:
///
///     auto motion = scene::SceneMotion::build(loaded->scene);
///     if (!motion) return motion.error();
///     const std::vector<DualQuaterniond> world_T_body = motion->worldPoses(1.5);  // per body

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/keyframe_track.hpp"
#include "dqanim/kinematics/motion.hpp"
#include "dqanim/kinematics/polynomial/line.hpp"
#include "dqanim/kinematics/polynomial/motion_polynomial_motion.hpp"
#include "dqanim/scene/scene_file.hpp"

namespace dqanim::scene {

/// A "motion_polynomial" body's motion with scene time as its argument, and its linkage.
///
/// Scene time u maps to the polynomial as the spec says: "full" sweeps ℝ ∪ {∞} once over the
/// scene's time range (MotionPolynomialMotion's whole-motion sweep, s = (u − start)/(end − start),
/// starting and ending at t = ∞), [t0, t1] maps u linearly onto t ∈ [t0, t1]. Either way the pose
/// is evaluated homogeneously at a pair (a, b) (t = a/b; b = 0 is t = ∞), so no parameter is ever
/// infinite. The linkage is the factorization P = A_n (t − H_1)⋯(t − H_n) selected by "order"
/// (index in factorizeAll()'s enumeration; without "order", the given factors of a "factors" spec,
/// or the first factorization of a "coefficients" spec). With a "drive", scene time u turns joint k
/// of that factorization at constant speed instead: θ = speed · (u − start), t = t(θ) of
/// parameterOfJointAngle() (pose_interpolation.hpp), θ = 0 at t = ∞.
class PolynomialMotion final : public Motion {
 public:
  /// Builds it from the spec. Errors (not a motion polynomial, no factorization, an order beyond
  /// the factorizations that exist) are sentences without location.
  static Result<std::shared_ptr<const PolynomialMotion>> create(const MotionPolynomialSpec& spec,
                                                                const TimeRange& time);

  DualQuaterniond poseAt(double time) const override;
  /// The pose with its body twist and derivative, analytically: the jet of the homogeneous
  /// parameter (a, b) of the sweep, the range or the drive, through
  /// MotionPolynomialMotion::derivativesAtHomogeneous().
  PoseDerivatives derivativesAt(double time) const override;

  /// The factors H_1, …, H_n of the drawn factorization (monic P); empty when there is no
  /// linkage and the factorization failed numerically (the motion does not need it).
  const std::vector<DualQuaterniond>& factors() const { return factors_; }
  /// The poses of links 0 … n at scene time u, in the body's parent frame: link 0 is the pose of
  /// the leading coefficient A_n (the identity for a monic P), link i = link 0 · (a − b H_1)⋯
  /// (a − b H_i) normalized, so link n is poseAt(u) up to rounding.
  std::vector<DualQuaterniond> linkPoses(double time) const;
  /// Joint i's axis (i = 0 … n − 1) at scene time u in the parent frame: the axis of H_{i+1}
  /// moved by link i.
  std::vector<Line<double>> jointAxes(double time) const;
  bool linkage() const { return linkage_; }
  /// The chains drawn: 1, or every factorization's with "closed_loop" (chain 0 is factors()).
  std::size_t chainCount() const { return 1 + other_chains_.size(); }
  /// linkPoses() and jointAxes() of chain `chain` (< chainCount()).
  std::vector<DualQuaterniond> linkPoses(double time, std::size_t chain) const;
  std::vector<Line<double>> jointAxes(double time, std::size_t chain) const;

 private:
  PolynomialMotion(MotionPolynomialMotion motion, std::vector<DualQuaterniond> factors,
                   int parameter_exponent, const MotionPolynomialSpec& spec, const TimeRange& time);
  /// (a, b) with u = a/b for scene time `time` (u = t / 2^σ the parameter of motion_).
  std::pair<double, double> homogeneousParameter(double time) const;
  /// (a, b) with their first two derivatives in scene time.
  HomogeneousParameterJet parameterJet(double time) const;

  /// The motion of the normalized polynomial R(u), u = t / 2^σ (normalizeMotionPolynomial()).
  MotionPolynomialMotion motion_;
  std::vector<DualQuaterniond> factors_;         ///< H_i, in the file's parameter t
  std::vector<DualQuaterniond> scaled_factors_;  ///< K_i = H_i / 2^σ, factors of R's monic form
  /// The other factorizations' K_i, for a closed loop (empty otherwise).
  std::vector<std::vector<DualQuaterniond>> other_chains_;
  DualQuaterniond leading_pose_;
  bool full_;
  double parameter_start_;
  double parameter_end_;
  double time_start_;
  double time_span_;
  bool linkage_;
  std::optional<DriveSpec> drive_;
};

/// Builds the motion parent_T_body(t) of one MotionSpec, with the scene time as its argument.
///
/// - HelixSpec → HelixMotion(alpha, beta, period);
/// - StaticSpec → ConstantMotion(pose);
/// - KeyframesSpec → KeyframeTrack(keys, options);
/// - MotionPolynomialSpec → PolynomialMotion;
/// - RobotJointSpec → JointMotion (a robot link on its joint, joint_motion.hpp);
/// - GltfSpec → GltfNodeMotion (up · world_T_node), or with "resample" a KeyframeTrack through
///   its poses at the chain's key times.
/// `time` is the scene's interval (motions that map scene time onto a parameter need it).
/// Errors name the body location, e.g. "/bodies/2/motion: …"; `pointer` is that location.
Result<std::shared_ptr<const Motion>> makeMotion(const MotionSpec& spec, const TimeRange& time,
                                                 const std::string& pointer);

/// Every body's motion, local and composed, for one scene. Immutable after build(); poses may be
/// evaluated from several threads at once.
class SceneMotion {
 public:
  /// Builds the motions of every body of `scene` (see makeMotion()), and the camera's when it
  /// has one. Errors (a motion that cannot be built) start with "/bodies/I/motion: " or
  /// "/camera/motion: ", for the caller to prefix with the file.
  static Result<SceneMotion> build(const Scene& scene);

  std::size_t bodyCount() const { return local_.size(); }
  /// The body's own motion: motion_T_body(t) of body i, in its motion frame (parentTMotion()).
  /// Without an "origin" this is parent_T_body(t) (the world's frame when it has no parent).
  const Motion& localMotion(std::size_t i) const { return *local_[i]; }
  /// parent_T_motion of body i: its fixed "origin", the identity without one.
  DualQuaterniond parentTMotion(std::size_t i) const {
    return origin_[i] ? *origin_[i] : DualQuaterniond();
  }
  /// parent_T_body(t) of body i: parentTMotion(i) · localMotion(i).poseAt(t), the product taken
  /// only when the body has an origin (as in worldPoses()).
  DualQuaterniond parentTBody(std::size_t i, double t) const;
  /// world_T_motion(t) of body i: the frame its own motion, screw axes and joint axes live in,
  /// world_T_parent(t) · parentTMotion(i), without posing the other bodies.
  DualQuaterniond worldTMotionFrame(std::size_t i, double t) const;
  /// world_T_body(t) of body i: its own motion composed with its ancestors' (a ComposedMotion
  /// chain for bodies with a parent, the local motion otherwise). Gives exactly the poses of
  /// worldPoses() (the same products in the same order).
  const Motion& worldMotion(std::size_t i) const { return *world_[i]; }
  const std::shared_ptr<const Motion>& worldMotionPtr(std::size_t i) const { return world_[i]; }
  /// The keyframe track of body i, or null when its motion is not a keyframe track.
  const KeyframeTrack* keyframeTrack(std::size_t i) const;
  /// The motion polynomial of body i, or null when its motion is not one.
  const PolynomialMotion* polynomialMotion(std::size_t i) const;
  /// The index of body i's parent, or −1 for the world.
  long parentIndex(std::size_t i) const { return parent_[i]; }
  /// world_T_rig(t) of the camera's `motion`, or null when the camera has none
  /// (camera_motion.hpp places the camera with it).
  const Motion* cameraMotion() const { return camera_.get(); }

  /// world_T_body(t) of every body, in the scene's body order: each parent's world pose is
  /// computed once and multiplied on the left of its children's local poses, parents first.
  /// Precondition: t is not NaN.
  std::vector<DualQuaterniond> worldPoses(double t) const;

  /// world_T_body(t) of every body with its world body twist (ω, v) and the twist's time
  /// derivative (kinematics/pose_derivatives.hpp: angular velocity and origin velocity in the
  /// body's own frame): each local Motion::derivativesAt(), composed through the parents by
  /// composeDerivatives(), parents first. The poses equal worldPoses()' to rounding.
  /// Precondition: t is not NaN.
  std::vector<PoseDerivatives> worldDerivatives(double t) const;

 private:
  std::vector<std::shared_ptr<const Motion>> local_;
  std::vector<std::optional<DualQuaterniond>> origin_;  // empty: the identity
  std::vector<std::shared_ptr<const Motion>> world_;
  std::vector<long> parent_;
  std::vector<std::size_t> order_;  // parents first
  std::shared_ptr<const Motion> camera_;
};

/// Every body's world pose at scene time t (SceneMotion::worldPoses()).
inline std::vector<DualQuaterniond> worldPoses(const SceneMotion& motion, double t) {
  return motion.worldPoses(t);
}

}  // namespace dqanim::scene
