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
