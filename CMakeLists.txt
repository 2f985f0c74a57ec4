cmake_minimum_required(VERSION 3.25)
project(dqanim VERSION 0.1.0 DESCRIPTION "Rigid-body kinematics with dual quaternions, rendered"
        LANGUAGES C CXX)

option(DQANIM_WERROR "Treat warnings in dqanim's own targets as errors" ON)
option(DQANIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DQANIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DQANIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DQANIM_BUILD_FUZZERS "Build the libFuzzer harnesses (needs clang)" OFF)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere: the Python extension (python/) links the same static
# libraries as the binary. Debian's compiler makes position-independent executables anyway, so
# the binary's code hardly changes; -fno-semantic-interposition keeps calls within a library
# direct (nobody interposes dqanim's symbols).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options($<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-fno-semantic-interposition>)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(DqanimWarnings)
include(DqanimUnityBuild)
include(DqanimInstall)

if(DQANIM_SANITIZE)
  # Whole-program instrumentation: every target, so that no uninstrumented code hides an error.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DQANIM_BUILD_FUZZERS)
  # Coverage instrumentation for libFuzzer plus ASan and UBSan on every target (clang only); the
  # harnesses in tests/fuzz link libFuzzer itself.
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DQANIM_BUILD_FUZZERS needs clang (use the `fuzz` preset)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(common)
add_subdirectory(policy)
add_subdirectory(kinematics)
add_subdirectory(image)
add_subdirectory(renderer)
add_subdirectory(scene)
add_subdirectory(preview)
add_subdirectory(mechanism)
add_subdirectory(tools)
option(DQANIM_BUILD_PYTHON "Build the Python package (python/; needs Debian's pybind11-dev)" ON)
if(DQANIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The CMake package (find_package(dqanim) after `tools/dqanim install` / `cmake --install`): one
# export set per module (cmake/DqanimInstall.cmake), the config that loads them on demand, and the
# example scenes and assets the installed `dqanim` renders (it looks in ../share/dqanim), and the
# scene schema they name.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/dqanimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/dqanimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dqanim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dqanimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dqanimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/dqanimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dqanim)
install(DIRECTORY scenes assets DESTINATION ${CMAKE_INSTALL_DATADIR}/dqanim
        PATTERN make_assets.py EXCLUDE)
# The scenes' "$schema" is ../docs/scene.schema.json, beside them when installed too.
install(FILES docs/scene.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/dqanim/docs)
# The prose docs every --help and message points at ("docs/robustness.md, …"): PREFIX/share/doc/
# dqanim holds README.md and docs/, so that a "docs/NAME.md" of a message is a path from there and
# the README's links resolve as in the source tree.
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "*.svg" PATTERN "*.json")

if(DQANIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DQANIM_BUILD_FUZZERS AND NOT DQANIM_BUILD_TESTS)
  add_subdirectory(tests/fuzz)  # otherwise tests/CMakeLists.txt adds it
endif()
