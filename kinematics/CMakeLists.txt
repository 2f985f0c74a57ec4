# dqanim::kinematics — the pure math (quaternions, dual quaternions, interpolation, motions,
# motion polynomials). Header templates over the scalar type, plus the non-template code in src/.
# Depends on common and Eigen only: no GL, no JSON, no file I/O.
add_library(dqanim_kinematics STATIC
  src/helix.cpp
  src/joint_motion.cpp
  src/keyframe_track.cpp
  src/lagrange.cpp
  src/lie_cubic_spline.cpp
  src/factorization.cpp
  src/pose_interpolation.cpp
  src/motions.cpp
  src/motion_polynomial_motion.cpp
  src/pose_derivatives.cpp
  src/real_polynomial.cpp
)
add_library(dqanim::kinematics ALIAS dqanim_kinematics)
target_link_libraries(dqanim_kinematics PUBLIC dqanim::common Eigen3::Eigen
                      PRIVATE $<BUILD_INTERFACE:dqanim::common_internal>)
target_compile_features(dqanim_kinematics PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_kinematics)
dqanim_unity_build(dqanim_kinematics BATCH 6)

# Internal (src/dqanim/kinematics/): the cumulative B-spline behind KeyframeTrack's "bspline"
# interpolation (keyframe_track.cpp).
dqanim_internal_headers(kinematics dqanim_kinematics)
# Public: all of the math. Some headers are here because a public one includes them
# (small_angle.hpp by quaternion.hpp, pose_interpolation_formulas.hpp by pose_interpolation.hpp).
dqanim_install_module(kinematics dqanim_kinematics HEADERS
  dual_number.hpp
  dual_quaternion.hpp
  helix.hpp
  homogeneous_matrix.hpp
  interpolation.hpp
  joint_motion.hpp
  keyframe_track.hpp
  lagrange.hpp
  lie_cubic_spline.hpp
  motion.hpp
  motions.hpp
  pose_derivatives.hpp
  quaternion.hpp
  screw.hpp
  screw_derivatives.hpp
  small_angle.hpp
  polynomial/dual_quaternion_polynomial.hpp
  polynomial/factorization.hpp
  polynomial/joint_frames.hpp
  polynomial/line.hpp
  polynomial/linkage.hpp
  polynomial/motion_polynomial_motion.hpp
  polynomial/normalization.hpp
  polynomial/polynomial_format.hpp
  polynomial/pose_interpolation.hpp
  polynomial/pose_interpolation_formulas.hpp
  polynomial/real_polynomial.hpp
)
add_subdirectory(exact)
