# dqanim::common — the small pieces every module shares: Result<T>/Error (result.hpp) and atomic
# file writes (atomic_file.hpp). POSIX only; no third-party dependencies.
add_library(dqanim_common STATIC
  atomic_file.cpp
)
add_library(dqanim::common ALIAS dqanim_common)
target_include_directories(dqanim_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(dqanim_common PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_common)
