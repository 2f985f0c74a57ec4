# Runs check_layers.py on fixture_bad/ and expects exit 1 with exactly its three violations.
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${FIXTURE} ${TABLE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "expected exit 1, got ${rc}\n${out}${err}")
endif()
foreach(expected
    "kinematics/src/uses_renderer.cpp:3: kinematics may not include renderer (dqanim/renderer/draw_list.hpp)"
    "kinematics/src/uses_renderer.cpp:4: kinematics may not use glm (glm/vec3.hpp)"
    "renderer/include/dqanim/renderer/uses_scene.hpp:4: renderer may not include scene (dqanim/scene/scene_file.hpp)"
    "3 include(s) break the layering")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "missing from the output: ${expected}\n--- output:\n${out}")
  endif()
endforeach()
