# dqanim::common — the small pieces every module shares: Result<T>/Error, the assertion macro,
# atomic file writes, bounded file reading, regular-file opening, number formatting, did-you-mean and the bounded queue. POSIX and the
# standard library only; nothing of ours.
add_library(dqanim_common STATIC
  src/atomic_file.cpp
  src/content_hash.cpp
  src/huge_pages.cpp
  src/number_format.cpp
  src/number_text.cpp
  src/output_path.cpp
  src/read_file.cpp
  src/regular_file.cpp
  src/suggest.cpp
  src/version.cpp
)
add_library(dqanim::common ALIAS dqanim_common)
# Position-independent: the assimp module (renderer/src/assimp_module.hpp) links it.
set_target_properties(dqanim_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(dqanim_common PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_features(dqanim_common PUBLIC cxx_std_20)
# The version the render manifests record and `dqanim --version` prints.
set_source_files_properties(src/version.cpp PROPERTIES COMPILE_DEFINITIONS
                            DQANIM_VERSION="${PROJECT_VERSION}")
dqanim_set_warnings(dqanim_common)

dqanim_install_module(common dqanim_common)
