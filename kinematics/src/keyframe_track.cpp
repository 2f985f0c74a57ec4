#include "dqanim/kinematics/keyframe_track.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/huge_pages.hpp"
#include "dqanim/common/number_format.hpp"

namespace dqanim {

std::string validateKeyframes(std::span<const Keyframe> keys) {
  if (keys.empty()) return "a keyframe track needs at least one key";
  for (std::size_t i = 0; i < keys.size(); ++i) {
    // Built only for a message: a track of a million keys (a trajectory file) checks them all.
    const auto key = [i] { return "key " + std::to_string(i); };
    if (!std::isfinite(keys[i].time)) return key() + ": the time is not a finite number";
    if (i > 0 && !(keys[i].time > keys[i - 1].time)) {
      return key() + ": time " + formatShortest(keys[i].time) + " is not later than key " +
             std::to_string(i - 1) + "'s time " + formatShortest(keys[i - 1].time) +
             "; key times must increase strictly";
    }
    if (!keys[i].pose.isUnitRelative(kKeyframeUnitTolerance)) {
      const DualNumberd n = keys[i].pose.squaredNorm();
      return key() +
             ": the pose is not a unit dual quaternion (|Q1|^2 = " + formatShortest(n.real) +
             ", Study residual " + formatShortest(n.dual) + ")";
    }
  }
  return {};
}

KeyframeTrack::KeyframeTrack(std::vector<Keyframe> keys, KeyframeTrackOptions options)
    : keys_(std::move(keys)), options_(options) {
  DQANIM_ASSERT(!keys_.empty(), "dqanim::KeyframeTrack::KeyframeTrack(): no keys");
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    DQANIM_ASSERT(std::isfinite(keys_[i].time),
                  "dqanim::KeyframeTrack::KeyframeTrack(): key times must be finite");
    DQANIM_ASSERT(i == 0 || keys_[i].time > keys_[i - 1].time,
                  "dqanim::KeyframeTrack::KeyframeTrack(): key times must increase strictly");
    DQANIM_ASSERT(keys_[i].pose.isUnitRelative(kKeyframeUnitTolerance),
                  "dqanim::KeyframeTrack::KeyframeTrack(): key poses must be unit");
  }
  const std::size_t n = keys_.size();
  // A trajectory file's track has a million keys: hundreds of MB faulted in at once.
  reserveWithHugePages(times_, n);
  reserveWithHugePages(poses_, n);
  reserveWithHugePages(translations_, n);
  for (const Keyframe& key : keys_) {
    times_.push_back(key.time);
    DualQuaterniond pose = key.pose;
    // Shortest path: the sign that makes ⟨previous Q1, Q1⟩ ≥ 0, chained from the first key.
    if (options_.shortest_path && !poses_.empty() &&
        poses_.back().primal().dot(pose.primal()) < 0.0) {
      pose = -pose;
    }
    poses_.push_back(pose);
    translations_.push_back(key.pose.translation());  // T = 2 Q2 Q1*, the same for ±Q
  }
  reserveWithHugePages(inverse_durations_, n - 1);
  reserveWithHugePages(segments_, n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    inverse_durations_.push_back(1.0 / (times_[i + 1] - times_[i]));
    segments_.emplace_back(poses_[i], poses_[i + 1], /*shortest_path=*/false);
  }
  if (options_.interpolation != KeyframeInterpolation::kScLerp &&
      options_.translation == TranslationInterpolation::kLagrange) {
    lagrange_.emplace(times_, translations_);
  }
}

std::size_t KeyframeTrack::segmentAt(double t) const {
  DQANIM_ASSERT(!segments_.empty(),
                "dqanim::KeyframeTrack::segmentAt(): the track has a single key");
  DQANIM_ASSERT(!std::isnan(t), "dqanim::KeyframeTrack::segmentAt(): t is NaN");
  // The first key time > t, minus one: t_i ≤ t < t_{i+1}; clamped to the existing segments.
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::ptrdiff_t i = (it - times_.begin()) - 1;
  return static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(i, 0, static_cast<std::ptrdiff_t>(segments_.size()) - 1));
}

const ScLerpSegment<double>& KeyframeTrack::segment(std::size_t i) const {
  DQANIM_ASSERT(i < segments_.size(),
                "dqanim::KeyframeTrack::segment(): the segment index is out of range");
  return segments_[i];
}

DualQuaterniond KeyframeTrack::poseAt(double t) const {
  DQANIM_ASSERT(!std::isnan(t), "dqanim::KeyframeTrack::poseAt(): t is NaN");
  if (t <= times_.front()) return poses_.front();
  if (t >= times_.back()) return poses_.back();
  const std::size_t i = segmentAt(t);
  // The segment's own parameter s ∈ [0, 1).
  const double s = (t - times_[i]) * inverse_durations_[i];
  if (options_.interpolation == KeyframeInterpolation::kScLerp) return segments_[i](s);

  const Quaterniond& r0 = poses_[i].rotation();
  const Quaterniond& r1 = poses_[i + 1].rotation();
  // The keys are already sign-adjusted, so the plain forms follow them as chained.
  const Quaterniond rotation =
      options_.interpolation == KeyframeInterpolation::kSlerp ? slerp(r0, r1, s) : nlerp(r0, r1, s);
  const Eigen::Vector3d translation =
      lagrange_ ? (*lagrange_)(t)
                : Eigen::Vector3d((1.0 - s) * translations_[i] + s * translations_[i + 1]);
  return DualQuaterniond::fromRotationTranslation(rotation, translation);
}

}  // namespace dqanim
