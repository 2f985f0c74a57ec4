find_package(nlohmann_json 3 REQUIRED)

# Scene → motion glue (no GL).
dqanim_add_test(scene_motion_test
  SOURCES scene_motion_test.cpp
  LIBS dqanim::scene
  LABELS cli)

# `dqanim poses` end to end (no GL).
dqanim_add_test(poses_command_test
  SOURCES poses_command_test.cpp
  LIBS dqanim::kinematics nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(poses_command_test PRIVATE DQANIM_CLI="$<TARGET_FILE:dqanim>"
                                                      DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(poses_command_test dqanim)

# `dqanim render` and `dqanim strobe` end to end (GL).
dqanim_add_test(render_command_test
  SOURCES render_command_test.cpp
  LIBS dqanim::image
  LABELS cli gl)
target_compile_definitions(render_command_test PRIVATE DQANIM_CLI="$<TARGET_FILE:dqanim>"
                                                       DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(render_command_test dqanim)
