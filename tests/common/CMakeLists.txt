# common/: one test file per header of common/ (public and internal: common_internal).
dqanim_add_test(common_test
  SOURCES
    assert_test.cpp
    atomic_file_test.cpp
    bounded_queue_test.cpp
    content_hash_test.cpp
    huge_pages_test.cpp
    message_text_test.cpp
    number_format_test.cpp
    number_text_test.cpp
    output_path_test.cpp
    read_file_test.cpp
    regular_file_test.cpp
    result_test.cpp
    sanitizers_test.cpp
    suggest_test.cpp
  LIBS dqanim::common_internal
  LABELS common)
# Whether this build instruments with AddressSanitizer (sanitizers_test.cpp).
if(DQANIM_SANITIZE OR DQANIM_BUILD_FUZZERS)
  target_compile_definitions(common_test PRIVATE DQANIM_TEST_ASAN_BUILD=1)
else()
  target_compile_definitions(common_test PRIVATE DQANIM_TEST_ASAN_BUILD=0)
endif()
