find_package(nlohmann_json 3 REQUIRED)

# The command line's option parsers (no GL).
dqanim_add_test(cli_options_test
  SOURCES frame_range_test.cpp shard_test.cpp sheet_option_test.cpp
  LIBS dqanim::cli
  LABELS cli)

# Scene → motion glue (no GL).
dqanim_add_test(scene_motion_test
  SOURCES scene_motion_test.cpp
  LIBS dqanim::scene
  LABELS cli)

# `dqanim poses` end to end (no GL).
dqanim_add_test(poses_command_test
  SOURCES poses_command_test.cpp
  LIBS dqanim::kinematics dqanim::image dqanim::preview nlohmann_json::nlohmann_json dqanim_test_run_cli
  LABELS cli)
target_compile_definitions(poses_command_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `dqanim info` end to end (no GL).
dqanim_add_test(info_command_test
  SOURCES info_command_test.cpp
  LIBS dqanim::preview nlohmann_json::nlohmann_json dqanim_test_run_cli
  LABELS cli)
target_compile_definitions(info_command_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# URDF robots through `dqanim poses`: the links against the URDF's forward kinematics (no GL).
dqanim_add_test(robot_poses_test
  SOURCES robot_poses_test.cpp
  LIBS dqanim::preview nlohmann_json::nlohmann_json Eigen3::Eigen dqanim_test_run_cli
  LABELS cli)
target_compile_definitions(robot_poses_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `dqanim export` end to end (no GL).
dqanim_add_test(export_command_test
  SOURCES export_command_test.cpp
  LIBS dqanim::kinematics dqanim::image dqanim::preview nlohmann_json::nlohmann_json dqanim_test_run_cli
  LABELS cli)
target_compile_definitions(export_command_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Peak resident memory of `dqanim` on inputs made at test time (one budget per resource; the
# golden case draws, hence gl).
dqanim_add_test(memory_budget_test
  SOURCES memory_budget_test.cpp
  LIBS dqanim::image dqanim::preview dqanim_test_run_cli
  LABELS cli gl)
target_compile_definitions(memory_budget_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `dqanim render` and `dqanim strobe` (still and --sheet) end to end (GL).
dqanim_add_test(render_command_test
  SOURCES render_command_test.cpp strobe_sheet_test.cpp
  LIBS dqanim::image dqanim::preview dqanim_test_run_cli
  LABELS cli gl)
target_compile_definitions(render_command_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# SIGINT/SIGTERM to strobe, poses, export, diff and golden while they work: exit 1, nothing
# partial, no temporary (GL: strobe and golden draw).
dqanim_add_test(interrupt_test
  SOURCES interrupt_test.cpp
  LIBS dqanim::image dqanim::preview dqanim_test_run_cli
  LABELS cli gl)
target_compile_definitions(interrupt_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `dqanim diff` end to end: runs the built binary and checks exit codes, messages and JSON.
dqanim_add_test(diff_command_test
  SOURCES
    diff_command_test.cpp
  LIBS dqanim::image nlohmann_json::nlohmann_json dqanim_test_run_cli
  LABELS cli)

# The command-line tests run the built binary.
dqanim_add_test(polynomial_cli_test
  SOURCES factor_cli_test.cpp design_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json dqanim_test_run_cli
  LABELS polynomial cli)
target_compile_definitions(polynomial_cli_test PRIVATE
  DQANIM_POLYNOMIAL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/polynomial/data")
# The polynomial entry points under stress (the numerics of tests/stress/polynomial_stress_test.cpp
# through `dqanim factor` in process and through scenes; here because it includes the CLI).
dqanim_add_test(polynomial_entry_stress_test
  SOURCES polynomial_entry_stress_test.cpp
  LIBS dqanim::cli dqanim::scene nlohmann_json::nlohmann_json
  LABELS stress)

# Standard output errors and cut message lines of every command (no GL).
dqanim_add_test(standard_streams_test
  SOURCES standard_streams_test.cpp
  LIBS dqanim::cli dqanim::image dqanim_test_run_cli
  LABELS cli)
target_compile_definitions(standard_streams_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `dqanim golden check|update` end to end (GL).
dqanim_add_test(golden_command_test
  SOURCES golden_command_test.cpp
  LIBS dqanim::image nlohmann_json::nlohmann_json dqanim_test_run_cli
  LABELS cli gl)

# `dqanim diff --report` as a browser shows it: headless Chromium (Debian's `chromium`) loads the
# page; the DOM's rows, measures and decoded images, and screenshots at three slider positions.
# Skipped (77) with a message when chromium is not installed.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli.diff_report_in_a_browser
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/diff_report_browser_test.py
                 $<TARGET_FILE:dqanim>)
set_tests_properties(cli.diff_report_in_a_browser PROPERTIES
  LABELS "cli;browser" SKIP_RETURN_CODE 77 TIMEOUT 180)

# `dqanim render --shard` and `dqanim verify` end to end (GL): concurrent shards into one folder,
# verify's exits and messages, --resume of what verify named.
dqanim_add_test(verify_command_test
  SOURCES verify_command_test.cpp
  LIBS dqanim::image dqanim::preview dqanim_test_run_cli
  LABELS cli gl)
target_compile_definitions(verify_command_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
