# Installing dqanim: each module is one component of the CMake package `dqanim` with its own
# export set (lib/cmake/dqanim/dqanim-<component>-targets.cmake), so that dqanimConfig.cmake
# (cmake/dqanimConfig.cmake.in) loads a component, and looks up its third-party dependencies,
# only when a consumer uses it.
include(GNUInstallDirs)

# dqanim_install_module(COMPONENT TARGET [HELPER_TARGETS...])
# Installs the module's static library TARGET as dqanim::COMPONENT, its public headers
# (<module>/include/ → include/) and its export set. HELPER_TARGETS are static libraries TARGET
# links privately (their objects are needed to link a consumer; their headers are not installed),
# exported in the same set under their EXPORT_NAME.
function(dqanim_install_module component target)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${component})
  install(TARGETS ${target} ${ARGN} EXPORT dqanim-${component}-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT dqanim-${component}-targets NAMESPACE dqanim::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dqanim)
endfunction()
