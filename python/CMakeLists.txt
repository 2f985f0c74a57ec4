# The `dqanim` Python package: the extension module dqanim._core (pybind11, src/) and the package
# around it (dqanim/*.py), assembled in build/PRESET/python/dqanim so that PYTHONPATH=
# build/PRESET/python imports it, and installed by `tools/dqanim install` where Debian's python3
# finds it (cmake/DqanimPythonInstall.cmake). Debian's python3 and pybind11-dev, never a pip one.

# Debian's interpreter, not whichever python3 is first on PATH (a pyenv one has other headers and
# no Debian numpy).
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the package is built for")
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

set(DQANIM_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/dqanim)

pybind11_add_module(dqanim_python MODULE
  src/arrays.cpp
  src/bind_dual_quaternion.cpp
  src/bind_images.cpp
  src/bind_interpolation.cpp
  src/bind_mechanism.cpp
  src/bind_motions.cpp
  src/bind_render_check.cpp
  src/bind_scene.cpp
  src/errors.cpp
  src/image_arrays.cpp
  src/module.cpp
  src/session_policy.cpp
)
set_target_properties(dqanim_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${DQANIM_PYTHON_PACKAGE_DIR})
target_link_libraries(dqanim_python PRIVATE dqanim::common dqanim::policy dqanim::kinematics
                                            dqanim::image dqanim::scene dqanim::preview
                                            dqanim::mechanism nlohmann_json::nlohmann_json)
target_compile_features(dqanim_python PRIVATE cxx_std_20)
dqanim_set_warnings(dqanim_python)

# The package's Python files, copied at configure time (CMake re-runs when one changes).
set(DQANIM_PYTHON_FILES __init__.py __init__.pyi py.typed _diff.py _documents.py _image.py
                        _mechanism.py _scene.py _verify.py
                        distributed.py)
foreach(file IN LISTS DQANIM_PYTHON_FILES)
  configure_file(dqanim/${file} ${DQANIM_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()
# Where the package finds the `dqanim` executable that imports mesh files in a child process:
# the build's binary here; the installed one after `tools/dqanim install` (DqanimPythonInstall).
file(GENERATE OUTPUT ${DQANIM_PYTHON_PACKAGE_DIR}/_config.py CONTENT
  "# Written by the build: the dqanim executable beside this package.\nDQANIM_EXECUTABLE = \"$<TARGET_FILE:dqanim>\"\n")
add_dependencies(dqanim_python dqanim)

include(DqanimPythonInstall)
dqanim_install_python_package(dqanim_python "${DQANIM_PYTHON_FILES}")
