# The child the isolated-import tests start: answers as `dqanim __import-mesh` does, or
# misbehaves on purpose (crash, hang, memory, a lying answer).
add_executable(mesh_import_probe mesh_import_probe.cpp)
target_link_libraries(mesh_import_probe PRIVATE dqanim::renderer)
dqanim_set_warnings(mesh_import_probe)

# Meshes, mesh import, outline edges and frame planning (no GL).
dqanim_add_test(renderer_mesh_test
  SOURCES
    frame_plan_test.cpp
    mesh_test.cpp
    mesh_file_check_test.cpp
    mesh_import_test.cpp
    mesh_loader_test.cpp
    mesh_transfer_test.cpp
    outline_edges_test.cpp
    pool_sizing_test.cpp
    sample_average_test.cpp
  LIBS dqanim::renderer_internal dqanim::common_internal
  LABELS renderer)
# sample_average.hpp, outline_edges.hpp, frame_plan.hpp, mesh_file_check.hpp and mesh_transfer.hpp
# are private to the renderer (and common's sanitizers.hpp internal): their tests read them from
# the sources.
add_dependencies(renderer_mesh_test mesh_import_probe)
target_compile_definitions(renderer_mesh_test PRIVATE
  DQANIM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  DQANIM_MESH_IMPORT_PROBE="$<TARGET_FILE:mesh_import_probe>")

# A helper the GL tests run as a child process (to vary LP_NUM_THREADS before Mesa starts): it
# renders a fixed scene and writes the raw pixels to a file.
add_executable(renderer_probe render_probe.cpp)
target_link_libraries(renderer_probe PRIVATE dqanim::renderer)
dqanim_set_warnings(renderer_probe)

# GL contexts and drawing (OSMesa / EGL on llvmpipe; no display needed).
dqanim_add_test(renderer_gl_test
  SOURCES
    gl_context_test.cpp
    renderer_test.cpp
    shading_test.cpp
    render_pool_test.cpp
  LIBS dqanim::renderer_internal dqanim_test_run_cli
  LABELS gl)
# shaders.hpp and gl_context.hpp are private to the renderer: the GL tests read them from the
# sources, with the glad loader they include.
target_link_libraries(renderer_gl_test PRIVATE dqanim_glad)
add_dependencies(renderer_gl_test renderer_probe)
target_compile_definitions(renderer_gl_test PRIVATE
  DQANIM_RENDER_PROBE="$<TARGET_FILE:renderer_probe>")
