dqanim_add_test(kinematics_test
  SOURCES
    dual_number_test.cpp
    dual_quaternion_test.cpp
    helix_test.cpp
    homogeneous_matrix_test.cpp
    interpolation_test.cpp
    joint_motion_test.cpp
    keyframe_spline_test.cpp
    keyframe_track_test.cpp
    lagrange_test.cpp
    motions_test.cpp
    pose_derivatives_test.cpp
    quaternion_test.cpp
    screw_test.cpp
    small_angle_test.cpp
  LIBS dqanim::kinematics
  LABELS kinematics)
