# The preview layer without GL: poses to renderer transforms, the frame files of a render, body
# meshes from scene specs, golden manifests, comparisons as JSON; internal headers too
# (frame_budget, frame_label, frame_set, frame_records, camera_fit).
dqanim_add_test(preview_test
  SOURCES pose_conversion_test.cpp frame_budget_test.cpp frame_label_test.cpp frame_set_test.cpp
    moving_camera_test.cpp scene_meshes_test.cpp scene_view_test.cpp golden_manifest_test.cpp
    comparison_json_test.cpp frame_records_test.cpp
  LIBS dqanim::preview_internal
  LABELS preview)
target_compile_definitions(preview_test PRIVATE DQANIM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# glTF in (scene/gltf_animation.hpp) and out (preview/gltf_export.hpp), GL-free; the Khronos
# validator (npm gltf-validator, tools/install-npm-peers.sh) checks the files, skipped without it.
# The test files are written with the internal gltf_builder.hpp, node meshes read with the scene's
# internal gltf_mesh.hpp.
dqanim_add_test(gltf_test
  SOURCES gltf_test.cpp
  LIBS dqanim::preview_internal dqanim_test_run_cli
  LABELS preview scene peers)
target_compile_definitions(gltf_test PRIVATE
  DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DQANIM_NPM_MODULES="${CMAKE_BINARY_DIR}/npm/node_modules")

# The preview layer with GL (skipped where no context can be made): the scene's GL set-up, the
# strobe still, the render job.
dqanim_add_test(preview_gl_test
  SOURCES default_lights_test.cpp framing_test.cpp ground_shadow_test.cpp label_render_test.cpp
    render_job_test.cpp
    scene_gl_test.cpp translucency_order_test.cpp
  LIBS dqanim::preview_internal
  LABELS preview gl)
# Internal headers of the preview layer (ground_shadow.hpp for its GL-free parts, frame_label.hpp).
target_compile_definitions(preview_gl_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The front door (preview/scene_renderer.hpp): the render job's pixels and bytes, errors, two
# renderers and two threads, and a short soak of a warm renderer. Skipped only where no GL context
# can be made at all.
dqanim_add_test(scene_renderer_test
  SOURCES scene_renderer_test.cpp
  LIBS dqanim::preview_internal Threads::Threads
  LABELS preview gl)
target_compile_definitions(scene_renderer_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Real mesh files of other programs (tests/preview/real_meshes/, each with its licence): imported
# through the checks and rendered. Skipped only where no GL context can be made.
dqanim_add_test(real_mesh_files_test
  SOURCES real_mesh_files_test.cpp
  LIBS dqanim::preview dqanim::renderer
  LABELS preview gl)
target_compile_definitions(real_mesh_files_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The golden suite (preview/golden_suite.hpp) on a tiny manifest in a temporary folder: update,
# check, missing and different frames, the report. Skipped only where no GL context can be made.
dqanim_add_test(golden_suite_test
  SOURCES golden_suite_test.cpp
  LIBS dqanim::preview
  LABELS preview gl)
