# The installed CMake package, used by a project of its own (project/) against a temporary
# prefix; see install_test.sh. Needs the whole build (it installs it), so it runs after the
# build like every test. Label `install`; skipped (77) without a GL context.
set(consumer_args -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(DQANIM_SANITIZE)
  # The installed libraries are instrumented: the consumer links the sanitizer runtimes too.
  list(APPEND consumer_args "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
add_test(NAME install.consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work ${consumer_args})
set_tests_properties(install.consumer PROPERTIES LABELS "install;gl" TIMEOUT 240
                                                 SKIP_RETURN_CODE 77)
