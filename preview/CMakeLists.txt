# dqanim::preview — scene → pictures: the bodies' meshes (primitives and files) uploaded once, a
# renderer draw list per scene time (bodies, axes, trails, ghosts, screw axes, ground, world axes) or
# a strobe still, and the render job that turns a scene into PNG frames.
add_library(dqanim_preview STATIC
  src/camera_fit.cpp
  src/comparison_json.cpp
  src/contact_sheet.cpp
  src/frame_budget.cpp
  src/frame_label.cpp
  src/frame_records.cpp
  src/frame_set.cpp
  src/gltf_builder.cpp
  src/gltf_export.cpp
  src/golden_manifest.cpp
  src/golden_suite.cpp
  src/ground_shadow.cpp
  src/render_check.cpp
  src/render_job.cpp
  src/render_manifest.cpp
  src/render_pool_cache.cpp
  src/scene_gl.cpp
  src/scene_framing.cpp
  src/scene_info.cpp
  src/scene_renderer.cpp
  src/scene_meshes.cpp
  src/scene_view.cpp
  src/scene_view_bounds.cpp
  src/scene_view_camera.cpp
  src/scene_view_linkage.cpp
  src/scene_view_overlays.cpp
)
add_library(dqanim::preview ALIAS dqanim_preview)
target_link_libraries(dqanim_preview PUBLIC dqanim::common dqanim::policy dqanim::kinematics dqanim::image
                                            dqanim::renderer dqanim::scene
                                     PRIVATE $<BUILD_INTERFACE:dqanim::common_internal>
                                             $<BUILD_INTERFACE:dqanim::scene_internal>)
target_compile_features(dqanim_preview PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_preview)
dqanim_unity_build(dqanim_preview BATCH 8)
# its internal types are members of a class of its header (cmake/DqanimUnityBuild.cmake)
set_source_files_properties(src/golden_suite.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Internal (src/dqanim/preview/ and src/): the camera framing, the label layout, the glTF writer,
# the frame budget, the frame files of a render directory, the ground shadow.
dqanim_internal_headers(preview dqanim_preview dqanim::common_internal dqanim::scene_internal)
# Public: the entry points — a scene's DrawList (SceneView), its GL side (SceneGl, SceneMeshes), the
# render job and its manifest, the strobe still, the contact sheet, the glTF export — and the
# conversion of poses to renderer transforms for a user who builds Frames of their own.
dqanim_install_module(preview dqanim_preview HEADERS
  contact_sheet.hpp
  gltf_export.hpp
  pose_conversion.hpp
  comparison_json.hpp
  golden_manifest.hpp
  golden_suite.hpp
  render_check.hpp
  render_job.hpp
  render_manifest.hpp
  render_pool_cache.hpp
  scene_gl.hpp
  scene_info.hpp
  scene_meshes.hpp
  scene_renderer.hpp
  scene_view.hpp
)
