# Fails when a C++ file of the project is not formatted by .clang-format (clang-format --dry-run
# names each file and line that would change).
file(GLOB_RECURSE sources RELATIVE ${SOURCE_DIR}
     ${SOURCE_DIR}/common/*.[ch]pp ${SOURCE_DIR}/kinematics/*.[ch]pp ${SOURCE_DIR}/image/*.[ch]pp
     ${SOURCE_DIR}/renderer/*.[ch]pp ${SOURCE_DIR}/scene/*.[ch]pp ${SOURCE_DIR}/preview/*.[ch]pp
     ${SOURCE_DIR}/tools/*.[ch]pp ${SOURCE_DIR}/tests/*.[ch]pp)
list(FILTER sources EXCLUDE REGEX "^tests/layering/fixture_bad/")
execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror ${sources}
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "not formatted by .clang-format (run clang-format -i on these):\n${err}")
endif()
