motion_test(control_flexible_test LABELS unit flexible
  SOURCES elastic_arm_test.cpp flexible_plant_test.cpp
  LIBS motion_control)
