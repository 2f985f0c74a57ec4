# dqanim::kinematics — the pure math (quaternions, dual quaternions, interpolation, motions).
# Header templates over the scalar type, plus the non-template motions in src/.
# Depends on Eigen only: no GL, no JSON, no file I/O.
add_library(dqanim_kinematics STATIC
  src/helix.cpp
  src/keyframe_track.cpp
  src/lagrange.cpp
  src/motions.cpp
)
add_library(dqanim::kinematics ALIAS dqanim_kinematics)
target_include_directories(dqanim_kinematics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dqanim_kinematics PUBLIC Eigen3::Eigen)
target_compile_features(dqanim_kinematics PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_kinematics)
