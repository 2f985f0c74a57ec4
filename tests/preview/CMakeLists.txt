# The preview layer: poses to renderer transforms (no GL).
dqanim_add_test(preview_test
  SOURCES pose_conversion_test.cpp
  LIBS dqanim::preview
  LABELS preview)
