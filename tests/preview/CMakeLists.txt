# The preview layer: poses to renderer transforms, body meshes from scene specs (no GL).
dqanim_add_test(preview_test
  SOURCES pose_conversion_test.cpp scene_meshes_test.cpp
  LIBS dqanim::preview
  LABELS preview)
target_compile_definitions(preview_test PRIVATE DQANIM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
