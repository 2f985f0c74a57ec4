dqanim_add_test(kinematics_test
  SOURCES
    quaternion_test.cpp
  LIBS dqanim::kinematics
  LABELS kinematics)
