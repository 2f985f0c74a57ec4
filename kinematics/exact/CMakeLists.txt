# dqanim::kinematics_exact — the kinematics templates on GMP rationals (mpq_class) and the exact
# factorization of motion polynomials. A target of its own so that dqanim::kinematics needs no GMP;
# used by dqanim::mechanism (`dqanim factor --exact`, `dqanim design --exact`) and installed as the
# package's component kinematics_exact (its consumers need GMP's gmpxx).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)  # Debian: libgmp-dev (gmpxx.h, libgmpxx)

add_library(dqanim_kinematics_exact STATIC src/exact_factorization.cpp src/exact_design.cpp)
add_library(dqanim::kinematics_exact ALIAS dqanim_kinematics_exact)
target_include_directories(dqanim_kinematics_exact PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(dqanim_kinematics_exact PUBLIC dqanim::kinematics PkgConfig::GMPXX)
target_compile_features(dqanim_kinematics_exact PUBLIC cxx_std_20)
dqanim_set_warnings(dqanim_kinematics_exact)
dqanim_unity_build(dqanim_kinematics_exact)

dqanim_install_module(kinematics_exact dqanim_kinematics_exact MODULE kinematics/exact HEADERS
  exact_design.hpp
  exact_factorization.hpp
  rational.hpp
)
