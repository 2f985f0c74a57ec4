# dqanim::scene — scene files (JSON with comments) parsed and validated into plain data.
# Depends on common, the kinematics, nlohmann-json, tinygltf (glTF animations, Debian's shared
# libtinygltf: it keeps CUBICSPLINE tangents, which assimp drops) and urdfdom (URDF robots) only: no GL, no renderer, no CLI.
find_package(nlohmann_json 3.11 REQUIRED)
find_package(TinyGLTF REQUIRED)
# URDF robots (docs/robots.md): Debian's liburdfdom-dev, found through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

add_library(dqanim_scene STATIC
  src/camera_motion.cpp
  src/gltf_accessor_view.cpp
  src/gltf_animation.cpp
  src/gltf_files.cpp
  src/gltf_mesh_reader.cpp
  src/gltf_reader.cpp
  src/image_size.cpp
  src/json_document.cpp
  src/scene_file.cpp
  src/scene_inputs.cpp
  src/scene_motion.cpp
  src/scene_keys.cpp
  src/parse_body.cpp
  src/parse_camera.cpp
  src/parse_label.cpp
  src/parse_gltf_motion.cpp
  src/parse_motion.cpp
  src/parse_design_input.cpp
  src/parse_pose.cpp
  src/parse_robot.cpp
  src/parse_trajectory.cpp
  src/parser_support.cpp
  src/scene_parser.cpp
  src/trajectory_file.cpp
  src/urdf_model.cpp
)
add_library(dqanim::scene ALIAS dqanim_scene)
target_link_libraries(dqanim_scene PUBLIC dqanim::common dqanim::policy dqanim::kinematics nlohmann_json::nlohmann_json)
target_link_libraries(dqanim_scene PRIVATE TinyGLTF::TinyGLTF PkgConfig::URDFDOM
                                           $<BUILD_INTERFACE:dqanim::common_internal>)
target_compile_features(dqanim_scene PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_scene)
dqanim_unity_build(dqanim_scene BATCH 8)

# Internal (src/dqanim/scene/ and src/): the JSON reader with pointer errors, the key table and
# did-you-mean of the parser, the image-size limits, the mesh of a glTF node (preview/ draws it),
# the parser's own pieces. The preview sources and the CLI link dqanim::scene_internal.
dqanim_internal_headers(scene dqanim_scene dqanim::common_internal)
# Public: scene files read into plain data, that data made motions, the camera's motion, frame
# ranges, trajectory files, glTF animations, the input of motion design.
dqanim_install_module(scene dqanim_scene HEADERS
  camera_motion.hpp
  design_input.hpp
  frame_range.hpp
  gltf_animation.hpp
  scene_file.hpp
  scene_inputs.hpp
  scene_motion.hpp
  scene_parser.hpp
  trajectory_file.hpp
)
