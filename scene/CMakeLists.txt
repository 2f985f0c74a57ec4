# dqanim::scene — scene files (JSON with comments) parsed and validated into plain data.
# Depends on the kinematics (poses) and nlohmann-json only: no GL, no renderer.
find_package(nlohmann_json 3.11 REQUIRED)

add_library(dqanim_scene STATIC
  frame_range.cpp
  image_size.cpp
  json_document.cpp
  scene_file.cpp
  scene_motion.cpp
  scene_parser.cpp
  suggest.cpp
)
add_library(dqanim::scene ALIAS dqanim_scene)
target_include_directories(dqanim_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dqanim_scene PUBLIC dqanim::kinematics nlohmann_json::nlohmann_json)
target_compile_features(dqanim_scene PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_scene)

