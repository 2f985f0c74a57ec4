#pragma once
/// \file
/// Keyframe tracks: a motion through poses given at key times (thesis §5.3–5.4).
///
/// Between consecutive keys the pose is interpolated piecewise, by ScLerp of the whole pose or by
/// Slerp / NLerp of the rotation with a linear or Lagrange translation curve. Each of these passes
/// through the keys and is continuous, but not C¹ at the keys (Opomba 5.29, 5.30): the velocity
/// jumps from one segment to the next. Lagrange translation is one polynomial through all keys
/// (smooth, but see the Runge caution in lagrange.hpp). Two smooth choices work on the whole pose
/// in the screw logarithm: kSpline, the C² interpolating spline of lie_cubic_spline.hpp (through
/// every key, natural end conditions), and kBSpline, the approximating cumulative cubic B-spline
/// of cumulative_bspline.hpp. Before the first key and after the last the pose is clamped to the
/// first and last key.
///
/// Example:
///
///     std::vector<Keyframe> keys = {{0.0, DualQuaterniond()},
///                                   {1.0, DualQuaterniond::fromTranslation({1, 0, 0})}};
///     const std::string problem = validateKeyframes(keys);  // empty: times increase, poses unit
///     const KeyframeTrack track(std::move(keys));  // ScLerp between the keys by default
///     const DualQuaterniond half_way = track.poseAt(0.5);

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/interpolation.hpp"
#include "dqanim/kinematics/lagrange.hpp"
#include "dqanim/kinematics/lie_cubic_spline.hpp"
#include "dqanim/kinematics/motion.hpp"
#include "dqanim/kinematics/pose_derivatives.hpp"
#include "dqanim/kinematics/screw.hpp"

namespace dqanim {

/// A pose at a time: parent_T_body at `time`.
struct Keyframe {
  double time = 0.0;
  DualQuaterniond pose;  ///< unit
};

/// How a track interpolates between keys.
enum class KeyframeInterpolation {
  kScLerp,  ///< ScLerp of the whole pose: one screw motion per segment
  kSlerp,   ///< Slerp of the rotation, translation by TranslationInterpolation
  kNLerp,   ///< NLerp of the rotation (not constant speed), translation by TranslationInterpolation
  /// The C² interpolating spline in the screw logarithm (lie_cubic_spline.hpp): passes through
  /// every key at its time, continuous velocity and acceleration, natural end conditions. Two
  /// keys give exactly ScLerp. Always shortest path.
  kSpline,
  /// The cumulative cubic B-spline of the keys as control poses (cumulative_bspline.hpp),
  /// approximating. Segment i runs from t_i to t_{i+1} with control poses P_{i−1} … P_{i+2};
  /// phantom keys P_{−1} = P_0 (P_1* P_0) and P_n = P_{n−1} (P_{n−2}* P_{n−1}) (the reflections
  /// of the neighbours along the end segments' screws) make it start exactly at the first key
  /// and end exactly at the last; the interior keys are only approached. Two keys give ScLerp.
  /// Uniform: C² in time only for equally spaced key times (otherwise each segment keeps its
  /// shape, and the speed changes at a key by the ratio of the two durations). Always shortest
  /// path.
  kBSpline,
};

/// How a kSlerp / kNLerp track interpolates the translation (ignored by kScLerp).
enum class TranslationInterpolation {
  kLinear,    ///< piecewise linear between consecutive keys
  kLagrange,  ///< the Lagrange polynomial through all keys at the key times (Trditev 5.6)
};

struct KeyframeTrackOptions {
  KeyframeInterpolation interpolation = KeyframeInterpolation::kScLerp;
  TranslationInterpolation translation = TranslationInterpolation::kLinear;
  /// Replace each key by its negative (the same pose) when the primal parts of it and the
  /// previous (already adjusted) key have a negative dot product, so every segment turns by at
  /// most π and the curve is continuous as a dual quaternion, not only as a pose. Off: the keys'
  /// coefficients are followed as given (a segment may go the long way round).
  bool shortest_path = true;
};

/// How far from unit a key's pose may be: |Q1|² − 1 at most 1e-9 and the Study residual
/// 2⟨Q1, Q2⟩ at most 1e-9 · max(1, |Q2|) (DualQuaternion::isUnitRelative(): rounding alone gives
/// a residual that grows with the translation). A loader normalizes user poses, so this only
/// catches poses that were never unit.
inline constexpr double kKeyframeUnitTolerance = 1e-9;

/// Checks keys for KeyframeTrack's preconditions: at least one key, finite times that increase
/// strictly, unit poses (within kKeyframeUnitTolerance, relative to the dual part). Returns the empty string when they
/// hold, else a sentence naming the first offending key (for a scene loader to prefix with the
/// file and location), e.g. "key 2: time 1 is not later than key 1's time 1; key times must
/// increase strictly".
std::string validateKeyframes(std::span<const Keyframe> keys);

/// A Motion through keyframes. Immutable; per-segment data (the relative logarithm for ScLerp,
/// the key rotations and translations, the Lagrange weights, the spline's cubics) is computed
/// once in the constructor, so poseAt() is a binary search plus one segment evaluation.
class KeyframeTrack final : public Motion {
 public:
  /// Preconditions: validateKeyframes(keys) is empty (asserted, with messages starting
  /// "dqanim::KeyframeTrack::KeyframeTrack(): ").
  explicit KeyframeTrack(std::vector<Keyframe> keys, KeyframeTrackOptions options = {});

  /// The interpolated pose; keys().front().pose for t ≤ startTime(), keys().back().pose for
  /// t ≥ endTime() (up to sign with shortest_path). Precondition: t is not NaN.
  /// Corner case: kNLerp without shortest_path asserts at the midpoint of a segment between
  /// antipodal keys (see nlerp()).
  DualQuaterniond poseAt(double t) const override;

  /// The pose with its analytic body twist and twist derivative (pose_derivatives.hpp), for
  /// every interpolation. Inside [startTime(), endTime()] the derivatives are those of the
  /// segment segmentAt(t) evaluates (at a key of a piecewise interpolation: the right-hand
  /// derivatives; at endTime(): the last segment's left-hand ones); outside, where the pose is
  /// clamped, zero. A single key: zero.
  PoseDerivatives derivativesAt(double t) const override;

  /// The keys as given.
  const std::vector<Keyframe>& keys() const { return keys_; }
  const KeyframeTrackOptions& options() const { return options_; }
  double startTime() const { return keys_.front().time; }
  double endTime() const { return keys_.back().time; }

  /// keys().size() − 1.
  std::size_t segmentCount() const { return segments_.size(); }
  /// The index i of the segment [t_i, t_{i+1}) that poseAt(t) evaluates, after clamping t to
  /// [startTime(), endTime()] (the last segment for t ≥ endTime()). Precondition: at least two
  /// keys, t not NaN.
  std::size_t segmentAt(double t) const;
  /// Segment i as a ScLerp segment between its (sign-adjusted) keys.
  const ScLerpSegment<double>& segment(std::size_t i) const;
  /// The screw axis of segment i in the parent frame (see ScLerpSegment::screw()): what a kScLerp
  /// track turns about between t_i and t_{i+1}. Precondition: i < segmentCount().
  Screw<double> segmentScrew(std::size_t i) const { return segment(i).screw(); }

 private:
  std::vector<Keyframe> keys_;
  KeyframeTrackOptions options_;
  std::vector<double> times_;
  std::vector<DualQuaterniond> poses_;  // sign-adjusted keys
  std::vector<Eigen::Vector3d> translations_;
  std::vector<double> inverse_durations_;
  std::vector<ScLerpSegment<double>> segments_;
  std::optional<LagrangeCurve> lagrange_;
  std::optional<LieCubicSpline> spline_;
  DualQuaterniond bspline_first_control_;  // the phantom key P_{−1}

  DualQuaterniond bsplinePoseAt(std::size_t i, double s) const;
  DualQuaternionJet<double> rotationTranslationJet(std::size_t i, double t, double s) const;
};

}  // namespace dqanim
