# Numerics under stress (docs/robustness.md): extreme keys and translations through the motions,
# nearly equal and nearly non-generic factors through the factorization.
dqanim_add_test(stress_test
  SOURCES
    kinematics_stress_test.cpp
    polynomial_stress_test.cpp
  LIBS dqanim::kinematics
  LABELS stress)
