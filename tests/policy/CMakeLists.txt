# The resource policy: every limit at and just over its default, policy files, the environment.
dqanim_add_test(policy_test
  SOURCES policy_test.cpp
  LIBS dqanim::policy
  LABELS policy)
target_compile_definitions(policy_test PRIVATE DQANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
