# dqanim::mechanism — motion polynomials in and out: factorization and design inputs as values,
# the jobs that factor a motion polynomial or design one through poses, their JSON and text
# reports, and the URDF of their open chains. Depends on common, the policy, the kinematics (with
# their exact part, GMP) and the scene module's JSON reader and design input; nlohmann-json.
find_package(nlohmann_json 3.11 REQUIRED)

add_library(dqanim_mechanism STATIC
  src/design_report.cpp
  src/exact_design_input.cpp
  src/exact_number.cpp
  src/factor_input.cpp
  src/factor_report.cpp
  src/report_format.cpp
  src/urdf_writer.cpp
)
add_library(dqanim::mechanism ALIAS dqanim_mechanism)
target_include_directories(dqanim_mechanism PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(dqanim_mechanism PUBLIC dqanim::common dqanim::policy dqanim::kinematics
                                              dqanim::kinematics_exact dqanim::scene
                                              nlohmann_json::nlohmann_json
                                      PRIVATE $<BUILD_INTERFACE:dqanim::common_internal>
                                              $<BUILD_INTERFACE:dqanim::scene_internal>)
target_compile_features(dqanim_mechanism PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_mechanism)
dqanim_unity_build(dqanim_mechanism BATCH 8)
# Its private headers (report_format.hpp, exact_design_input.hpp) live beside the sources in src/;
# they include common's number formatting and the scene module's JSON reader, both internal.
dqanim_internal_headers(mechanism dqanim_mechanism dqanim::common_internal dqanim::scene_internal)

dqanim_install_module(mechanism dqanim_mechanism HEADERS
  design_report.hpp
  exact_number.hpp
  factor_input.hpp
  factor_report.hpp
  urdf_writer.hpp
)
