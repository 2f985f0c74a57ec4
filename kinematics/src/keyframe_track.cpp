#include "dqanim/kinematics/keyframe_track.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dqanim/common/assert.hpp"
#include "dqanim/common/huge_pages.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/kinematics/cumulative_bspline.hpp"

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
  // The splines work on poses (curves in SE(3), not in the double cover): always shortest path.
  const bool smooth = options_.interpolation == KeyframeInterpolation::kSpline ||
                      options_.interpolation == KeyframeInterpolation::kBSpline;
  const bool shortest_path = options_.shortest_path || smooth;
  for (const Keyframe& key : keys_) {
    times_.push_back(key.time);
    DualQuaterniond pose = key.pose;
    // Shortest path: the sign that makes ⟨previous Q1, Q1⟩ ≥ 0, chained from the first key.
    if (shortest_path && !poses_.empty() && poses_.back().primal().dot(pose.primal()) < 0.0) {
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
  if (smooth && n >= 2) {
    std::vector<DualVector<double>> logs;
    logs.reserve(n - 1);
    for (const ScLerpSegment<double>& segment : segments_) logs.push_back(segment.relativeLog());
    if (options_.interpolation == KeyframeInterpolation::kSpline) spline_.emplace(times_, logs);
    // P_{−1} = P_0 exp(−L_0) = P_0 (P_1* P_0)
    bspline_first_control_ = poses_[0] * exp(logs[0] * -1.0);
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

namespace {

/// NLerp of a segment's rotations as the keys give them. Without "shortest_path" consecutive keys
/// may be Q and −Q (the same pose): Lerp = (1 − 2s) r0 then vanishes at s = ½, where nlerp()
/// asserts, and is ±r0 on both sides, so the rotation stands still at r0 (the nearer key's).
Quaterniond nlerpAsGiven(const Quaterniond& r0, const Quaterniond& r1, double s) {
  if (!(lerp(r0, r1, s).squaredNorm() > 0)) return r0;
  return nlerp(r0, r1, s);
}

}  // namespace

DualQuaterniond KeyframeTrack::poseAt(double t) const {
  DQANIM_ASSERT(!std::isnan(t), "dqanim::KeyframeTrack::poseAt(): t is NaN");
  if (t <= times_.front()) return poses_.front();
  if (t >= times_.back()) return poses_.back();
  const std::size_t i = segmentAt(t);
  // The segment's own parameter s ∈ [0, 1).
  const double s = (t - times_[i]) * inverse_durations_[i];
  if (options_.interpolation == KeyframeInterpolation::kScLerp) return segments_[i](s);
  // P_i exp ξ_i(s)
  if (spline_) return poses_[i] * exp(spline_->segment(i)(s));
  if (options_.interpolation == KeyframeInterpolation::kBSpline) return bsplinePoseAt(i, s);

  const Quaterniond& r0 = poses_[i].rotation();
  const Quaterniond& r1 = poses_[i + 1].rotation();
  // The keys are already sign-adjusted, so the plain forms follow them as chained.
  const Quaterniond rotation = options_.interpolation == KeyframeInterpolation::kSlerp
                                   ? slerp(r0, r1, s)
                                   : nlerpAsGiven(r0, r1, s);
  const Eigen::Vector3d translation =
      lagrange_ ? (*lagrange_)(t)
                : Eigen::Vector3d((1.0 - s) * translations_[i] + s * translations_[i + 1]);
  return DualQuaterniond::fromRotationTranslation(rotation, translation);
}

namespace {

/// Slerp's or NLerp's rotation with its s-derivatives (not yet divided by the duration).
std::array<Quaterniond, 3> rotationJet(const Quaterniond& r0, const Quaterniond& r1, double s,
                                       bool slerp_rotation) {
  if (slerp_rotation) {
    // R = r0 exp(s l), l = log(r0* r1):  R′ = R l,  R″ = R l² = −|l|² R
    const Eigen::Vector3d l = log(r0.conjugated() * r1);
    const Quaterniond r = slerp(r0, r1, s);
    return {r, r * Quaterniond::pure(l), r * -l.squaredNorm()};
  }
  // R = N/n with N = (1 − s) r0 + s r1, N′ = r1 − r0, N″ = 0, n = |N|:
  // n′ = R·N′, n″ = (|N′|² − n′²)/n, R′ = (N′ − R n′)/n, R″ = −(2 R′ n′ + R n″)/n
  const Eigen::Vector4d big_n = lerp(r0, r1, s).coefficients();
  const Eigen::Vector4d dn = (r1 - r0).coefficients();
  const double norm = big_n.norm();
  // Antipodal keys at s = ½ (nlerpAsGiven()): the rotation ±r0 stands still, R′ = R″ = 0.
  if (!(norm > 0))
    return {r0, Quaterniond::fromCoefficients(Eigen::Vector4d::Zero()),
            Quaterniond::fromCoefficients(Eigen::Vector4d::Zero())};
  const Eigen::Vector4d r = big_n / norm;
  const double norm1 = r.dot(dn);
  const double norm2 = (dn.squaredNorm() - norm1 * norm1) / norm;
  const Eigen::Vector4d r1v = (dn - r * norm1) / norm;
  const Eigen::Vector4d r2v = -(2.0 * r1v * norm1 + r * norm2) / norm;
  return {Quaterniond::fromCoefficients(r), Quaterniond::fromCoefficients(r1v),
          Quaterniond::fromCoefficients(r2v)};
}

}  // namespace

DualQuaterniond KeyframeTrack::bsplinePoseAt(std::size_t i, double s) const {
  // Segment i: control poses P_{i−1} … P_{i+2}, logs L_{i−1}, L_i, L_{i+1}; at the ends the
  // phantom keys repeat the end segment's log.
  const std::size_t last = segments_.size() - 1;
  const DualQuaterniond& first = i == 0 ? bspline_first_control_ : poses_[i - 1];
  return cumulativeBSpline(first, segments_[i == 0 ? 0 : i - 1].relativeLog(),
                           segments_[i].relativeLog(),
                           segments_[std::min(i + 1, last)].relativeLog(), s);
}

DualQuaternionJet<double> KeyframeTrack::rotationTranslationJet(std::size_t i, double t,
                                                                double s) const {
  const double k = inverse_durations_[i];
  const std::array<Quaterniond, 3> r =
      rotationJet(poses_[i].rotation(), poses_[i + 1].rotation(), s,
                  options_.interpolation == KeyframeInterpolation::kSlerp);
  std::array<Eigen::Vector3d, 3> g;
  if (lagrange_) {
    g = lagrange_->derivatives(t);
  } else {
    g = {(1.0 - s) * translations_[i] + s * translations_[i + 1],
         (translations_[i + 1] - translations_[i]) * k, Eigen::Vector3d::Zero()};
  }
  // d/dt of R(s): R′ k, R″ k²
  return poseJetFromRotationTranslation({r[0], r[1] * k, r[2] * (k * k)}, g);
}

PoseDerivatives KeyframeTrack::derivativesAt(double t) const {
  DQANIM_ASSERT(!std::isnan(t), "dqanim::KeyframeTrack::derivativesAt(): t is NaN");
  PoseDerivatives d;
  d.pose = poseAt(t);
  if (segments_.empty() || t < times_.front() || t > times_.back()) return d;
  const std::size_t i = segmentAt(t);
  const double k = inverse_durations_[i];
  const double s = std::min((t - times_[i]) * k, 1.0);
  switch (options_.interpolation) {
    case KeyframeInterpolation::kScLerp: {
      // X = P exp(s L): constant body twist W = 2 L / h
      const DualVector<double>& l = segments_[i].relativeLog();
      d.body_twist << 2.0 * k * l.primal, 2.0 * k * l.dual;
      return d;
    }
    case KeyframeInterpolation::kSpline: {
      const DualQuaternionJet<double> e = expWithDerivatives(spline_->segment(i).jet(s, k));
      // The body twist of P_i E is E's: P_i is constant.
      PoseDerivatives result = fromPoseJet(e);
      result.pose = d.pose;
      return result;
    }
    case KeyframeInterpolation::kBSpline: {
      const std::size_t last = segments_.size() - 1;
      PoseDerivatives result = fromPoseJet(cumulativeBSplineWithDerivatives(
          i == 0 ? bspline_first_control_ : poses_[i - 1],
          segments_[i == 0 ? 0 : i - 1].relativeLog(), segments_[i].relativeLog(),
          segments_[std::min(i + 1, last)].relativeLog(), s, k));
      result.pose = d.pose;
      return result;
    }
    default: {
      PoseDerivatives result = fromPoseJet(rotationTranslationJet(i, t, s));
      result.pose = d.pose;
      return result;
    }
  }
}

}  // namespace dqanim
