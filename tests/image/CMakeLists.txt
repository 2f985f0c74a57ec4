find_package(ZLIB REQUIRED)

# The image library: PNG codec, comparison and its report, atomic writes; with internal headers
# (run_deflate.hpp; common's output_path.hpp and bounded_queue.hpp).
dqanim_add_test(image_test
  SOURCES
    png_test.cpp
    run_deflate_test.cpp
    image_compare_test.cpp
    bound_options_test.cpp
    diff_report_test.cpp
    perceptual_metrics_test.cpp
    frame_writer_test.cpp
    text_test.cpp
    allocation_tracker.cpp
  LIBS dqanim::image_internal dqanim::common_internal ZLIB::ZLIB
  LABELS image)


# `--metric yiq` against pixelmatch 7.2 under node (BUILD/npm/node_modules, installed by
# tools/install-npm-peers.sh, which `tools/dqanim test` runs and the `npm_peers` target runs on
# request); the tests skip with a message when the peers are not installed.
dqanim_add_test(image_peer_test
  SOURCES pixelmatch_crosscheck_test.cpp
  LIBS dqanim::image dqanim_test_run_cli
  LABELS image peers)
target_compile_definitions(image_peer_test PRIVATE
  DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DQANIM_NPM_MODULES="${CMAKE_BINARY_DIR}/npm/node_modules")
add_custom_target(npm_peers
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/install-npm-peers.sh ${CMAKE_BINARY_DIR}
  COMMENT "pixelmatch 7.2, pngjs and odiff-bin into ${CMAKE_BINARY_DIR}/npm"
  VERBATIM)
