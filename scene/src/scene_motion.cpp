// MotionSpec → Motion, parents composed (see scene_motion.hpp).
#include "dqanim/scene/scene_motion.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

#include "dqanim/common/number_format.hpp"
#include "dqanim/kinematics/helix.hpp"
#include "dqanim/kinematics/motions.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "dqanim/kinematics/polynomial/linkage.hpp"
#include "dqanim/kinematics/polynomial/pose_interpolation.hpp"

namespace dqanim::scene {

Result<std::shared_ptr<const PolynomialMotion>> PolynomialMotion::create(
    const MotionPolynomialSpec& spec, const TimeRange& time) {
  std::vector<DualQuaterniond> values;
  for (const DualQuaternionCoefficients& c : spec.values) {
    values.push_back(DualQuaterniond::fromCoefficients(c));
  }
  const bool given_factors = spec.form == MotionPolynomialSpec::Form::kFactors;
  const DualQuaternionPolynomiald p = given_factors
                                          ? DualQuaternionPolynomiald::fromLinearFactors(values)
                                          : DualQuaternionPolynomiald(values);
  if (given_factors && !p.allFinite()) {
    return Error{
        "the product (t - H1)...(t - Hn) of the factors has coefficients beyond the range of "
        "double"};
  }
  // The analysis normalises P (zero leading coefficients dropped, powers of two that keep the
  // motion): the same function and the same refusals as `dqanim factor`.
  const MotionPolynomialAnalysis<double> analysis = analyzeMotionPolynomial(p);
  switch (analysis.status) {
    case MotionPolynomialStatus::kFactorizable:
      break;
    case MotionPolynomialStatus::kNotMotionPolynomial:
      return Error{"not a motion polynomial: " + analysis.reason};
    case MotionPolynomialStatus::kNotGeneric:
      return Error{"the motion polynomial has no factorization into rotations: " + analysis.reason};
    case MotionPolynomialStatus::kOutOfRange:
      return Error{"the motion polynomial cannot be analysed in double precision: " +
                   analysis.reason};
  }
  if (spec.drive) {
    // θ = ω (time − start) over the scene's span, and (ω/2)² in the parameter's second
    // derivative: beyond the range of double sin θ is NaN and the pose's primal part NaN.
    const double w = spec.drive->speed_deg_per_s * std::numbers::pi / 180;
    if (!std::isfinite(w * (time.end - time.start)) || !std::isfinite(0.25 * w * w)) {
      return Error{"the drive's speed_deg_per_s " + formatShortest(spec.drive->speed_deg_per_s) +
                   " is beyond double precision: the joint angle over the scene's " +
                   formatShortest(time.end - time.start) + " s or its rate squared overflows"};
    }
  }
  std::vector<DualQuaterniond> factors;
  double backward_error = 0.0;
  if (given_factors && !spec.order) {
    factors = values;
  } else {
    // The index-th order directly (no enumeration of the orders before it, whatever the index).
    const std::size_t index = spec.order ? static_cast<std::size_t>(*spec.order) : 0;
    const std::optional<std::vector<int>> order = orderAtIndex(analysis, index);
    if (!order) {
      return Error{"'order' " + std::to_string(index) + " does not exist: the polynomial has " +
                   countText(analysis.orderingCount(), "factorization") + " (0 to " +
                   std::to_string(analysis.orderingCount() - 1) + ")"};
    }
    Result<Factorization<double>> f = factorizeInOrder(analysis, *order);
    if (!f) return f.error();
    backward_error = f->backward_error;
    factors = std::move(f)->factors;
  }
  // The joint axes need finite rotation quaternions (a non-zero vector part); a polynomial too
  // badly conditioned for double (a root cluster the analysis could not resolve, overflow in a
  // step) leaves none. The motion itself needs no factors: without a linkage they are dropped.
  bool usable = std::isfinite(backward_error);
  for (const DualQuaterniond& h : factors) {
    usable = usable && h.coefficients().allFinite() && h.primal().vec().cwiseAbs().maxCoeff() > 0.0;
  }
  if (!usable) {
    if (spec.linkage || spec.drive) {
      return Error{
          "the factorization for the linkage failed numerically (the polynomial is too badly "
          "conditioned for double precision)"};
    }
    factors.clear();
  }
  const double span = time.end - time.start;
  const double period = span > 0 ? span : 1.0;
  MotionPolynomialMotion motion(analysis.normalized.polynomial,
                                MotionPolynomialMotion::Parametrization::kWholeMotion, period);
  auto result = std::shared_ptr<PolynomialMotion>(new PolynomialMotion(
      std::move(motion), std::move(factors), analysis.parameterExponent(), spec, time));
  if (spec.closed_loop && !result->factors_.empty()) {
    // The other chain of the loop.
    const std::optional<std::vector<int>> order =
        orderAtIndex(analysis, static_cast<std::size_t>(spec.loop_order));
    Result<Factorization<double>> f =
        order ? factorizeInOrder(analysis, *order) : Result<Factorization<double>>(Error{});
    if (!f) return Error{"the second chain of the closed loop does not exist"};
    std::vector<DualQuaterniond> scaled;
    for (const DualQuaterniond& h : f->factors) {
      if (!h.coefficients().allFinite() || !(h.primal().vec().cwiseAbs().maxCoeff() > 0.0)) {
        return Error{"a factorization of the closed loop failed numerically"};
      }
      scaled.push_back(scaledByPowerOfTwo(h, -analysis.parameterExponent()));
    }
    result->other_chains_.push_back(std::move(scaled));
  }
  return std::shared_ptr<const PolynomialMotion>(std::move(result));
}

PolynomialMotion::PolynomialMotion(MotionPolynomialMotion motion,
                                   std::vector<DualQuaterniond> factors, int parameter_exponent,
                                   const MotionPolynomialSpec& spec, const TimeRange& time)
    : motion_(std::move(motion)),
      factors_(std::move(factors)),
      leading_pose_(motion_.poseAtInfinity()),
      full_(spec.full),
      parameter_start_(std::ldexp(spec.parameter_start, -parameter_exponent)),
      parameter_end_(std::ldexp(spec.parameter_end, -parameter_exponent)),
      time_start_(time.start),
      time_span_(time.end - time.start),
      linkage_(spec.linkage),
      drive_(spec.drive) {
  // K_i = H_i / 2^σ: the factors of the motion's polynomial, whose parameter is u = t / 2^σ.
  for (const DualQuaterniond& h : factors_) {
    scaled_factors_.push_back(scaledByPowerOfTwo(h, -parameter_exponent));
  }
}

HomogeneousParameterJet PolynomialMotion::parameterJet(double time) const {
  if (drive_) {
    // θ = ω (time − start), (a, b) = (h0 sin(θ/2) + |h| cos(θ/2), sin(θ/2)): each derivative by
    // ω/2, each second derivative −(ω/2)² times the value.
    const double w = drive_->speed_deg_per_s * std::numbers::pi / 180;
    const DualQuaterniond& k = scaled_factors_[static_cast<std::size_t>(drive_->joint)];
    const ProjectiveParameter t = parameterOfJointAngle(k, w * (time - time_start_));
    const double half = 0.5 * w * (time - time_start_), hw = 0.5 * w;
    const double h0 = k.primal().w(), hv = k.primal().vec().norm();
    return {{t.a, hw * (h0 * std::cos(half) - hv * std::sin(half)), -hw * hw * t.a},
            {t.b, hw * std::cos(half), -hw * hw * t.b}};
  }
  const double u = time_span_ > 0 ? (time - time_start_) / time_span_ : 0.0;
  const double du = time_span_ > 0 ? 1.0 / time_span_ : 0.0;
  if (!full_) {
    // (t, 1), scaled by a power of two for |t| > 1 so that a − b K cannot overflow.
    const double t = std::lerp(parameter_start_, parameter_end_, u);
    if (!std::isfinite(t)) return {{1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};  // t = ∞
    const double dt = (parameter_end_ - parameter_start_) * du;
    const double scale = std::abs(t) <= 1.0 ? 1.0 : std::ldexp(1.0, -(std::ilogb(t) + 1));
    return {{t * scale, dt * scale, 0.0}, {scale, 0.0, 0.0}};
  }
  // MotionPolynomialMotion's sweep: (a, b) = (c sin πs − r cos πs, sin πs) with s = u.
  const double angle = std::numbers::pi * u, w = std::numbers::pi * du;
  const double c = motion_.center(), r = motion_.radius();
  const double a = c * std::sin(angle) - r * std::cos(angle), b = std::sin(angle);
  return {{a, w * (c * std::cos(angle) + r * std::sin(angle)), -w * w * a},
          {b, w * std::cos(angle), -w * w * b}};
}

std::pair<double, double> PolynomialMotion::homogeneousParameter(double time) const {
  const HomogeneousParameterJet jet = parameterJet(time);
  return {jet.a[0], jet.b[0]};
}

PoseDerivatives PolynomialMotion::derivativesAt(double time) const {
  return motion_.derivativesAtHomogeneous(parameterJet(time));
}

DualQuaterniond PolynomialMotion::poseAt(double time) const {
  if (drive_) {
    const auto [a, b] = homogeneousParameter(time);
    return MotionPolynomialMotion::unitPose(motion_.polynomial().evaluateHomogeneous(a, b));
  }
  const double u = time_span_ > 0 ? (time - time_start_) / time_span_ : 0.0;
  if (!full_) return motion_.poseAtParameter(std::lerp(parameter_start_, parameter_end_, u));
  return motion_.poseAtSweep(u);
}

std::vector<DualQuaterniond> PolynomialMotion::linkPoses(double time) const {
  return linkPoses(time, 0);
}

std::vector<Line<double>> PolynomialMotion::jointAxes(double time) const {
  return jointAxes(time, 0);
}

std::vector<DualQuaterniond> PolynomialMotion::linkPoses(double time, std::size_t chain) const {
  const auto [a, b] = homogeneousParameter(time);
  std::vector<DualQuaterniond> poses{leading_pose_};
  for (const DualQuaterniond& k : chain == 0 ? scaled_factors_ : other_chains_[chain - 1]) {
    // a − b K: the linear factor (u − K) times b, the same pose (u = t / 2^σ, K = H / 2^σ).
    const DualQuaterniond factor =
        DualQuaterniond(Quaterniond::real(a), Quaterniond::zero()) - k * b;
    poses.push_back((poses.back() * MotionPolynomialMotion::unitPose(factor)).normalized());
  }
  return poses;
}

std::vector<Line<double>> PolynomialMotion::jointAxes(double time, std::size_t chain) const {
  const std::vector<DualQuaterniond> links = linkPoses(time, chain);
  const std::vector<DualQuaterniond>& factors =
      chain == 0 ? scaled_factors_ : other_chains_[chain - 1];
  std::vector<Line<double>> axes;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    // The axis of K_i is that of H_i (direction and moment are divided by |vector part|).
    axes.push_back(rotationAxis(factors[i]).transformed(links[i]));
  }
  return axes;
}

namespace {

/// A "gltf" motion: the node's glTF evaluation, or its poses at the key times re-interpolated.
Result<std::shared_ptr<const Motion>> makeGltfMotion(const GltfSpec& spec,
                                                     const std::string& pointer) {
  if (!spec.animation) return Error{pointer + ": the glTF animation was not read"};
  const DualQuaterniond up = spec.y_up ? gltfYUpToZUp() : DualQuaterniond::identity();
  auto motion = std::make_shared<GltfNodeMotion>(spec.animation, up);
  if (!spec.resample) return std::shared_ptr<const Motion>(std::move(motion));
  std::vector<Keyframe> keys;
  for (const double t : spec.animation->keyTimes()) keys.push_back({t, motion->poseAt(t)});
  // A node that no channel of the chain moves has no key times: its rest pose.
  if (keys.empty()) keys.push_back({0.0, motion->poseAt(0.0)});
  if (const std::string problem = validateKeyframes(keys); !problem.empty()) {
    return Error{pointer + ": resampled keys: " + problem};
  }
  return std::shared_ptr<const Motion>(std::make_shared<KeyframeTrack>(keys, *spec.resample));
}

}  // namespace

Result<std::shared_ptr<const Motion>> makeMotion(const MotionSpec& spec, const TimeRange& time,
                                                 const std::string& pointer) {
  return std::visit(
      [&](const auto& s) -> Result<std::shared_ptr<const Motion>> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, HelixSpec>) {
          return std::shared_ptr<const Motion>(
              std::make_shared<HelixMotion>(s.alpha, s.beta, s.period));
        } else if constexpr (std::is_same_v<S, StaticSpec>) {
          return std::shared_ptr<const Motion>(std::make_shared<ConstantMotion>(s.pose));
        } else if constexpr (std::is_same_v<S, KeyframesSpec>) {
          // A trajectory's track, made by the parser and shared by the bodies that read its file.
          if (s.track) return std::shared_ptr<const Motion>(s.track);
          // The parser checked the same preconditions; this keeps a hand-built Scene honest.
          if (const std::string problem = validateKeyframes(s.keys); !problem.empty()) {
            return Error{pointer + ": " + problem};
          }
          return std::shared_ptr<const Motion>(std::make_shared<KeyframeTrack>(s.keys, s.options));
        } else if constexpr (std::is_same_v<S, GltfSpec>) {
          return makeGltfMotion(s, pointer);
        } else if constexpr (std::is_same_v<S, RobotJointSpec>) {
          return std::shared_ptr<const Motion>(std::make_shared<JointMotion>(
              s.origin, s.type, s.axis, s.value, s.multiplier, s.offset));
        } else {
          auto motion = PolynomialMotion::create(s, time);
          if (!motion) return Error{pointer + ": " + motion.error().message};
          return std::shared_ptr<const Motion>(std::move(*motion));
        }
      },
      spec);
}

Result<SceneMotion> SceneMotion::build(const Scene& scene) {
  SceneMotion m;
  const std::size_t n = scene.bodies.size();
  m.local_.resize(n);
  m.origin_.resize(n);
  m.world_.resize(n);
  m.parent_.assign(n, -1);
  m.order_ = parentsFirstOrder(scene);
  for (std::size_t i = 0; i < n; ++i) {
    auto motion =
        makeMotion(scene.bodies[i].motion, scene.time, "/bodies/" + std::to_string(i) + "/motion");
    if (!motion) return motion.error();
    m.local_[i] = std::move(*motion);
    m.origin_[i] = scene.bodies[i].origin;
    if (scene.bodies[i].parent_index)
      m.parent_[i] = static_cast<long>(*scene.bodies[i].parent_index);
  }
  for (std::size_t i : m.order_) {
    // parent_T_body = origin · motion: a ComposedMotion only for a body with an origin.
    std::shared_ptr<const Motion> parent_T_body = m.local_[i];
    if (m.origin_[i]) {
      parent_T_body = std::make_shared<ComposedMotion>(
          std::make_shared<ConstantMotion>(*m.origin_[i]), std::move(parent_T_body));
    }
    m.world_[i] = m.parent_[i] < 0 ? std::move(parent_T_body)
                                   : std::make_shared<ComposedMotion>(
                                         m.world_[static_cast<std::size_t>(m.parent_[i])],
                                         std::move(parent_T_body));
  }
  if (scene.camera.motion) {
    auto camera = makeMotion(*scene.camera.motion, scene.time, "/camera/motion");
    if (!camera) return camera.error();
    m.camera_ = std::move(*camera);
  }
  return m;
}

const PolynomialMotion* SceneMotion::polynomialMotion(std::size_t i) const {
  return dynamic_cast<const PolynomialMotion*>(local_[i].get());
}

const KeyframeTrack* SceneMotion::keyframeTrack(std::size_t i) const {
  return dynamic_cast<const KeyframeTrack*>(local_[i].get());
}

DualQuaterniond SceneMotion::parentTBody(std::size_t i, double t) const {
  const DualQuaterniond own = local_[i]->poseAt(t);
  return origin_[i] ? *origin_[i] * own : own;
}

DualQuaterniond SceneMotion::worldTMotionFrame(std::size_t i, double t) const {
  const long parent = parent_[i];
  if (parent < 0) return parentTMotion(i);
  const DualQuaterniond world_T_parent = world_[static_cast<std::size_t>(parent)]->poseAt(t);
  return origin_[i] ? world_T_parent * *origin_[i] : world_T_parent;
}

std::vector<DualQuaterniond> SceneMotion::worldPoses(double t) const {
  std::vector<DualQuaterniond> poses(local_.size());
  for (std::size_t i : order_) {
    const DualQuaterniond local = parentTBody(i, t);
    // world_T_body = world_T_parent · parent_T_body
    poses[i] = parent_[i] < 0 ? local : poses[static_cast<std::size_t>(parent_[i])] * local;
  }
  return poses;
}

std::vector<PoseDerivatives> SceneMotion::worldDerivatives(double t) const {
  std::vector<PoseDerivatives> derivatives(local_.size());
  for (std::size_t i : order_) {
    PoseDerivatives local = local_[i]->derivativesAt(t);
    // origin · motion: a constant on the left moves the pose and leaves the body twist (body
    // frame) and its derivative as they are.
    if (origin_[i]) local.pose = *origin_[i] * local.pose;
    derivatives[i] = parent_[i] < 0 ? local
                                    : composeDerivatives(
                                          derivatives[static_cast<std::size_t>(parent_[i])], local);
  }
  return derivatives;
}

}  // namespace dqanim::scene
