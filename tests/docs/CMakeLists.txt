# The documentation matches the program: every option of every subcommand's --help is in
# docs/cli.md, and every option docs/cli.md names is in --help; every scene example runs.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.cli_options_match_help
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_docs.py
                 $<TARGET_FILE:dqanim> ${PROJECT_SOURCE_DIR}/docs/cli.md)
# The checker names both kinds of mismatch (fixture_cli.md lacks --video and invents --bogus).
add_test(NAME docs.cli_check_names_the_mismatches
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_docs.py
                 $<TARGET_FILE:dqanim> ${CMAKE_CURRENT_SOURCE_DIR}/fixture_cli.md)
set_tests_properties(docs.cli_check_names_the_mismatches PROPERTIES
  PASS_REGULAR_EXPRESSION "render: --video: in --help, not in .*fixture_cli.md.*render: --bogus: in .*fixture_cli.md, not in --help")
# Every scene, motion and mesh example of README.md and docs/*.md parses and builds its motion.
add_test(NAME docs.scene_examples_run_as_written
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_examples.py
                 $<TARGET_FILE:dqanim> ${PROJECT_SOURCE_DIR})
# docs/scene.schema.json is a valid Draft 2020-12 schema, every example scene (scenes/,
# tests/scene/good/, README.md and docs/*.md) validates against it, and bad scenes are refused
# by the schema and the parser alike (python3-jsonschema; the keys' agreement with the parser is
# tests/scene/scene_keys_test.cpp).
add_test(NAME docs.scenes_match_schema
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_scene_schema.py
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:dqanim>)
set_tests_properties(docs.cli_options_match_help docs.cli_check_names_the_mismatches
                     docs.scene_examples_run_as_written docs.scenes_match_schema
                     PROPERTIES LABELS docs TIMEOUT 60)

# The API reference (docs/Doxyfile over the installed headers, as `tools/dqanim docs` builds it)
# has no Doxygen warning; skipped (77) when doxygen is not installed.
add_test(NAME docs.doxygen_reference_is_clean
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_doxygen.py
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/doxygen)
set_tests_properties(docs.doxygen_reference_is_clean PROPERTIES LABELS docs TIMEOUT 300
                                                                SKIP_RETURN_CODE 77)

# The C++ examples of README.md and docs/*.md compile against the public headers: each ```cpp
# block becomes a source file at configure time (extract_cpp_snippets.py says how a block is
# marked as a fragment or skipped), compiled by the target docs_snippets, which links the
# modules' libraries and so sees their public include directories only, never an internal
# header. Not part of `all`: the test builds it, and a compiler error names the page and line.
file(GLOB doc_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/*.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${doc_pages}
                                                               extract_cpp_snippets.py)
execute_process(COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/extract_cpp_snippets.py
                        ${CMAKE_CURRENT_BINARY_DIR}/snippets ${doc_pages}
                OUTPUT_VARIABLE doc_snippets RESULT_VARIABLE extract_status)
if(NOT extract_status EQUAL 0)
  message(FATAL_ERROR "tests/docs/extract_cpp_snippets.py failed (${extract_status})")
endif()
if(doc_snippets)
  add_library(docs_snippets OBJECT EXCLUDE_FROM_ALL ${doc_snippets})
  target_link_libraries(docs_snippets PRIVATE dqanim::preview dqanim::scene dqanim::renderer
                                              dqanim::image dqanim::kinematics dqanim::policy
                                              dqanim::common)
  target_compile_features(docs_snippets PRIVATE cxx_std_20)
  # The project's warnings, as errors; a fragment may leave a variable unused.
  target_compile_options(docs_snippets PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror
                                               -Wno-unused-variable -Wno-unused-but-set-variable)
  add_test(NAME docs.cpp_snippets_compile
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target docs_snippets)
  set_tests_properties(docs.cpp_snippets_compile PROPERTIES LABELS docs TIMEOUT 600)
else()
  message(STATUS "no ```cpp blocks in README.md or docs/*.md: docs.cpp_snippets_compile not added")
endif()
