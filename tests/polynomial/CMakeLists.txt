dqanim_add_test(polynomial_test
  SOURCES
    dual_quaternion_polynomial_test.cpp
    factorization_test.cpp
    linkage_test.cpp
    motion_polynomial_motion_test.cpp
    real_polynomial_test.cpp
  LIBS dqanim::kinematics
  LABELS polynomial)

# The command-line tests run the built binary.
find_package(nlohmann_json 3 REQUIRED)
dqanim_add_test(polynomial_cli_test
  SOURCES factor_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS polynomial cli)
target_compile_definitions(polynomial_cli_test PRIVATE
  DQANIM_BINARY="$<TARGET_FILE:dqanim>"
  DQANIM_POLYNOMIAL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(polynomial_cli_test dqanim)
