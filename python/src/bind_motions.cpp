// dqanim.Motion, dqanim.helix and dqanim.KeyframeTrack: motions t ↦ pose, evaluated over numpy
// arrays of times.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "batch.hpp"
#include "bindings.hpp"
#include "dqanim/kinematics/helix.hpp"
#include "dqanim/kinematics/keyframe_track.hpp"
#include "dqanim/kinematics/motion.hpp"
#include "errors.hpp"

namespace dqanim::python {
namespace {

Values timesOf(py::handle t) {
  Values times = asValues(t, "t");
  for (std::size_t i = 0; i < times.count; ++i) {
    if (std::isnan(times.data[i])) {
      throw BadInput((times.batched ? "t[" + std::to_string(i) + "]" : std::string("t")) +
                     ": NaN is no time");
    }
  }
  return times;
}

DoubleArray motionPoses(const Motion& motion, py::handle t) {
  const Values times = timesOf(t);
  DoubleArray out = newRows(times.count, 8, times.batched);
  double* result = out.mutable_data();
  forEachChunk(times.count, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) storePose(result, i, motion.poseAt(times.data[i]));
  });
  return out;
}

py::dict motionDerivatives(const Motion& motion, py::handle t) {
  const Values times = timesOf(t);
  DoubleArray pose = newRows(times.count, 8, times.batched);
  DoubleArray twist = newRows(times.count, 6, times.batched);
  DoubleArray twist_rate = newRows(times.count, 6, times.batched);
  double* p = pose.mutable_data();
  double* w = twist.mutable_data();
  double* dw = twist_rate.mutable_data();
  forEachChunk(times.count, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const PoseDerivatives d = motion.derivativesAt(times.data[i]);
      storePose(p, i, d.pose);
      for (int k = 0; k < 6; ++k) {
        w[i * 6 + k] = d.body_twist[k];
        dw[i * 6 + k] = d.body_twist_derivative[k];
      }
    }
  });
  py::dict result;
  result["pose"] = pose;
  result["body_twist"] = twist;
  result["body_twist_derivative"] = twist_rate;
  return result;
}

template <class Choice>
Choice choiceOf(const std::string& value, const char* name,
                std::initializer_list<std::pair<const char*, Choice>> choices) {
  std::string names;
  for (const auto& [text, choice] : choices) {
    if (value == text) return choice;
    names += names.empty() ? "" : ", ";
    names += std::string("\"") + text + "\"";
  }
  throw BadInput(std::string(name) + ": unknown value \"" + value + "\"; expected one of " + names);
}

std::shared_ptr<KeyframeTrack> makeTrack(py::handle times_in, py::handle poses_in,
                                         const std::string& interpolation,
                                         const std::optional<std::string>& translation,
                                         bool shortest_path) {
  const Values times = asValues(times_in, "times");
  const Rows poses = asRows(poses_in, 8, "poses");
  if (!times.batched || !poses.batched) {
    throw BadInput("times and poses: expected shapes (N,) and (N, 8), got " +
                   shapeText(times.array) + " and " + shapeText(poses.array));
  }
  if (times.count != poses.count) {
    throw BadInput("times has " + std::to_string(times.count) + " entries but poses has " +
                   std::to_string(poses.count) + " rows");
  }
  KeyframeTrackOptions options;
  options.interpolation =
      choiceOf<KeyframeInterpolation>(interpolation, "interpolation",
                                      {{"sclerp", KeyframeInterpolation::kScLerp},
                                       {"slerp", KeyframeInterpolation::kSlerp},
                                       {"nlerp", KeyframeInterpolation::kNLerp},
                                       {"spline", KeyframeInterpolation::kSpline},
                                       {"bspline", KeyframeInterpolation::kBSpline}});
  const bool separate = options.interpolation == KeyframeInterpolation::kSlerp ||
                        options.interpolation == KeyframeInterpolation::kNLerp;
  const bool smooth = options.interpolation == KeyframeInterpolation::kSpline ||
                      options.interpolation == KeyframeInterpolation::kBSpline;
  // The scene format's rules and words (scene/src/parse_motion.cpp).
  if (translation) {
    if (!separate) {
      throw BadInput("translation: applies only to \"slerp\" and \"nlerp\" interpolation (" +
                     std::string(smooth ? "\"spline\" and \"bspline\" move the whole pose in "
                                          "the screw logarithm)"
                                        : "ScLerp moves along the screw)"));
    }
    options.translation =
        choiceOf<TranslationInterpolation>(*translation, "translation",
                                           {{"linear", TranslationInterpolation::kLinear},
                                            {"lagrange", TranslationInterpolation::kLagrange}});
  }
  if (smooth && !shortest_path) {
    throw BadInput(
        "shortest_path: \"spline\" and \"bspline\" always take the shortest path "
        "between consecutive keys (the screw logarithm is singular at a relative "
        "rotation of 2π)");
  }
  options.shortest_path = shortest_path;
  // Poses within the Python tolerance are made exactly unit, as a scene file's are.
  checkUnitPoses(poses, "poses");
  std::vector<Keyframe> keys(times.count);
  for (std::size_t i = 0; i < times.count; ++i) {
    keys[i] = {times.data[i], poseOf(poses, i).normalized()};
  }
  if (const std::string problem = validateKeyframes(keys); !problem.empty()) {
    throw BadInput("KeyframeTrack: " + problem);
  }
  if (!options.shortest_path && options.interpolation == KeyframeInterpolation::kNLerp) {
    for (std::size_t i = 1; i < keys.size(); ++i) {
      if ((keys[i].pose.primal() + keys[i - 1].pose.primal()).squaredNorm() == 0) {
        throw BadInput("KeyframeTrack: keys " + std::to_string(i - 1) + " and " +
                       std::to_string(i) +
                       " are antipodal: NLerp without shortest_path has no pose half-way");
      }
    }
  }
  return std::make_shared<KeyframeTrack>(std::move(keys), options);
}

}  // namespace

void bindMotions(py::module_& m) {
  py::class_<Motion, std::shared_ptr<Motion>>(
      m, "Motion", R"(A rigid motion t ↦ pose (parent_T_body) with its derivatives.

poses(t): the pose [w, x, y, z, dw, dx, dy, dz] (unit, Q = R + ε/2·T·R) at a time t, shape (8,),
or at each of an array of times, shape (N, 8).
derivatives(t): a dict of "pose" (N, 8), "body_twist" (N, 6) = (ω, v) in the body frame, and
"body_twist_derivative" (N, 6) (its time derivative), from W = 2 X* Ẋ (docs/conventions.md).)")
      .def("poses", &motionPoses, py::arg("t"), "The poses at t (a number or shape (N,)).")
      .def("derivatives", &motionDerivatives, py::arg("t"),
           "Pose, body twist (ω, v) and its derivative at t (a number or shape (N,)).");

  m.def(
      "helix",
      [](double alpha, double beta, double period) -> std::shared_ptr<Motion> {
        if (!std::isfinite(alpha) || !std::isfinite(beta) || !std::isfinite(period)) {
          throw BadInput("helix: alpha, beta and T must be finite");
        }
        if (period == 0) throw BadInput("helix: the period T is zero");
        return std::make_shared<HelixMotion>(alpha, beta, period);
      },
      py::arg("alpha"), py::arg("beta"), py::arg("T"),
      R"(The helical motion of the thesis's Example 2.7.

The body origin follows γ(t) = (α cos t − α, α sin t, β t), a helix of radius α about the
vertical line through (−α, 0), rising β per radian, while the body turns about its z axis by
2πt/T: pose(t) = R(t) + ε/2·(0, γ(t))·R(t). pose(0) is the identity. Derivatives are exact.)");

  py::class_<KeyframeTrack, Motion, std::shared_ptr<KeyframeTrack>>(
      m, "KeyframeTrack", R"(A motion through poses given at key times (thesis §5.3–5.4).

times: shape (N,), strictly increasing; poses: shape (N, 8), unit (within 1e-6; made exactly unit).
interpolation: "sclerp" (one screw motion per segment, the default), "slerp" or "nlerp" (the
rotation, with the translation by `translation`: "linear", the default, or "lagrange"), "spline" (the C²
interpolating spline in the screw logarithm, through every key) or "bspline" (the cumulative cubic
B-spline of the keys as control poses: approximating, C² for equal spacing).
shortest_path: replace each key by its negative where needed so that no segment turns by more
than π. Before the first key and after the last the pose is clamped.)")
      .def(py::init(&makeTrack), py::arg("times"), py::arg("poses"),
           py::arg("interpolation") = "sclerp", py::arg("translation") = py::none(),
           py::arg("shortest_path") = true)
      .def_property_readonly(
          "times",
          [](const KeyframeTrack& track) {
            DoubleArray out(static_cast<py::ssize_t>(track.keys().size()));
            for (std::size_t i = 0; i < track.keys().size(); ++i)
              out.mutable_data()[i] = track.keys()[i].time;
            return out;
          },
          "The key times, shape (N,).")
      .def_property_readonly(
          "key_poses",
          [](const KeyframeTrack& track) {
            std::vector<DualQuaterniond> poses;
            for (const Keyframe& key : track.keys()) poses.push_back(key.pose);
            return poseArray(poses);
          },
          "The key poses as given (normalized), shape (N, 8).")
      .def_property_readonly("start_time", &KeyframeTrack::startTime)
      .def_property_readonly("end_time", &KeyframeTrack::endTime);
}

}  // namespace dqanim::python
