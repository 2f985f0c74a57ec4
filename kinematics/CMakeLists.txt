# dqanim::kinematics — the pure math (quaternions, dual quaternions, interpolation, motions,
# motion polynomials). Header templates over the scalar type, plus the non-template code in src/.
# Depends on common and Eigen only: no GL, no JSON, no file I/O.
add_library(dqanim_kinematics STATIC
  src/helix.cpp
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
target_include_directories(dqanim_kinematics PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(dqanim_kinematics PUBLIC dqanim::common Eigen3::Eigen)
target_compile_features(dqanim_kinematics PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_kinematics)

dqanim_install_module(kinematics dqanim_kinematics)
add_subdirectory(exact)
