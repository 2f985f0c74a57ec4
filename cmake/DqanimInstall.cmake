# Installing dqanim: each module is one component of the CMake package `dqanim` with its own
# export set (lib/cmake/dqanim/dqanim-<component>-targets.cmake), so that dqanimConfig.cmake
# (cmake/dqanimConfig.cmake.in) loads a component, and looks up its third-party dependencies,
# only when a consumer uses it.
#
# Public and internal headers. A module's public headers — what a user of the library includes —
# are listed one by one in its CMakeLists.txt and live in <module>/include/dqanim/<module>/; they
# are installed, and nothing else is. Its internal headers live in
# <module>/src/dqanim/<module>/ under the same include path ("dqanim/<module>/x.hpp", so that
# moving a header between the two changes no include line and docs/layers.txt's test reads both);
# they are reached through <module>/src, an include directory private to the module's own target
# and given to other targets of this build only by dqanim::<module>_internal (below). No target
# exports the repository root or a src/ directory. tests/install/check_installed_headers.py
# checks the lists against include/ and against what `cmake --install` writes, and that no
# public header includes an internal one.
include(GNUInstallDirs)

# The list of every installed header ("module header" lines, header relative to include/), for
# tests/install; filled by dqanim_install_module().
set(DQANIM_PUBLIC_HEADER_LIST ${PROJECT_BINARY_DIR}/dqanim_public_headers.txt)
file(WRITE ${DQANIM_PUBLIC_HEADER_LIST} "")

# dqanim_internal_headers(COMPONENT TARGET [INTERNAL_DEPENDENCIES...])
# The module's internal headers (<module>/src, where src/dqanim/<module>/*.hpp and the private
# headers beside the sources live): PRIVATE to TARGET, and as dqanim::COMPONENT_internal — an
# interface target of this build only, never installed — for the other modules' sources, the CLI
# and the tests that need them (each says why in its CMakeLists.txt). INTERNAL_DEPENDENCIES are
# the other modules' internal targets that these headers include. Link it as
# `PRIVATE $<BUILD_INTERFACE:dqanim::COMPONENT_internal>` from an installed target, so that the
# export set never names it.
function(dqanim_internal_headers component target)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  add_library(dqanim_${component}_internal INTERFACE)
  add_library(dqanim::${component}_internal ALIAS dqanim_${component}_internal)
  target_include_directories(dqanim_${component}_internal INTERFACE
                             $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
  target_link_libraries(dqanim_${component}_internal INTERFACE ${target} ${ARGN})
endfunction()

# dqanim_install_module(COMPONENT TARGET [HELPER_TARGETS...] [MODULE DIR] HEADERS header...)
# Installs the module's static library TARGET as dqanim::COMPONENT, exactly the public headers
# HEADERS (paths relative to <module>/include/dqanim/<module>/, installed as
# include/dqanim/<module>/…; they form TARGET's HEADERS file set, whose base directory is TARGET's
# public include directory) and its export set. MODULE is the module's folder and include path
# when it is not COMPONENT (kinematics/exact for the component kinematics_exact). HELPER_TARGETS are static libraries TARGET links
# privately (their objects are needed to link a consumer; their headers are not installed),
# exported in the same set under their EXPORT_NAME.
function(dqanim_install_module component target)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "" "MODULE" "HEADERS")
  if(NOT ARG_HEADERS)
    message(FATAL_ERROR "dqanim_install_module(${component}): no HEADERS")
  endif()
  if(NOT ARG_MODULE)
    set(ARG_MODULE ${component})
  endif()
  set(base ${CMAKE_CURRENT_SOURCE_DIR}/include)
  list(TRANSFORM ARG_HEADERS PREPEND ${base}/dqanim/${ARG_MODULE}/ OUTPUT_VARIABLE files)
  target_sources(${target} PUBLIC FILE_SET HEADERS BASE_DIRS ${base} FILES ${files})
  foreach(header IN LISTS ARG_HEADERS)
    file(APPEND ${DQANIM_PUBLIC_HEADER_LIST} "${ARG_MODULE} dqanim/${ARG_MODULE}/${header}\n")
  endforeach()

  set_target_properties(${target} PROPERTIES EXPORT_NAME ${component})
  install(TARGETS ${target} EXPORT dqanim-${component}-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  if(ARG_UNPARSED_ARGUMENTS)
    install(TARGETS ${ARG_UNPARSED_ARGUMENTS} EXPORT dqanim-${component}-targets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
  install(EXPORT dqanim-${component}-targets NAMESPACE dqanim::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dqanim)
endfunction()
