# dqanim::renderer — offscreen OpenGL 3.3 core rendering (OSMesa or EGL, chosen at run time),
# meshes (assimp and built-in primitives) and drawing a plain DrawList; the render pool.
# The GL libraries are opened with dlopen() at run time, so the program starts (and reports a clear
# error) on a machine without libOSMesa or without libEGL; only their headers are needed to build.
find_package(glm CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_path(DQANIM_OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)  # libosmesa6-dev
find_path(DQANIM_EGL_INCLUDE_DIR EGL/egl.h REQUIRED)      # libegl-dev

# The GL loader, generated offline by Debian's python3-glad: GL 3.3 core, no extensions, "mx"
# (multi-context) mode so that every function pointer lives in a GladGLContext owned by one
# renderer — no global GL state. Entry points are fetched through the active backend's
# GetProcAddress.
find_program(DQANIM_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DQANIM_SYSTEM_PYTHON3)
  message(FATAL_ERROR "dqanim: /usr/bin/python3 is needed to run python3-glad (the GL loader generator)")
endif()
set(DQANIM_GLAD_DIR "${CMAKE_CURRENT_BINARY_DIR}/glad")
add_custom_command(
  OUTPUT "${DQANIM_GLAD_DIR}/include/glad/gl.h" "${DQANIM_GLAD_DIR}/src/gl.c"
  COMMAND "${DQANIM_SYSTEM_PYTHON3}" -m glad --quiet --api gl:core=3.3 --extensions= --reproducible
          --out-path "${DQANIM_GLAD_DIR}" c --mx
  COMMENT "Generating the OpenGL 3.3 core loader with glad"
  VERBATIM)
# Private to the renderer: only renderer/src (gl_context.hpp) includes <glad/gl.h>, so the
# installed package ships the library (dqanim::glad, linked by dqanim::renderer) without headers.
add_library(dqanim_glad STATIC "${DQANIM_GLAD_DIR}/src/gl.c")
target_include_directories(dqanim_glad PUBLIC $<BUILD_INTERFACE:${DQANIM_GLAD_DIR}/include>)
set_target_properties(dqanim_glad PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME glad)

add_library(dqanim_renderer STATIC
  src/assimp_module_loader.cpp
  src/band_drawer.cpp
  src/frame_plan.cpp
  src/gl_backend.cpp
  src/gl_context.cpp
  src/gl_resources.cpp
  src/isolated_import.cpp
  src/mesh.cpp
  src/mesh_file_check.cpp
  src/mesh_format_check.cpp
  src/mesh_loader.cpp
  src/mesh_references.cpp
  src/mesh_transfer.cpp
  src/outline_edges.cpp
  src/renderer.cpp
  src/render_pool.cpp
  src/sample_average.cpp
  src/shaders.cpp
)
add_library(dqanim::renderer ALIAS dqanim_renderer)
target_link_libraries(dqanim_renderer
  PUBLIC glm::glm dqanim::image dqanim::policy dqanim::common Threads::Threads
  PRIVATE dqanim_glad ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:dqanim::common_internal>)
target_include_directories(dqanim_renderer PRIVATE ${DQANIM_OSMESA_INCLUDE_DIR} ${DQANIM_EGL_INCLUDE_DIR})
target_compile_features(dqanim_renderer PUBLIC cxx_std_20)
# GLM: radians everywhere, depth range [-1, 1] (OpenGL), no experimental warnings.
target_compile_definitions(dqanim_renderer PUBLIC GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
dqanim_set_warnings(dqanim_renderer)
dqanim_unity_build(dqanim_renderer BATCH 8)
# its internal types are members of a class of its header (cmake/DqanimUnityBuild.cmake)
set_source_files_properties(src/render_pool.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# assimp in a module of its own, loaded by the first mesh file a process imports
# (src/assimp_module.hpp): a process that imports none never maps libassimp.
add_library(dqanim_assimp_import MODULE src/assimp_import.cpp)
set_target_properties(dqanim_assimp_import PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                                                      VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(dqanim_assimp_import PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                        ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dqanim_assimp_import PRIVATE assimp::assimp glm::glm dqanim::common
                                                   dqanim::policy dqanim::common_internal)
target_compile_features(dqanim_assimp_import PRIVATE cxx_std_20)
target_compile_definitions(dqanim_assimp_import PRIVATE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
dqanim_set_warnings(dqanim_assimp_import)
install(TARGETS dqanim_assimp_import LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/dqanim)
add_dependencies(dqanim_renderer dqanim_assimp_import)
file(RELATIVE_PATH dqanim_module_from_bin ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/dqanim/dqanim_assimp_import.so)
target_compile_definitions(dqanim_renderer PRIVATE
  DQANIM_ASSIMP_MODULE_FROM_BIN="${dqanim_module_from_bin}"
  DQANIM_ASSIMP_MODULE_INSTALLED="${CMAKE_INSTALL_FULL_LIBDIR}/dqanim/dqanim_assimp_import.so"
  DQANIM_ASSIMP_MODULE_BUILT="$<TARGET_FILE:dqanim_assimp_import>")

# Internal (src/): the GL contexts and loader, shaders, frame planning, the band drawer, the
# isolated mesh import and its checks — the private headers beside the sources.
dqanim_internal_headers(renderer dqanim_renderer)
# Public: a DrawList to draw, the Renderer and RenderPool that draw it, meshes and their loader, the
# choice of GL backend.
dqanim_install_module(renderer dqanim_renderer dqanim_glad HEADERS
  draw_list.hpp
  gl_backend.hpp
  mesh.hpp
  mesh_loader.hpp
  render_pool.hpp
  renderer.hpp
)
