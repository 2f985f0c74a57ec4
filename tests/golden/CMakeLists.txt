# Golden-image suite: every example scene rendered at 160×120 and compared with tests/golden/<stem>/
# within the bounds of manifest.txt (one entry per scene, with its reason), all in one process:
# `dqanim golden check`. A failing frame's render and diff image go to golden-out/<stem>/ of the
# build folder and their paths are printed. `tools/dqanim update-golden` re-renders the goldens.
set(golden_selftest ${CMAKE_CURRENT_SOURCE_DIR}/golden_selftest.sh)
set(golden_out ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME golden.suite
         COMMAND $<TARGET_FILE:dqanim> golden check ${CMAKE_CURRENT_SOURCE_DIR}/manifest.txt
                 --out ${golden_out}/golden-out --verbose)
set_tests_properties(golden.suite PROPERTIES LABELS "golden;gl" TIMEOUT 180)

# The suite catches a real change: a colour 5/255 off, a body moved by 0.05 units.
add_test(NAME golden.catches_colour_change
         COMMAND bash ${golden_selftest} catches $<TARGET_FILE:dqanim> ${PROJECT_SOURCE_DIR}
                 ${golden_out} colour_change helix_cube
                 "s/\"color\": \\[0.87, 0.45, 0.2\\]/\"color\": [0.87, 0.45, 0.22]/")
add_test(NAME golden.catches_moved_body
         COMMAND bash ${golden_selftest} catches $<TARGET_FILE:dqanim> ${PROJECT_SOURCE_DIR}
                 ${golden_out} moved_body parent_child "s/\\[1.05, 0, 0.1\\]/[1.1, 0, 0.1]/")
add_test(NAME golden.update_is_idempotent
         COMMAND bash ${golden_selftest} idempotent $<TARGET_FILE:dqanim> ${PROJECT_SOURCE_DIR}
                 ${golden_out})
# ... and lets another rasterizer's rounding through (the stand-in for other Mesa versions/CPUs).
add_test(NAME golden.softpipe_within_bounds
         COMMAND bash ${golden_selftest} noise $<TARGET_FILE:dqanim> ${PROJECT_SOURCE_DIR}
                 ${golden_out})
set_tests_properties(golden.catches_colour_change golden.catches_moved_body
                     golden.update_is_idempotent golden.softpipe_within_bounds PROPERTIES LABELS "golden;gl" TIMEOUT 180)
add_test(NAME golden.covers_every_scene
         COMMAND bash ${golden_selftest} covers ${PROJECT_SOURCE_DIR})
set_tests_properties(golden.covers_every_scene PROPERTIES LABELS golden TIMEOUT 60)
