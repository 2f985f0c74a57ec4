find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# dqanim_cli: the command line as a library (options → library calls → messages and exit codes),
# linked by the `dqanim` binary, the tests and the fuzzers, so that no source is compiled twice.
# Each subcommand lives in its own cli/<name>_command.cpp and is registered in cli/app.cpp.
add_library(dqanim_cli STATIC
  cli/app.cpp
  cli/compare_options.cpp
  cli/comparison_output.cpp
  cli/diff_command.cpp
  cli/design_command.cpp
  cli/factor_command.cpp
  cli/frame_range.cpp
  cli/golden_command.cpp
  cli/mesh_import_mode.cpp
  cli/render_command.cpp
  cli/strobe_command.cpp
  cli/poses_command.cpp
  cli/export_command.cpp
  cli/process_start.cpp
  cli/scene_support.cpp
  cli/shard.cpp
  cli/sheet_option.cpp
  cli/standard_streams.cpp
  cli/verify_command.cpp
  cli/info_command.cpp
  cli/video_pipe.cpp
)
add_library(dqanim::cli ALIAS dqanim_cli)
target_include_directories(dqanim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dqanim_cli PUBLIC CLI11::CLI11 dqanim::common dqanim::policy dqanim::kinematics
                                        dqanim::kinematics_exact dqanim::image
                                        dqanim::scene dqanim::preview dqanim::mechanism
                                        nlohmann_json::nlohmann_json)
# The internal headers the command line needs beside the public API (like the CLI itself, none of
# them is installed): common's bounded file reading, output-path checks, number formatting and
# number text, did-you-mean and content hashes (the render manifest's scene fingerprint); the
# scene module's JSON reader (factor and design inputs, golden manifests), image-size limits
# (--size) and did-you-mean; the preview module's frame budget (strobe) and the frame files of a
# render directory (--resume, --force). They are the command's own business — reading its input
# files, checking its outputs, its messages — not what a library user calls; a function a user
# needs too goes public instead. PUBLIC because the cli/*.hpp headers the tests include use them.
target_link_libraries(dqanim_cli PUBLIC dqanim::common_internal dqanim::scene_internal
                                        dqanim::preview_internal)
# The default scene is found, when the current directory has no scenes/, in the installed data
# (DQANIM_DATA_DIR, relative to the executable's folder: <prefix>/bin/../share/dqanim), then in the
# source tree.
# The docs that messages name ("docs/NAME.md") are found the same way: <prefix>/share/doc/dqanim
# (DQANIM_DOC_DIR, relative to the executable's folder), then the source tree.
file(RELATIVE_PATH dqanim_data_from_bin ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/dqanim)
file(RELATIVE_PATH dqanim_doc_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DOCDIR})
target_compile_definitions(dqanim_cli PRIVATE DQANIM_VERSION="${PROJECT_VERSION}"
                                              DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              DQANIM_DATA_DIR="${dqanim_data_from_bin}"
                                              DQANIM_DOC_DIR="${dqanim_doc_from_bin}")
target_compile_features(dqanim_cli PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_cli)
dqanim_unity_build(dqanim_cli BATCH 9)

add_executable(dqanim cli/main.cpp)
target_link_libraries(dqanim PRIVATE dqanim::cli)
dqanim_set_warnings(dqanim)
install(TARGETS dqanim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
