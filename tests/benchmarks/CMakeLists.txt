# Google Benchmark programs: built with the tests, never run by ctest. Each block is one program.

# --- kinematics_benchmark: dual quaternion product, point transform, Slerp, ScLerp, against
# Eigen's Quaternion::slerp and GLM's slerp in the same binary.
find_package(benchmark REQUIRED)
find_package(glm CONFIG REQUIRED)
add_executable(kinematics_benchmark kinematics_benchmark.cpp)
target_link_libraries(kinematics_benchmark PRIVATE dqanim::kinematics benchmark::benchmark glm::glm)
target_compile_features(kinematics_benchmark PRIVATE cxx_std_20)
dqanim_set_warnings(kinematics_benchmark)
# --- end kinematics_benchmark
