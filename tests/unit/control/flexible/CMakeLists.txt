motion_test(control_flexible_test LABELS unit
  SOURCES elastic_arm_test.cpp flexible_plant_test.cpp flexible_laws_test.cpp
  LIBS motion_control)
# The study's 15 closed-loop runs and its measured mode, under their own label: the sanitizer
# builds leave them out (the same laws and plant run there in control_flexible_test).
motion_test(control_flexible_study_test LABELS study
  SOURCES flexible_study_test.cpp flexible_measured_test.cpp
  LIBS motion_control)
motion_test(control_flexible_alloc_test LABELS unit
  SOURCES flexible_alloc_test.cpp
  LIBS motion_control motion_alloc_trap)
motion_test(control_flexible_sim_bus_test LABELS unit
  SOURCES flexible_sim_bus_test.cpp
  LIBS motion_drivers)
