find_package(nlohmann_json 3 REQUIRED)

# The numbers of the inputs as exact rationals (no GL).
dqanim_add_test(mechanism_test
  SOURCES exact_number_test.cpp
  LIBS dqanim::mechanism_internal
  LABELS polynomial)

# The factorization and design jobs through the library, byte-compared with the built `dqanim`.
dqanim_add_test(mechanism_report_test
  SOURCES report_test.cpp
  LIBS dqanim::mechanism_internal dqanim_test_run_cli
  LABELS polynomial cli)
target_compile_definitions(mechanism_report_test PRIVATE
  DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DQANIM_POLYNOMIAL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/polynomial/data")

# The URDF of a factorization's open chain, read back by urdfdom (Debian: liburdfdom-dev;
# check_urdf from liburdfdom-tools is run when installed), and `dqanim factor --urdf` and
# `dqanim design --urdf` end to end. Without urdfdom the test is not built.
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM IMPORTED_TARGET urdfdom)
if(URDFDOM_FOUND)
  dqanim_add_test(urdf_writer_test
    SOURCES urdf_writer_test.cpp
    LIBS dqanim::mechanism_internal PkgConfig::URDFDOM nlohmann_json::nlohmann_json dqanim_test_run_cli
    LABELS polynomial cli)
  target_compile_definitions(urdf_writer_test PRIVATE
    DQANIM_POLYNOMIAL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/polynomial/data")
else()
  message(STATUS "urdfdom not found (Debian: liburdfdom-dev): urdf_writer_test is not built")
endif()
