dqanim_add_test(scene_test
  SOURCES
    bad_corpus_test.cpp
    camera_motion_test.cpp
    gltf_accessor_view_test.cpp
    gltf_files_test.cpp
    image_size_test.cpp
    json_document_test.cpp
    scene_file_test.cpp
    scene_keys_test.cpp
    scene_label_test.cpp
    scene_parser_test.cpp
    scene_trajectory_test.cpp
    trajectory_file_test.cpp
    urdf_robot_test.cpp
  LIBS dqanim::scene_internal
  LABELS scene)
# The corpus (tests/bad_inputs/scene) and data files are read from the source tree.
target_compile_definitions(scene_test PRIVATE DQANIM_SCENE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The internal headers (json_document.hpp, scene_keys.hpp, image_size.hpp, suggest.hpp) are read
# from the sources (dqanim::scene_internal); gltf_accessor_view.hpp, private to the scene library
# too, speaks tinygltf's model.
find_package(TinyGLTF REQUIRED)
target_link_libraries(scene_test PRIVATE TinyGLTF::TinyGLTF)

# The schema the key table is compared with, and the parser that reads the keys
# (scene_keys_test.cpp).
target_compile_definitions(scene_test PRIVATE
  DQANIM_SCENE_SCHEMA="${PROJECT_SOURCE_DIR}/docs/scene.schema.json"
  DQANIM_SCENE_SOURCE_DIR="${PROJECT_SOURCE_DIR}/scene/src")
