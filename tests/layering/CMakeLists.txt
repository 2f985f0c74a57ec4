# The module table of docs/layers.txt, checked against every include of the sources and tests.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering.includes_follow_the_table
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
# The check fails, naming file and line, on a tree that breaks the table (fixture_bad/).
add_test(NAME layering.check_names_the_forbidden_includes
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE}
                 -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
                 -DFIXTURE=${CMAKE_CURRENT_SOURCE_DIR}/fixture_bad
                 -DTABLE=${PROJECT_SOURCE_DIR}/docs/layers.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_violations.cmake)
set_tests_properties(layering.includes_follow_the_table layering.check_names_the_forbidden_includes
                     PROPERTIES LABELS layering TIMEOUT 60)

# Every C++ file is formatted by .clang-format.
find_program(DQANIM_CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
add_test(NAME style.clang_format_applied
         COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${DQANIM_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(style.clang_format_applied PROPERTIES LABELS layering TIMEOUT 120)

# No function over 120 lines in the renderer, the preview layer, the scene and mechanism modules or
# the CLI.
add_test(NAME style.functions_fit_in_a_head
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_function_length.py
                 ${PROJECT_SOURCE_DIR} 120 renderer preview scene mechanism tools/cli)
set_tests_properties(style.functions_fit_in_a_head PROPERTIES LABELS layering TIMEOUT 60)

# tests/allowed-skips.txt is well formed, and tools/check_skips.py (run by `tools/dqanim test`
# after ctest) accepts an allowed skip and fails on another, naming it and its message
# (fixture_skips.xml: the ffmpeg skip, and a GL test that skipped).
add_test(NAME suite.check_skips_names_a_forbidden_skip
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_skips.py
                 ${PROJECT_SOURCE_DIR}/tests/allowed-skips.txt
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixture_skips.xml)
set_tests_properties(suite.check_skips_names_a_forbidden_skip PROPERTIES
  LABELS layering TIMEOUT 60
  PASS_REGULAR_EXPRESSION "allowed skip: RenderCommandTest.VideoWithRealFfmpegIsAnMp4OfEveryFrame .*SKIPPED BUT MAY NOT: Renderer.BandsLeaveNoSeam .*no GL context can be made: No OpenGL context could be created.*1 test\\(s\\) skipped that must run here")
