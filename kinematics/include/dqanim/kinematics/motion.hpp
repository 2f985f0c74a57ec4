#pragma once
/// \file
/// The one "pose at time t" interface that every motion implements (helix, keyframe track,
/// constant pose, motion polynomial, composition), so that scene loading and rendering never need
/// to know which kind of motion a body has.

#include "dqanim/kinematics/dual_quaternion.hpp"

namespace dqanim {

/// A rigid motion t ↦ parent_T_body(t).
///
/// poseAt(t) is a unit dual quaternion mapping body coordinates to the parent's (the world's for a
/// body without parent): p_parent = poseAt(t).transformPoint(p_body). Implementations are
/// immutable after construction and safe to call from several threads at once.
class Motion {
 public:
  virtual ~Motion() = default;
  /// The pose at time t (any real t; motions defined on an interval clamp or extend as they
  /// document).
  virtual DualQuaterniond poseAt(double t) const = 0;
};

}  // namespace dqanim
