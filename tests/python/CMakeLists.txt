# The Python package's tests (pytest, Debian's python3-pytest), one ctest entry per file, run by
# the interpreter the package was built for, against the package in build/PRESET/python and the
# `dqanim` binary of the same build (the tests compare with its output).
set(DQANIM_PYTEST_ENVIRONMENT
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "DQANIM_EXECUTABLE=$<TARGET_FILE:dqanim>"
  # nothing written into the source tree: no __pycache__, no .pytest_cache
  "PYTHONDONTWRITEBYTECODE=1"
  # test_pip_install.py packs this build's extension and executable into a wheel
  "DQANIM_BUILD_DIR=${CMAKE_BINARY_DIR}")
foreach(suite math mechanism scene diff package notebook pip_install hostile verify distributed)
  add_test(NAME python.${suite}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${suite} PROPERTIES ENVIRONMENT "${DQANIM_PYTEST_ENVIRONMENT}"
                                                  LABELS python TIMEOUT 600)
endforeach()
# The ```python blocks of README.md and docs/*.md run as written.
add_test(NAME python.docs_snippets_run
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_python_snippets.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(python.docs_snippets_run PROPERTIES ENVIRONMENT "${DQANIM_PYTEST_ENVIRONMENT}"
                                                         LABELS "python;docs" TIMEOUT 300)
