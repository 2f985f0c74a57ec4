# common/: one test file per header of common/include/dqanim/common/.
dqanim_add_test(common_test
  SOURCES
    atomic_file_test.cpp
    number_format_test.cpp
    output_path_test.cpp
    read_file_test.cpp
    regular_file_test.cpp
    suggest_test.cpp
  LIBS dqanim::common
  LABELS common)
