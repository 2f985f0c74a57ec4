# A project outside dqanim that uses its installed CMake package, as a user's would
# (tests/consumer/install_test.sh configures it against a temporary install prefix).
#
#   DQANIM_CONSUMER=kinematics        find_package(dqanim COMPONENTS kinematics), links only the
#                                     kinematics: needs Eigen and nothing else
#   DQANIM_CONSUMER=kinematics-plain  plain find_package(dqanim), links only the kinematics: the
#                                     other components' packages are not looked up either
#   DQANIM_CONSUMER=mechanism         find_package(dqanim COMPONENTS mechanism): the program of
#                                     mechanism_consumer.cpp factors a motion polynomial file and
#                                     prints the JSON report (needs GMP and nlohmann-json, no GL)
#   DQANIM_CONSUMER=preview           find_package(dqanim COMPONENTS preview): the 13-line
#                                     program of preview_consumer.cpp writes frame I of a scene
#                                     through dqanim::preview::SceneRenderer (the front door)
cmake_minimum_required(VERSION 3.25)
project(dqanim_consumer LANGUAGES CXX)

set(DQANIM_CONSUMER kinematics CACHE STRING "kinematics, kinematics-plain, mechanism or preview")
if(DQANIM_CONSUMER STREQUAL "kinematics")
  find_package(dqanim 0.1 REQUIRED COMPONENTS kinematics)
elseif(DQANIM_CONSUMER STREQUAL "mechanism")
  find_package(dqanim 0.1 REQUIRED COMPONENTS mechanism)
elseif(DQANIM_CONSUMER STREQUAL "preview")
  find_package(dqanim 0.1 REQUIRED COMPONENTS preview)
else()
  find_package(dqanim 0.1 REQUIRED)
endif()

add_executable(kinematics_consumer kinematics_consumer.cpp)
target_link_libraries(kinematics_consumer PRIVATE dqanim::kinematics)

if(DQANIM_CONSUMER STREQUAL "mechanism")
  add_executable(mechanism_consumer mechanism_consumer.cpp)
  target_link_libraries(mechanism_consumer PRIVATE dqanim::mechanism)
endif()
if(DQANIM_CONSUMER STREQUAL "preview")
  add_executable(preview_consumer preview_consumer.cpp)
  target_link_libraries(preview_consumer PRIVATE dqanim::preview)
endif()
