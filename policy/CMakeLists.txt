# dqanim::policy — the resource policy: every limit on what one input may make dqanim allocate or
# compute, its default and its reason, and the policy files and environment variables that raise
# or lower them (docs/robustness.md, "Resource policy"). Depends on common only; nlohmann-json
# (header-only) reads policy files and is needed to build this library, not to link it.
find_package(nlohmann_json 3.11 REQUIRED)

add_library(dqanim_policy STATIC
  src/policy.cpp
)
add_library(dqanim::policy ALIAS dqanim_policy)
# Position-independent: the assimp module (renderer/src/assimp_module.hpp) links it.
set_target_properties(dqanim_policy PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(dqanim_policy PUBLIC dqanim::common
                      PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                              $<BUILD_INTERFACE:dqanim::common_internal>)
target_compile_features(dqanim_policy PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_policy)
dqanim_unity_build(dqanim_policy)

dqanim_install_module(policy dqanim_policy HEADERS
  policy.hpp
)
