dqanim_add_test(scene_test
  SOURCES
    bad_corpus_test.cpp
    frame_range_test.cpp
    image_size_test.cpp
    json_document_test.cpp
    scene_file_test.cpp
    scene_parser_test.cpp
    suggest_test.cpp
  LIBS dqanim::scene
  LABELS scene)
# The corpus and data files are read from the source tree.
target_compile_definitions(scene_test PRIVATE DQANIM_SCENE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The libFuzzer harness (clang only; not run by ctest).
if(DQANIM_BUILD_FUZZERS)
  add_executable(scene_fuzzer scene_fuzzer.cpp)
  target_link_libraries(scene_fuzzer PRIVATE dqanim::scene)
  target_compile_definitions(scene_fuzzer PRIVATE DQANIM_SCENE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_options(scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  dqanim_set_warnings(scene_fuzzer)
endif()
