find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The `dqanim` command line. Each subcommand lives in its own tools/cli/<name>_command.cpp and is
# registered in tools/cli/main.cpp.
add_executable(dqanim
  cli/main.cpp
  cli/diff_command.cpp
  cli/factor_command.cpp
  cli/factor_io.cpp
  cli/render_command.cpp
  cli/strobe_command.cpp
  cli/poses_command.cpp
  cli/scene_support.cpp
  cli/video_pipe.cpp
)
target_include_directories(dqanim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dqanim PRIVATE CLI11::CLI11 dqanim::kinematics)
target_link_libraries(dqanim PRIVATE dqanim::image nlohmann_json::nlohmann_json)
target_link_libraries(dqanim PRIVATE dqanim::scene dqanim::scene_render)
# The default scene is found in the source tree when the current directory has no scenes/.
target_compile_definitions(dqanim PRIVATE DQANIM_VERSION="${PROJECT_VERSION}"
                                          DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_features(dqanim PRIVATE cxx_std_20)
dqanim_set_warnings(dqanim)
