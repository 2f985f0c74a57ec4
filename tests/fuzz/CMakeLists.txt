# libFuzzer harnesses (tests/fuzz/*_fuzzer.cpp).
#
# - With DQANIM_BUILD_FUZZERS (the `fuzz` preset, clang): each harness links libFuzzer; the whole
#   build is instrumented (see the top-level CMakeLists.txt); tools/fuzz.sh runs them.
# - In the test build: each harness is linked with replay_test.cpp instead, and its seeds and
#   regression inputs (regressions/<harness>/: what fuzzing found, absent until it finds something)
#   run as ordinary tests, in the sanitizer build too; a missing seed folder fails the replay.
find_package(nlohmann_json 3 REQUIRED)

set(DQANIM_FUZZ_HARNESSES scene scene_motion png factor mesh gltf trajectory policy golden_manifest)
set(scene_fuzz_libs dqanim::scene)
set(scene_motion_fuzz_libs dqanim::preview)
set(png_fuzz_libs dqanim::image)
set(factor_fuzz_libs dqanim::mechanism)
set(mesh_fuzz_libs dqanim::renderer)
set(gltf_fuzz_libs dqanim::scene)
set(trajectory_fuzz_libs dqanim::scene)
set(policy_fuzz_libs dqanim::policy)
set(golden_manifest_fuzz_libs dqanim::preview)
# Seed directories (relative to the source tree), as tools/fuzz.sh passes them.
set(scene_fuzz_seeds "tests/scene/good;tests/bad_inputs/scene")
set(scene_motion_fuzz_seeds "scenes;tests/scene/good;tests/bad_inputs/scene")
set(png_fuzz_seeds "tests/fuzz/seeds/png;tests/bad_inputs/diff;tests/bad_inputs/diff/good")
set(factor_fuzz_seeds "tests/polynomial/data;tests/bad_inputs/factor")
set(mesh_fuzz_seeds "assets;tests/bad_inputs/mesh/meshes")
set(gltf_fuzz_seeds "tests/fuzz/seeds/gltf;assets/gltf")
set(trajectory_fuzz_seeds "tests/fuzz/seeds/trajectory;assets/trajectories;tests/bad_inputs/scene/trajectories")
set(policy_fuzz_seeds "tests/fuzz/seeds/policy")
set(golden_manifest_fuzz_seeds "tests/fuzz/seeds/golden;tests/golden")

foreach(harness IN LISTS DQANIM_FUZZ_HARNESSES)
  if(DQANIM_BUILD_FUZZERS)
    set(target ${harness}_fuzzer)
    add_executable(${target} ${harness}_fuzzer.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_replay_${harness}_test)
    dqanim_add_test(${target}
      SOURCES replay_test.cpp ${harness}_fuzzer.cpp
      LABELS fuzz)
    string(REPLACE ";" ":" dirs "${${harness}_fuzz_seeds}")
    target_compile_definitions(${target} PRIVATE DQANIM_REPLAY_DIRS="${dirs}"
                                                 DQANIM_REPLAY_REGRESSIONS="tests/fuzz/regressions/${harness}")
  endif()
  target_link_libraries(${target} PRIVATE ${${harness}_fuzz_libs})
  target_compile_definitions(${target} PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_features(${target} PRIVATE cxx_std_20)
  dqanim_set_warnings(${target})
endforeach()
