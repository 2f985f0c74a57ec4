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

# The installed headers are the modules' HEADERS lists (cmake/DqanimInstall.cmake): every header
# under an include/ is listed, `cmake --install` writes exactly the listed ones, and no public
# header includes an internal one (check_installed_headers.py). Needs the whole build, like
# install.consumer; no GL.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME install.headers_are_the_lists
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_installed_headers.py
                 ${PROJECT_SOURCE_DIR} ${DQANIM_PUBLIC_HEADER_LIST}
                 --install ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/headers)
# The check names each kind of problem (fixture_headers/: an unlisted header, a listed one that is
# missing, a public header including an internal one).
add_test(NAME install.headers_check_names_the_problems
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_installed_headers.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixture_headers
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixture_headers/headers.txt)
set_tests_properties(install.headers_check_names_the_problems PROPERTIES
  PASS_REGULAR_EXPRESSION "unlisted.hpp: not in the HEADERS.*lists dqanim/image/gone.hpp.*uses_internal.hpp:4: includes dqanim/image/detail.hpp, which is not installed")
set_tests_properties(install.headers_are_the_lists install.headers_check_names_the_problems
                     PROPERTIES LABELS "install;layering" TIMEOUT 120)
