dqanim_add_test(polynomial_test
  SOURCES
    dual_quaternion_polynomial_test.cpp
    factorization_test.cpp
    joint_frames_test.cpp
    linkage_test.cpp
    motion_polynomial_motion_test.cpp
    normalization_test.cpp
    pose_interpolation_test.cpp
    real_polynomial_test.cpp
  LIBS dqanim::kinematics
  LABELS polynomial)


# Exact rational arithmetic (GMP): a target of its own, like the library.
dqanim_add_test(polynomial_exact_test
  SOURCES exact_factorization_test.cpp exact_design_test.cpp
  LIBS dqanim::kinematics_exact
  LABELS polynomial)
