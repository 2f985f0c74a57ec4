# dqanim::common — the small pieces every module shares: Result<T>/Error, the assertion macro,
# atomic file writes, bounded file reading, regular-file opening, number formatting, did-you-mean
# and the bounded queue. POSIX and the standard library only; nothing of ours.
add_library(dqanim_common STATIC
  src/atomic_file.cpp
  src/content_hash.cpp
  src/huge_pages.cpp
  src/message_text.cpp
  src/number_format.cpp
  src/number_text.cpp
  src/output_path.cpp
  src/read_file.cpp
  src/regular_file.cpp
  src/suggest.cpp
  src/undoable_writes.cpp
  src/version.cpp
)
add_library(dqanim::common ALIAS dqanim_common)
# Position-independent: the assimp module (renderer/src/assimp_module.hpp) links it.
set_target_properties(dqanim_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(dqanim_common PUBLIC cxx_std_20)
# The version the render manifests record and `dqanim --version` prints.
set_source_files_properties(src/version.cpp PROPERTIES COMPILE_DEFINITIONS
                            DQANIM_VERSION="${PROJECT_VERSION}")
dqanim_set_warnings(dqanim_common)
dqanim_unity_build(dqanim_common)

# Internal (src/dqanim/common/): the shared plumbing of the other modules' sources and of the CLI —
# bounded file reading, regular-file opening, output-path checks, number formatting and number
# text, names from files in messages, did-you-mean, content hashes, the bounded queue, huge-page advice, the sanitizer probe.
# Every module links dqanim::common_internal privately.
dqanim_internal_headers(common dqanim_common)
# Public: the result type and the assertion macro every header of the API uses, and the atomic
# writes whose write-call hook (WriteCall) the frame writer and the render job take, and the
# input files every output is checked against (input_file.hpp: scene_inputs.hpp and the URDF
# writers' declarations use it).
dqanim_install_module(common dqanim_common HEADERS
  assert.hpp
  atomic_file.hpp
  input_file.hpp
  result.hpp
  version.hpp
)
