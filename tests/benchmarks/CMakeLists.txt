# Google Benchmark programs: built with the tests, never run by ctest. Each block is one program.

# --- kinematics_benchmark: dual quaternion product, point transform, Slerp, ScLerp, against
# Eigen's Quaternion::slerp and GLM's slerp in the same binary.
find_package(benchmark REQUIRED)
find_package(glm CONFIG REQUIRED)
add_executable(kinematics_benchmark kinematics_benchmark.cpp)
target_link_libraries(kinematics_benchmark PRIVATE dqanim::kinematics benchmark::benchmark glm::glm)
target_compile_features(kinematics_benchmark PRIVATE cxx_std_20)
dqanim_set_warnings(kinematics_benchmark)
# --- end kinematics_benchmark

# --- png_benchmark: PNG encoder settings (dqanim/image/png.hpp), time and size against
# libspng's defaults in the same binary; decoding for reference.
find_package(benchmark REQUIRED)
add_executable(png_benchmark png_benchmark.cpp)
target_link_libraries(png_benchmark PRIVATE dqanim::image benchmark::benchmark)
target_compile_features(png_benchmark PRIVATE cxx_std_20)
dqanim_set_warnings(png_benchmark)
# --- end png_benchmark

# --- renderer_benchmark: the renderer's reference job (`dqanim render` of scenes/helix_cube.json,
# the helix cube of Example 2.7, 120 frames, run by preview::RenderJob) with and without PNG
# output, steady-state frame rates at 640×480 and 1920×1080, an 81,920-triangle icosphere, and
# the PNG encoder against stb_image_write's defaults (the baseline).
add_executable(renderer_benchmark renderer_benchmark.cpp)
target_link_libraries(renderer_benchmark PRIVATE dqanim::preview_internal
                      benchmark::benchmark)
target_include_directories(renderer_benchmark PRIVATE /usr/include/stb)
target_compile_definitions(renderer_benchmark PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dqanim_set_warnings(renderer_benchmark)
target_compile_features(renderer_benchmark PRIVATE cxx_std_20)
# --- end renderer_benchmark

# --- polynomial_benchmark: motion polynomial factorization (all 720 orders at n = 6 with shared
# prefixes against recomputing each from scratch, one at n = 8 and n = 16), with backward errors;
# one exact factorization (`factor --exact`) against one floating one of the same rational input.
find_package(benchmark REQUIRED)
add_executable(polynomial_benchmark polynomial_benchmark.cpp)
target_link_libraries(polynomial_benchmark PRIVATE dqanim::kinematics dqanim::kinematics_exact
                                                   benchmark::benchmark)
target_compile_features(polynomial_benchmark PRIVATE cxx_std_20)
dqanim_set_warnings(polynomial_benchmark)
# --- end polynomial_benchmark

# --- mesh_import_benchmark: per example mesh, the checks before assimp, the import in this
# process and the isolated import through `dqanim __import-mesh` (docs/robustness.md).
find_package(benchmark REQUIRED)
add_executable(mesh_import_benchmark mesh_import_benchmark.cpp)
# mesh_file_check.hpp is private to the renderer.
target_link_libraries(mesh_import_benchmark PRIVATE dqanim::renderer_internal benchmark::benchmark)
add_dependencies(mesh_import_benchmark dqanim)
target_compile_definitions(mesh_import_benchmark PRIVATE
  DQANIM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets" DQANIM_BINARY="$<TARGET_FILE:dqanim>")
target_compile_features(mesh_import_benchmark PRIVATE cxx_std_20)
dqanim_set_warnings(mesh_import_benchmark)
# --- end mesh_import_benchmark

# --- scene_view_benchmark: the scene view of a long parent chain (bounds, trails, a frame with
# ghosts) against the per-body chain evaluation it replaced, side by side.
find_package(benchmark REQUIRED)
add_executable(scene_view_benchmark scene_view_benchmark.cpp)
target_link_libraries(scene_view_benchmark PRIVATE dqanim::preview benchmark::benchmark)
target_compile_features(scene_view_benchmark PRIVATE cxx_std_20)
dqanim_set_warnings(scene_view_benchmark)
# --- end scene_view_benchmark

# --- trajectory_benchmark: a 10^6-row TUM and CSV trajectory file loaded by the scene's reader,
# against reading the bytes only and a std::strtod loop in the same binary; the whole scene load
# with its keyframe track, and the memory a row costs.
find_package(benchmark REQUIRED)
add_executable(trajectory_benchmark trajectory_benchmark.cpp)
target_link_libraries(trajectory_benchmark PRIVATE dqanim::scene dqanim::common_internal
                      benchmark::benchmark)
target_compile_features(trajectory_benchmark PRIVATE cxx_std_20)
dqanim_set_warnings(trajectory_benchmark)
# --- end trajectory_benchmark

# --- scene_renderer_soak: one warm SceneRenderer drawing 10^5 frames in one process; resident
# memory within 5 % and no blank frame (docs/performance.md, "SceneRenderer").
add_executable(scene_renderer_soak scene_renderer_soak.cpp)
target_link_libraries(scene_renderer_soak PRIVATE dqanim::preview)
target_include_directories(scene_renderer_soak PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(scene_renderer_soak PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_features(scene_renderer_soak PRIVATE cxx_std_20)
dqanim_set_warnings(scene_renderer_soak)
# --- end scene_renderer_soak
