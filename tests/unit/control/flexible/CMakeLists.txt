motion_test(control_flexible_test LABELS unit
  SOURCES elastic_arm_test.cpp flexible_plant_test.cpp flexible_laws_test.cpp
  LIBS motion_control)
motion_test(control_flexible_alloc_test LABELS unit
  SOURCES flexible_alloc_test.cpp
  LIBS motion_control motion_alloc_trap)
motion_test(control_flexible_sim_bus_test LABELS unit
  SOURCES flexible_sim_bus_test.cpp
  LIBS motion_drivers)
