# Unity builds of the libraries and the command line: CMake compiles each batch of a target's
# sources as one unit, so Eigen, nlohmann-json and CLI11 are parsed once per batch instead of once
# per file (docs/performance.md, "Building": the first `tools/dqanim render` builds these). Batches
# of 8 for the modules whose units are light beside the headers they parse (the CLI, scene,
# preview, mechanism, renderer, image), 6 for the template-heavy kinematics and 4 for the small
# modules: measured, the dqanim target's CPU time is within 2 % of its minimum and both cores
# stay busy to the end. A source whose internal types are members of a class
# declared in a header is kept out of the batches (SKIP_UNITY_BUILD_INCLUSION): in a batch GCC
# cannot tell that its anonymous namespace belongs to that file alone (-Wsubobject-linkage).
# -DDQANIM_UNITY_BUILD=OFF compiles file by file, for tools that want one unit per source.
option(DQANIM_UNITY_BUILD "Compile the libraries' and the CLI's sources in batches" ON)

# dqanim_unity_build(TARGET [BATCH N]): N sources a unit (default 4).
function(dqanim_unity_build target)
  cmake_parse_arguments(ARG "" "BATCH" "" ${ARGN})
  if(NOT ARG_BATCH)
    set(ARG_BATCH 4)
  endif()
  if(DQANIM_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${ARG_BATCH})
  endif()
endfunction()
