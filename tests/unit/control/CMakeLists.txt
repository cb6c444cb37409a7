motion_test(control_foundation_test LABELS unit
  SOURCES two_link_arm_test.cpp pid_test.cpp quintic_test.cpp
  LIBS motion_control)
