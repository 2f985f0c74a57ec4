# dqanim::image — images in memory (image.hpp), PNG reading and writing (libspng + zlib) and the
# image comparison behind `dqanim diff`. No GL: usable by the renderer, the CLI and the tests.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # vectorized Adler-32 and CRC-32
find_package(ZLIB REQUIRED)

add_library(dqanim_image STATIC
  png.cpp
  run_deflate.cpp
  image_compare.cpp
)
add_library(dqanim::image ALIAS dqanim_image)
target_include_directories(dqanim_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dqanim_image PUBLIC dqanim::common PRIVATE PkgConfig::SPNG PkgConfig::DEFLATE ZLIB::ZLIB)
target_compile_features(dqanim_image PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_image)
