# dqanim::image — images in memory (image.hpp), PNG reading and writing (libspng + zlib), the
# image comparison behind `dqanim diff` and its HTML report, the frame-sequence writer (PNG files
# written atomically on writer threads), and text drawn into images (stb_truetype with DejaVu Sans
# built in). No GL: usable by the renderer, the CLI and the tests.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # vectorized Adler-32 and CRC-32
find_package(ZLIB REQUIRED)

add_library(dqanim_image STATIC
  src/bound_options.cpp
  src/frame_writer.cpp
  src/diff_report.cpp
  src/image_compare.cpp
  src/perceptual_metrics.cpp
  src/png.cpp
  src/png_fast_decode.cpp
  src/run_deflate.cpp
  src/text.cpp
  src/embedded_font.cpp
)
add_library(dqanim::image ALIAS dqanim_image)
find_package(Threads REQUIRED)
target_link_libraries(dqanim_image PUBLIC dqanim::common dqanim::policy Threads::Threads
                      PRIVATE PkgConfig::SPNG PkgConfig::DEFLATE ZLIB::ZLIB
                              $<BUILD_INTERFACE:dqanim::common_internal>)
target_compile_features(dqanim_image PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_image)
dqanim_unity_build(dqanim_image BATCH 8)
# its internal types are members of a class of its header (cmake/DqanimUnityBuild.cmake)
set_source_files_properties(src/frame_writer.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# pixelmatch's counts depend on each product being rounded on its own, as in JavaScript: no fused
# multiply-add (which -march settings with FMA would otherwise allow).
set_source_files_properties(src/perceptual_metrics.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# The font text is drawn with, embedded into the library (src/embedded_font.cpp) so that labels do
# not depend on the fonts of the machine that renders. Debian's fonts-dejavu-core installs it; the
# header-only rasteriser is libstb-dev's <stb/stb_truetype.h>.
find_file(DQANIM_FONT_FILE DejaVuSans.ttf
          PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH REQUIRED
          DOC "The TrueType font embedded into dqanim::image (DejaVu Sans)")
find_path(DQANIM_STB_INCLUDE_DIR stb/stb_truetype.h REQUIRED
          DOC "The directory holding stb/stb_truetype.h (libstb-dev)")
file(SHA256 "${DQANIM_FONT_FILE}" DQANIM_FONT_SHA256)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${DQANIM_FONT_FILE}")
set_source_files_properties(src/embedded_font.cpp PROPERTIES
  OBJECT_DEPENDS "${DQANIM_FONT_FILE}"
  COMPILE_DEFINITIONS "DQANIM_FONT_FILE=\"${DQANIM_FONT_FILE}\";DQANIM_FONT_SHA256=\"${DQANIM_FONT_SHA256}\"")
target_include_directories(dqanim_image SYSTEM PRIVATE ${DQANIM_STB_INCLUDE_DIR})

# Internal (src/dqanim/image/ and src/): the run-only deflate of the fast PNG encoder, the fast
# decoder, the embedded font, the RGBA view.
dqanim_internal_headers(image dqanim_image)
# Public: images, PNG reading and writing, the comparison and its measures and report, the frame
# writer, text.
dqanim_install_module(image dqanim_image HEADERS
  bound_options.hpp
  diff_report.hpp
  frame_writer.hpp
  image.hpp
  image_compare.hpp
  perceptual_metrics.hpp
  png.hpp
  text.hpp
)
