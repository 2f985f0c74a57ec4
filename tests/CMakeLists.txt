find_package(GTest REQUIRED)
include(GoogleTest)

# dqanim_add_test(NAME SOURCES... [LIBS libs...] [LABELS labels...])
# One executable per module's test sources; every TEST becomes its own ctest entry.
function(dqanim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_features(${name} PRIVATE cxx_std_20)
  dqanim_set_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

# Running programs from tests (support/run_cli.hpp): every test that starts the built `dqanim`,
# or any other program, links this; it is the one place that gives the tests dqanim's path.
find_package(Threads REQUIRED)
add_library(dqanim_test_run_cli STATIC support/run_cli.cpp)
target_include_directories(dqanim_test_run_cli PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(dqanim_test_run_cli PUBLIC Threads::Threads PRIVATE dqanim::common)
target_compile_definitions(dqanim_test_run_cli PRIVATE DQANIM_CLI="$<TARGET_FILE:dqanim>")
target_compile_features(dqanim_test_run_cli PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_test_run_cli)
add_dependencies(dqanim_test_run_cli dqanim)

add_subdirectory(common)
add_subdirectory(kinematics)
add_subdirectory(image)
add_subdirectory(renderer)
add_subdirectory(scene)
add_subdirectory(preview)
add_subdirectory(polynomial)
add_subdirectory(cli)
add_subdirectory(golden)
add_subdirectory(bad_inputs)
add_subdirectory(fuzz)
add_subdirectory(stress)
add_subdirectory(layering)
add_subdirectory(consumer)

if(DQANIM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)  # built, not run by ctest
endif()
