# dqanim::kinematics — the pure math (quaternions, dual quaternions, interpolation, motions).
# Depends on Eigen only: no GL, no JSON, no file I/O.
add_library(dqanim_kinematics INTERFACE)
add_library(dqanim::kinematics ALIAS dqanim_kinematics)
target_include_directories(dqanim_kinematics INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(dqanim_kinematics INTERFACE Eigen3::Eigen)
target_compile_features(dqanim_kinematics INTERFACE cxx_std_20)
