# The shared pieces of common/ that no other module's tests cover.
dqanim_add_test(common_test
  SOURCES number_format_test.cpp
  LIBS dqanim::common
  LABELS common)
