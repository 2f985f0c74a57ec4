find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The image library: PNG codec, comparison, atomic writes.
dqanim_add_test(image_test
  SOURCES
    png_test.cpp
    run_deflate_test.cpp
    image_compare_test.cpp
    atomic_file_test.cpp
    allocation_tracker.cpp
  LIBS dqanim::image ZLIB::ZLIB
  LABELS image)

# `dqanim diff` end to end: runs the built binary and checks exit codes, messages and JSON.
dqanim_add_test(diff_command_test
  SOURCES
    diff_command_test.cpp
  LIBS dqanim::image nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(diff_command_test PRIVATE DQANIM_CLI="$<TARGET_FILE:dqanim>")
add_dependencies(diff_command_test dqanim)
