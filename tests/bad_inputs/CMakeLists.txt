# The bad-input corpus run through the built binary (tests/bad_inputs/README.md). The scene folder
# is also read by tests/scene/bad_corpus_test.cpp through the parser.
dqanim_add_test(bad_input_cli_test
  SOURCES bad_input_cli_test.cpp
  LIBS dqanim_test_run_cli
  LABELS cli bad_inputs)
target_compile_definitions(bad_input_cli_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
