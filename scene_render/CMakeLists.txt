# dqanim::scene_render — scene → renderer glue: the bodies' meshes (primitives and files) uploaded
# once, and a renderer Frame per scene time (bodies, axes, trails, ghosts, screw axes, ground,
# world axes) or a strobe still. Depends on the scene (GL-free) and the renderer's public API.
add_library(dqanim_scene_render STATIC
  scene_meshes.cpp
  scene_view.cpp
)
add_library(dqanim::scene_render ALIAS dqanim_scene_render)
target_include_directories(dqanim_scene_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dqanim_scene_render PUBLIC dqanim::scene dqanim::renderer dqanim::kinematics)
target_compile_features(dqanim_scene_render PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_scene_render)
