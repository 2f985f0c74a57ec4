# The shared pieces of common/ that no other module's tests cover (internal headers:
# number_format.hpp).
dqanim_add_test(common_test
  SOURCES number_format_test.cpp
  LIBS dqanim::common_internal
  LABELS common)
