// MotionSpec → Motion, parents composed (see scene_motion.hpp).
#include "dqanim/scene/scene_motion.hpp"

#include <cmath>
#include <numbers>
#include <type_traits>
#include <utility>
#include <variant>

#include "dqanim/kinematics/helix.hpp"
#include "dqanim/kinematics/motions.hpp"
#include "dqanim/kinematics/polynomial/factorization.hpp"
#include "dqanim/kinematics/polynomial/linkage.hpp"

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
  const MotionPolynomialAnalysis<double> analysis = analyzeMotionPolynomial(p);
  if (analysis.status != MotionPolynomialStatus::kFactorizable) {
    return Error{
        (analysis.status == MotionPolynomialStatus::kNotMotionPolynomial
             ? std::string("not a motion polynomial: ")
             : std::string("the motion polynomial has no factorization into rotations: ")) +
        analysis.reason};
  }
  std::vector<DualQuaterniond> factors;
  if (given_factors && !spec.order) {
    factors = values;
  } else {
    const std::size_t index = spec.order ? static_cast<std::size_t>(*spec.order) : 0;
    const std::vector<Factorization<double>> all = factorizeAll(analysis, index + 1);
    if (index >= all.size()) {
      return Error{"'order' " + std::to_string(index) + " does not exist: the polynomial has " +
                   std::to_string(analysis.orderingCount()) + " factorizations (0 to " +
                   std::to_string(analysis.orderingCount() - 1) + ")"};
    }
    factors = all[index].factors;
  }
  const double span = time.end - time.start;
  const double period = span > 0 ? span : 1.0;
  MotionPolynomialMotion motion(p, MotionPolynomialMotion::Parametrization::kWholeMotion, period);
  return std::shared_ptr<const PolynomialMotion>(
      new PolynomialMotion(std::move(motion), std::move(factors), spec, time));
}

PolynomialMotion::PolynomialMotion(MotionPolynomialMotion motion,
                                   std::vector<DualQuaterniond> factors,
                                   const MotionPolynomialSpec& spec, const TimeRange& time)
    : motion_(std::move(motion)),
      factors_(std::move(factors)),
      leading_pose_(motion_.poseAtInfinity()),
      full_(spec.full),
      parameter_start_(spec.parameter_start),
      parameter_end_(spec.parameter_end),
      time_start_(time.start),
      time_span_(time.end - time.start),
      linkage_(spec.linkage) {}

std::pair<double, double> PolynomialMotion::homogeneousParameter(double time) const {
  const double u = time_span_ > 0 ? (time - time_start_) / time_span_ : 0.0;
  if (!full_) return {std::lerp(parameter_start_, parameter_end_, u), 1.0};
  // MotionPolynomialMotion's sweep: (a, b) = (c sin πs − r cos πs, sin πs).
  const double angle = std::numbers::pi * u;  // πs with s = u
  return {motion_.center() * std::sin(angle) - motion_.radius() * std::cos(angle), std::sin(angle)};
}

DualQuaterniond PolynomialMotion::poseAt(double time) const {
  const double u = time_span_ > 0 ? (time - time_start_) / time_span_ : 0.0;
  if (!full_) return motion_.poseAtParameter(std::lerp(parameter_start_, parameter_end_, u));
  return motion_.poseAtSweep(u);
}

std::vector<DualQuaterniond> PolynomialMotion::linkPoses(double time) const {
  const auto [a, b] = homogeneousParameter(time);
  std::vector<DualQuaterniond> poses{leading_pose_};
  for (const DualQuaterniond& h : factors_) {
    // a − b H: the linear factor (t − H) times b, the same pose.
    const DualQuaterniond factor =
        DualQuaterniond(Quaterniond::real(a), Quaterniond::zero()) - h * b;
    poses.push_back((poses.back() * factor.normalized()).normalized());
  }
  return poses;
}

std::vector<Line<double>> PolynomialMotion::jointAxes(double time) const {
  const std::vector<DualQuaterniond> links = linkPoses(time);
  std::vector<Line<double>> axes;
  for (std::size_t i = 0; i < factors_.size(); ++i) {
    axes.push_back(rotationAxis(factors_[i]).transformed(links[i]));
  }
  return axes;
}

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
          // The parser checked the same preconditions; this keeps a hand-built Scene honest.
          if (const std::string problem = validateKeyframes(s.keys); !problem.empty()) {
            return Error{pointer + ": " + problem};
          }
          return std::shared_ptr<const Motion>(std::make_shared<KeyframeTrack>(s.keys, s.options));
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
  m.world_.resize(n);
  m.parent_.assign(n, -1);
  m.order_ = parentsFirstOrder(scene);
  for (std::size_t i = 0; i < n; ++i) {
    auto motion =
        makeMotion(scene.bodies[i].motion, scene.time, "/bodies/" + std::to_string(i) + "/motion");
    if (!motion) return motion.error();
    m.local_[i] = std::move(*motion);
    if (scene.bodies[i].parent_index)
      m.parent_[i] = static_cast<long>(*scene.bodies[i].parent_index);
  }
  for (std::size_t i : m.order_) {
    m.world_[i] = m.parent_[i] < 0
                      ? m.local_[i]
                      : std::make_shared<ComposedMotion>(
                            m.world_[static_cast<std::size_t>(m.parent_[i])], m.local_[i]);
  }
  return m;
}

const PolynomialMotion* SceneMotion::polynomialMotion(std::size_t i) const {
  return dynamic_cast<const PolynomialMotion*>(local_[i].get());
}

const KeyframeTrack* SceneMotion::keyframeTrack(std::size_t i) const {
  return dynamic_cast<const KeyframeTrack*>(local_[i].get());
}

std::vector<DualQuaterniond> SceneMotion::worldPoses(double t) const {
  std::vector<DualQuaterniond> poses(local_.size());
  for (std::size_t i : order_) {
    const DualQuaterniond local = local_[i]->poseAt(t);
    // world_T_body = world_T_parent · parent_T_body
    poses[i] = parent_[i] < 0 ? local : poses[static_cast<std::size_t>(parent_[i])] * local;
  }
  return poses;
}

}  // namespace dqanim::scene
