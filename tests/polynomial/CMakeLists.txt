dqanim_add_test(polynomial_test
  SOURCES
    dual_quaternion_polynomial_test.cpp
    factorization_test.cpp
    linkage_test.cpp
    motion_polynomial_motion_test.cpp
    normalization_test.cpp
    pose_interpolation_test.cpp
    real_polynomial_test.cpp
  LIBS dqanim::kinematics
  LABELS polynomial)

